"""Goal runs in MiniWorld: how often a plan reaches the red box, seeking the reward ``(Reward, >, 0)``.

Each run is one learning life, ``sbl learn --world miniworld:ENV_ID --goal '(Reward, >, 0)' --seed S
--max-actions K``, through the same :func:`~sbl_engine.gym.run_gym` call, with the default learner and
planner but for the planner's ``budget`` (``--budget``, the most nodes one search expands): the goal is
given from the start and counts as reached only when a plan's action earns the
reward; an episode won by exploration is seen, learned from and counted (``seen_by_chance``), and the
life goes on. The runs go seed by seed, each seed in every world before the next seed, so that a
measurement stopped early has as many seeds of each world.

Usage::

    python benchmarks/miniworld_goals.py [--worlds OneRoom,Hallway] [--seeds 0-19] [--max-actions 1500]
        [--budget 600] [--json] [--save FILE]

``--save FILE`` writes the JSON report (the arguments, the settings that differ from the defaults, the code's
:func:`~sbl_engine.experiments.journal.code_version`, every run and each world's summary) atomically after
every run, so a measurement cut short keeps the runs it finished; ``--json`` prints the report instead
of the table. Progress goes to standard error. Everything but ``seconds`` and ``environment_seconds``
(wall-clock time) depends only on the arguments. Needs ``pip install '.[miniworld]'``.
"""

from __future__ import annotations

import os

for _variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
from collections.abc import Sequence  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sbl_engine.experiments.journal import code_version  # noqa: E402
from sbl_engine.gym import run_gym  # noqa: E402
from sbl_engine.settings import Settings  # noqa: E402
from sbl_rules import SblError  # noqa: E402
from sbl_rules.io.atomic import atomic_write  # noqa: E402

GOAL = "(Reward, >, 0)"
"""The goal of every run: a step that earns MiniWorld's reward, which comes on reaching the red box."""

WORLDS = ("MiniWorld-OneRoom-v0", "MiniWorld-Hallway-v0")
"""The worlds measured by default."""

FIELDS = (
    "goal_reached",
    "reached_by_plan",
    "goal_at",
    "plan_length",
    "seen_by_chance",
    "actions",
    "episodes",
    "surprises",
    "rules",
    "seconds",
    "environment_seconds",
)
"""What each run records of :meth:`~sbl_engine.gym.GymRun.summary`."""


def run_one(env_id: str, seed: int, max_actions: int, settings: Settings) -> dict[str, Any]:
    """One life in ``env_id`` seeking :data:`GOAL` for at most ``max_actions``: its figures."""
    spec = f"miniworld:{env_id}"
    summary = run_gym(spec, seed=seed, max_actions=max_actions, goal=GOAL, settings=settings).summary()
    return {"world": env_id, "seed": seed, **{name: summary[name] for name in FIELDS}}


