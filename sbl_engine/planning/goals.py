"""Goals (section VI.G): a condition clause, or a goal scene to be seen again.

"The robot can be given a target or goal scene either prior to, or during,
or after the learning process." A :class:`GoalCondition` is reached when its
condition clause holds on the observation. A :class:`GoalScene` is reached when
the observation *counts as* the scene, which a :data:`SceneMatcher` decides;
the default :class:`ToleranceMatcher` asks for the same visual features, sizes
within a fraction and centroids within a distance, and ignores the scalar
sensors unless given a sensor tolerance (a scene is what the camera sees).
The simulated robot brings its own perceptual tolerance as another matcher
(any callable ``(observation, scene) -> bool``).

The planner also needs to know how far an observation is from a goal:
:meth:`GoalScene.estimate` and :meth:`GoalCondition.estimate` guess a number
of actions (``docs/algorithm.md``).

>>> from sbl_rules import Observation
>>> scene = Observation({"BlueWall": (4800, 160, 70)})
>>> ToleranceMatcher()(Observation({"BlueWall": (5000, 162, 70)}, {"Range": 30}), scene)
True
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

from sbl_engine.semantics import condition_holds, holds
from sbl_rules import And, Atom, Clause, Constant, ModelError, Observation, Or
from sbl_rules.walkers import nnf

__all__ = ["Goal", "GoalCondition", "GoalScene", "SceneMatcher", "ToleranceMatcher", "as_goal", "goal_reached"]

SceneMatcher = Callable[[Observation, Observation], bool]
"""Decides whether an observation (first) counts as a goal scene (second)."""

_POSITION_STEP = 80.0

_SIZE_STEP = math.log(1.25)
"""The step a goal scene's estimate counts a size's distance in: a ratio of 25 %."""


def _size_term(size: float, wanted: float) -> float:
    """How many steps of 25 % ``size`` is from ``wanted``, without bound."""
    return abs(math.log((size + 1) / (wanted + 1))) / _SIZE_STEP


@dataclass(frozen=True, slots=True)
class ToleranceMatcher:
    """The default test of "the scene is seen again".

    Attributes:
        size: the largest relative difference of a feature's size.
        position: the largest difference of a centroid coordinate, in pixels.
        sensor: the largest difference of a sensor reading; ``None`` ignores sensors.
    """

    size: float = 0.1
    position: float = 10.0
    sensor: float | None = None

    def __call__(self, observation: Observation, scene: Observation) -> bool:
        if set(observation.features) != set(scene.features):
            return False
        for name, wanted in scene.features.items():
            seen = observation.features[name]
            if abs(seen.size - wanted.size) > self.size * wanted.size:
                return False
            if abs(seen.x - wanted.x) > self.position or abs(seen.y - wanted.y) > self.position:
                return False
        if self.sensor is not None:
            for name, reading in scene.sensors.items():
                seen_reading = observation.sensor(name)
                if seen_reading is None or abs(seen_reading - reading) > self.sensor:
                    return False
        return True


@dataclass(frozen=True, slots=True)
class GoalScene:
    """A goal scene: an observation to be seen again, and the name people know it by (when it has one)."""

    scene: Observation
    name: str | None = field(default=None, compare=False)

    def reached(self, observation: Observation, matcher: SceneMatcher) -> bool:
        """Whether ``observation`` counts as the scene by ``matcher``."""
        return matcher(observation, self.scene)

    def estimate(self, observation: Observation, last_seen: Observation | None = None) -> float:
        """A guess of the actions still needed: one per feature present in one and not the
        other, plus each size's ratio in steps of 25 % and each centroid's offset in 80 pixels
        (at most 2: two turns bring a feature from any place in the image to any other).

        A size's term has no bound: a wall ten times too small is farther from the scene than a wall
        five times too small, and an approach across the box must look like progress at every step,
        or the search spends its budget on the turns around a far wall (``docs/algorithm.md``,
        *A size's term has no bound*). A feature of the scene that is out of view but was in view in
        ``last_seen`` (the observation a plan starts from) costs one action to bring back into view
        plus its size's term as it was seen there: turning away from a far wall does not bring it
        nearer, and at a cost of 1 alone a far wall out of view looked nearer than in view
        (*A wall turned away from is as far as it was*). The terms are added in name order: a sum in
        set order would differ in its last bits from one process to another (string hashing is
        salted), and so would the search's ties."""
        total = 0.0
        for name in sorted(observation.features.keys() | self.scene.features.keys()):
            seen, wanted = observation.feature(name), self.scene.feature(name)
            if seen is None and wanted is not None and last_seen is not None:
                seen_before = last_seen.feature(name)
                if seen_before is not None:
                    total += 1.0 + _size_term(seen_before.size, wanted.size)
                    continue
            if seen is None or wanted is None:
                total += 1.0
                continue
            total += _size_term(seen.size, wanted.size)
            total += min(2.0, (abs(seen.x - wanted.x) + abs(seen.y - wanted.y)) / _POSITION_STEP)
        return total


@dataclass(frozen=True, slots=True)
class GoalCondition:
    """A goal stated as a condition clause on the observation."""

    clause: Clause

    def __post_init__(self) -> None:
        if self.clause.kind == "prediction":
            raise ModelError("a goal is a condition clause, not a prediction clause")

    def reached(self, observation: Observation, matcher: SceneMatcher | None = None) -> bool:
        """Whether the clause holds on ``observation``."""
        return holds(self.clause, observation)

    def estimate(self, observation: Observation, last_seen: Observation | None = None) -> float:
        """The number of atoms still false (an AND adds its parts, an OR takes its best); ``last_seen``
        is not needed (a clause has no sizes)."""
        return _unmet(nnf(self.clause), observation)


def _unmet(clause: Clause, observation: Observation) -> float:
    if isinstance(clause, Atom):
        return 0.0 if condition_holds(clause, observation) else 1.0  # type: ignore[arg-type]
    if isinstance(clause, Constant):
        return 0.0 if clause.truth else math.inf
    parts = [_unmet(arg, observation) for arg in clause.args]
    if isinstance(clause, And):
        return sum(parts)
    if isinstance(clause, Or):
        return min(parts)
    raise TypeError(f"not in negation normal form: {clause!r}")


Goal = GoalScene | GoalCondition
"""A goal of the planner."""


def as_goal(goal: Goal | Observation | Clause | None) -> Goal | None:
    """``goal`` as a :data:`Goal`: an observation becomes a scene, a clause a condition.

    Raises:
        ModelError: ``goal`` is none of these.
    """
    if goal is None or isinstance(goal, (GoalScene, GoalCondition)):
        return goal
    if isinstance(goal, Observation):
        return GoalScene(goal)
    if isinstance(goal, Clause):
        return GoalCondition(goal)
    raise ModelError(f"a goal is a scene (an Observation) or a condition clause, not {type(goal).__name__}")


def goal_reached(goal: Goal, observation: Observation, matcher: SceneMatcher) -> bool:
    """Whether ``observation`` reaches ``goal`` (a scene is judged by ``matcher``)."""
    return goal.reached(observation, matcher)
