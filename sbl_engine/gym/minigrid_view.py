"""The MiniGrid perceptor: the agent's egocentric grid view as features named by colour and object.

A MiniGrid observation's ``image`` is the agent's view, ``width`` by ``height``
cells (7 by 7 by default), each cell ``(object, colour, state)``; ``image[i, j]``
is column ``i`` (left to right) and row ``j`` (far to near), and the agent stands
in the bottom row's middle cell, facing up the view. The perceptor makes of it:

* one feature for each kind of object in view, named by its colour and object:
  ``GreyWall``, ``GreenGoal``, ``YellowKey``, ``RedLava``, ``BlueBall``; its size
  is the number of cells it covers and its ``x`` and ``y`` the mean column and row
  of those cells (rounded to three decimals), so that stepping towards a goal
  raises its ``y`` and a wall ahead grows as the agent comes nearer;
* a door named by its state too, ``OpenYellowDoor``, ``ClosedYellowDoor`` or
  ``LockedYellowDoor``: toggling a door makes one feature vanish and another appear,
  which the learner's presence predictions capture, whereas a state sensor would
  have to say which of several doors it reads;
* the object the agent carries as the feature ``Carried`` and its name
  (``CarriedYellowKey``, size 1, at the agent's cell): MiniGrid shows it in the
  agent's own cell, which is otherwise always empty, so it is no object in view, and
  "carrying the key" is the condition ``(CarriedYellowKey, %, 0)``;
* with ``heading``, the agent's compass direction (``0`` east, ``1`` south, ``2``
  west, ``3`` north, MiniGrid's ``direction``) as the sensor ``Heading``.

Empty and unseen cells are no feature: a feature that is not listed is absent,
and what lies behind a wall is not seen.

>>> import numpy as np
>>> view = np.zeros((7, 7, 3), dtype=np.uint8); view[:, :, 0] = 1
>>> view[3, 4] = (8, 1, 0); view[:, 0] = (2, 5, 0)
>>> MiniGridPerceptor().perceive({"image": view, "direction": 0}).features
{'GreenGoal': (1, 3.0, 4.0), 'GreyWall': (7, 3.0, 0.0)}
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from sbl_rules.ops import Op

from .errors import GymError
from .perceptor import Number, Percept

__all__ = ["CARRIED", "HEADING", "INSTALL", "VIEW_PRIORITY", "MiniGridPerceptor"]

CARRIED = "Carried"
"""The prefix of the carried object's feature name."""

HEADING = "Heading"
"""The name of the compass sensor, with ``heading``."""

VIEW_PRIORITY: tuple[Op, ...] = (Op.PRESENT, Op.ABSENT, Op.Y_GT, Op.Y_LT, Op.X_GT, Op.X_LT, Op.GT, Op.LT, Op.EQ)
"""The comparison operators the view's features call for, highest first: the paper's (set A), with the
vertical displacement first."""

_NOTHING = frozenset({"unseen", "empty", "agent"})
"""MiniGrid's objects that are no feature (the view never shows the agent)."""

_PLACES = 3

INSTALL = "pip install 'sbl[minigrid]'"
"""How to install MiniGrid with sbl."""


class _Names:
    """Feature names by MiniGrid's cell codes, from its own tables (``minigrid.core.constants``)."""

    def __init__(self) -> None:
        try:
            from minigrid.core.constants import COLOR_TO_IDX, OBJECT_TO_IDX, STATE_TO_IDX
        except ImportError:
            raise GymError(f"the MiniGrid perceptor needs MiniGrid: {INSTALL}") from None
        self.objects = {index: name for name, index in OBJECT_TO_IDX.items() if name not in _NOTHING}
        self.nothing = frozenset(OBJECT_TO_IDX[name] for name in _NOTHING)
        self.colours = {index: name.capitalize() for name, index in COLOR_TO_IDX.items()}
        self.door_states = {index: name.capitalize() for name, index in STATE_TO_IDX.items()}

    def name(self, obj: int, colour: int, state: int) -> str | None:
        """The feature name of a cell, ``None`` for nothing."""
        if obj in self.nothing:
            return None
        try:
            kind = self.objects[obj]
            name = self.colours[colour] + kind.capitalize()
            return self.door_states[state] + name if kind == "door" else name
        except KeyError:
            known = f"({obj}, {colour}, {state})"
            raise GymError(f"the MiniGrid cell {known} names no known object, colour or state") from None


class MiniGridPerceptor:
    """Reads a MiniGrid observation (its ``image`` and ``direction``) as features, and the heading as a sensor.

    Args:
        heading: perceive the agent's compass direction as the sensor :data:`HEADING`.

    Raises:
        GymError: MiniGrid is not installed.
    """

    def __init__(self, *, heading: bool = False) -> None:
        self.heading = heading
        self._names = _Names()

    def feature_name(self, obj: int, colour: int, state: int) -> str | None:
        """The feature name of a cell ``(object, colour, state)`` (carried or not), or ``None`` for an empty or
        unseen cell.

        Raises:
            GymError: an object, colour or door state MiniGrid does not define.
        """
        return self._names.name(obj, colour, state)

    def perceive(self, observation: Any) -> Percept:
        """The features of the view in ``observation["image"]`` (and the heading, if perceived).

        Raises:
            GymError: the observation is not a MiniGrid observation.
        """
        if not isinstance(observation, Mapping) or "image" not in observation:
            raise GymError("a MiniGrid observation is a mapping with an 'image'")
        image = np.asarray(observation["image"])
        if image.ndim != 3 or image.shape[2] != 3 or min(image.shape[:2]) < 1:
            raise GymError(f"a MiniGrid view has shape (width, height, 3), not {image.shape}")
        width, height = image.shape[0], image.shape[1]
        agent = (width // 2, height - 1)
        cells: dict[str, list[tuple[int, int]]] = {}
        for (i, j), cell in _cells(image):
            name = self._names.name(*cell)
            if name is None:
                continue
            if (i, j) == agent:
                name = CARRIED + name
            cells.setdefault(name, []).append((i, j))
        features = {name: _extent(cells[name]) for name in sorted(cells)}
        sensors: dict[str, Number] = {}
        if self.heading:
            sensors[HEADING] = _direction(observation)
        return Percept(features, sensors)


def _cells(image: np.ndarray) -> list[tuple[tuple[int, int], tuple[int, int, int]]]:
    codes = image.astype(np.int64).tolist()
    return [((i, j), tuple(cell)) for i, column in enumerate(codes) for j, cell in enumerate(column)]  # type: ignore[misc]


def _extent(where: list[tuple[int, int]]) -> tuple[int, float, float]:
    count = len(where)
    x = round(sum(i for i, _ in where) / count, _PLACES)
    y = round(sum(j for _, j in where) / count, _PLACES)
    return count, x, y


def _direction(observation: Mapping[str, Any]) -> int:
    direction = observation.get("direction")
    if isinstance(direction, bool) or not isinstance(direction, (int, np.integer)) or not 0 <= direction <= 3:
        raise GymError(f"a MiniGrid observation's direction is 0, 1, 2 or 3, not {direction!r}")
    return int(direction)
