"""Success rates and forgetting, measured against the paper's configuration.

The switches were made for the paper's reasons, so every run here takes ``learner.reasons: first``.
Three parts, each over seeds ``0 .. N-1`` and the same seeds for every variant:

* ``symbolic``: the symbolic box (:mod:`sbl_engine.symbolic_world`) whose
  actions are rewired to their opposites after 200 actions; goal scenes (the
  four walls seen from one cell away, in turn) are given from action 100 on.
  Before and after the change: goals reached by plan, surprises; after it:
  actions to the first goal reached by plan and the surprise recovery;
* ``robot``: the changing-world scenarios of the robot
  (:data:`~sbl_engine.experiments.robustness.SCENARIOS` ``repaint`` and ``carried``);
* ``plain``: set A and set B on the robot for 400 actions without a goal
  (surprises, rules); the goal rate of set A is the robot scenarios' first phase.

The variants (:data:`VARIANTS`): ``paper`` (both switches off), ``rates`` (success
rates and the planner's preference), ``forget`` (forgetting with its default
settings, no preference) and ``rates+forget``. The robot parts run
:data:`ROBOT_VARIANTS` only (a robot run with a goal takes a minute or more), and
act as the robot does; the symbolic lives act as the paper's robot
(:data:`SYMBOLIC_ACTING`).

*Surprise recovery* is the number of actions after the change until the
surprises of the last :data:`WINDOW` actions are no more than those of the
:data:`WINDOW` actions before the change (``—`` when that never happens).

Usage::

    python benchmarks/beyond_forgetting.py --seeds 5 [--parts plain,symbolic,robot] [--workers K] [--jsonl FILE]
    python benchmarks/beyond_forgetting.py --report FILE

Progress goes to standard error, the Markdown tables to standard output; ``--jsonl`` keeps every run
as it ends, and ``--report`` prints the tables of such a file (of a sweep stopped early, say).
"""

from __future__ import annotations

import os

for _variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from collections.abc import Callable, Mapping, Sequence  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sbl_engine.experiments.robustness import run_scenario  # noqa: E402
from sbl_engine.experiments.run import run_learning  # noqa: E402
from sbl_engine.learner import Agent, GoalReached, RuleForgotten, Surprise  # noqa: E402
from sbl_engine.planning.goals import GoalScene  # noqa: E402
from sbl_engine.settings import Settings  # noqa: E402
from sbl_engine.symbolic_world import Rewired, SymbolicWorld  # noqa: E402

WINDOW = 30
"""Actions either side of a change whose surprises are compared."""

VARIANTS: dict[str, Settings] = {
    "paper": Settings.of(reasons="first"),
    "rates": Settings.of(reasons="first", success_rates=True),
    "forget": Settings.of(reasons="first", forget=True),
    "rates+forget": Settings.of(reasons="first", success_rates=True, forget=True),
}
"""The settings of each variant: the paper's reasons, and success rates (the planner's reliability cost with
them) and forgetting (its default threshold and trials) on or off."""

SYMBOLIC_ACTING: dict[str, Any] = {"explore_by": "action", "approach": "off", "step_check": "forecast", "until": "seen"}
"""How the symbolic lives act while a goal stands, added to their variant's settings: as the paper's robot,
every action drawn alike, no step towards the nearest forecast after a search that finds no plan, a plan step
judged by its forecast, and a goal reached when first seen (the next goal is then given)."""

ROBOT_VARIANTS = ("paper", "forget")
"""The variants run on the robot: without a goal the planner is not used, so ``rates`` is ``paper``
exactly (counting is passive) and ``rates+forget`` is ``forget``; with one, the preference made
planning several times slower on the symbolic box, beyond this benchmark's budget on the robot."""
GOAL_POSES = ((2, 1, 0), (3, 2, 2), (2, 4, 4), (1, 2, 6))
"""Each wall seen from one cell away: the symbolic goal scenes, given in turn."""


