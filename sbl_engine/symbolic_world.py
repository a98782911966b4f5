"""A small symbolic world: a grid robot in a box of coloured walls (section V, without pixels).

The box is ``width`` cells wide (west to east) and ``depth`` cells deep (north
to south), with a red wall to the north, blue to the east, green to the south
and yellow to the west, and a white floor. The robot stands on a cell facing
one of eight headings (``0`` north, ``2`` east, ``4`` south, ``6`` west; odd
headings face a corner). What its camera sees is computed symbolically:

* facing a wall squarely, that wall, centred (``x`` 160, ``y`` 70), whose size
  grows as the robot comes nearer and fills the view (:data:`FULL`) within one
  cell of it;
* facing a corner, its two walls, the left one at ``x`` 80 and the right one at
  ``x`` 240, each with half the size it would have squarely;
* the floor (size :data:`FLOOR_SIZE`), visible unless the robot is within one
  cell of the wall ahead (or touches a wall of the corner ahead): the paper's
  camera "loses sight of the ground plane when it is approximately 6 inches
  from the wall";
* a range reading ``Range``: 10 per cell of distance to the wall ahead, up to
  ``range_cells`` cells; beyond, the sensor's maximum;
* with ``pose_sensors``, the robot's pose as three more sensors, ``PoseX``,
  ``PoseY`` and ``Heading``: nothing is hidden then, and every outcome is a
  function of what the robot perceives.

Forward and backward move one cell along the heading (diagonally when facing
a corner) and do nothing at a wall; turns change the heading. The action labels
``a1`` ... tell nothing: :meth:`SymbolicWorld.label` maps a meaning to its
label for tests. Everything is deterministic; there is no noise and no reset.

Facing the red wall the paper's worked examples arise (section VI.C-F): forward
grows the red wall (Rule 1), backward shrinks it (Rule 2), the floor vanishes
near the wall (the split of Rule 1 into Rules 1 and 3, abstract Rule 5), and
backing into the rear wall stops the robot (the split of Rule 2 into Rules 2
and 4, then their refinement).

>>> world = SymbolicWorld(pose=(2, 3, 0))
>>> world.observe()
Observation({'RedWall': (4800, 160, 70), 'WhiteFloor': (3000, 160, 200)}, {'Range': 30})
>>> world.perform(world.label("forward")); world.pose
Pose(x=2, y=2, heading=0)
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

from sbl_rules import ModelError, Observation

__all__ = [
    "ACTION_SETS",
    "FLOOR",
    "FLOOR_SIZE",
    "FULL",
    "OPPOSITE",
    "POSE_SENSORS",
    "RANGE",
    "WALLS",
    "Pose",
    "Rewired",
    "SymbolicWorld",
    "wall_size",
]

WALLS: dict[int, str] = {0: "RedWall", 2: "BlueWall", 4: "GreenWall", 6: "YellowWall"}
"""The wall on each side of the box, by the heading that faces it."""

FLOOR = "WhiteFloor"
RANGE = "Range"
POSE_SENSORS = ("PoseX", "PoseY", "Heading")
"""The sensors of the pose, with ``pose_sensors``."""
FULL = 7200
"""The size of a wall that fills the view."""
STEP = 1200
"""How much a squarely seen wall grows per cell nearer."""
FLOOR_SIZE = 3000

ACTION_SETS: dict[str, tuple[str, ...]] = {
    "4": ("right", "forward", "left", "backward"),
    "6": ("right_small", "backward", "left_large", "forward", "left_small", "right_large"),
}
"""Meanings of the labels ``a1``, ``a2``, ... in each action set (a fixed scramble)."""

_TURN = {"right": 1, "left": -1, "right_small": 1, "left_small": -1, "right_large": 2, "left_large": -2}
_STEP_VECTOR = {0: (0, -1), 1: (1, -1), 2: (1, 0), 3: (1, 1), 4: (0, 1), 5: (-1, 1), 6: (-1, 0), 7: (-1, -1)}


class Pose(NamedTuple):
    """Where the robot is: cell ``x`` (west to east), ``y`` (north to south), heading in eighths."""

    x: int
    y: int
    heading: int


def wall_size(distance: int) -> int:
    """The size of a wall seen squarely from ``distance`` cells (0 is touching it)."""
    if distance <= 1:
        return FULL
    return max(STEP // 2, FULL - STEP * (distance - 1))


class SymbolicWorld:
    """The box world as an :class:`~sbl_engine.environment.Environment`.

    Args:
        width: cells from the west wall to the east wall.
        depth: cells from the north wall to the south wall.
        headings: 4 (turns of 90 degrees) or 8 (turns of 45 degrees, corners in view).
        action_set: ``"4"`` (forward, backward, left, right) or ``"6"`` (forward,
            backward, small and large turns each way: the paper's set A; needs 8 headings).
        pose: the start pose ``(x, y, heading)``; the middle of the box facing north by default.
        range_cells: how many cells the range sensor reads.
        pose_sensors: perceive the pose as the sensors :data:`POSE_SENSORS` too.

    Raises:
        ModelError: a parameter or the pose is out of range.
    """

    def __init__(
        self,
        width: int = 5,
        depth: int = 6,
        *,
        headings: int = 4,
        action_set: str = "4",
        pose: Sequence[int] | None = None,
        range_cells: int = 2,
        pose_sensors: bool = False,
    ) -> None:
        if width < 2 or depth < 2:
            raise ModelError("the box must be at least 2 by 2 cells")
        if headings not in (4, 8):
            raise ModelError(f"headings must be 4 or 8, not {headings!r}")
        if action_set not in ACTION_SETS:
            raise ModelError(f"unknown action set {action_set!r}: expected one of {sorted(ACTION_SETS)}")
        if action_set == "6" and headings != 8:
            raise ModelError("the 6-action set needs 8 headings")
        self.width, self.depth, self.headings, self.range_cells = width, depth, headings, range_cells
        self.pose_sensors = pose_sensors
        self._meanings = ACTION_SETS[action_set]
        self._labels = tuple(f"a{i + 1}" for i in range(len(self._meanings)))
        self._pose = self._checked(Pose(*(pose if pose is not None else (width // 2, depth // 2, 0))))

    @property
    def actions(self) -> tuple[str, ...]:
        """The action labels ``a1``, ``a2``, ..."""
        return self._labels

    @property
    def pose(self) -> Pose:
        """The robot's pose (for tests and tooling; the learner never reads it)."""
        return self._pose

    @pose.setter
    def pose(self, value: Sequence[int]) -> None:
        self._pose = self._checked(Pose(*value))

    def label(self, meaning: str) -> str:
        """The label of the action that means ``meaning`` (e.g. ``"forward"``)."""
        try:
            return self._labels[self._meanings.index(meaning)]
        except ValueError:
            raise ModelError(f"no action means {meaning!r} here: {sorted(self._meanings)}") from None

    def meaning(self, label: str) -> str:
        """What the action labelled ``label`` does."""
        return self._meanings[self._labels.index(label)]

    def poses(self) -> list[Pose]:
        """Every pose of the robot, in a fixed order."""
        step = 8 // self.headings
        return [Pose(x, y, h) for y in range(self.depth) for x in range(self.width) for h in range(0, 8, step)]

    def observe(self) -> Observation:
        """What the camera and the range sensor perceive at the current pose."""
        return self.scene_at(self._pose)

    def perform(self, action: str) -> None:
        """Carry out ``action``: move one cell, or turn.

        Raises:
            ModelError: ``action`` is not one of :attr:`actions`.
        """
        if action not in self._labels:
            raise ModelError(f"unknown action {action!r}: expected one of {list(self._labels)}")
        self._pose = self.successor(self._pose, self.meaning(action))

    def successor(self, pose: Pose, meaning: str) -> Pose:
        """The pose after doing ``meaning`` at ``pose``."""
        if meaning in ("forward", "backward"):
            dx, dy = _STEP_VECTOR[pose.heading]
            sign = 1 if meaning == "forward" else -1
            x, y = pose.x + sign * dx, pose.y + sign * dy
            if 0 <= x < self.width and 0 <= y < self.depth:
                return Pose(x, y, pose.heading)
            return pose
        turn = _TURN[meaning] * (8 // self.headings)
        return Pose(pose.x, pose.y, (pose.heading + turn) % 8)

    def scene_at(self, pose: Sequence[int]) -> Observation:
        """The observation perceived at ``pose``: the goal scene of that pose."""
        pose = self._checked(Pose(*pose))
        features: dict[str, tuple[int, int, int]] = {}
        if pose.heading % 2 == 0:
            distance = self._distance(pose, pose.heading)
            features[WALLS[pose.heading]] = (wall_size(distance), 160, 70)
            floor_visible = distance >= 2
        else:
            left, right = (pose.heading - 1) % 8, (pose.heading + 1) % 8
            near_left, near_right = self._distance(pose, left), self._distance(pose, right)
            features[WALLS[left]] = (wall_size(near_left) // 2, 80, 70)
            features[WALLS[right]] = (wall_size(near_right) // 2, 240, 70)
            distance = min(near_left, near_right)
            floor_visible = distance >= 1
        if floor_visible:
            features[FLOOR] = (FLOOR_SIZE, 160, 200)
        sensors = {RANGE: 10 * min(distance, self.range_cells + 1)}
        if self.pose_sensors:
            sensors.update(zip(POSE_SENSORS, pose, strict=True))
        return Observation(features, sensors)

    def _distance(self, pose: Pose, heading: int) -> int:
        return {0: pose.y, 2: self.width - 1 - pose.x, 4: self.depth - 1 - pose.y, 6: pose.x}[heading]

    def _checked(self, pose: Pose) -> Pose:
        if not (0 <= pose.x < self.width and 0 <= pose.y < self.depth):
            raise ModelError(f"pose {tuple(pose)} is outside the {self.width} by {self.depth} box")
        if not 0 <= pose.heading < 8 or pose.heading % (8 // self.headings):
            raise ModelError(f"heading {pose.heading} is not one of this world's {self.headings} headings")
        return pose


OPPOSITE = {"forward": "backward", "backward": "forward", "left": "right", "right": "left"}
"""Each of the symbolic robot's motions and the one that undoes it."""


class Rewired:
    """A symbolic world that changes: once :attr:`rewired` is set, every action does its opposite.

    The environment of the changing-world runs that measure success rates and
    forgetting (``docs/beyond/forgetting.md``): the rules learned before the
    change all become wrong at once, and the learner must notice and relearn.
    """

    def __init__(self, world: SymbolicWorld) -> None:
        self.world, self.rewired = world, False

    @property
    def actions(self) -> tuple[str, ...]:
        """The wrapped world's action labels."""
        return self.world.actions

    def observe(self) -> Observation:
        """What the wrapped world shows."""
        return self.world.observe()

    def perform(self, action: str) -> None:
        """Perform ``action``, or its opposite once rewired."""
        if self.rewired:
            action = self.world.label(OPPOSITE[self.world.meaning(action)])
        self.world.perform(action)
