"""The floor: a random walk until the goal scene is first seen.

Each action is drawn uniformly from the robot's actions by a seeded PCG64
stream. The walk learns nothing, so it is what any learner must beat: a
learner that needs as many actions as the random walk has learned nothing
useful about the goal.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .perception import PerceivedEnv

__all__ = ["WalkResult", "random_walk", "walk_rng"]


@dataclass(frozen=True, slots=True)
class WalkResult:
    """One random walk.

    Attributes:
        reached: whether the goal scene was seen within the budget.
        actions: actions performed until it was first seen (the budget when it was not).
        path: the action indices performed, in order.
    """

    reached: bool
    actions: int
    path: tuple[int, ...]


def walk_rng(seed: int, leg: int = 0) -> np.random.Generator:
    """The action stream of the walk for ``seed`` and ``leg`` (one stream a leg, independent of the others)."""
    return np.random.Generator(np.random.PCG64([seed, leg, 0x3A1C]))


def random_walk(env: PerceivedEnv, goal: str, budget: int, rng: np.random.Generator) -> WalkResult:
    """Walk from where ``env`` stands until goal scene ``goal`` is seen, for at most ``budget`` actions.

    A goal already seen before the first action is reached with 0 actions.
    """
    path: list[int] = []
    while not env.sees_goal(goal):
        if len(path) >= budget:
            return WalkResult(False, budget, tuple(path))
        action = int(rng.integers(env.n_actions))
        env.step(action)
        path.append(action)
    return WalkResult(True, len(path), tuple(path))
