"""The multi-goal protocol: the four corner goals one after another, and what each leg records.

A *leg* is one goal given to a learner from where its robot stands. The
goals of seed ``s`` are the four corner scenes in the world's order, rotated
to start at the corner the SBL experiments draw for ``s``
(:func:`sbl_engine.experiments.sweep.schedule`): the first leg is the single-goal
comparison, and every corner comes first for a quarter of the seeds or so.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from sbl_engine.experiments.sweep import GOAL_SCENES, schedule

__all__ = ["Leg", "goal_order", "pose_tuple"]


def goal_order(preset: str, seed: int) -> tuple[str, ...]:
    """The four corner goals of ``seed``, starting with the goal of the seed's SBL experiment.

    >>> goal_order("A", 0)[0] == schedule("A", 0).goal
    True
    """
    first = GOAL_SCENES.index(schedule(preset, seed).goal)
    return GOAL_SCENES[first:] + GOAL_SCENES[:first]


def pose_tuple(pose: Any) -> tuple[float, float, float]:
    """A pose as plain rounded numbers for reports (6 decimals)."""
    return (round(float(pose[0]), 6), round(float(pose[1]), 6), round(float(pose[2]), 6))


@dataclass(frozen=True, slots=True)
class Leg:
    """What one learner did for one goal.

    Attributes:
        goal: the goal scene's name.
        start: the robot's pose when the goal was given (tooling; no learner reads it).
        reached: by plan (SBL), reliably (Q-learning), seen (random walk), found (oracle).
        actions: actions of this leg until then; the leg's budget when not reached.
        first_seen: actions of this leg until the goal scene was first seen, or ``None``.
        details: the learner's own figures (plan lengths, rules, table size, ...).
    """

    goal: str
    start: tuple[float, float, float]
    reached: bool
    actions: int
    first_seen: int | None
    details: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        """The leg as plain JSON data."""
        return {
            "goal": self.goal,
            "start": list(self.start),
            "reached": self.reached,
            "actions": self.actions,
            "first_seen": self.first_seen,
            "details": dict(sorted(self.details.items())),
        }

    @staticmethod
    def from_json(data: dict[str, Any]) -> Leg:
        """The leg saved by :meth:`to_json`."""
        start = data["start"]
        return Leg(
            data["goal"],
            (start[0], start[1], start[2]),
            data["reached"],
            data["actions"],
            data["first_seen"],
            dict(data["details"]),
        )
