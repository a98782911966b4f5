"""A sweep of Table 1's sets over seeds, as the paper's section VII ran them, on any executor.

Each (set, seed) is a :class:`Trial`: the robot starts at a random pose drawn
from the seed (:func:`~.run.run_learning`), the goal is one of the four corner
scenes drawn from the seed, and it is assigned at a point of the schedule
chosen by the seed — before learning, after a short period, or after the box
was traversed (:data:`GOAL_AFTER`). Set A uses all three points; the later sets
only the last two, as the paper did ("assigning the goal prior to commencing
learning would almost always lead to this result, thus it was not considered in
subsequent experiments").

A run that reaches the goal without a plan is discarded and rerun with the next
seed offset (:func:`attempt_seed`), at most :data:`MAX_RERUNS` times; the
reruns are counted. A trial whose every attempt reached the goal without a plan
is *given up*: it is counted but kept out of the statistics.

:func:`run_trial` is one task, returning plain JSON data, so that :func:`sweep`
runs on any :class:`concurrent.futures.Executor`: none (serially), a
process pool, or a Dask cluster's ``Client.get_executor()``. The results come
back in the trials' order, so the same arguments give the same table.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from concurrent.futures import Executor
from dataclasses import dataclass
from functools import partial
from typing import Any

import numpy as np

from sbl_engine.settings import Settings

from .presets import PRESETS

__all__ = [
    "GOAL_AFTER",
    "GOAL_SCENES",
    "MAX_RERUNS",
    "RERUN_STRIDE",
    "RunFunction",
    "Trial",
    "attempt_seed",
    "default_workers",
    "process_executor",
    "run_trial",
    "schedule",
    "sweep",
    "trials_of",
]

GOAL_SCENES: tuple[str, ...] = ("red-blue", "blue-green", "green-yellow", "yellow-red")
"""The robot's goal scenes, one a corner of the box (``worlds/box.yaml``)."""

GOAL_AFTER: dict[str, int] = {"before": 0, "short": 60, "traversed": 200}
"""When the goal is assigned, in actions: before learning, after a short period, after the box was traversed."""

MAX_RERUNS = 5
"""The most times one trial is rerun after reaching its goal without a plan."""

RERUN_STRIDE = 10_000
"""Attempt ``k`` of seed ``s`` runs with seed ``s + k * RERUN_STRIDE``, away from every trial's own seed."""

RunFunction = Callable[..., Any]
"""Called like :func:`~.run.run_learning`; returns an object with ``summary()`` or a summary dict."""


@dataclass(frozen=True, slots=True)
class Trial:
    """One experiment of a set: what :func:`run_trial` runs.

    Attributes:
        preset: the set's letter.
        seed: the trial's seed (``0 .. seeds-1``).
        world: the world's name or file.
        goal: the goal scene's name.
        goal_after: the goal is assigned after this many actions.
        max_actions: the budget of actions.
    """

    preset: str
    seed: int
    world: str
    goal: str
    goal_after: int
    max_actions: int


def _timings(preset: str) -> tuple[int, ...]:
    if preset.upper() == "A":
        return (GOAL_AFTER["before"], GOAL_AFTER["short"], GOAL_AFTER["traversed"])
    return (GOAL_AFTER["short"], GOAL_AFTER["traversed"])


def schedule(preset: str, seed: int, world: str = "box", max_actions: int = 400) -> Trial:
    """The trial of ``preset`` for ``seed``: its goal scene and when the goal is assigned.

    The scene is drawn from the seed alone (the same corner for every set), the
    timing cycles with the seed through the set's points of :data:`GOAL_AFTER`.

    >>> schedule("A", 2).goal_after, schedule("B", 2).goal_after
    (200, 60)
    """
    rng = np.random.Generator(np.random.PCG64([seed, 0x5B1]))
    goal = GOAL_SCENES[int(rng.integers(len(GOAL_SCENES)))]
    timings = _timings(preset)
    return Trial(preset.upper(), seed, world, goal, timings[seed % len(timings)], max_actions)


def attempt_seed(seed: int, attempt: int) -> int:
    """The run seed of attempt ``attempt`` (0 is the first) of the trial with ``seed``."""
    return seed + attempt * RERUN_STRIDE


def _summary(result: Any) -> dict[str, Any]:
    return dict(result) if isinstance(result, dict) else dict(result.summary())


