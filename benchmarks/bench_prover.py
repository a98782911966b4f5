"""Cost of the prover: one split-identity proof, and checking a 1,000-rule world model.

Both are measured against building the same z3 formulas alone (the encoding
of :mod:`sbl_engine.prover.encoding`, no solving), so the ratio shows what
solving, confirming and bookkeeping add. Rules are generated deterministically
with :func:`sbl_engine.logic.split`, ``refine`` and ``abstract`` from a fixed
seed. Target: a split-identity proof with up to 10 atoms in under 5 ms.

Run: ``python benchmarks/bench_prover.py [--quick] [--json]``.
"""

from __future__ import annotations

import argparse
import json
import random
import statistics
import time
from collections.abc import Callable

from sbl_engine import logic
from sbl_engine.prover.encoding import encode
from sbl_engine.prover.theorems import (
    abstraction_formula,
    check_model,
    pair_formula,
    split_formula,
    split_identity,
)
from sbl_rules import And, Clause, Condition, Not, Or, Prediction, Rule, WorldModel
from sbl_rules.ops import Op

FEATURES = ("RedWall", "BlueWall", "GreenWall", "YellowWall", "WhiteFloor", "Range")
ACTIONS = ("FORWARD", "BACKWARD", "LEFT", "RIGHT")


def _clause(rng: random.Random, atoms: int, make: Callable[[random.Random], Clause]) -> Clause:
    clause = make(rng)
    for _ in range(atoms - 1):
        other = make(rng)
        clause = rng.choice((And, Or))(clause, Not(other) if rng.random() < 0.3 else other)
    return clause


def _condition(rng: random.Random) -> Clause:
    return Condition(rng.choice(FEATURES), rng.choice(list(Op)), rng.randrange(0, 400))


def _prediction(rng: random.Random) -> Clause:
    value = rng.randrange(-50, 400) if rng.random() < 0.2 else None
    return Prediction(rng.choice(FEATURES), rng.choice(list(Op)), value)


def _split(rng: random.Random, index: int) -> tuple[Rule, Rule, Rule]:
    """A rule with 3 condition and 2 prediction atoms, split on 3 more and a P2 of 2: 10 atoms."""
    rule = Rule(str(index), _clause(rng, 3, _condition), rng.choice(ACTIONS), _clause(rng, 2, _prediction))
    first, second = logic.split(rule, _clause(rng, 3, _condition), _clause(rng, 2, _prediction), f"{index}.1")
    return rule, first, second


def _median_seconds(run: Callable[[], object], repeats: int) -> float:
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        samples.append(time.perf_counter() - start)
    return statistics.median(samples)


def measure_split(count: int, repeats: int, seed: int = 1) -> dict[str, float]:
    """Median seconds of one split-identity proof, and of encoding its formula alone."""
    rng = random.Random(seed)
    splits = [_split(rng, i) for i in range(count)]
    for split in splits:
        split_identity(*split).raise_if_violated()
    prove = [_median_seconds(lambda s=split: split_identity(*s), repeats) for split in splits]
    build = [_median_seconds(lambda s=split: encode(split_formula(*s)), repeats) for split in splits]
    return {"proof": statistics.median(prove), "build": statistics.median(build)}


def build_model(size: int, seed: int = 2) -> WorldModel:
    """A valid model of about ``size`` rules: split pairs, some refined, and their abstractions."""
    rng = random.Random(seed)
    rules: list[Rule] = []
    index = 0
    while len(rules) < size:
        rule = Rule(str(index), _clause(rng, 2, _condition), rng.choice(ACTIONS), _clause(rng, 1, _prediction))
        if size - len(rules) == 1:
            rules.append(rule)
            break
        p2 = _clause(rng, 1, _prediction) if rng.random() < 0.6 else None
        first, second = logic.split(rule, _clause(rng, 2, _condition), p2, f"{index}.1")
        for _ in range(rng.randrange(3)):
            if rng.random() < 0.5:
                first, second = logic.refine(first, second, _clause(rng, 1, _condition))
            else:
                second, first = logic.refine(second, first, _clause(rng, 1, _condition))
        rules += [first, second]
        abstract = logic.abstract(first, second, f"A{index}")
        if abstract is not None and len(rules) < size:
            rules.append(abstract)
        index += 1
    return WorldModel(actions=ACTIONS, rules=tuple(rules))


def _encode_model(model: WorldModel) -> None:
    by_id = {r.id: r for r in model.rules}
    for first, second in model.pairs():
        encode(pair_formula(first, second))
    for rule in model.rules:
        if rule.abstract and len(rule.sources) == 2:
            formula = abstraction_formula((by_id[rule.sources[0]], by_id[rule.sources[1]]), rule)
            if formula is not None:
                encode(formula)


def measure_model(size: int, repeats: int) -> dict[str, float]:
    """Seconds to check a ``size``-rule model, and to encode its formulas alone."""
    model = build_model(size)
    failed = check_model(model)
    if failed:
        raise SystemExit(f"the generated model fails its identities: {failed[0].describe()}")
    pairs = len(model.pairs())
    abstracts = sum(1 for r in model.rules if r.abstract)
    return {
        "rules": len(model.rules),
        "pairs": pairs,
        "abstract": abstracts,
        "check": _median_seconds(lambda: check_model(model), repeats),
        "build": _median_seconds(lambda: _encode_model(model), repeats),
    }


def main() -> None:
    """Print (or ``--json``) the medians and ratios."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer rules and repeats")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args()
    split = measure_split(count=10 if args.quick else 50, repeats=5 if args.quick else 21)
    model = measure_model(size=1000, repeats=1 if args.quick else 3)
    figures = {
        "split_identity_ms": split["proof"] * 1000,
        "split_build_ms": split["build"] * 1000,
        "split_ratio": split["proof"] / split["build"],
        "model_rules": model["rules"],
        "model_pairs": model["pairs"],
        "model_abstract_rules": model["abstract"],
        "check_model_s": model["check"],
        "model_build_s": model["build"],
        "model_ratio": model["check"] / model["build"],
    }
    if args.json:
        print(json.dumps(figures, indent=2))
        return
    print("split identity, 10 atoms (median of the proofs):")
    print(f"  proof           {figures['split_identity_ms']:8.3f} ms   (target < 5 ms)")
    print(f"  z3 formula only {figures['split_build_ms']:8.3f} ms   ratio {figures['split_ratio']:.1f}")
    print(f"check_model, {model['rules']} rules ({model['pairs']} pairs, {model['abstract']} abstract):")
    print(f"  check           {figures['check_model_s']:8.3f} s")
    print(f"  z3 formula only {figures['model_build_s']:8.3f} s    ratio {figures['model_ratio']:.1f}")


if __name__ == "__main__":
    main()
