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

One instance need not hold every feature of the state: a robot that drove at
one wall at a time remembers no step towards a corner, and the nearest
instance then has one of the corner's two walls, which the forecast leaves as
it is. :meth:`NearestInstances.nearest_for` finds, for one feature (or sensor),
the remembered instance of the action in which it was in view before and after
and looked most like it does in the state (:func:`state_distance`); with
``PlannerSettings(magnitudes="feature")`` each feature's change comes from its
own such instance (:func:`carry_each`). ``docs/algorithm.md`` (*VI.G Planning*)
gives the reasons.

>>> from sbl_rules import Observation
>>> far = Observation({"Red": (1000, 100, 60)}), Observation({"Red": (1400, 100, 60)})
>>> near = Observation({"Red": (9000, 100, 60)}), Observation({"Red": (13000, 100, 60)})
>>> memory = NearestInstances([(far[0], "FORWARD", far[1]), (near[0], "FORWARD", near[1])])
>>> memory.nearest("FORWARD", Observation({"Red": (8000, 110, 60)}))[1] == near
True
>>> memory.nearest_for("FORWARD", "Red", Observation({"Red": (1100, 90, 60), "Blue": (900, 250, 60)}))[1] == far
True
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Collection, Iterable, Mapping

from sbl_rules import FeatureState, Observation

__all__ = [
    "FEATURE_MISMATCH",
    "InstanceFor",
    "NearestInstances",
    "carry",
    "carry_each",
    "distance",
    "state_distance",
    "within_readings",
]

_POSITION_SCALE = 80.0
_SENSOR_SCALE = 50.0
FEATURE_MISMATCH = 2.0
"""What a feature present in one observation and not the other adds to their :func:`distance`."""

Instance = tuple[Observation, Observation]
InstanceFor = Callable[[str], "Instance | None"]
"""The instance a name's change is carried from (``None``: none; the name keeps what the predictions made of it)."""


def distance(first: Observation, second: Observation, bound: float = math.inf) -> float:
    """How unlike two observations are: for each feature in both, the size's log ratio and the
    centroid's offset in 80-pixel steps; :data:`FEATURE_MISMATCH` for each feature in one only;
    each sensor's difference in 50 counts.

    Once the sum reaches ``bound`` it is returned as it stands (some value at least ``bound``):
    a search for the nearest need not finish adding up a candidate that has lost.
    """
    return _distance(first.features, first.sensors, second.features, second.sensors, bound)


def _distance(
    features: Mapping[str, FeatureState],
    sensors: Mapping[str, float],
    other_features: Mapping[str, FeatureState],
    other_sensors: Mapping[str, float],
    bound: float,
) -> float:
    """:func:`distance` of two observations given by their parts, :func:`state_distance` written out: the
    planner calls it for every remembered instance of an action, from every state it forecasts."""
    total = 0.0
    log = math.log
    for name, state in features.items():
        if total >= bound:
            return total
        other = other_features.get(name)
        if other is None:
            total += FEATURE_MISMATCH
            continue
        total += (
            abs(log((state[0] + 1) / (other[0] + 1)))
            + (abs(state[1] - other[1]) + abs(state[2] - other[2])) / _POSITION_SCALE
        )
    total += FEATURE_MISMATCH * sum(1 for name in other_features if name not in features)
    for name, reading in sensors.items():
        other_reading = other_sensors.get(name)
        total += FEATURE_MISMATCH if other_reading is None else abs(reading - other_reading) / _SENSOR_SCALE
    return total


