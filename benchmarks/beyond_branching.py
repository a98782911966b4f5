"""Probabilistic branching against the paper's learner: set G (vision only) and set A.

The switch belongs to the paper's reasons, so every run here takes ``learner.reasons: first``.
For each set, each seed ``0 .. N-1`` and the switch off and on
(``run_learning(..., settings=robot_settings(on))``), one run of the sweep's trial
(:func:`~sbl_engine.experiments.sweep.schedule`: the seed's corner scene,
assigned after 60 or 200 actions, at most 400 actions, the run stopping at
the goal when it is first seen, ``acting.until: seen``), without reruns: a goal
reached by chance is counted as such. Then,
for the same seeds, a learning-only run (no goal, all 400 actions), which
compares how the learner settles without the planner in the way. Prints two
Markdown tables.

Usage::

    python benchmarks/beyond_branching.py [--seeds N] [--sets G,A] [--workers K] [--json] [--goals G]
    python benchmarks/beyond_branching.py --from-log LOG [--symbolic]   # the tables of the runs a run logged

Progress goes to standard error, one JSON line a run (``--from-log`` reads
those lines back); the tables depend only on the arguments (seconds are left
out of them). ``--goals`` limits the goal runs to some of the sets (default:
all of ``--sets``), since a goal run with failing planning searches takes minutes.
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
from collections import Counter  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sbl_engine.experiments.run import run_learning  # noqa: E402
from sbl_engine.experiments.sweep import process_executor, schedule  # noqa: E402
from sbl_engine.learner import Agent  # noqa: E402
from sbl_engine.prover.theorems import check_model  # noqa: E402
from sbl_engine.settings import Settings  # noqa: E402
from sbl_engine.symbolic_world import SymbolicWorld  # noqa: E402

Task = tuple[str, int, bool, bool, int]
"""A set's letter, a seed, branching on, with a goal, the budget of actions."""

SYMBOLIC_AGENT: dict[str, Any] = {
    "explore_by": "action",
    "approach": "off",
    "step_check": "forecast",
    "until": "seen",
    "magnitudes": "last",
    "combinations": 4,
}
"""How the agent acts and plans in the symbolic box: as the paper's robot, every action drawn alike, no step
towards the nearest forecast after a search that finds no plan, a plan step judged by its forecast, a goal
reached when first seen, and forecasts that take each rule's last success, in up to four combinations of an
action's rules."""


def robot_settings(on: bool) -> Settings:
    """The robot's settings with the paper's reasons, branching ``on`` or off, and a goal reached when first
    seen (the sweep's trial)."""
    return Settings.of(reasons="first", branching=on, until="seen")


def symbolic_settings(on: bool, verify: bool = False) -> Settings:
    """The symbolic box's settings (:data:`SYMBOLIC_AGENT`) with the paper's reasons, branching ``on`` or off,
    every construction proved with ``verify``."""
    return Settings.of(reasons="first", branching=on, verify=verify, **SYMBOLIC_AGENT)


def run_one(task: Task) -> dict[str, Any]:
    """One run; its figures as plain data."""
    preset, seed, on, with_goal, max_actions = task
    trial = schedule(preset, seed, max_actions=max_actions)
    events: Counter[str] = Counter()
    start = time.perf_counter()
    result = run_learning(
        "box",
        preset,
        seed,
        max_actions,
        goal=trial.goal if with_goal else None,
        goal_after=trial.goal_after if with_goal else 0,
        on_event=lambda event: events.update([type(event).__name__]),
        settings=robot_settings(on),
    )
    rules = result.agent.rules
    return {
        "preset": preset,
        "seed": seed,
        "branching": on,
        "goal": with_goal,
        "by_plan": result.reached_by_plan,
        "reached": result.goal_reached,
        "actions": result.actions,
        "surprises": result.surprises,
        "last_third": result.surprises_by_third[2],
        "rules": result.rules,
        "unexplained": events["SurpriseUnexplained"],
        "branched": events["RuleBranched"],
        "refinements": events["RuleRefined"],
        "probabilistic": sum(1 for rule in rules if rule.branches),
        "seconds": round(time.perf_counter() - start, 1),
    }