def surprise_recovery(surprises: Sequence[int], change: int, window: int = WINDOW) -> int | None:
    """Actions after ``change`` until the last ``window`` actions' surprises are no more than before it."""
    before = sum(surprises[max(0, change - window) : change])
    for end in range(change + window, len(surprises) + 1):
        if sum(surprises[end - window : end]) <= before:
            return end - change
    return None


class _Tally:
    """Counts a life's surprises per action, goals reached by plan and rules forgotten."""

    def __init__(self) -> None:
        self.surprises: list[int] = []
        self.goals: list[tuple[int, bool]] = []
        self.forgotten = 0
        self._current = 0

    def __call__(self, event: object) -> None:
        if isinstance(event, Surprise):
            self._current += 1
        elif isinstance(event, RuleForgotten):
            self.forgotten += 1
        elif isinstance(event, GoalReached):
            self.goals.append((event.step, event.by_plan))

    def close_step(self) -> None:
        self.surprises.append(self._current)
        self._current = 0


def symbolic_run(variant: str, seed: int, learning: int = 200, after: int = 300) -> dict[str, Any]:
    """One symbolic life: goals from action 100, the actions rewired at ``learning``, ``after`` more."""
    world = Rewired(SymbolicWorld())
    agent = Agent(world, seed=seed, settings=VARIANTS[variant].replace(**SYMBOLIC_ACTING))
    tally = _Tally()
    agent.subscribe(tally)
    turn = 0
    for index in range(learning + after):
        if index == learning:
            world.rewired = True
        if index >= 100 and agent.goal is None:
            agent.set_goal(GoalScene(world.world.scene_at(GOAL_POSES[turn % len(GOAL_POSES)])))
            turn += 1
        agent.step()
        tally.close_step()
    by_plan = [step for step, plan in tally.goals if plan]
    later = [step for step in by_plan if step >= learning]
    return {
        "variant": variant,
        "seed": seed,
        "goals_before": sum(1 for step in by_plan if step < learning),
        "goals_after": len(later),
        "first_goal_after": later[0] + 1 - learning if later else None,
        "surprises_before": sum(tally.surprises[learning - 100 : learning]),
        "surprises_after": sum(tally.surprises[learning:]),
        "surprise_recovery": surprise_recovery(tally.surprises, learning),
        "rules": agent.counters.rules,
        "forgotten": tally.forgotten,
    }


def robot_run(scenario: str, variant: str, seed: int) -> dict[str, Any]:
    """One changing-world scenario on the robot, with its surprise recovery."""
    tally = _Tally()
    start = time.perf_counter()
    result = run_scenario(scenario, seed, settings=VARIANTS[variant], on_event=tally)
    change = result["change_at"]
    goal, next_goal = result["goal"] or {}, result["next_goal"] or {}
    return {
        "scenario": scenario,
        "variant": variant,
        "seed": seed,
        "goal_by_plan": bool(goal.get("by_plan")),
        "goal_at": goal.get("reached_at") if goal.get("by_plan") else None,
        "next_goal_by_plan": bool(next_goal.get("by_plan")),
        "recovery": result["recovery"],
        "surprise_recovery": surprise_recovery(result["surprises_by_action"], change) if change is not None else None,
        "surprises_before": result["surprises_before"],
        "surprises_after": result["surprises_after"],
        "actions": result["actions"],
        "surprises": result["surprises"],
        "rules": result["rules"],
        "forgotten": tally.forgotten,
        "seconds": round(time.perf_counter() - start, 1),
    }


def plain_run(preset: str, variant: str, seed: int, max_actions: int = 400) -> dict[str, Any]:
    """Set ``preset`` on the robot without a goal."""
    tally = _Tally()
    result = run_learning(preset=preset, seed=seed, max_actions=max_actions, on_event=tally, settings=VARIANTS[variant])
    return {
        "preset": preset,
        "variant": variant,
        "seed": seed,
        "actions": result.actions,
        "surprises": result.surprises,
        "surprises_by_third": list(result.surprises_by_third),
        "rules": result.rules,
        "forgotten": tally.forgotten,
        "seconds": round(result.seconds, 1),
    }


