"""Goal rates in Gymnasium worlds: one life a seed, the goal ``(Reward, >, 0)``, reached by plan or not.

Each seed is one life of :func:`~sbl_engine.gym.run_gym` (``sbl learn --world SPEC --goal
'(Reward, >, 0)' --max-actions K --seed S`` runs the same), with the default settings: the goal
is given from the start and pursued until a plan reaches it; episodes won by exploration before
that are seen, learned from and counted (``seen_by_chance``), and the life goes on.

    python benchmarks/gym_goals.py --world minigrid:MiniGrid-Empty-8x8-v0 --seeds 0-19 --save empty.json

The report gives, per seed, the action at which a plan reached the goal (``—``: not within the
budget), the length of that plan, the episodes won by chance before it, the rules, and the
seconds of the life with the part of them spent in the world. ``--save FILE`` writes the JSON
report atomically after every seed, so an interrupted measurement keeps what it measured, and
``--resume`` takes the seeds a saved report already has from it.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))

from goal_runs import seed_range

from sbl_engine.gym import run_gym
from sbl_rules.io import atomic_write

GOAL = "(Reward, >, 0)"


def measure(world: str, seed: int, max_actions: int) -> dict[str, Any]:
    """One life's figures (:meth:`~sbl_engine.gym.GymRun.summary`)."""
    return run_gym(world, seed=seed, max_actions=max_actions, goal=GOAL).summary()


def summary(runs: list[dict[str, Any]]) -> dict[str, Any]:
    """How many lives reached the goal by plan, and the medians of what they took."""
    reached = sorted(run["goal_at"] for run in runs if run["reached_by_plan"])
    return {
        "lives": len(runs),
        "reached_by_plan": len(reached),
        "median_goal_at": reached[len(reached) // 2] if reached else None,
        "seconds": round(sum(run["seconds"] for run in runs), 1),
        "environment_seconds": round(sum(run["environment_seconds"] for run in runs), 1),
    }


def table(report: dict[str, Any]) -> str:
    """The report as Markdown: a row a seed, then the count by plan."""
    lines = [
        "| seed | by plan at | plan length | won by chance before | rules | seconds | world seconds |",
        "|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for run in report["runs"]:
        at = run["goal_at"] if run["reached_by_plan"] else "—"
        length = run["plan_length"] if run["reached_by_plan"] else "—"
        lines.append(
            f"| {run['seed']} | {at} | {length} | {run['seen_by_chance']} | {run['rules']} "
            f"| {run['seconds']:.0f} | {run['environment_seconds']:.1f} |"
        )
    total = report["summary"]
    lines.append(
        f"\n{report['world']}, at most {report['max_actions']:,} actions: reached by plan in "
        f"{total['reached_by_plan']} of {total['lives']} lives."
    )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--world", required=True, help="a world spec, minigrid:ENV_ID or gym:ENV_ID")
    parser.add_argument("--seeds", type=seed_range, default="0-19", help="seeds LO-HI or one seed (default 0-19)")
    parser.add_argument("--max-actions", type=int, default=1500, help="a life's most actions (default 1500)")
    parser.add_argument("--save", type=Path, help="write the JSON report here after every seed, atomically")
    parser.add_argument("--resume", action="store_true", help="take the seeds --save already has from it")
    parser.add_argument("--json", action="store_true", help="print the JSON report instead of the table")
    args = parser.parse_args(argv)
    if args.resume and args.save is None:
        parser.error("--resume needs --save")
    done: dict[int, dict[str, Any]] = {}
    if args.resume and args.save.exists():
        saved = json.loads(args.save.read_text())
        if saved["world"] != args.world or saved["max_actions"] != args.max_actions:
            parser.error(f"{args.save} measured {saved['world']} with {saved['max_actions']} actions")
        done = {run["seed"]: run for run in saved["runs"]}
    runs: list[dict[str, Any]] = []
    for seed in args.seeds:
        run = done.get(seed) or measure(args.world, seed, args.max_actions)
        runs.append(run)
        print(json.dumps(run), file=sys.stderr, flush=True)
        report = {"world": args.world, "goal": GOAL, "max_actions": args.max_actions, "runs": runs}
        report["summary"] = summary(runs)
        if args.save is not None:
            atomic_write(args.save, json.dumps(report, indent=2) + "\n")
    print(json.dumps(report, indent=2) if args.json else table(report))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