def symbolic_table(actions: int = 600) -> str:
    """The symbolic box (deterministic, no noise), every construction proved (``learner.verify``)."""
    lines = [
        "| Symbolic box | Branching | Surprises | Rules | Unexplained | Branchings | Probabilistic rules "
        "| Failed proofs |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for headings, action_set in ((4, "4"), (8, "6")):
        for on in (False, True):
            world = SymbolicWorld(headings=headings, action_set=action_set, pose=(1, 2, 0))
            agent = Agent(world, seed=11, settings=symbolic_settings(on, verify=True))
            events: Counter[str] = Counter()
            agent.subscribe(lambda event, seen=events: seen.update([type(event).__name__]))
            counters = agent.run(actions)
            model = agent.to_model()
            lines.append(
                f"| {headings} headings, {action_set} actions | {'on' if on else 'off'} | {counters.surprises} "
                f"| {counters.rules} | {counters.unexplained} | {events['RuleBranched']} "
                f"| {sum(1 for rule in model.rules if rule.branches)} | {len(check_model(model))} |"
            )
    return "\n".join(lines)


SYMBOLIC_GOALS = ((2, 2, 2), (0, 4, 4), (1, 0, 0), (1, 3, 4), (3, 1, 6))
SYMBOLIC_STARTS = ((2, 3, 0), (0, 0, 2), (4, 5, 4))


def symbolic_goals_table(seeds: int) -> str:
    """The symbolic box's goal scenes after 400 actions of learning (the planner tests' protocol), per switch."""
    from sbl_engine.learner import GoalReached

    lines = [
        "| Symbolic box goals | Branching | Goals | Reached by plan | Reached | Actions to a goal (mean) |",
        "|---|---|---|---|---|---|",
    ]
    for on in (False, True):
        goals = by_plan = reached = steps = 0
        for seed in range(seeds):
            world = SymbolicWorld(pose=(2, 3, 0))
            agent = Agent(world, seed=seed, settings=symbolic_settings(on))
            agent.run(400)
            for start in SYMBOLIC_STARTS:
                for goal in SYMBOLIC_GOALS:
                    world.pose = start
                    agent.observe()
                    agent.set_goal(world.scene_at(goal))
                    goals += 1
                    taken = 0
                    while agent.goal is not None and taken < 150:
                        events = agent.step()
                        taken += 1
                        ends = [event for event in events if isinstance(event, GoalReached)]
                        by_plan += bool(ends) and ends[0].by_plan
                    reached += agent.goal is None
                    steps += taken
                    agent.set_goal(None)
        lines.append(
            f"| seeds 0-{seeds - 1}, 15 goals each | {'on' if on else 'off'} | {goals} | {by_plan} | {reached} "
            f"| {steps / goals:.1f} |"
        )
    return "\n".join(lines)


def _mean(runs: list[dict[str, Any]], key: str) -> str:
    return f"{statistics.fmean(run[key] for run in runs):.1f}"


def goal_table(runs: list[dict[str, Any]]) -> str:
    """The goal runs: goal % by plan (and reached at all), and the means of the counters."""
    lines = [
        "| Set | Branching | Runs | Goal % by plan | Reached % | Actions | Surprises | Surprises / 100 actions "
        "| Rules | Unexplained | Branchings | Probabilistic rules |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for (preset, on), group in _groups(runs):
        per_100 = statistics.fmean(100 * run["surprises"] / max(1, run["actions"]) for run in group)
        lines.append(
            f"| {preset} | {'on' if on else 'off'} | {len(group)} "
            f"| {100 * sum(run['by_plan'] for run in group) / len(group):.0f} "
            f"| {100 * sum(run['reached'] for run in group) / len(group):.0f} "
            f"| {_mean(group, 'actions')} | {_mean(group, 'surprises')} | {per_100:.1f} | {_mean(group, 'rules')} "
            f"| {_mean(group, 'unexplained')} | {_mean(group, 'branched')} | {_mean(group, 'probabilistic')} |"
        )
    return "\n".join(lines)


def learning_table(runs: list[dict[str, Any]]) -> str:
    """The learning-only runs: means over seeds of the counters after all the actions."""
    lines = [
        "| Set | Branching | Runs | Actions | Surprises | Surprises in the last third | Refinements | Rules "
        "| Unexplained | Branchings | Probabilistic rules |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for (preset, on), group in _groups(runs):
        lines.append(
            f"| {preset} | {'on' if on else 'off'} | {len(group)} | {_mean(group, 'actions')} "
            f"| {_mean(group, 'surprises')} | {_mean(group, 'last_third')} | {_mean(group, 'refinements')} "
            f"| {_mean(group, 'rules')} | {_mean(group, 'unexplained')} | {_mean(group, 'branched')} "
            f"| {_mean(group, 'probabilistic')} |"
        )
    return "\n".join(lines)


def _groups(runs: list[dict[str, Any]]) -> list[tuple[tuple[str, bool], list[dict[str, Any]]]]:
    keys: list[tuple[str, bool]] = []
    for run in runs:
        key = (run["preset"], run["branching"])
        if key not in keys:
            keys.append(key)
    return [(key, [run for run in runs if (run["preset"], run["branching"]) == key]) for key in keys]


def main(argv: list[str] | None = None) -> int:
    """Run the comparison and print its tables."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--sets", default="G,A")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--max-actions", type=int, default=400)
    parser.add_argument("--goals", help="the sets that also get goal runs (default: all of --sets)")
    parser.add_argument("--json", action="store_true", help="print every run as JSON instead")
    parser.add_argument("--symbolic", action="store_true", help="also compare on the symbolic box (seconds)")
    parser.add_argument("--from-log", metavar="LOG", help="print the tables of the runs logged in LOG instead")
    args = parser.parse_args(argv)
    if args.from_log is not None:
        runs = _logged(Path(args.from_log))
    else:
        runs = _run_all(args)
    if args.json:
        print(json.dumps(runs, sort_keys=True, indent=1))
        return 0
    seeds = sorted({run["seed"] for run in runs})
    budget = max(run["actions"] for run in runs) if runs else args.max_actions
    print(f"Learning only: world box, seeds {seeds}, {budget} actions a run, no goal.\n")
    print(learning_table([run for run in runs if not run["goal"]]))
    goals = [run for run in runs if run["goal"]]
    if goals:
        print(
            f"\nWith a goal: world box, seeds {sorted({run['seed'] for run in goals})}, the sweep's goal scene and "
            f"timing a seed, at most {budget} actions, no reruns.\n"
        )
        print(goal_table(goals))
    if args.symbolic:
        print("\nThe symbolic box, seed 11, 600 actions, learner.verify on.\n")
        print(symbolic_table())
        print(f"\nThe symbolic box's goal scenes, {args.seeds} seeds, 400 actions of learning first.\n")
        print(symbolic_goals_table(args.seeds))
    return 0


def _run_all(args: argparse.Namespace) -> list[dict[str, Any]]:
    sets = [name.strip().upper() for name in args.sets.split(",") if name.strip()]
    goals = sets if args.goals is None else [name.strip().upper() for name in args.goals.split(",") if name.strip()]
    tasks: list[Task] = [
        (preset, seed, on, with_goal, args.max_actions)
        for with_goal in (False, True)
        for preset in (goals if with_goal else sets)
        for on in (False, True)
        for seed in range(args.seeds)
    ]
    runs = []
    executor = process_executor(args.workers) if args.workers > 1 else None
    results = executor.map(run_one, tasks) if executor is not None else map(run_one, tasks)
    for run in results:
        print(json.dumps(run, sort_keys=True), file=sys.stderr, flush=True)
        runs.append(run)
    if executor is not None:
        executor.shutdown()
    return runs


def _logged(path: Path) -> list[dict[str, Any]]:
    runs = []
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("{"):
            runs.append(json.loads(line))
    return runs


if __name__ == "__main__":
    raise SystemExit(main())
