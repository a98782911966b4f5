"""Cost of the prover: one split-identity proof, and checking a 1,000-rule world model.

A thin front end over :mod:`sbl_engine.benchmarking.prover` (``sbl bench``
runs the whole suite). Both figures are set beside building the same z3
formulas alone, so the ratio shows what solving, confirming and bookkeeping
add. The limit: a split-identity proof with up to 10 atoms in under 5 ms.

Run: ``python benchmarks/bench_prover.py [--quick] [--json]``.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sbl_engine.benchmarking import measure_model, measure_split


def main() -> None:
    """Print (or ``--json``) the medians and ratios."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer splits and repeats")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args()
    split = measure_split(count=10 if args.quick else 50, repeats=5 if args.quick else 21)
    model = measure_model(size=1000, repeats=1 if args.quick else 3)
    figures = {
        "split_identity_ms": split["proof_ms"],
        "split_build_ms": split["formula_ms"],
        "split_ratio": split["proof_over_formula"],
        "model_rules": model["rules"],
        "model_pairs": model["pairs"],
        "model_abstract_rules": model["abstract"],
        "check_model_s": model["check_s"],
        "model_build_s": model["formulas_s"],
        "model_ratio": model["check_over_formulas"],
    }
    if args.json:
        print(json.dumps(figures, indent=2))
        return
    print("split identity, 10 atoms (median of the proofs):")
    print(f"  proof           {split['proof_ms']:8.3f} ms   (limit < 5 ms)")
    print(f"  z3 formula only {split['formula_ms']:8.3f} ms   ratio {split['proof_over_formula']:.1f}")
    print(f"check_model, {model['rules']} rules ({model['pairs']} pairs, {model['abstract']} abstract):")
    print(f"  check           {model['check_s']:8.3f} s")
    print(f"  z3 formula only {model['formulas_s']:8.3f} s    ratio {model['check_over_formulas']:.1f}")


if __name__ == "__main__":
    main()