def summarise(runs: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """One world's runs in figures: how many reached the goal by plan, how many saw it by chance first."""
    reached = [run for run in runs if run["reached_by_plan"]]
    return {
        "seeds": len(runs),
        "by_plan": len(reached),
        "lives_with_a_reward_by_chance": sum(1 for run in runs if run["seen_by_chance"] > 0),
        "rewards_by_chance": sum(run["seen_by_chance"] for run in runs),
        "mean_actions_to_goal": round(statistics.mean(run["goal_at"] for run in reached), 1) if reached else None,
        "mean_rules": round(statistics.mean(run["rules"] for run in runs), 1) if runs else None,
        "mean_seconds": round(statistics.mean(run["seconds"] for run in runs), 1) if runs else None,
    }


def report(
    worlds: Sequence[str], seeds: Sequence[int], max_actions: int, settings: Settings, save: Path | None
) -> dict[str, Any]:
    """Every run, seed by seed across ``worlds``, and each world's summary; saved after every run."""
    data: dict[str, Any] = {
        "goal": GOAL,
        "worlds": list(worlds),
        "seeds": list(seeds),
        "max_actions": max_actions,
        "settings": settings.changes(),
        "code_version": code_version(),
        "runs": [],
    }
    for seed in seeds:
        for env_id in worlds:
            run = run_one(env_id, seed, max_actions, settings)
            data["runs"].append(run)
            data["summary"] = {world: summarise([r for r in data["runs"] if r["world"] == world]) for world in worlds}
            how = f"by plan after {run['goal_at']}" if run["reached_by_plan"] else "not by plan"
            print(
                f"{env_id} seed {seed}: {how}, {run['seen_by_chance']} by chance, {run['seconds']} s",
                file=sys.stderr,
                flush=True,
            )
            if save is not None:
                atomic_write(save, json.dumps(data, indent=2) + "\n")
    return data


def markdown(data: dict[str, Any]) -> str:
    """The report as a table: per world, the seeds, the runs by plan, the rewards seen by chance, the time."""
    lines = [
        f"goal {data['goal']}, at most {data['max_actions']} actions, default learner and planner"
        + "".join(f", {name} {value}" for values in data["settings"].values() for name, value in values.items()),
        "",
        "| world | seeds | reached by plan | actions to the goal (mean) | lives with a reward by chance "
        "| rewards by chance | rules (mean) | seconds a life (mean) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for world, figures in data.get("summary", {}).items():
        mean = figures["mean_actions_to_goal"]
        lines.append(
            f"| {world} | {figures['seeds']} | {figures['by_plan']} | {'—' if mean is None else mean} "
            f"| {figures['lives_with_a_reward_by_chance']} | {figures['rewards_by_chance']} "
            f"| {figures['mean_rules']} | {figures['mean_seconds']} |"
        )
    return "\n".join(lines) + "\n"


def seed_range(text: str) -> list[int]:
    """``"7"`` as ``[7]``, ``"0-19"`` as ``[0, ..., 19]``.

    Raises:
        argparse.ArgumentTypeError: not a seed or a range of seeds.
    """
    low, dash, high = text.partition("-")
    try:
        first, last = int(low), int(high) if dash else int(low)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected N or LO-HI, not {text!r}") from None
    if first < 0 or last < first:
        raise argparse.ArgumentTypeError(f"expected N or LO-HI with 0 <= LO <= HI, not {text!r}")
    return list(range(first, last + 1))


def main(argv: Sequence[str] | None = None) -> int:
    """Run the goal runs and print the table (or the JSON report)."""
    parser = argparse.ArgumentParser(prog=Path(__file__).name, description=__doc__.splitlines()[0])
    parser.add_argument(
        "--worlds",
        default=",".join(w.removeprefix("MiniWorld-").removesuffix("-v0") for w in WORLDS),
        help="MiniWorld environments, comma-separated, with or without MiniWorld- and -v0 (default: OneRoom,Hallway)",
    )
    parser.add_argument("--seeds", type=seed_range, default=seed_range("0-19"), help="N or LO-HI (default 0-19)")
    parser.add_argument("--max-actions", type=int, default=1500, help="the most actions of a life (default 1500)")
    parser.add_argument(
        "--budget", type=int, default=Settings().planner.budget, help="the most nodes one plan search expands"
    )
    parser.add_argument("--json", action="store_true", help="print the JSON report instead of the table")
    parser.add_argument("--save", type=Path, metavar="FILE", help="write the JSON report to FILE after every run")
    args = parser.parse_args(argv)
    if args.max_actions < 1:
        parser.error(f"--max-actions must be at least 1, not {args.max_actions}")
    worlds = [_env_id(name) for name in args.worlds.split(",") if name]
    if not worlds:
        parser.error("--worlds names no world")
    try:
        data = report(worlds, args.seeds, args.max_actions, Settings.of(budget=args.budget), args.save)
    except SblError as error:
        parser.exit(2, f"{parser.prog}: error: {error}\n")
    sys.stdout.write(json.dumps(data, indent=2) + "\n" if args.json else markdown(data))
    return 0


def _env_id(name: str) -> str:
    name = name.strip()
    name = name if name.startswith("MiniWorld-") else f"MiniWorld-{name}"
    return name if name.rsplit("-", 1)[-1].startswith("v") and name.count("-") >= 2 else f"{name}-v0"


if __name__ == "__main__":
    sys.exit(main())
