"""``sbl bench``: the performance suite of :mod:`sbl_engine.benchmarking`.

::

    sbl bench            # everything, models up to 10,000 rules: 15-30 minutes
    sbl bench --quick    # models up to 1,000 rules, 70 actions of one demo run, eight short goal runs: minutes
    sbl bench --json     # one JSON object on standard output

It times the learner's cycle and rule selection (indexed against a naive
scan), the planner, the prover, model files (against PyYAML's C parser and
emitters) and their memory, the robot per frame, whole learning cycles per
action at the demo's settings, and goal-seeking runs (the learner's and the
planner's cost beside the world's, alone and from a model grown in other
boxes), and sets each limited figure beside its limit. Progress goes to
standard error. The JSON keys are documented in
:mod:`sbl_engine.benchmarking.suite`: flat figures named with their unit and
model size, plus the ``machine``, ``run`` and ``limits`` blocks. The exit
status is 0 whether or not the limits are met: timings depend on the
machine and its load, which the output reports.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

__all__ = ["bench", "format_figures", "register"]


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add ``bench`` to the ``sbl`` parser."""
    parser = subparsers.add_parser(
        "bench",
        help="run the performance suite: engine, planner, prover, files, memory, robot",
        description="Time the engine, planner, prover, model files and the robot, with the machine, "
        "and set each limited figure beside its limit. Progress goes to standard error.",
    )
    parser.add_argument(
        "--quick",
        action="store_true",
        help="models up to 1,000 rules, the first 70 actions of one demo run, four short goal-seeking runs "
        "alone and four from a model grown in two other boxes",
    )
    parser.add_argument("--json", action="store_true", help="print one JSON object of every figure")
    parser.set_defaults(handler=bench)


def _number(value: Any) -> str:
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def format_figures(results: dict[str, Any]) -> str:
    """The suite's results as text: the machine, each section's figures, then the limits."""
    from sbl_engine.benchmarking.suite import unit_of

    machine = results["machine"]
    run = results["run"]
    lines = [
        f"sbl bench ({run['sizes']}): {run['seconds']:.1f} s wall, {run['cpu_seconds']:.1f} s CPU",
        "machine: " + ", ".join(f"{key} {value}" for key, value in machine.items()),
    ]
    section = None
    for key in sorted(k for k, v in results.items() if not isinstance(v, dict)):
        head = key.split("_")[0]
        if head != section:
            section = head
            lines.append(f"{section}:")
        lines.append(f"  {key:<48} {_number(results[key]):>12} {unit_of(key) or ''}".rstrip())
    lines.append("limits (each figure must stay below its limit):")
    for key, limit in results["limits"].items():
        verdict = "met" if limit["met"] else "MISSED"
        lines.append(f"  {key:<48} {_number(limit['figure']):>12} < {_number(limit['limit'])}  {verdict}")
    return "\n".join(lines)


def bench(args: argparse.Namespace) -> int:
    """Run ``sbl bench``; prints the figures (or one JSON object) and returns 0."""
    from sbl_engine.benchmarking import FULL, QUICK, run_suite

    def progress(section: str) -> None:
        print(f"sbl bench: {section}...", file=sys.stderr, flush=True)

    results = run_suite(QUICK if args.quick else FULL, progress=progress)
    if args.json:
        print(json.dumps(results, indent=2, sort_keys=True, allow_nan=False))
    else:
        print(format_figures(results))
    return 0
