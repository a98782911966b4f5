"""Magnitudes for the planner's forecasts from the remembered instance most like the state.

A prediction rule says *what* changes — ``(RedWall, >)``: the red wall grows —
not by how much; the paper's rule keeps one instance, its last success, and
:mod:`.prediction` takes the magnitude from it. But the red wall grows by
4,000 pixels a step near it and by 400 far from it, and a turn that moves it
across the image also changes its size, which no rule about its centroid
foretells; a forecast with the last instance's step and every other attribute
kept (the frame assumption) misses a goal scene that asks for sizes and places
within a tolerance, however good the rules.

The learner remembers its recent instances (:class:`~sbl_engine.learner.evidence.Experience`).
:class:`NearestInstances` finds, for an action and a (forecast) state, the
remembered instance of that action whose "before" is most like the state
(:func:`distance`); the forecaster then takes each rule's magnitudes from it
when the rule's way of coming true held on it, and moves every attribute that
no applied prediction names as it moved in that instance (:func:`carry`). The
rules still decide what happens — which features appear, vanish, grow or move
and whether the action is known at all; the instance only says how much.
``docs/algorithm.md`` (*VI.G Forecast magnitudes*) gives the reasons.

>>> from sbl_rules import Observation
>>> far = Observation({"Red": (1000, 100, 60)}), Observation({"Red": (1400, 100, 60)})
>>> near = Observation({"Red": (9000, 100, 60)}), Observation({"Red": (13000, 100, 60)})
>>> memory = NearestInstances([(far[0], "FORWARD", far[1]), (near[0], "FORWARD", near[1])])
>>> memory.nearest("FORWARD", Observation({"Red": (8000, 110, 60)}))[1] == near
True
"""

from __future__ import annotations

import math
from collections.abc import Collection, Iterable, Mapping

from sbl_rules import Observation

__all__ = ["FEATURE_MISMATCH", "NearestInstances", "carry", "distance", "within_readings"]

_POSITION_SCALE = 80.0
_SENSOR_SCALE = 50.0
FEATURE_MISMATCH = 2.0
"""What a feature present in one observation and not the other adds to their :func:`distance`."""

Instance = tuple[Observation, Observation]


def distance(first: Observation, second: Observation, bound: float = math.inf) -> float:
    """How unlike two observations are: for each feature in both, the size's log ratio and the
    centroid's offset in 80-pixel steps; :data:`FEATURE_MISMATCH` for each feature in one only;
    each sensor's difference in 50 counts.

    Once the sum reaches ``bound`` it is returned as it stands (some value at least ``bound``):
    a search for the nearest need not finish adding up a candidate that has lost.
    """
    total = 0.0
    for name, state in first.features.items():
        if total >= bound:
            return total
        other = second.feature(name)
        if other is None:
            total += FEATURE_MISMATCH
            continue
        total += abs(math.log((state.size + 1) / (other.size + 1)))
        total += (abs(state.x - other.x) + abs(state.y - other.y)) / _POSITION_SCALE
    total += FEATURE_MISMATCH * sum(1 for name in second.features if name not in first.features)
    for name, reading in first.sensors.items():
        other_reading = second.sensor(name)
        total += FEATURE_MISMATCH if other_reading is None else abs(reading - other_reading) / _SENSOR_SCALE
    return total


class NearestInstances:
    """The remembered instances by action, and the one most like a state.

    Ties go to the most recent instance (it was seen under the world as it is now).
    """

    def __init__(self, experience: Iterable[tuple[Observation, str, Observation]]) -> None:
        self._by_action: dict[str, list[Instance]] = {}
        self.readings: dict[str, tuple[float, float]] = {}
        """Each sensor's lowest and highest reading in the remembered instances."""
        for before, action, after in experience:
            self._by_action.setdefault(action, []).append((before, after))
            for seen in (before, after):
                for name, reading in seen.sensors.items():
                    low, high = self.readings.get(name, (reading, reading))
                    self.readings[name] = (min(low, reading), max(high, reading))
        self._found: dict[tuple[str, Observation], tuple[int, Instance] | None] = {}

    def __len__(self) -> int:
        return sum(len(instances) for instances in self._by_action.values())

    def nearest(self, action: str, observation: Observation) -> tuple[int, Instance] | None:
        """The instance of ``action`` whose "before" is nearest ``observation``, with its index among
        that action's instances; ``None`` when none of ``action`` is remembered."""
        key = (action, observation)
        if key in self._found:
            return self._found[key]
        instances = self._by_action.get(action, ())
        best: tuple[int, Instance] | None = None
        best_distance = math.inf
        for index in range(len(instances) - 1, -1, -1):
            gap = distance(observation, instances[index][0], best_distance)
            if gap < best_distance:
                best, best_distance = (index, instances[index]), gap
        self._found[key] = best
        return best


def within_readings(sensors: dict, readings: Mapping[str, tuple[float, float]]) -> None:
    """Keep each forecast sensor reading (``sensors``, changed in place) within the lowest and highest
    reading the sensor gave in the remembered instances (``readings``).

    A range sensor reads at most its range: moving a reading of 98 by a remembered +28 forecasts 126, a
    reading no instance ever gave, and a goal scene that reads the maximum (nothing in range) would
    never be matched.
    """
    for name, reading in sensors.items():
        bounds = readings.get(name)
        if bounds is not None:
            sensors[name] = min(max(reading, bounds[0]), bounds[1])


def carry(
    current: Observation, features: dict, sensors: dict, instance: Instance, named: Collection[tuple[str, int]]
) -> None:
    """Move each attribute of the forecast (``features``, ``sensors``, changed in place) that no applied
    prediction names (``named``: name and attribute index, 0 for a size or reading) as it moved in
    ``instance``: a size by the instance's ratio, a centroid or reading by its difference.

    Only features present in ``current``, in the forecast and in both of the instance's
    observations move; the others keep what the predictions made of them.
    """
    before, after = instance
    for name, state in features.items():
        seen = current.feature(name)
        was, became = before.feature(name), after.feature(name)
        if seen is None or was is None or became is None:
            continue
        if (name, 0) not in named:
            state[0] = max(0, round(seen.size * (became.size + 1) / (was.size + 1)))
        for index in (1, 2):
            if (name, index) not in named:
                state[index] = seen[index] + (became[index] - was[index])
    for name in list(sensors):
        seen_reading, was_reading, became_reading = current.sensor(name), before.sensor(name), after.sensor(name)
        if seen_reading is None or was_reading is None or became_reading is None:
            continue
        if (name, 0) not in named:
            sensors[name] = max(0, seen_reading + (became_reading - was_reading))
