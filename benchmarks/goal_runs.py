"""The end-to-end goal run over many seeds: does the goal come by plan in 9 of any 10?

The goal run is ``sbl learn --world box --preset A --goal-scene red-blue --goal-after 60
--max-actions 400``, and what the report judges is whether it reaches the goal by plan in at least
9 of any 10 seeds. Each seed is one such run, through the same
:func:`~sbl_engine.experiments.run.run_learning` call as ``sbl learn`` makes, with the settings of
``--settings FILE`` (:func:`~sbl_engine.settings.load_settings`; without it the defaults: the
robot's planner, the goal pursued until a plan reaches it). The report gives every seed's action at
which a plan reached the goal (``—``: not within the budget) with the chance sightings before it in
brackets, in rows of ten seeds, each row's count by plan, and two readings of "any 10": the worst
row, and the worst ten consecutive seeds. Each run also records how far the robot was from the goal
scene's pose when the goal was given (``distance_at_goal``, inches), and the report counts the runs
by plan in bands of that distance: what limits the goal run is crossing the box
(``docs/experiments.md``, *The end-to-end goal run*).

Usage::

    python benchmarks/goal_runs.py [--seeds 0-39] [--workers K] [--json] [--save FILE]
        [--world W] [--preset P] [--goal-scene NAME] [--goal-after K] [--max-actions K]
        [--settings FILE] [--at-least INCHES]

``--json`` prints one JSON object (the goal run's arguments as ``goal_run``, the settings that
differ from the defaults as ``settings``, the code's
:func:`~sbl_engine.experiments.journal.code_version`, every run and the summary) instead of the
table; ``--save FILE`` also writes it (atomically). Progress goes to standard error. The table
depends only on the arguments; the JSON's ``seconds`` and ``environment_seconds`` are wall-clock
time.

``--at-least INCHES`` runs only the seeds whose robot is at least that far from the goal scene's
pose when the goal is given, found by running each seed up to the goal's assignment first
(:func:`screen`, with the same settings). The runs that fail start far, so two codes compared on
the far seeds alone differ where they can; the planner plays no part before the goal is given, so
the screen keeps the same seeds for any two planners. A screened report is a stratum, not the goal
run: its "9 of any 10" is not judged.
"""

from __future__ import annotations

import os

for _variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import math  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
from bisect import bisect_right  # noqa: E402
from collections.abc import Callable, Iterable, Sequence  # noqa: E402
from concurrent.futures import Executor  # noqa: E402
from dataclasses import dataclass, field, replace  # noqa: E402
from itertools import pairwise  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sbl_engine.cli.arguments import creation_priority  # noqa: E402
from sbl_engine.experiments.journal import code_version  # noqa: E402
from sbl_engine.experiments.presets import preset  # noqa: E402
from sbl_engine.experiments.run import environment_for, run_learning  # noqa: E402
from sbl_engine.experiments.sweep import process_executor  # noqa: E402
from sbl_engine.robot import load_world  # noqa: E402
from sbl_engine.settings import Settings, load_settings  # noqa: E402
from sbl_rules import SblError, WorldModel  # noqa: E402
from sbl_rules.io.atomic import atomic_write  # noqa: E402

WANTED = 9
"""Runs by plan of any ten seeds that the report judges enough: "9 of any 10"."""

ROW = 10
"""Seeds a row of the table, and the width of the window "any 10" slides."""


@dataclass(frozen=True, slots=True)
class GoalRun:
    """What one seed's run is asked to do: the goal run's arguments of ``sbl learn``, and its settings."""

    world: str = "box"
    preset: str = "A"
    goal_scene: str = "red-blue"
    goal_after: int = 60
    max_actions: int = 400
    settings: Settings = field(default_factory=Settings)

    def arguments(self) -> dict[str, Any]:
        """The arguments other than the settings, as the JSON report's ``goal_run`` records them."""
        return {
            "world": self.world,
            "preset": self.preset,
            "goal_scene": self.goal_scene,
            "goal_after": self.goal_after,
            "max_actions": self.max_actions,
        }


GOAL_RUN = GoalRun()
"""The goal run's own arguments, with the default settings."""

BANDS = (15.0, 25.0, 35.0)
"""The edges, in inches, of the bands of distance from the goal's pose that the report counts runs in."""

BAND_NAMES = (
    *(f"{low:g}-{high:g} in" for low, high in pairwise((0.0, *BANDS))),
    f"{BANDS[-1]:g}+ in",
    "n/a",
)
"""The bands' names, nearest first; ``"n/a"`` holds the runs that ended before the goal was given."""


