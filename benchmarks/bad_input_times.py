"""How long sbl takes to refuse each bad input, against the limit of one second.

Times ``sbl check``'s reading of every committed file of ``tests/data/bad/``
and of the inputs too big to commit (files over the size limit, clauses
nested 100,000 deep: :func:`corpus.write_generated`), and every bad command
line of ``tests/data/bad/cli/arguments.yaml`` run by ``main()``. Each is
timed in this process after one untimed pass, so that imports are paid once
(the median of ``--repeats`` runs); ``--processes`` also times each command
line as a fresh ``python -m sbl_engine.cli`` process, interpreter start and
imports included, beside the cost of ``sbl --version`` alone. Prints the
slowest inputs and the maximum against the limit; exit status 0 either way
(timings depend on the machine and its load).

Run: ``python benchmarks/bad_input_times.py [--repeats N] [--processes] [--top N] [--json]``.
"""

from __future__ import annotations

import argparse
import functools
import json
import os
import statistics
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]

import corpus  # noqa: E402

from sbl_engine.cli.check import check_file  # noqa: E402

LIMIT_S = 1.0
"""The limit: no bad input takes over a second."""


def _median_seconds(action: Callable[[], object], repeats: int) -> float:
    action()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        action()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def time_files(folder: Path, repeats: int) -> dict[str, float]:
    """Seconds of ``check_file`` on every committed and generated bad file, by name."""
    folder.mkdir()
    paths = [*corpus.corpus_files(), *corpus.write_generated(folder)]
    return {p.name: _median_seconds(functools.partial(check_file, os.fspath(p)), repeats) for p in paths}


def time_command_lines(folder: Path, repeats: int, processes: bool) -> tuple[dict[str, float], dict[str, float]]:
    """Seconds of every bad command line in this process and, with ``processes``, as a fresh process."""
    folder.mkdir()
    in_process: dict[str, float] = {}
    as_process: dict[str, float] = {}
    for index, case in enumerate(corpus.cli_cases()):
        tmp = folder / f"case{index}"
        tmp.mkdir()
        filled = corpus.fill(case, tmp)
        in_process[case.name] = _median_seconds(functools.partial(corpus.run_in_process, filled.argv), repeats)
        if processes:
            start = time.perf_counter()
            corpus.run_process(filled.argv, timeout=120)
            as_process[case.name] = time.perf_counter() - start
    return in_process, as_process


def _startup_seconds() -> float:
    start = time.perf_counter()
    corpus.run_process(["--version"], timeout=120)
    return time.perf_counter() - start


def _report(title: str, times: dict[str, float], top: int) -> None:
    worst = max(times.values())
    verdict = "within" if worst <= LIMIT_S else "OVER"
    print(f"{title}: {len(times)} inputs, max {worst * 1000:.1f} ms ({verdict} the {LIMIT_S:.0f} s limit)")
    for name, seconds in sorted(times.items(), key=lambda item: -item[1])[:top]:
        print(f"  {seconds * 1000:9.1f} ms  {name}")


def main() -> None:
    """Time every bad input and print the slowest, as text or JSON."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3, help="timed runs an input, the median kept (default 3)")
    parser.add_argument("--processes", action="store_true", help="also time each command line as a fresh process")
    parser.add_argument("--top", type=int, default=8, help="slowest inputs listed a group (default 8)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        files = time_files(Path(folder) / "files", args.repeats)
        command_lines, processes = time_command_lines(Path(folder) / "cli", args.repeats, args.processes)
    groups = {"files": files, "command lines in process": command_lines}
    if processes:
        groups["command lines as processes"] = processes
    result: dict[str, object] = {
        "limit_s": LIMIT_S,
        "max_s": {name: max(times.values()) for name, times in groups.items()},
        "within_limit": {name: max(times.values()) <= LIMIT_S for name, times in groups.items()},
        "seconds": groups,
    }
    startup = _startup_seconds() if processes else None
    if startup is not None:
        result["process_startup_s"] = startup
    if args.json:
        print(json.dumps(result, indent=2, sort_keys=True))
        return
    for name, times in groups.items():
        _report(name, times, args.top)
    if startup is not None:
        print(f"(a bare 'sbl --version' process takes {startup * 1000:.0f} ms)")


if __name__ == "__main__":
    main()
