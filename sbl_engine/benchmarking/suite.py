"""The whole performance suite: every performance figure in one flat mapping, with the machine.

:func:`run_suite` measures, in this order: the large models (:mod:`.rooms`),
the engine's cycle and rule selection, the planner, the model files and
their memory, the prover, the robot per frame, whole learning cycles per
action, and goal-seeking runs: the learner's and the planner's cost per action
over the world's, and the searches that found no plan (:mod:`.goals`). Every figure
is a number under a flat key that names its section, its quantity, its unit and,
where it depends on one, the model's size::

    engine_cycle_ms_median@1000_rules    selection_naive_over_indexed@1000_rules
    files_load_over_cloader@10000_rules  world_render_plus_perception_ms

Units are a word of the key (:func:`unit_of`): ``ms``, ``us``, ``s``,
``mib``, ``bytes``; ``cpu`` marks processor time where the rest are wall-clock
time (on a loaded machine the wall clock also counts waiting for a core);
``A_over_B`` is the ratio of two figures of the same run (ours against a
baseline or a limit: ``files_load_over_cloader``,
``selection_naive_over_indexed``); the rest are counts. ``@N_rules`` is the size asked
for; the rule count actually used is its own figure (``engine_rules@N_rules``),
since whole pairs are never cut. Beside the figures are three blocks:
``machine`` (:func:`.machine.machine`), ``run`` (which sizes, wall and CPU
seconds in all and by section: on a loaded machine the wall time is the
larger) and
``limits`` (each limited figure, its limit and whether this run met it).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from sbl_rules import Rule

from .engine import measure_cycle, measure_selection
from .files import measure_files, measure_memory, model_for
from .goals import grown_in_rooms, measure_goal_runs
from .machine import machine
from .planner import measure_planner
from .prover import measure_model, measure_split
from .rooms import learned_rooms, model_of, trajectory
from .timing import one_core
from .world import DEMO, PAPER_MS_PER_ACTION, DemoSettings, measure_frames, measure_learning

__all__ = ["FULL", "LIMITS", "QUICK", "UNITS", "Sizes", "limits_met", "run_suite", "unit_of"]

Progress = Callable[[str], None]
Rooms = list[tuple[Rule, ...]]

UNITS = {"ms": "ms", "us": "µs", "s": "s", "mib": "MiB", "bytes": "bytes"}
"""The unit words of a figure's key and how they are printed."""


def unit_of(key: str) -> str | None:
    """The printed unit of figure ``key``: ``x`` for a ratio, ``None`` for a count.

    >>> unit_of("engine_cycle_ms_median@50_rules"), unit_of("files_load_over_cloader@10_rules")
    ('ms', 'x')
    >>> unit_of("planner_found@10_rules") is None
    True
    """
    words = key.split("@")[0].split("_")
    if "over" in words:
        return "x"
    return next((UNITS[word] for word in words if word in UNITS), None)


@dataclass(frozen=True, slots=True)
class Sizes:
    """How much the suite measures: model sizes, repeats, frames, seeds.

    Attributes:
        name: what the run is called in its ``run`` block (``full``, ``quick``).
        engine_rules: model sizes of the cycle and selection figures.
        planner_rules: model sizes of the planner figures.
        file_rules: the model size of the file and memory figures.
        prover_rules: the model size of the prover's model check.
        room_steps: actions of learning in each room of a large model.
        cycles: learning cycles timed on each model.
        queries: selection queries timed on each model.
        goals: goal scenes planned for on each model.
        splits: split identities proved.
        repeats: repeats of each proof and of the model check.
        file_repeats: repeats of each file figure (one load of a large model is many samples already).
        frames: robot frames timed.
        seeds: seeds of the demo runs timed per action.
        demo: the settings of those runs (the demo's own, :data:`.world.DEMO`, but in tests).
        goal_seeds: seeds of the goal-seeking runs (:mod:`.goals`), each run towards the four corner scenes.
        goal_actions: the most actions of each goal-seeking run.
        goal_rooms: other boxes the grown model of the same runs is learned in, ``room_steps`` actions each
            (:func:`~.goals.grown_in_rooms`; 9 hold about 10 times the rules of one box); 0: no grown model.
    """

    name: str
    engine_rules: tuple[int, ...]
    planner_rules: tuple[int, ...]
    file_rules: int
    prover_rules: int
    room_steps: int
    cycles: int
    queries: int
    goals: int
    splits: int
    repeats: int
    file_repeats: int
    frames: int
    seeds: tuple[int, ...]
    demo: DemoSettings = DEMO
    goal_seeds: tuple[int, ...] = (100, 101)
    goal_actions: int = 400
    goal_rooms: int = 9


