"""The planner's time to a goal scene, against the number of rules.

From the first room's start pose (:data:`.rooms.START`) to goal scenes spread
over the box world's poses, with a model from :mod:`.rooms`: the other rooms'
rules never apply there, so the figure shows what the rule count itself costs.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Sequence

from sbl_engine.learner import RuleMemory
from sbl_engine.planning import GoalScene, search
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import Rule

from .rooms import START

__all__ = ["measure_planner"]


def measure_planner(rules: Sequence[Rule], goals: int) -> dict[str, float]:
    """Plan from :data:`.rooms.START` to each of ``goals`` goal scenes with ``rules``.

    Returns:
        ``rules``, ``goals``, ``found`` (plans found), ``median_ms`` and
        ``max_ms`` of the searches, and ``median_expanded`` (search nodes).
    """
    world = SymbolicWorld(pose=START)
    memory = RuleMemory(rules)
    poses = world.poses()
    chosen = poses[:: max(1, len(poses) // max(1, goals))][: max(1, goals)]
    start_observation = world.observe()
    times, found, expanded = [], 0, []
    for pose in chosen:
        goal = GoalScene(world.scene_at(pose))
        start = time.perf_counter()
        result = search(memory, start_observation, goal, world.actions)
        times.append(time.perf_counter() - start)
        found += result.plan is not None
        expanded.append(result.expanded)
    return {
        "rules": len(rules),
        "goals": len(chosen),
        "found": found,
        "median_ms": statistics.median(times) * 1e3,
        "max_ms": max(times) * 1e3,
        "median_expanded": statistics.median(expanded),
    }
