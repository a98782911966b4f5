"""Learning lives in the symbolic grid box: the worlds ``grid`` and ``grid-observed``.

``grid`` is :class:`~sbl_engine.symbolic_world.SymbolicWorld` as it is, the
box of coloured walls without pixels; ``grid-observed`` perceives the robot's
pose as three more sensors, so that nothing is hidden and every outcome is a
function of the observation: a deterministic, fully observed world in which a
learner that converges is surprised by nothing once it has met every state.
The start pose is drawn from the seed, as the simulated robot's is.

>>> run = run_symbolic("grid-observed", seed=3, max_actions=50)
>>> run.summary()["world"], run.summary()["actions"]
('grid-observed', 50)
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from sbl_engine.environment import TimedEnvironment
from sbl_engine.learner import Agent, Event, GoalReached
from sbl_engine.settings import Settings
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import Clause, ModelError
from sbl_rules.notation import parse_condition

__all__ = ["GRID_WORLDS", "SymbolicRun", "grid_world", "run_symbolic"]

GRID_WORLDS = {"grid": False, "grid-observed": True}
"""The symbolic worlds by name, and whether each perceives the pose."""


def grid_world(name: str, seed: int) -> SymbolicWorld:
    """The symbolic world ``name`` with the robot at a pose drawn from ``seed``.

    Raises:
        ModelError: ``name`` is not one of :data:`GRID_WORLDS`.
    """
    if name not in GRID_WORLDS:
        raise ModelError(f"no symbolic world named {name!r} (known: {', '.join(GRID_WORLDS)})")
    world = SymbolicWorld(pose_sensors=GRID_WORLDS[name])
    poses = world.poses()
    world.pose = poses[int(np.random.Generator(np.random.PCG64(seed)).integers(len(poses)))]
    return world


@dataclass
class SymbolicRun:
    """One life in a symbolic world: the agent and what it did."""

    world: str
    seed: int
    agent: Agent
    seconds: float
    goal_at: int | None
    environment_seconds: float = 0.0

    def summary(self) -> dict[str, object]:
        """The run's figures as plain JSON data."""
        counters = self.agent.counters
        return {
            "world": self.world,
            "seed": self.seed,
            "actions": counters.actions,
            "predictions": counters.predictions,
            "surprises": counters.surprises,
            "rules": counters.rules,
            "abstract_rules": counters.abstract_rules,
            "goal_reached": self.goal_at is not None,
            "goal_at": self.goal_at,
            "seconds": round(self.seconds, 3),
            "environment_seconds": round(self.environment_seconds, 3),
        }


def run_symbolic(
    world: str,
    seed: int = 0,
    max_actions: int = 400,
    goal: str | Clause | None = None,
    on_event: Callable[[Event], None] | None = None,
    settings: Settings | None = None,
) -> SymbolicRun:
    """Learn in the symbolic world ``world`` for ``max_actions`` actions, or until ``goal`` is reached.

    ``goal`` is a condition clause (text or parsed), given from the start; ``settings`` are the
    learner's and the planner's (the defaults when ``None``).
    """
    environment = TimedEnvironment(grid_world(world, seed))
    target = parse_condition(goal, source="<goal>") if isinstance(goal, str) else goal
    agent = Agent(environment, seed=seed, world=world, settings=settings)
    if on_event is not None:
        agent.subscribe(on_event)
    start = time.perf_counter()
    goal_at = None
    agent.set_goal(target)
    for _ in range(max_actions):
        if any(isinstance(event, GoalReached) for event in agent.step()):
            goal_at = agent.counters.actions
            break
    return SymbolicRun(world, seed, agent, time.perf_counter() - start, goal_at, environment.seconds)