FULL = Sizes(
    name="full",
    engine_rules=(10, 50, 100, 1000, 10000),
    planner_rules=(10, 100, 1000, 10000),
    file_rules=10000,
    prover_rules=1000,
    room_steps=500,
    cycles=600,
    queries=800,
    goals=40,
    splits=50,
    repeats=3,
    file_repeats=1,
    frames=300,
    seeds=(0, 1, 2),
)
"""``sbl bench``: every figure at full size, a few minutes."""

QUICK = Sizes(
    name="quick",
    engine_rules=(10, 50, 100, 1000),
    planner_rules=(100, 1000),
    file_rules=300,
    prover_rules=1000,
    room_steps=150,
    cycles=150,
    queries=300,
    goals=8,
    splits=10,
    repeats=1,
    file_repeats=1,
    frames=60,
    seeds=(0,),
    demo=DemoSettings(max_actions=DEMO.goal_after + 10),
    goal_seeds=(100,),
    goal_actions=160,
    goal_rooms=2,
)
"""``sbl bench --quick``: models up to 1,000 rules (files of 300, rooms of 150 actions, no planning with
10 rules, which exhausts its budget), 70 actions of one demo run and four goal-seeking runs of 160 actions,
alone and from a model grown in two other boxes; a few minutes."""

LIMITS: dict[str, float] = {
    "engine_cycle_ms_median@50_rules": 0.5,
    "planner_ms_median@1000_rules": 100.0,
    "prover_split_ms_median": 5.0,
    "world_render_plus_perception_ms": 30.0,
    "world_render_plus_perception_cpu_ms": 30.0,
    "learning_ms_per_action": PAPER_MS_PER_ACTION,
    "learning_cpu_ms_per_action": PAPER_MS_PER_ACTION,
    "goals_learner_over_world_median": 3.0,
    "goals_failed_search_step_ms_median": 50.0,
}
"""The figures' limits, the paper's time per action among them: each figure must stay below its limit.

The robot's limits are set on both its wall-clock and its processor time:
on a machine busy with other work the first can miss while the second meets.
"""


def _sized(prefix: str, figures: dict[str, float], rules: int) -> dict[str, float]:
    return {f"{prefix}_{name}@{rules}_rules": value for name, value in figures.items()}


def _rooms(rooms: Rooms, size: int, steps: int) -> dict[str, float]:
    """Learn the rooms of a ``size``-rule model into ``rooms``, for the sections after."""
    start = time.perf_counter()
    rooms.extend(learned_rooms(size, steps))
    return {"models_rooms": len(rooms), "models_learning_s": time.perf_counter() - start}


def _engine(rooms: Rooms, sizes: Sizes) -> dict[str, float]:
    walk = trajectory(sizes.cycles)
    figures: dict[str, float] = {}
    for size in sizes.engine_rules:
        rules = model_of(rooms, size)
        cycle = measure_cycle(rules, walk)
        figures |= _sized(
            "engine",
            {
                "rules": cycle["rules"],
                "rules_after": cycle["rules_after"],
                "cycle_ms_median": cycle["median_ms"],
                "cycle_ms_p90": cycle["p90_ms"],
            },
            size,
        )
        selection = measure_selection(rules, walk, sizes.queries)
        figures |= _sized("selection", {k: v for k, v in selection.items() if k != "rules"}, size)
    return figures


def _planner(rooms: Rooms, sizes: Sizes) -> dict[str, float]:
    figures: dict[str, float] = {}
    for size in sizes.planner_rules:
        found = measure_planner(model_of(rooms, size), sizes.goals)
        figures |= _sized(
            "planner",
            {
                "rules": found["rules"],
                "goals": found["goals"],
                "found": found["found"],
                "ms_median": found["median_ms"],
                "ms_max": found["max_ms"],
                "expanded_median": found["median_expanded"],
            },
            size,
        )
    return figures


def _files(rooms: Rooms, sizes: Sizes) -> dict[str, float]:
    model = model_for(model_of(rooms, sizes.file_rules))
    files = measure_files(model, sizes.file_repeats)
    memory = measure_memory(model)
    named = {"yaml_bytes" if k == "bytes" else k: v for k, v in files.items()}
    return _sized("files", named, sizes.file_rules) | _sized("memory", memory, sizes.file_rules)