def run_seed(task: tuple[GoalRun, int]) -> dict[str, Any]:
    """One seed of the goal run: the run's summary, as ``sbl learn --json`` prints it, and
    ``distance_at_goal``: inches from the goal scene's pose to the robot's when the goal was given
    (``None`` when the run ended before)."""
    goal_run, seed = task
    where: list[tuple[float, float]] = []

    def at_assignment(actions: int, model: Callable[[], WorldModel]) -> bool:
        if actions == goal_run.goal_after and not where:
            learner = model().learner
            if learner is not None and learner.environment is not None:
                where.append((learner.environment.x, learner.environment.y))
        return False

    result = run_learning(
        world=goal_run.world,
        preset=goal_run.preset,
        seed=seed,
        max_actions=goal_run.max_actions,
        goal=goal_run.goal_scene,
        goal_after=goal_run.goal_after,
        settings=goal_run.settings,
        checkpoint=at_assignment,
    )
    if goal_run.goal_after == 0:
        start = environment_for(goal_run.world, preset(goal_run.preset), seed).pose
        where.append((start.x, start.y))
    goal = load_world(goal_run.world).goals[goal_run.goal_scene]
    distance = round(math.hypot(where[0][0] - goal.x, where[0][1] - goal.y), 1) if where else None
    summary = result.summary()
    if result.agent.settings.beyond.priority_learning is not None:
        summary["creation_priority"] = creation_priority(result.agent)
    return {**summary, "distance_at_goal": distance}


def distance_at_assignment(task: tuple[GoalRun, int]) -> float | None:
    """How far from the goal scene's pose (inches) the seed's robot is when the goal is given: the run
    up to the assignment only (``None`` when the run ends before)."""
    goal_run, seed = task
    until = min(goal_run.goal_after, goal_run.max_actions)
    return run_seed((replace(goal_run, max_actions=until), seed))["distance_at_goal"]


def screen(goal_run: GoalRun, seeds: Sequence[int], inches: float, executor: Executor | None = None) -> list[int]:
    """The seeds of ``seeds`` (in order) whose robot is at least ``inches`` from the goal scene's pose when
    the goal is given (:func:`distance_at_assignment`)."""
    tasks = [(goal_run, seed) for seed in seeds]
    distances = map(distance_at_assignment, tasks) if executor is None else executor.map(distance_at_assignment, tasks)
    return [
        seed for seed, distance in zip(seeds, distances, strict=True) if distance is not None and distance >= inches
    ]


def band(distance: float | None) -> str:
    """The name of the band of :data:`BANDS` that ``distance`` falls in (``"n/a"`` for ``None``)."""
    return BAND_NAMES[-1] if distance is None else BAND_NAMES[bisect_right(BANDS, distance)]