def _mean(values: Sequence[float | None]) -> str:
    known = [v for v in values if v is not None]
    return f"{statistics.fmean(known):.1f}" if known else "—"


def _median(values: Sequence[float | None]) -> str:
    known = [v for v in values if v is not None]
    return f"{statistics.median(known):g}" if known else "—"


def _count(values: Sequence[bool | int | None], seeds: int) -> str:
    return f"{sum(1 for v in values if v)} / {seeds}"


def _median_of_runs(values: Sequence[int | None]) -> str:
    """The median of the known values, with how many runs had one."""
    return f"{_median(values)} ({sum(1 for v in values if v is not None)} / {len(values)})"


def _table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def _grouped(runs: Sequence[Mapping[str, Any]], *keys: str) -> dict[tuple[Any, ...], list[Mapping[str, Any]]]:
    groups: dict[tuple[Any, ...], list[Mapping[str, Any]]] = {}
    for run in runs:
        groups.setdefault(tuple(run[key] for key in keys), []).append(run)
    return groups


def symbolic_table(runs: Sequence[Mapping[str, Any]]) -> str:
    """The symbolic part's table, a row a variant."""
    rows = []
    for (variant,), group in _grouped(runs, "variant").items():
        rows.append(
            [
                variant,
                _mean([r["goals_before"] for r in group]),
                _mean([r["goals_after"] for r in group]),
                _median_of_runs([r["first_goal_after"] for r in group]),
                _mean([r["surprises_before"] for r in group]),
                _mean([r["surprises_after"] for r in group]),
                _median_of_runs([r["surprise_recovery"] for r in group]),
                _mean([r["rules"] for r in group]),
                _mean([r["forgotten"] for r in group]),
            ]
        )
    header = (
        "Variant",
        "Goals by plan, actions 100-199",
        "Goals by plan after the change (300 actions)",
        "Actions to the first goal after it (runs)",
        "Surprises, last 100 before",
        "Surprises, 300 after",
        "Surprise recovery (runs)",
        "Rules",
        "Forgotten",
    )
    return _table(header, rows)


def robot_table(runs: Sequence[Mapping[str, Any]]) -> str:
    """The robot scenarios' table, a row a scenario and variant."""
    rows = []
    for (scenario, variant), group in _grouped(runs, "scenario", "variant").items():
        seeds = len(group)
        rows.append(
            [
                scenario,
                variant,
                _count([r["goal_by_plan"] for r in group], seeds),
                _median([r["goal_at"] for r in group]),
                _count([r["next_goal_by_plan"] for r in group], seeds),
                _median_of_runs([r["recovery"] for r in group]),
                _median_of_runs([r["surprise_recovery"] for r in group]),
                f"{_mean([r['surprises_before'] for r in group])} / {_mean([r['surprises_after'] for r in group])}",
                _mean([r["actions"] for r in group]),
                _mean([r["surprises"] for r in group]),
                _mean([r["rules"] for r in group]),
                _mean([r["forgotten"] for r in group]),
            ]
        )
    header = (
        "Scenario",
        "Variant",
        "Goal by plan",
        "Median actions",
        "Next goal by plan",
        "Median recovery (runs)",
        "Surprise recovery (runs)",
        f"Surprises {WINDOW} before / after",
        "Actions",
        "Surprises",
        "Rules",
        "Forgotten",
    )
    return _table(header, rows)


def plain_table(runs: Sequence[Mapping[str, Any]]) -> str:
    """The plain runs' table, a row a set and variant."""
    rows = []
    for (preset, variant), group in _grouped(runs, "preset", "variant").items():
        thirds = [statistics.fmean(r["surprises_by_third"][i] for r in group) for i in range(3)]
        rows.append(
            [
                preset,
                variant,
                _mean([r["actions"] for r in group]),
                _mean([r["surprises"] for r in group]),
                " / ".join(f"{third:.1f}" for third in thirds),
                _mean([r["rules"] for r in group]),
                _mean([r["forgotten"] for r in group]),
            ]
        )
    header = ("Set", "Variant", "Actions", "Surprises", "Surprises by third", "Rules", "Forgotten")
    return _table(header, rows)


