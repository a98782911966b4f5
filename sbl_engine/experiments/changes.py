"""Changes of the world while the robot lives in it: the light, a wall's paint, where the robot stands.

A world file says how the world is (:mod:`sbl_engine.robot.worldfile`, with
its ``noise:``); these *world events* say how it changes during a run, which
no file can express. Each is a small frozen value that happens between two
actions, when the life has performed ``at`` actions, or :data:`AFTER_LEARNING`:
once the robot has reached its first goal (or spent the learning budget), as
the scenarios of :mod:`.robustness` resolve it.

* :class:`LightingChange` — the light is ``factor`` times the world file's from
  the next frame on (:meth:`RobotEnvironment.set_lighting
  <sbl_engine.robot.adapter.RobotEnvironment.set_lighting>`);
* :class:`Repaint` — a wall (or the floor) is painted another colour; the goal
  scenes perceived so far are forgotten, since they no longer exist;
* :class:`Carry` — the robot is carried to another pose, and the agent re-reads
  what it sees (:meth:`Agent.observe <sbl_engine.learner.agent.Agent.observe>`),
  as after the paper's set E moves by hand: nothing is learned from the move.

The light and the paint show from the next frame on, so the learner meets them
as the outcome of its next action; a carried robot sees its new place at once.

>>> event = Repaint("north", (120, 40, 190), at=AFTER_LEARNING)
>>> event.describe()
'north wall painted (120, 40, 190) after learning'
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from sbl_engine.learner import Agent
from sbl_engine.robot import RobotEnvironment, RobotError
from sbl_engine.robot.camera import SURFACES

from .run import VisionOnly

__all__ = ["AFTER_LEARNING", "Carry", "LightingChange", "Repaint", "When", "WorldEvent", "apply_event", "robot_of"]

AFTER_LEARNING: Literal["after-learning"] = "after-learning"
"""An event's time: once the first goal is reached, or the learning budget is spent."""

When = int | Literal["after-learning"]
"""When an event happens: after this many actions of the life, or :data:`AFTER_LEARNING`."""


def _check_when(at: When) -> None:
    if at != AFTER_LEARNING and not (isinstance(at, int) and not isinstance(at, bool) and at >= 0):
        raise RobotError(f"an event happens after a number of actions (0 or more) or {AFTER_LEARNING!r}, not {at!r}")


def _when_text(at: When) -> str:
    return "after learning" if at == AFTER_LEARNING else f"from action {at}"


@dataclass(frozen=True, slots=True)
class LightingChange:
    """The light becomes ``factor`` times the world file's brightness (0.5 halves it).

    Raises:
        RobotError: ``factor`` is negative or not finite, or ``at`` is not a time.
    """

    factor: float
    at: When = AFTER_LEARNING
    kind: Literal["lighting"] = "lighting"

    def __post_init__(self) -> None:
        _check_when(self.at)
        if not (isinstance(self.factor, int | float) and math.isfinite(self.factor) and self.factor >= 0):
            raise RobotError(f"a lighting factor must be finite and not negative, not {self.factor!r}")

    def apply(self, robot: RobotEnvironment, agent: Agent | None = None) -> None:
        """Change the light; the agent meets it in its next observation."""
        robot.set_lighting(self.factor)

    def describe(self) -> str:
        """One line for a table: ``light x0.5 from action 40``."""
        return f"light x{self.factor:g} {_when_text(self.at)}"


@dataclass(frozen=True, slots=True)
class Repaint:
    """``surface`` (a wall's side, ``north`` ... ``west``, or ``floor``) is painted ``rgb``.

    Raises:
        RobotError: no such surface, a channel outside 0-255, or ``at`` is not a time.
    """

    surface: str
    rgb: tuple[int, int, int]
    at: When = AFTER_LEARNING
    kind: Literal["repaint"] = "repaint"

    def __post_init__(self) -> None:
        _check_when(self.at)
        if self.surface not in SURFACES:
            raise RobotError(f"cannot repaint {self.surface!r}: the surfaces are {', '.join(SURFACES)}")
        rgb = tuple(self.rgb)
        if len(rgb) != 3 or not all(isinstance(c, int) and not isinstance(c, bool) and 0 <= c <= 255 for c in rgb):
            raise RobotError(f"a colour is three integers from 0 to 255, not {self.rgb!r}")

    def apply(self, robot: RobotEnvironment, agent: Agent | None = None) -> None:
        """Repaint the surface; the goal scenes perceived so far are forgotten."""
        robot.repaint(self.surface, self.rgb)

    def describe(self) -> str:
        """One line for a table: ``north wall painted (120, 40, 190) after learning``."""
        what = "floor" if self.surface == "floor" else f"{self.surface} wall"
        return f"{what} painted {tuple(self.rgb)} {_when_text(self.at)}"


@dataclass(frozen=True, slots=True)
class Carry:
    """The robot is carried to ``pose`` (x, y in inches, heading in degrees) without acting.

    Raises:
        RobotError: ``at`` is not a time (a pose outside the box is refused when applied).
    """

    pose: tuple[float, float, float]
    at: When = AFTER_LEARNING
    kind: Literal["carry"] = "carry"

    def __post_init__(self) -> None:
        _check_when(self.at)
        if len(self.pose) != 3 or not all(isinstance(v, int | float) and math.isfinite(v) for v in self.pose):
            raise RobotError(f"a pose is three finite numbers (x, y, heading), not {self.pose!r}")

    def apply(self, robot: RobotEnvironment, agent: Agent | None = None) -> None:
        """Put the robot at the pose and let the agent re-read what it sees (its plan is dropped).

        Raises:
            RobotError: the pose puts the robot outside the box.
        """
        robot.place(self.pose)
        if agent is not None:
            agent.observe()

    def describe(self) -> str:
        """One line for a table: ``carried to (12, 12, 225) after learning``."""
        x, y, heading = self.pose
        return f"carried to ({x:g}, {y:g}, {heading:g}) {_when_text(self.at)}"


WorldEvent = LightingChange | Repaint | Carry
"""A change of the world at run time."""


def robot_of(environment: RobotEnvironment | VisionOnly) -> RobotEnvironment:
    """The :class:`RobotEnvironment` under ``environment`` (a set G or H robot is wrapped in :class:`VisionOnly`)."""
    return environment.robot if isinstance(environment, VisionOnly) else environment


def apply_event(event: WorldEvent, environment: RobotEnvironment | VisionOnly, agent: Agent | None = None) -> None:
    """Apply ``event`` to the robot of ``environment``, and to ``agent`` when it must re-observe.

    Raises:
        RobotError: the event cannot happen in this world (a pose outside the box).
    """
    event.apply(robot_of(environment), agent)
