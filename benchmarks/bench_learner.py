"""Benchmark of the learner's cycle, rule selection and the planner, at small and large models.

A thin front end over :mod:`sbl_engine.benchmarking` (``sbl bench`` runs the
whole suite): the engine time of one learning cycle, indexed rule selection
against a naive scan (as a ratio), and planning time to goal scenes, on the
symbolic box world with large models learned in renamed rooms
(:mod:`sbl_engine.benchmarking.rooms`). The limits: under 0.5 ms per cycle at
50 rules, planning under 100 ms at 1,000 rules.

Usage::

    python benchmarks/bench_learner.py [--quick] [--json]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sbl_engine.benchmarking import (
    learned_rooms,
    measure_cycle,
    measure_planner,
    measure_selection,
    model_of,
    trajectory,
)


def main(argv: list[str] | None = None) -> int:
    """Print (or ``--json``) the cycle, selection and planner figures at each size."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="models up to 1,000 rules, fewer steps and goals")
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    args = parser.parse_args(argv)
    quick = ((50, 100, 1000), 300, 200, 12)
    sizes, steps, cycles, goals = quick if args.quick else ((50, 100, 1000, 10000), 500, 600, 40)
    began = time.perf_counter()
    rooms = learned_rooms(max(sizes), steps)
    walk = trajectory(cycles)
    results: dict[str, object] = {}
    for size in sizes:
        rules = model_of(rooms, size)
        results[f"cycle@{size}"] = measure_cycle(rules, walk)
        results[f"selection@{size}"] = measure_selection(rules, walk)
        results[f"planner@{size}"] = measure_planner(rules, goals)
    results["seconds"] = time.perf_counter() - began
    if args.json:
        print(json.dumps(results, indent=2, sort_keys=True))
        return 0
    for name, values in results.items():
        if isinstance(values, dict):
            shown = ", ".join(f"{k} {v:.3g}" if isinstance(v, float) else f"{k} {v}" for k, v in values.items())
            print(f"{name:17} {shown}")
    print(f"{'total':17} {results['seconds']:.1f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