def _prover(sizes: Sizes) -> dict[str, float]:
    split = measure_split(sizes.splits, max(3, sizes.repeats * 7))
    model = measure_model(sizes.prover_rules, sizes.repeats)
    named = {"rules": "model_rules", "pairs": "model_pairs", "abstract": "model_abstract_rules"}
    return {
        "prover_split_ms_median": split["proof_ms"],
        "prover_split_formula_ms_median": split["formula_ms"],
        "prover_split_over_formula": split["proof_over_formula"],
        **_sized("prover", {named.get(k, k): v for k, v in model.items()}, sizes.prover_rules),
    }


def _world(sizes: Sizes) -> dict[str, float]:
    with one_core():
        frames = measure_frames(sizes.demo.world, sizes.frames, seed=0)
    return {f"world_{name}": value for name, value in frames.items()}


def _learning(sizes: Sizes) -> dict[str, float]:
    learning = measure_learning(sizes.seeds, sizes.demo)
    renamed = {
        "median_ms": "cycle_ms_median",
        "p90_ms": "cycle_ms_p90",
        "max_ms": "cycle_ms_max",
        "environment_ms": "environment_ms_per_action",
        "engine_ms": "engine_ms_per_action",
        "seconds": "total_s",
    }
    return {f"learning_{renamed.get(name, name)}": value for name, value in learning.items()}


def _goals(sizes: Sizes) -> dict[str, float]:
    found = measure_goal_runs(sizes.goal_seeds, sizes.goal_actions)
    return {f"goals_{name}": value for name, value in found.items()}


def _grown_goals(sizes: Sizes) -> dict[str, float]:
    if not sizes.goal_rooms:
        return {}
    grown = grown_in_rooms(sizes.goal_rooms, sizes.room_steps)
    found = measure_goal_runs(sizes.goal_seeds, sizes.goal_actions, grown=grown)
    return {"goals_grown_rules": len(grown.rules)} | {f"goals_grown_{name}": value for name, value in found.items()}


def limits_met(figures: dict[str, Any]) -> dict[str, dict[str, Any]]:
    """Each limit of :data:`LIMITS` that ``figures`` has: its limit, the figure and whether it is below."""
    return {
        key: {"limit": limit, "figure": figures[key], "met": figures[key] < limit}
        for key, limit in LIMITS.items()
        if key in figures
    }


def run_suite(sizes: Sizes = FULL, progress: Progress | None = None) -> dict[str, Any]:
    """Run every benchmark at ``sizes``; the flat figures with ``machine``, ``run`` and ``limits``.

    ``progress`` is told the name of each section as it starts.
    """
    began, cpu = time.perf_counter(), time.process_time()
    tell = progress or (lambda _section: None)
    spent: dict[str, dict[str, float]] = {}
    largest = max(*sizes.engine_rules, *sizes.planner_rules, sizes.file_rules)
    rooms: Rooms = []
    sections: tuple[tuple[str, Callable[[], dict[str, float]]], ...] = (
        ("large models (rooms)", lambda: _rooms(rooms, largest, sizes.room_steps)),
        ("engine cycle and rule selection", lambda: _engine(rooms, sizes)),
        ("planner", lambda: _planner(rooms, sizes)),
        ("model files and memory", lambda: _files(rooms, sizes)),
        ("prover", lambda: _prover(sizes)),
        ("robot per frame", lambda: _world(sizes)),
        ("learning per action (demo settings)", lambda: _learning(sizes)),
        ("goal-seeking runs (set A, the corner scenes)", lambda: _goals(sizes)),
        ("the same from a model grown in other boxes", lambda: _grown_goals(sizes)),
    )
    figures: dict[str, Any] = {}
    for name, measure in sections:
        tell(name)
        start, start_cpu = time.perf_counter(), time.process_time()
        figures |= measure()
        spent[name] = {"seconds": time.perf_counter() - start, "cpu_seconds": time.process_time() - start_cpu}
    figures["machine"] = machine()
    figures["limits"] = limits_met(figures)
    figures["run"] = {
        "sizes": sizes.name,
        "seconds": time.perf_counter() - began,
        "cpu_seconds": time.process_time() - cpu,
        "sections": spent,
    }
    return figures
