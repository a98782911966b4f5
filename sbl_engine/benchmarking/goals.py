"""What the robot pays for learning and planning on goal-seeking runs, against what its world costs.

A goal-seeking run is set A in the box with one of the four corner scenes
(:data:`~sbl_engine.experiments.sweep.GOAL_SCENES`) assigned after 60 actions,
pursued until a plan reaches it or the actions are spent: the runs the planner's
cost matters in, unlike a learned model whose other rooms never apply. Each run
reports its ``seconds`` and the part of them spent in the world's ``observe`` and
``perform`` (``environment_seconds``: physics, rendering, range, perception); the
rest is the learner's and the planner's. Each step that ran a search which found
no plan is timed whole (search, action and learning), with the nodes it expanded.

The same runs can start from a model grown in other boxes (:func:`grown_in_rooms`):
the robot of set A learned in ``rooms`` more boxes, each from its own seed, with
every feature named after its room (``OBJ1_3``), so that memory holds many times the
rules one box teaches and none of the other rooms' rules ever applies. What that costs
a goal-seeking run is what a rule index must make nearly free.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Sequence
from typing import Any

from sbl_rules import Rule, WorldModel

from .rooms import Room, room_rules
from .timing import percentile

__all__ = ["GOAL_AFTER", "grown_in_rooms", "measure_goal_runs"]

GOAL_AFTER = 60
"""Actions of free exploration before the goal scene is assigned."""


def grown_in_rooms(rooms: int, actions: int) -> WorldModel:
    """The rules the robot of set A learns in ``rooms`` other boxes, ``actions`` actions each, as one model.

    Room ``i`` (1 to ``rooms``) is the box from seed ``1000 + i`` seen through
    :class:`~.rooms.Room`, every feature named with the suffix ``_i``; only rules that
    require one of their room's features to be present are kept (whole pairs and
    abstractions), as :mod:`.rooms` builds the symbolic world's large models.
    """
    from sbl_engine.experiments.presets import preset as find_preset
    from sbl_engine.experiments.run import environment_for, robot_significance
    from sbl_engine.learner import Agent

    chosen = find_preset("A")
    rules: list[Rule] = []
    for index in range(1, rooms + 1):
        robot = environment_for("box", chosen, 1000 + index)
        agent = Agent(
            Room(robot, f"_{index}"),  # type: ignore[arg-type]
            seed=1000 + index,
            priority=chosen.priority,
            significance=robot_significance(robot),
        )
        agent.run(actions)
        rules.extend(room_rules(agent.rules, index))
    return WorldModel(actions=robot.actions, priority=chosen.priority, rules=tuple(rules))


def measure_goal_runs(
    seeds: Sequence[int],
    max_actions: int = 400,
    scenes: Sequence[str] | None = None,
    grown: WorldModel | None = None,
) -> dict[str, Any]:
    """Run each seed towards each corner scene and measure its learner's cost per action beside its world's.

    With ``grown`` (:func:`grown_in_rooms`), each run starts from that model's rules.

    Returns:
        ``runs`` and ``reached_by_plan``; per run, the medians and 90th percentiles of ``learner_ms_per_action``
        (learning and planning), ``world_ms_per_action`` and ``learner_over_world``; over all runs, ``searches``,
        ``searches_failed``, ``failed_expanded_median`` (nodes a search that found nothing expanded),
        ``failed_search_step_ms_median``/``_p90`` (the whole step of such a search) and
        ``failed_ms_per_node_median``.
    """
    from sbl_engine.experiments.run import run_learning
    from sbl_engine.experiments.sweep import GOAL_SCENES
    from sbl_engine.learner import PlanFound, PlanNotFound

    learner_ms: list[float] = []
    world_ms: list[float] = []
    ratios: list[float] = []
    failed_ms: list[float] = []
    failed_nodes: list[int] = []
    searches = by_plan = 0
    for seed in seeds:
        for scene in scenes if scenes is not None else GOAL_SCENES:
            last = [time.perf_counter()]

            def on_step(_agent: object, events: tuple[object, ...], last: list[float] = last) -> None:
                nonlocal searches
                now = time.perf_counter()
                searches += sum(isinstance(event, (PlanFound, PlanNotFound)) for event in events)
                missed = [event.expanded for event in events if isinstance(event, PlanNotFound)]
                if missed:
                    failed_ms.append((now - last[0]) * 1e3)
                    failed_nodes.append(sum(missed))
                last[0] = now

            result = run_learning(
                preset="A",
                seed=seed,
                max_actions=max_actions,
                goal=scene,
                goal_after=GOAL_AFTER,
                on_step=on_step,
                resume=grown,
            )
            actions = max(1, result.actions)
            world = result.environment_seconds * 1e3 / actions
            learner = (result.seconds - result.environment_seconds) * 1e3 / actions
            learner_ms.append(learner)
            world_ms.append(world)
            ratios.append(learner / world if world > 0 else float("inf"))
            by_plan += result.reached_by_plan
    per_node = [ms / nodes for ms, nodes in zip(failed_ms, failed_nodes, strict=True) if nodes]
    return {
        "runs": len(ratios),
        "reached_by_plan": by_plan,
        "learner_ms_per_action_median": statistics.median(learner_ms),
        "learner_ms_per_action_p90": percentile(learner_ms, 0.9),
        "world_ms_per_action_median": statistics.median(world_ms),
        "learner_over_world_median": statistics.median(ratios),
        "learner_over_world_p90": percentile(ratios, 0.9),
        "searches": searches,
        "searches_failed": len(failed_ms),
        "failed_expanded_median": statistics.median(failed_nodes) if failed_nodes else 0,
        "failed_search_step_ms_median": statistics.median(failed_ms) if failed_ms else 0.0,
        "failed_search_step_ms_p90": percentile(failed_ms, 0.9) if failed_ms else 0.0,
        "failed_ms_per_node_median": statistics.median(per_node) if per_node else 0.0,
    }
