"""Observations: what the perceptor saw at one instant, as plain immutable data.

An observation names the visual features that are present, each with its
size (pixel area) and centroid ``x``, ``y``, and the scalar sensors with their
readings (the range sensor). A feature that is not listed is absent. Rules
keep their last successful instance as two observations ("before past" and
"after past", section IV), which is why this data type lives in the language
package; its meaning (how a clause evaluates on it) lives in ``sbl_engine``.

>>> obs = Observation({"RedWall": (4200, 160, 70)}, {"Range": 190})
>>> obs.feature("RedWall").size, obs.feature("WhiteFloor")
(4200, None)
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from types import MappingProxyType
from typing import NamedTuple

from .ast import check_name
from .errors import ModelError

__all__ = ["FeatureState", "Observation"]

Number = int | float


class FeatureState(NamedTuple):
    """The attributes of one present visual feature."""

    size: Number
    x: Number
    y: Number


def _number(value: object, what: str) -> Number:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ModelError(f"{what} must be a number, not {value!r}")
    if isinstance(value, float) and not math.isfinite(value):
        raise ModelError(f"{what} must be finite, not {value!r}")
    return value


def _state(name: str, value: object) -> FeatureState:
    if isinstance(value, Mapping):
        unknown = set(value) - {"size", "x", "y"}
        if unknown:
            raise ModelError(f"feature {name}: unknown attribute {sorted(unknown)[0]!r}")
        try:
            value = (value["size"], value["x"], value["y"])
        except KeyError as missing:
            raise ModelError(f"feature {name}: missing attribute {missing.args[0]!r}") from None
    if not isinstance(value, (tuple, list)) or len(value) != 3:
        raise ModelError(f"feature {name}: expected (size, x, y), not {value!r}")
    size, x, y = (_number(v, f"feature {name} attribute") for v in value)
    if size < 0:
        raise ModelError(f"feature {name}: size must not be negative, not {size!r}")
    return FeatureState(size, x, y)


class Observation:
    """An immutable, hashable snapshot of the perceived features and sensors.

    Args:
        features: present features, name to ``(size, x, y)`` (a tuple,
            :class:`FeatureState` or a mapping with those keys).
        sensors: scalar sensors, name to reading.

    Feature and sensor names share one namespace, since conditions name both
    the same way: ``(Range, <, 50)``.
    """

    __slots__ = ("_feature_view", "_features", "_hash", "_sensor_view", "_sensors")
    _features: dict[str, FeatureState]
    _sensors: dict[str, Number]
    _feature_view: Mapping[str, FeatureState]
    _sensor_view: Mapping[str, Number]
    _hash: int

    def __init__(
        self,
        features: Mapping[str, object] | None = None,
        sensors: Mapping[str, Number] | None = None,
    ) -> None:
        feats = {check_name(n): _state(n, v) for n, v in (features or {}).items()}
        sens = {check_name(n, "sensor"): _number(v, f"sensor {n}") for n, v in (sensors or {}).items()}
        clash = feats.keys() & sens.keys()
        if clash:
            raise ModelError(f"{sorted(clash)[0]!r} is both a feature and a sensor")
        self._fill(dict(sorted(feats.items())), dict(sorted(sens.items())))

    @classmethod
    def from_checked(
        cls, features: Mapping[str, tuple[Number, Number, Number]], sensors: Mapping[str, Number]
    ) -> Observation:
        """An observation made of parts that are known to be valid, without checking them again.

        For code that derives observations from observations (the planner forecasts
        thousands per search): the names must be those of valid observations and
        the values finite numbers, sizes not negative. Anything else must go
        through the constructor, which checks.
        """
        made = object.__new__(cls)
        made._fill(
            {name: FeatureState(*features[name]) for name in sorted(features)},
            {name: sensors[name] for name in sorted(sensors)},
        )
        return made

    def _fill(self, features: dict[str, FeatureState], sensors: dict[str, Number]) -> None:
        """Set the parts, their read-only views (made once: the planner reads them millions of times) and the hash."""
        set_slot = object.__setattr__
        set_slot(self, "_features", features)
        set_slot(self, "_sensors", sensors)
        set_slot(self, "_feature_view", MappingProxyType(features))
        set_slot(self, "_sensor_view", MappingProxyType(sensors))
        set_slot(self, "_hash", hash((tuple(features.items()), tuple(sensors.items()))))

    @property
    def features(self) -> Mapping[str, FeatureState]:
        """Present features by name, in name order (a read-only view)."""
        return self._feature_view

    @property
    def sensors(self) -> Mapping[str, Number]:
        """Scalar sensor readings by name, in name order (a read-only view)."""
        return self._sensor_view

    def feature(self, name: str) -> FeatureState | None:
        """The state of feature ``name``, or ``None`` when it is absent."""
        return self._features.get(name)

    def sensor(self, name: str) -> Number | None:
        """The reading of sensor ``name``, or ``None`` when there is none."""
        return self._sensors.get(name)

    def names(self) -> tuple[str, ...]:
        """Every feature and sensor name, features first, each in name order."""
        return (*self._features, *self._sensors)

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError("Observation is immutable")

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Observation):
            return NotImplemented
        return self._features == other._features and self._sensors == other._sensors

    def __hash__(self) -> int:
        return self._hash

    def __reduce__(self) -> tuple[type, tuple[dict[str, FeatureState], dict[str, Number]]]:
        return (Observation, (self._features, self._sensors))

    def __repr__(self) -> str:
        feats = {n: tuple(s) for n, s in self._features.items()}
        return f"Observation({feats!r}, {self._sensors!r})"