Task = tuple[str, tuple[Any, ...]]
"""A part's name and the arguments of its run function."""

RUNS: dict[str, Callable[..., dict[str, Any]]] = {"symbolic": symbolic_run, "robot": robot_run, "plain": plain_run}
TABLES: dict[str, tuple[str, Callable[[Sequence[Mapping[str, Any]]], str]]] = {
    "symbolic": ("Symbolic box, actions rewired at action 200", symbolic_table),
    "plain": ("Robot, sets A and B, 400 actions without a goal", plain_table),
    "robot": ("Robot, changing worlds (preset A)", robot_table),
}


def tasks_of(parts: Sequence[str], seeds: int) -> list[Task]:
    """Every run of ``parts``, cheap parts first, the variants of one seed next to each other."""
    tasks: list[Task] = []
    if "plain" in parts:
        tasks += [("plain", (p, v, s)) for p in ("A", "B") for s in range(seeds) for v in ROBOT_VARIANTS]
    if "symbolic" in parts:
        tasks += [("symbolic", (v, s)) for s in range(seeds) for v in VARIANTS]
    if "robot" in parts:
        tasks += [("robot", (n, v, s)) for n in ("repaint", "carried") for s in range(seeds) for v in ROBOT_VARIANTS]
    return tasks


def run_task(task: Task) -> dict[str, Any]:
    """One run, tagged with its part."""
    part, arguments = task
    start = time.perf_counter()
    return {"part": part, **RUNS[part](*arguments), "wall": round(time.perf_counter() - start, 1)}


def tables(runs: Sequence[Mapping[str, Any]]) -> str:
    """The Markdown tables of the runs given (a part's rows in the order its runs came)."""
    out = []
    for part, (title, table) in TABLES.items():
        mine = sorted((r for r in runs if r["part"] == part), key=lambda r: (r.get("scenario", ""), r["seed"]))
        if mine:
            out += [f"\n### {title}\n\n", table(mine)]
    return "".join(out)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the parts (or read runs already made) and print their tables."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5, help="seeds 0 .. N-1 (default 5)")
    parser.add_argument("--parts", default="plain,symbolic,robot", help="comma-separated parts (default: all)")
    parser.add_argument("--workers", type=int, default=1, help="processes (default 1)")
    parser.add_argument("--jsonl", type=Path, help="append every run to FILE as it ends (JSON Lines)")
    parser.add_argument("--report", type=Path, help="make no run: print the tables of the runs in FILE (JSON Lines)")
    args = parser.parse_args(argv)
    if args.report is not None:
        lines = args.report.read_text(encoding="utf-8").splitlines()
        sys.stdout.write(tables([json.loads(line) for line in lines if line.strip()]))
        return 0
    parts = [part.strip() for part in args.parts.split(",") if part.strip()]
    if args.seeds < 1 or args.workers < 1 or not parts or set(parts) - set(RUNS):
        parser.error("need --seeds and --workers of at least 1 and parts among symbolic, robot, plain")
    tasks = tasks_of(parts, args.seeds)
    runs = []
    if args.workers == 1:
        results = map(run_task, tasks)
    else:
        from sbl_engine.experiments.sweep import process_executor

        pool = process_executor(args.workers)
        results = pool.map(run_task, tasks)
    for task, run in zip(tasks, results, strict=True):
        runs.append(run)
        print(f"{task[0]} {task[1]}: {run['wall']} s", file=sys.stderr, flush=True)
        if args.jsonl is not None:
            with args.jsonl.open("a", encoding="utf-8") as stream:
                stream.write(json.dumps(run, sort_keys=True) + "\n")
    sys.stdout.write(f"Seeds 0-{args.seeds - 1}.\n" + tables(runs))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
