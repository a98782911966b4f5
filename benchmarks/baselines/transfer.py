"""Each learner through the legs of one seed (:mod:`.legs`), from the same start pose.

* **SBL** keeps one agent and its model across the legs (:mod:`.sbl_learner`).
* **Q-learning** starts a fresh table every leg: its values are the values of
  one goal's reward, so a new goal must be learned anew by construction.
* **The random walk** is the floor: actions until each goal is first seen.

Every learner's robot starts at the pose the SBL run of the seed starts from,
with the same noise streams, and begins each later leg where its robot stood
at the end of the one before. The **oracle** measures the shortest path from
the first leg's start (the same for every learner, :func:`oracle_start`) and
from wherever SBL's successful plans began (:func:`with_plan_oracle`).
"""

from __future__ import annotations

from dataclasses import replace

from sbl_engine.experiments.presets import preset
from sbl_engine.robot.geometry import Pose

from .legs import Leg, pose_tuple
from .oracle import Oracle
from .perception import Discretiser, PerceivedEnv
from .qlearning import QSettings, q_learn
from .random_walk import random_walk, walk_rng

__all__ = ["oracle_start", "q_learning_legs", "random_walk_legs", "start_env", "with_plan_oracle"]


def start_env(world: str, preset_name: str, seed: int) -> PerceivedEnv:
    """The Gymnasium box world with the preset's actions and sensors, at the start of seed ``seed``'s SBL run."""
    chosen = preset(preset_name)
    env = PerceivedEnv(world, chosen.action_set, chosen.has_range)
    env.reset(seed)
    return env


def random_walk_legs(world: str, preset_name: str, seed: int, goals: tuple[str, ...], budget: int) -> list[Leg]:
    """A random walk through ``goals`` in order, ``budget`` actions at most a leg."""
    env = start_env(world, preset_name, seed)
    legs = []
    for index, goal in enumerate(goals):
        start = pose_tuple(env.pose)
        walk = random_walk(env, goal, budget, walk_rng(seed, index))
        legs.append(Leg(goal, start, walk.reached, walk.actions, walk.actions if walk.reached else None))
    return legs


def q_learning_legs(
    world: str,
    preset_name: str,
    seed: int,
    goals: tuple[str, ...],
    budget: int,
    settings: QSettings = QSettings(),  # noqa: B008 (frozen)
    discretiser: Discretiser = Discretiser(),  # noqa: B008 (frozen)
) -> list[Leg]:
    """Q-learning through ``goals`` in order, a fresh table a leg, ``budget`` actions at most a leg."""
    env = start_env(world, preset_name, seed)
    legs = []
    for index, goal in enumerate(goals):
        start = pose_tuple(env.pose)
        result = q_learn(env, goal, budget, seed, index, settings, discretiser)
        details = {"visits": result.visits, "states": result.states, "evaluations": result.evaluations}
        legs.append(Leg(goal, start, result.reached, result.actions, result.first_seen, details))
    return legs


def with_plan_oracle(oracle: Oracle, legs: list[Leg]) -> list[Leg]:
    """SBL's legs with ``oracle_from_plan`` in the details of each leg reached by a plan.

    It is the length of the shortest path from where that plan began
    (``plan_start``) to the leg's goal, ``None`` when none was found.
    """
    marked = []
    for leg in legs:
        plan_start = leg.details.get("plan_start")
        if leg.reached and plan_start:
            found = oracle.shortest(Pose(*plan_start), leg.goal)
            leg = replace(leg, details={**leg.details, "oracle_from_plan": None if found is None else found.length})
        marked.append(leg)
    return marked


def oracle_start(oracle: Oracle, world: str, preset_name: str, seed: int, goal: str) -> int | None:
    """The shortest path's length from the start pose of seed ``seed`` to ``goal`` (``None`` when none was found)."""
    found = oracle.shortest(start_env(world, preset_name, seed).pose, goal)
    return None if found is None else found.length
