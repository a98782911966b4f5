"""Noisy and changing worlds: every scenario of :mod:`sbl_engine.experiments.robustness` over seeds.

For each scenario and seed ``0 .. N-1`` one run (:func:`run_scenario`), and for
a scenario with changes its control (the same run with the changes left out,
identical up to them; controls that are the same run are run once). Prints a
Markdown table a scenario: seeds reaching the goal by plan out of N, the
median actions to it, the next goal after learning, the median actions to
recover (from the change until a goal is next reached by plan), and the
surprises in the window before and after the change, the control's in brackets.

Usage::

    python benchmarks/robustness.py [--seeds N] [--scenarios a,b] [--workers K] [--json] [--save FILE]

``--json`` prints one JSON object (rows and every run) instead of the table;
``--save FILE`` also writes that object (atomically). Progress goes to standard
error; the table's bytes depend only on the arguments.
"""

from __future__ import annotations

import os

for _variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from collections.abc import Sequence  # noqa: E402
from concurrent.futures import Executor  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sbl_engine.experiments.robustness import (  # noqa: E402
    SCENARIOS,
    WINDOW,
    Scenario,
    markdown_table,
    run_scenario,
    scenario,
    summarise,
)
from sbl_engine.experiments.sweep import process_executor  # noqa: E402
from sbl_rules.io.atomic import atomic_write  # noqa: E402

Task = tuple[str, int, bool]
"""A scenario's name, a seed, and whether it is the control run."""


def control_key(spec: Scenario, seed: int) -> tuple[Any, ...]:
    """What makes two control runs the same run: everything but the changes themselves."""
    times = tuple(event.at for event in spec.events)
    schedule = (spec.goal, spec.goal_after, spec.learning_actions, spec.next_goal, spec.recovery_actions)
    return (spec.world, spec.preset, *schedule, times, seed)


def tasks_of(names: Sequence[str], seeds: int) -> tuple[list[Task], dict[Task, Task]]:
    """The runs to do, in order, and for each control task the task whose run it shares."""
    tasks: list[Task] = []
    shared: dict[Task, Task] = {}
    first: dict[tuple[Any, ...], Task] = {}
    for name in names:
        spec = scenario(name)
        for seed in range(seeds):
            tasks.append((name, seed, False))
            if spec.events:
                task = (name, seed, True)
                owner = first.setdefault(control_key(spec, seed), task)
                if owner == task:
                    tasks.append(task)
                else:
                    shared[task] = owner
    return tasks, shared


def run_task(task: Task) -> dict[str, Any]:
    """One run of the sweep, with its wall-clock seconds."""
    name, seed, unchanged = task
    start = time.perf_counter()
    result = run_scenario(name, seed, unchanged=unchanged)
    return {**result, "seconds": round(time.perf_counter() - start, 1)}


def report(names: Sequence[str], seeds: int, executor: Executor | None = None) -> dict[str, Any]:
    """Every run and the table's rows, as plain data."""
    tasks, shared = tasks_of(names, seeds)
    results = map(run_task, tasks) if executor is None else executor.map(run_task, tasks)
    done: dict[Task, dict[str, Any]] = {}
    for task, result in zip(tasks, results, strict=True):
        done[task] = result
        goal = result["goal"] or {}
        tag = " (unchanged)" if task[2] else ""
        print(
            f"{task[0]}{tag} seed {task[1]}: {result['actions']} actions, goal at {goal.get('reached_at')}"
            f" by plan {goal.get('by_plan')}, recovery {result['recovery']}, {result['seconds']} s",
            file=sys.stderr,
            flush=True,
        )
    for task, owner in shared.items():
        done[task] = done[owner]
    rows = []
    for name in names:
        runs = [done[(name, seed, False)] for seed in range(seeds)]
        controls = [done[(name, seed, True)] for seed in range(seeds)] if scenario(name).events else []
        rows.append(summarise(scenario(name), runs, controls))
    runs_out = [{key: value for key, value in done[task].items() if key != "seconds"} for task in tasks]
    return {"seeds": seeds, "window": WINDOW, "rows": rows, "runs": runs_out}


def main(argv: Sequence[str] | None = None) -> int:
    """Run the scenarios and print the table (or the JSON report)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5, help="seeds 0 .. N-1 a scenario (default 5)")
    parser.add_argument("--scenarios", default=",".join(SCENARIOS), help="comma-separated (default: all)")
    parser.add_argument("--workers", type=int, default=1, help="processes (default 1: serially, here)")
    parser.add_argument("--json", action="store_true", help="print the JSON report instead of the table")
    parser.add_argument("--save", type=Path, help="also write the JSON report to FILE")
    args = parser.parse_args(argv)
    names = [name.strip() for name in args.scenarios.split(",") if name.strip()]
    unknown = [name for name in names if name not in SCENARIOS]
    if unknown or not names or args.seeds < 1 or args.workers < 1:
        parser.error(f"need known scenarios ({', '.join(SCENARIOS)}), --seeds and --workers of at least 1")
    if args.workers == 1:
        data = report(names, args.seeds)
    else:
        with process_executor(args.workers) as pool:
            data = report(names, args.seeds, pool)
    text = json.dumps(data, indent=2) + "\n"
    if args.save is not None:
        atomic_write(args.save, text)
    if args.json:
        sys.stdout.write(text)
    else:
        sys.stdout.write(f"Seeds 0-{args.seeds - 1}, window {WINDOW} actions.\n\n" + markdown_table(data["rows"]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