def run_trial(
    trial: Trial, run: RunFunction | None = None, max_reruns: int = MAX_RERUNS, settings: Settings | None = None
) -> dict[str, Any]:
    """Run ``trial``, rerunning it while the goal is reached without a plan.

    A trial is the paper's: it ends when the goal is first seen, by plan or not, whatever
    ``settings`` say of ``acting.until``; one that saw it by chance is rerun.

    Args:
        trial: what to run.
        run: the run function (:func:`~.run.run_learning` by default; injected by tests).
        max_reruns: the most reruns.
        settings: the learner's and the planner's settings (the defaults when ``None``).

    Returns:
        The kept run's summary with the trial's ``trial_seed``, ``goal``, ``goal_after``, the
        ``reruns`` done and ``given_up`` (every attempt reached the goal without a plan).
    """
    if run is None:
        from .run import run_learning

        run = run_learning
    chosen = (settings if settings is not None else Settings()).replace(until="seen")
    for attempt in range(max_reruns + 1):
        summary = _summary(
            run(
                world=trial.world,
                preset=trial.preset,
                seed=attempt_seed(trial.seed, attempt),
                max_actions=trial.max_actions,
                goal=trial.goal,
                goal_after=trial.goal_after,
                settings=chosen,
            )
        )
        by_chance = bool(summary["goal_reached"]) and not bool(summary["reached_by_plan"])
        if not by_chance:
            break
    summary.update(
        trial_seed=trial.seed, goal=trial.goal, goal_after=trial.goal_after, reruns=attempt, given_up=by_chance
    )
    return summary


def default_workers() -> int:
    """The number of processes a sweep uses by default: the machine's cores."""
    return max(1, os.cpu_count() or 1)


def process_executor(workers: int) -> Executor:
    """A pool of ``workers`` fresh (spawned) processes."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    return ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"))


def sweep(
    sets: Sequence[str] = tuple(PRESETS),
    seeds: int = 20,
    world: str = "box",
    max_actions: int = 400,
    executor: Executor | None = None,
    run: RunFunction | None = None,
    on_result: Callable[[dict[str, Any]], None] | None = None,
    finished: Mapping[Trial, dict[str, Any]] | None = None,
    on_trial: Callable[[Trial, dict[str, Any]], None] | None = None,
    settings: Settings | None = None,
) -> list[dict[str, Any]]:
    """Run every set of ``sets`` for seeds ``0 .. seeds-1``, and return the trials' results in order.

    The trials run seed by seed, every set of a seed before the next seed, so that a sweep
    stopped part way holds whole seeds: ``sbl experiments --seeds k --resume`` then makes
    the table of its first ``k`` seeds from the journal alone. The results come back set by
    set, whatever order the trials ran in.

    Args:
        sets: the sets' letters.
        seeds: how many seeds a set.
        world: the world's name or file.
        max_actions: each run's budget.
        executor: where the trials run; ``None`` runs them one after the other here.
        run: the run function handed to :func:`run_trial` (it must pickle for a process executor).
        on_result: called with each result of a trial run now, in order, as it arrives.
        finished: results of trials run before (a resumed sweep's :class:`~.journal.Journal`):
            these trials are not run again and their results take their places.
        on_trial: called with each trial run now and its result, as it arrives (to journal it).
        settings: the learner's and the planner's settings for every trial (the defaults when ``None``).

    Raises:
        ValueError: an unknown set, or ``seeds``/``max_actions`` out of range.
    """
    trials = trials_of(sets, seeds, world, max_actions)
    done = dict(finished or {})
    pending = sorted((trial for trial in trials if trial not in done), key=lambda trial: trial.seed)
    task = partial(run_trial, run=run, settings=settings)
    results: Iterable[dict[str, Any]] = map(task, pending) if executor is None else executor.map(task, pending)
    for trial, result in zip(pending, results, strict=True):
        done[trial] = result
        if on_trial is not None:
            on_trial(trial, result)
        if on_result is not None:
            on_result(result)
    return [done[trial] for trial in trials]


def trials_of(sets: Sequence[str], seeds: int, world: str = "box", max_actions: int = 400) -> list[Trial]:
    """The trials of a sweep, set by set and seed by seed.

    Raises:
        ValueError: an unknown set, no sets, or ``seeds``/``max_actions`` out of range.
    """
    unknown = [name for name in sets if name.upper() not in PRESETS]
    if unknown or not sets:
        raise ValueError(f"unknown set {', '.join(unknown) or '(none)'}: expected some of {', '.join(PRESETS)}")
    if not 1 <= seeds <= RERUN_STRIDE:
        raise ValueError(f"seeds must be between 1 and {RERUN_STRIDE}, not {seeds}")
    if max_actions < 1:
        raise ValueError(f"max_actions must be at least 1, not {max_actions}")
    return [schedule(name, seed, world, max_actions) for name in sets for seed in range(seeds)]
