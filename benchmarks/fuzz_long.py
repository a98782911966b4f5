"""A long fuzz run of every reader of untrusted input: the strategies of ``tests/test_fuzz.py``, many more examples.

Random text and bytes and mutations of the shipped valid files go to the
notation parser, the YAML, JSON and ``.sbl`` model loaders and the world-file
loader (:mod:`fuzzing`). Each input must be accepted or refused with sbl's own
located error. Failures do not stop the run: each distinct one (exception
type and where it was raised) is printed once with the smallest input
hypothesis found, and the exit status is 1 when there was any. Reports the
inputs tried and the slowest one per target.

Run: ``python benchmarks/fuzz_long.py [--examples N] [--seed N] [--target NAME ...] [--json]``.
"""

from __future__ import annotations

import argparse
import functools
import json
import sys
import tempfile
import time
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]

import fuzzing  # noqa: E402
from hypothesis import HealthCheck, given, seed, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

FILE_TARGETS = (".yaml", ".json", ".sbl", ".world.yaml")
"""The file loaders, by the suffix of the file they are given (``.world.yaml``: the world loader)."""


Make = Callable[[Any], tuple[Callable[[], object], str, str]]
"""How one drawn input becomes ``(read, text, source)`` for :func:`fuzzing.check_refusal`."""


def _text_target(read: Callable[[str, str], object]) -> Make:
    def make(text: str) -> tuple[Callable[[], object], str, str]:
        return functools.partial(read, text, fuzzing.SOURCE), text, fuzzing.SOURCE

    return make


def _targets(folder: Path) -> dict[str, tuple[st.SearchStrategy[Any], Make]]:
    """Each target: its strategy, and how to turn one drawn input into ``(read, text, source)``."""
    targets: dict[str, tuple[st.SearchStrategy[Any], Make]] = {}
    for name, read in fuzzing.TEXT_TARGETS.items():
        seeds = fuzzing.WORLD_SEEDS if name.startswith("world") else fuzzing.MODEL_SEEDS
        targets[name] = (fuzzing.fuzz_text(seeds), _text_target(read))
    for suffix in FILE_TARGETS:
        seeds = fuzzing.WORLD_SEEDS if suffix == ".world.yaml" else fuzzing.MODEL_SEEDS
        targets[f"file{suffix}"] = (
            fuzzing.fuzz_bytes(seeds),
            functools.partial(fuzzing.load_file, folder, suffix=suffix),
        )
    return targets


def fuzz(name: str, strategy: st.SearchStrategy[Any], make: Make, examples: int, at: int) -> dict[str, Any]:
    """Run one target for ``examples`` inputs; its figures and its distinct failures."""
    failures: dict[tuple[str, str, int], str] = {}
    tried, slowest, slowest_input = 0, 0.0, None

    @seed(at)
    @settings(max_examples=examples, deadline=None, database=None, suppress_health_check=list(HealthCheck))
    @given(strategy)
    def run(value: Any) -> None:
        nonlocal tried, slowest, slowest_input
        tried += 1
        read, text, source = make(value)
        start = time.perf_counter()
        try:
            fuzzing.check_refusal(read, text, source)
        except BaseException as error:
            frame = traceback.extract_tb(error.__traceback__)[-1]
            key = (type(error).__name__, frame.filename, frame.lineno or 0)
            if key not in failures:
                failures[key] = (
                    f"{type(error).__name__}: {error} (at {frame.filename}:{frame.lineno})\n  input {value!r:.300}"
                )
        elapsed = time.perf_counter() - start
        if elapsed > slowest:
            slowest, slowest_input = elapsed, value

    run()
    return {
        "target": name,
        "inputs": tried,
        "slowest_s": round(slowest, 4),
        "slowest_input": repr(slowest_input)[:120],
        "failures": list(failures.values()),
    }


def main() -> int:
    """Fuzz every target (or those named) and print what was found."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--examples", type=int, default=5000, help="inputs a target (default 5000)")
    parser.add_argument("--seed", type=int, default=0, help="hypothesis seed (default 0)")
    parser.add_argument("--target", action="append", help="only this target; repeatable")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        targets = _targets(Path(folder))
        unknown = sorted(set(args.target or ()) - set(targets))
        if unknown:
            parser.error(f"unknown target {', '.join(unknown)}: expected one of {', '.join(targets)}")
        results = []
        for name in args.target or targets:
            start = time.perf_counter()
            result = fuzz(name, *targets[name], args.examples, args.seed)
            result["seconds"] = round(time.perf_counter() - start, 2)
            results.append(result)
            if not args.json:
                found = len(result["failures"])
                print(
                    f"{name:<16} {result['inputs']:6d} inputs in {result['seconds']:7.2f} s, "
                    f"slowest {result['slowest_s'] * 1000:8.1f} ms, {found} failure(s)",
                    flush=True,
                )
                for failure in result["failures"]:
                    print(f"  {failure}")
    if args.json:
        print(json.dumps({"examples": args.examples, "seed": args.seed, "targets": results}, indent=2))
    return 1 if any(r["failures"] for r in results) else 0


if __name__ == "__main__":
    sys.exit(main())