def state_distance(state: FeatureState, other: FeatureState) -> float:
    """How unlike two states of a feature are: the size's log ratio plus the centroid's offset in 80-pixel steps."""
    return (
        abs(math.log((state.size + 1) / (other.size + 1)))
        + (abs(state.x - other.x) + abs(state.y - other.y)) / _POSITION_SCALE
    )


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
        self._parts = {
            action: [(frozenset(before.features), before.features, before.sensors) for before, _ in instances]
            for action, instances in self._by_action.items()
        }
        """Each remembered "before", as its feature names, features and sensors, by action: a "before" whose
        names differ from a state's in more than the nearest so far is farther, whatever its attributes."""
        self._found: dict[tuple[str, Observation], tuple[int, Instance] | None] = {}
        self._with: dict[tuple[str, str], list[tuple[int, Instance, FeatureState]]] = {}
        """The instances of an action that saw a feature before and after, with its state in their "before"."""
        self._reading: dict[tuple[str, str], list[tuple[int, Instance, float]]] = {}
        """The instances of an action that read a sensor before and after, with its reading in their "before"."""
        for action, instances in self._by_action.items():
            for index, (before, after) in enumerate(instances):
                for name in sorted(before.features.keys() & after.features.keys()):
                    self._with.setdefault((action, name), []).append((index, (before, after), before.features[name]))
                for name in sorted(before.sensors.keys() & after.sensors.keys()):
                    self._reading.setdefault((action, name), []).append((index, (before, after), before.sensors[name]))
        self._alike: dict[tuple[str, str, FeatureState | float], tuple[tuple[int, Instance], ...]] = {}
        """The instances of an action that saw a name most alike a state of it, most recent first."""
        self._found_for: dict[tuple[str, str, Observation], tuple[int, Instance]] = {}

    def __len__(self) -> int:
        return sum(len(instances) for instances in self._by_action.values())

    @functools.cached_property
    def changed(self) -> frozenset[str]:
        """The names of the features and sensors that changed in some remembered instance (worked out on
        first use: only a search for a condition goal asks)."""
        changed: set[str] = set()
        for instances in self._by_action.values():
            for before, after in instances:
                if before != after:
                    changed.update(
                        name
                        for name in before.names() + after.names()
                        if before.feature(name) != after.feature(name) or before.sensor(name) != after.sensor(name)
                    )
        return frozenset(changed)

    def nearest(self, action: str, observation: Observation) -> tuple[int, Instance] | None:
        """The instance of ``action`` whose "before" is nearest ``observation``, with its index among
        that action's instances; ``None`` when none of ``action`` is remembered."""
        key = (action, observation)
        if key in self._found:
            return self._found[key]
        instances = self._by_action.get(action, ())
        parts = self._parts.get(action, ())
        features, sensors = observation.features, observation.sensors
        names = features.keys()
        best: tuple[int, Instance] | None = None
        best_distance = math.inf
        for index in range(len(instances) - 1, -1, -1):
            other_names, other_features, other_sensors = parts[index]
            if FEATURE_MISMATCH * len(names ^ other_names) >= best_distance:
                continue
            gap = _distance(features, sensors, other_features, other_sensors, best_distance)
            if gap < best_distance:
                best, best_distance = (index, instances[index]), gap
        self._found[key] = best
        return best

    def nearest_for(self, action: str, name: str, observation: Observation) -> tuple[int, Instance] | None:
        """The instance of ``action`` in which ``name`` was in view (or read) before and after, and whose
        "before" saw it most like ``observation`` does (:func:`state_distance`; a reading by its difference
        in 50 counts), with its index among that action's instances; ``None`` when ``observation`` lacks
        ``name`` or no such instance is remembered.

        Of instances that saw ``name`` alike, the one whose whole "before" is nearest ``observation``
        (:func:`distance`) is taken, and of those the most recent: a sensor reads few values (a reward
        is 0 before nearly every action), so its own reading tells nothing of which instance the state
        resembles, and the most recent instance alone would forecast every step as the last one went."""
        state = observation.feature(name)
        reading = observation.sensor(name) if state is None else None
        seen: FeatureState | float | None = state if state is not None else reading
        if seen is None:
            return None
        key = (action, name, seen)
        alike = self._alike.get(key)
        if alike is None:
            alike = self._alike[key] = self._most_alike(action, name, state, reading)
        if len(alike) < 2:
            return alike[0] if alike else None
        tie = (action, name, observation)
        if tie not in self._found_for:
            self._found_for[tie] = self._nearest_among(action, alike, observation)
        return self._found_for[tie]

    def _most_alike(
        self, action: str, name: str, state: FeatureState | None, reading: float | None
    ) -> tuple[tuple[int, Instance], ...]:
        """The instances of ``action`` that saw ``name`` most like ``state`` (or ``reading``), most recent first."""
        alike: list[tuple[int, Instance]] = []
        best_distance = math.inf
        if state is not None:
            log, size, x, y = math.log, state[0] + 1, state[1], state[2]
            for index, instance, other in reversed(self._with.get((action, name), ())):
                gap = abs(log(size / (other[0] + 1))) + (abs(x - other[1]) + abs(y - other[2])) / _POSITION_SCALE
                if gap < best_distance:
                    alike, best_distance = [(index, instance)], gap
                elif gap == best_distance:
                    alike.append((index, instance))
        elif reading is not None:
            for index, instance, other_reading in reversed(self._reading.get((action, name), ())):
                gap = abs(reading - other_reading) / _SENSOR_SCALE
                if gap < best_distance:
                    alike, best_distance = [(index, instance)], gap
                elif gap == best_distance:
                    alike.append((index, instance))
        return tuple(alike)

    def _nearest_among(
        self, action: str, alike: tuple[tuple[int, Instance], ...], observation: Observation
    ) -> tuple[int, Instance]:
        """Of ``alike`` (most recent first), the one whose "before" is nearest ``observation``; the first of equals."""
        parts = self._parts[action]
        features, sensors = observation.features, observation.sensors
        names = features.keys()
        best, best_distance = alike[0], math.inf
        for index, instance in alike:
            other_names, other_features, other_sensors = parts[index]
            if FEATURE_MISMATCH * len(names ^ other_names) >= best_distance:
                continue
            gap = _distance(features, sensors, other_features, other_sensors, best_distance)
            if gap < best_distance:
                best, best_distance = (index, instance), gap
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
    carry_each(current, features, sensors, lambda name: instance, named)


def carry_each(
    current: Observation, features: dict, sensors: dict, instance_for: InstanceFor, named: Collection[tuple[str, int]]
) -> None:
    """:func:`carry`, each name moved as it moved in its own instance (``instance_for(name)``)."""
    for name, state in features.items():
        seen = current.feature(name)
        chosen = instance_for(name) if seen is not None else None
        if seen is None or chosen is None:
            continue
        was, became = chosen[0].feature(name), chosen[1].feature(name)
        if was is None or became is None:
            continue
        if (name, 0) not in named:
            state[0] = max(0, round(seen.size * (became.size + 1) / (was.size + 1)))
        for index in (1, 2):
            if (name, index) not in named:
                state[index] = seen[index] + (became[index] - was[index])
    for name in list(sensors):
        chosen = instance_for(name)
        if chosen is None:
            continue
        seen_reading, was_reading, became_reading = current.sensor(name), chosen[0].sensor(name), chosen[1].sensor(name)
        if seen_reading is None or was_reading is None or became_reading is None:
            continue
        if (name, 0) not in named:
            sensors[name] = max(0, seen_reading + (became_reading - was_reading))
