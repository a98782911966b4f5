"""Perceptors: what a Gymnasium observation shows, as the learner's features and sensors.

A :class:`Perceptor` is the one part of :class:`~sbl_engine.gym.GymWorld` that
knows what an environment's observations mean. It turns one observation into a
:class:`Percept`: visual *features*, each named (``GreenGoal``) with its size and
centroid ``x``, ``y``, and scalar *sensors*, each named with its reading. Names
must be valid feature names of the notation (:func:`sbl_rules.ast.check_name`),
and a name may not be both a feature and a sensor; a feature that is not listed
is absent. The world adds the sensor ``Reward`` itself, so no perceptor may name it.

:class:`VectorPerceptor` reads the flat vector of a ``Box`` observation space
(CartPole's four numbers), or the one number of a ``Discrete`` one (FrozenLake's
cell), as sensors; the MiniGrid perceptor
(:class:`~sbl_engine.gym.minigrid_view.MiniGridPerceptor`) reads the grid view.

>>> import numpy as np
>>> VectorPerceptor(("Cart", "Speed")).perceive(np.array([0.25, -1.5]))
Percept(features={}, sensors={'Cart': 0.25, 'Speed': -1.5})
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any, NamedTuple, Protocol, runtime_checkable

import numpy as np

from sbl_rules import ModelError
from sbl_rules.ast import check_name

from .errors import GymError

__all__ = ["Number", "Percept", "Perceptor", "VectorPerceptor"]

Number = int | float


class Percept(NamedTuple):
    """What one observation shows: features by name as ``(size, x, y)``, sensors by name as readings."""

    features: Mapping[str, tuple[Number, Number, Number]]
    sensors: Mapping[str, Number]


@runtime_checkable
class Perceptor(Protocol):
    """Turns an environment's observation into a :class:`Percept`.

    ``perceive`` is called once after every reset and every step, in order, so a
    perceptor may remember what it saw; for a world to be the same for the same
    seed, what it returns must depend on nothing else.
    """

    def perceive(self, observation: Any) -> Percept:
        """The features and sensors ``observation`` shows.

        Raises:
            GymError: the observation is not one this perceptor can read.
        """
        ...


class VectorPerceptor:
    """A flat numeric observation (a ``Box`` space) read as one sensor per component; a number as one sensor.

    Args:
        names: the sensors' names, one per component; ``S0``, ``S1``, ... when ``None``.

    Raises:
        GymError: a name is not a valid sensor name, or named twice.
    """

    def __init__(self, names: Sequence[str] | None = None) -> None:
        self.names = tuple(names) if names is not None else None
        if self.names is not None:
            for name in self.names:
                _checked_name(name)
            if len(set(self.names)) != len(self.names):
                raise GymError(f"a sensor is named twice among {list(self.names)}")

    def perceive(self, observation: Any) -> Percept:
        """Each component of ``observation`` as a sensor reading.

        Raises:
            GymError: the observation is not a flat vector of finite numbers, or its length
                is not the number of names.
        """
        values = np.atleast_1d(np.asarray(observation))
        if values.ndim != 1 or not np.issubdtype(values.dtype, np.number):
            raise GymError(f"a vector perceptor reads a flat numeric vector, not an array of shape {values.shape}")
        names = self.names if self.names is not None else tuple(f"S{i}" for i in range(values.size))
        if len(names) != values.size:
            raise GymError(f"the observation has {values.size} components, but {len(names)} sensors are named")
        readings: dict[str, Number] = {}
        for name, value in zip(names, values.tolist(), strict=True):
            if not math.isfinite(value):
                raise GymError(f"sensor {name} reads {value!r}, not a finite number")
            readings[name] = value
        return Percept({}, readings)


def _checked_name(name: str) -> str:
    try:
        return check_name(name, "sensor")
    except ModelError as error:
        raise GymError(str(error)) from None