def by_distance(results: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """For each band of distance at the goal's assignment that holds runs, nearest first: its runs and
    how many reached the goal by plan."""
    counts: dict[str, list[int]] = {name: [0, 0] for name in BAND_NAMES}
    for run in results:
        tally = counts[band(run.get("distance_at_goal"))]
        tally[0] += 1
        tally[1] += by_plan(run)
    return [{"band": name, "runs": runs, "by_plan": hits} for name, (runs, hits) in counts.items() if runs]


def runs(goal_run: GoalRun, seeds: Sequence[int], executor: Executor | None = None) -> list[dict[str, Any]]:
    """Every seed's summary, in the order of ``seeds`` (one line of progress a run on standard error)."""
    tasks = [(goal_run, seed) for seed in seeds]
    results = map(run_seed, tasks) if executor is None else executor.map(run_seed, tasks)
    done = []
    for summary in results:
        reached = summary["goal_at"] if by_plan(summary) else None
        print(
            f"seed {summary['seed']}: goal by plan at {reached}, {summary['seen_by_chance']} sightings, "
            f"{summary['surprises']} surprises, {summary['seconds']} s",
            file=sys.stderr,
            flush=True,
        )
        done.append(summary)
    return done


def by_plan(summary: dict[str, Any]) -> bool:
    """Whether the run's goal was reached by a plan."""
    return bool(summary["goal_reached"] and summary["reached_by_plan"])


def cell(summary: dict[str, Any]) -> str:
    """A seed's cell: the action a plan reached the goal at, or ``—``; chance sightings in brackets."""
    text = str(summary["goal_at"]) if by_plan(summary) else "—"
    return f"{text} ({summary['seen_by_chance']})" if summary["seen_by_chance"] else text


def rows(results: Sequence[dict[str, Any]]) -> list[list[dict[str, Any]]]:
    """The runs in rows of :data:`ROW` seeds, each row the seeds ``10k .. 10k + 9`` present in ``results``."""
    grouped: dict[int, list[dict[str, Any]]] = {}
    for summary in sorted(results, key=lambda run: run["seed"]):
        grouped.setdefault(summary["seed"] // ROW, []).append(summary)
    return [grouped[key] for key in sorted(grouped)]


def windows(results: Sequence[dict[str, Any]], width: int = ROW) -> list[tuple[int, int]]:
    """Every run of ``width`` consecutive seeds that ``results`` hold: its first seed and its count by plan."""
    reached = {run["seed"]: by_plan(run) for run in results}
    return [
        (first, sum(reached[seed] for seed in range(first, first + width)))
        for first in sorted(reached)
        if all(seed in reached for seed in range(first, first + width))
    ]


def worst_window(results: Sequence[dict[str, Any]], width: int = ROW) -> tuple[int, int] | None:
    """The first seed and the count by plan of the ``width`` consecutive seeds with the fewest by plan
    (the first such, when several tie), or ``None`` when the seeds hold no ``width`` consecutive ones."""
    return min(windows(results, width), key=lambda window: (window[1], window[0]), default=None)


def summarise(results: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """The figures of the goal runs: runs by plan, rows, the worst row and window, and the median actions.

    ``met`` is whether every full row and every ten consecutive seeds have :data:`WANTED` runs by plan,
    ``None`` without a full row of ten."""
    table = rows(results)
    counts = [sum(by_plan(run) for run in row) for row in table]
    full = [count for row, count in zip(table, counts, strict=True) if len(row) == ROW]
    window = worst_window(results)
    reached = [run["goal_at"] for run in results if by_plan(run)]
    return {
        "runs": len(results),
        "by_plan": len(reached),
        "rows": [
            {"first": row[0]["seed"], "seeds": len(row), "by_plan": count}
            for row, count in zip(table, counts, strict=True)
        ],
        "worst_row": min(full) if full else None,
        "worst_window": None if window is None else {"first": window[0], "by_plan": window[1]},
        "met": None if not full else min(full) >= WANTED and (window is None or window[1] >= WANTED),
        "median_actions": statistics.median(reached) if reached else None,
        "failures": [run["seed"] for run in results if not by_plan(run)],
        "by_distance": by_distance(results),
    }


def command(goal_run: GoalRun) -> str:
    """The ``sbl learn`` command of ``goal_run`` in backquotes, followed by the settings that differ from the
    defaults (a settings file holding them is ``--settings FILE``)."""
    changes = goal_run.settings.changes()
    text = (
        f"`sbl learn --world {goal_run.world} --preset {goal_run.preset} --goal-scene {goal_run.goal_scene} "
        f"--goal-after {goal_run.goal_after} --max-actions {goal_run.max_actions}"
    )
    if not changes:
        return text + "`"
    told = "; ".join(
        f"{section}.{name} {json.dumps(value)}" for section, fields in changes.items() for name, value in fields.items()
    )
    return f"{text} --settings FILE` (FILE: {told})"


def markdown(results: Sequence[dict[str, Any]], goal_run: GoalRun, screened: dict[str, Any] | None = None) -> str:
    """The table of ``docs/experiments.md`` (*The end-to-end goal run*) and the summary below it; ``screened``
    (a report's ``screen``) says which seeds were kept, and a screened table is not judged."""
    lines = [
        command(goal_run) + ": the action a plan reached the goal at (in brackets, chance sightings before it; "
        "— not reached).",
        "",
        "| seeds | " + " | ".join(f"+{k}" for k in range(ROW)) + " | by plan |",
        "|---" * (ROW + 2) + "|",
    ]
    for row in rows(results):
        first = row[0]["seed"] // ROW * ROW
        cells = {run["seed"] - first: cell(run) for run in row}
        count = sum(by_plan(run) for run in row)
        values = [cells.get(k, "") for k in range(ROW)]
        lines.append(f"| {first}-{first + ROW - 1} | " + " | ".join(values) + f" | **{count} / {len(row)}** |")
    figures = summarise(results)
    window = figures["worst_window"]
    if screened is not None:
        lines += [
            "",
            f"Only the {screened['kept']} of {screened['seeds']} seeds whose robot was at least "
            f"{screened['at_least']:g} inches from the goal's pose when the goal was given.",
        ]
    verdict = (
        "9 of any 10: not judged on a screened set."
        if screened is not None
        else {True: "9 of any 10: met.", False: "9 of any 10: not met.", None: "9 of any 10: fewer than ten seeds."}[
            figures["met"]
        ]
    )
    lines += [
        "",
        f"By plan: {figures['by_plan']} of {figures['runs']}; "
        + (f"worst row of ten: {figures['worst_row']}; " if figures["worst_row"] is not None else "no full row; ")
        + (
            f"worst ten consecutive seeds: {window['by_plan']} (from seed {window['first']}); "
            if window is not None
            else "no ten consecutive seeds; "
        )
        + f"median actions to the goal: {figures['median_actions']}; "
        + verdict,
        "",
        "By distance from the goal's pose when the goal was given: "
        + "; ".join(f"{row['band']}: {row['by_plan']} of {row['runs']}" for row in figures["by_distance"])
        + ".",
    ]
    return "\n".join(lines) + "\n"


def seed_range(text: str) -> list[int]:
    """``"0-39"`` or ``"7"`` as the seeds it names.

    Raises:
        argparse.ArgumentTypeError: not a seed or a range ``LO-HI`` of seeds, with ``LO <= HI``.
    """
    low, _, high = text.partition("-")
    try:
        first, last = int(low), int(high) if high else int(low)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected seeds as N or LO-HI, not {text!r}") from None
    if first < 0 or last < first:
        raise argparse.ArgumentTypeError(f"expected seeds LO-HI with 0 <= LO <= HI, not {text!r}")
    return list(range(first, last + 1))


def report(goal_run: GoalRun, seeds: Iterable[int], workers: int, at_least: float | None = None) -> dict[str, Any]:
    """Run the seeds (in ``workers`` processes when more than one) and gather the JSON report; with
    ``at_least``, only those :func:`screen` keeps, and the report's ``screen`` says how many of how many."""
    chosen = list(seeds)

    def screened_runs(executor: Executor | None = None) -> tuple[list[int], list[dict[str, Any]]]:
        kept = chosen if at_least is None else screen(goal_run, chosen, at_least, executor)
        return kept, runs(goal_run, kept, executor)

    if workers == 1:
        kept, done = screened_runs()
    else:
        with process_executor(workers) as pool:
            kept, done = screened_runs(pool)
    summary = summarise(done)
    data: dict[str, Any] = {
        "goal_run": goal_run.arguments(),
        "settings": goal_run.settings.changes(),
        "code_version": code_version(),
        "runs": done,
        "summary": summary,
    }
    if at_least is not None:
        summary["met"] = None
        data["screen"] = {"at_least": at_least, "seeds": len(chosen), "kept": len(kept)}
    return data


def main(argv: Sequence[str] | None = None) -> int:
    """Run the goal run over the seeds and print the table (or the JSON report)."""
    parser = argparse.ArgumentParser(prog=Path(__file__).name, description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=seed_range, default=seed_range("0-39"), help="N or LO-HI (default 0-39)")
    parser.add_argument("--workers", type=int, default=1, help="processes (default 1: serially, here)")
    parser.add_argument("--world", default=GOAL_RUN.world)
    parser.add_argument("--preset", default=GOAL_RUN.preset)
    parser.add_argument("--goal-scene", default=GOAL_RUN.goal_scene)
    parser.add_argument("--goal-after", type=int, default=GOAL_RUN.goal_after)
    parser.add_argument("--max-actions", type=int, default=GOAL_RUN.max_actions)
    parser.add_argument(
        "--settings",
        type=Path,
        metavar="FILE",
        help="sbl learn's --settings: the learner's and the planner's settings, any subset (YAML or JSON; "
        "default: the defaults, which sbl settings prints)",
    )
    parser.add_argument("--json", action="store_true", help="print the JSON report instead of the table")
    parser.add_argument("--save", type=Path, help="also write the JSON report to FILE")
    parser.add_argument(
        "--at-least",
        type=float,
        metavar="INCHES",
        help="only the seeds whose robot is at least INCHES from the goal's pose when the goal is given",
    )
    args = parser.parse_args(argv)
    if args.workers < 1 or args.goal_after < 0 or args.max_actions < 0:
        parser.error("--workers must be at least 1, --goal-after and --max-actions not negative")
    if args.at_least is not None and not args.at_least >= 0:
        parser.error(f"--at-least must be a distance of 0 inches or more, not {args.at_least}")
    try:
        settings = load_settings(args.settings) if args.settings is not None else Settings()
        goal_run = GoalRun(args.world, args.preset, args.goal_scene, args.goal_after, args.max_actions, settings)
        data = report(goal_run, args.seeds, args.workers, args.at_least)
    except SblError as error:
        parser.exit(2, f"{parser.prog}: error: {error}\n")
    text = json.dumps(data, indent=2) + "\n"
    if args.save is not None:
        atomic_write(args.save, text)
    sys.stdout.write(text if args.json else markdown(data["runs"], goal_run, data.get("screen")))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
