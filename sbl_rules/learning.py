"""The learner's whole state as plain data, saved with the model it learned.

A learner is its world model (rules with their last successful instances)
plus a :class:`LearnerState`: counters, the random generator's state, the
next rule id, the last observation, the goal, the current plan
(:class:`PlanStep` s), and the memory of the biased exploration and of the
last planning failure. A :class:`~sbl_rules.model.WorldModel` carries it in
its ``learner`` field, and the file formats save it, so that a life stopped
and resumed on an environment restored to the same pose continues exactly as
if never stopped. A run on the simulated robot (``sbl learn``) also saves
that environment: an :class:`EnvironmentState` (the robot's exact pose, its
random streams, what its perceptor remembers, the goal the run assigned) in
the state's ``environment`` field, so that a checkpoint resumes exactly too.
Everything here is pure data: the engine turns the generators' integers
back into generators.

>>> state = LearnerState(seed=7, rng_state=2**100, rng_inc=3)
>>> state.counters()["actions"]
0
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

from .ast import Clause, check_name
from .errors import ModelError
from .model import check_rule_id
from .observation import Observation
from .ops import Op

__all__ = [
    "COUNTED",
    "RNG_LIMITS",
    "EnvironmentState",
    "GeneratorState",
    "LearnerState",
    "OperatorState",
    "PlanStep",
    "RememberedFeature",
]

COUNTED = (
    "actions",
    "predictions",
    "surprises",
    "created",
    "splits",
    "refinements",
    "unexplained",
    "plans",
    "goals_reached",
)
"""The counters a :class:`LearnerState` carries (the numbers of rules come from the model)."""

RNG_LIMITS = {"rng_state": 2**128, "rng_inc": 2**128, "rng_has_uint32": 2, "rng_uinteger": 2**32}
"""Each PCG64 field of :class:`LearnerState` and the bound it stays below (from 0)."""


@dataclass(frozen=True, slots=True)
class PlanStep:
    """One step of a plan: the action, the rules that predict it, the observation expected after it.

    ``uncertain`` names the features of ``expected`` whose attributes are only
    a guess: they appeared in the forecast, with the attributes a rule's last
    instance saw.
    """

    action: str
    rules: tuple[str, ...]
    expected: Observation
    uncertain: tuple[str, ...] = ()


@dataclass(frozen=True, slots=True)
class LearnerState:
    """Everything but the model that a learner needs to go on exactly where it stopped.

    Attributes:
        seed: the seed the learner started from.
        rng_state, rng_inc, rng_has_uint32, rng_uinteger: the PCG64 generator's
            state (128-bit state and increment, the buffered 32-bit half).
        next_rule_id: the number of the next rule id.
        actions ... goals_reached: the counters of :data:`COUNTED`.
        observation: the last observation (``None`` before the first).
        goal_scene: the goal scene, if the goal is one.
        goal_condition: the goal clause, if the goal is one.
        plan: the remaining steps of the current plan (empty: no plan).
        explore_action: the action the biased exploration is repeating, if any.
        explore_remaining: how many more times it repeats it.
        plan_failed_at: where the last planning attempt failed, if the model has not changed since.
        plan_failed_model: the model fingerprint at that failure.
        failed_transitions: plan steps that diverged, as (observation before, rule ids), oldest first.
        setbacks: plans dropped in a row since the last detour.
        exploring: exploratory actions left in the current detour.
        settings: the settings the learner ran with, by section (``{"learner": {"reasons": "evidence"},
            ...}``, as :meth:`sbl_engine.settings.Settings.to_data` gives them); ``None`` when not saved.
        experience: the learner's recent instances (observation before, action, observation
            after), oldest first, from which it chooses the reasons of splits and refinements.
        operator_counts: when the learner learns its priority: (action, operator, predictions,
            surprises), the validations and surprises of the rules the operator made (of that
            action's rules, or of all when the action is ``None``), actions in name order
            (``None`` first), operators in the order of :class:`~sbl_rules.ops.Op`.
        rule_operators: when the learner learns its priority, per rule id (in the order the rules
            were made): the operator of the rule's ``P1``.
        environment: the environment the learner lived in, as it was, when a
            run saved it (``sbl learn``); ``None`` otherwise.

    Raises:
        ModelError: a field has the wrong type or is out of range, or two
            fields disagree (a goal that is both a scene and a condition, a
            planning failure without its fingerprint).
    """

    seed: int
    rng_state: int
    rng_inc: int
    rng_has_uint32: int = 0
    rng_uinteger: int = 0
    next_rule_id: int = 1
    actions: int = 0
    predictions: int = 0
    surprises: int = 0
    created: int = 0
    splits: int = 0
    refinements: int = 0
    unexplained: int = 0
    plans: int = 0
    goals_reached: int = 0
    observation: Observation | None = None
    goal_scene: Observation | None = None
    goal_condition: Clause | None = None
    plan: tuple[PlanStep, ...] = ()
    explore_action: str | None = None
    explore_remaining: int = 0
    plan_failed_at: Observation | None = None
    plan_failed_model: int | None = None
    failed_transitions: tuple[tuple[Observation, tuple[str, ...]], ...] = ()
    setbacks: int = 0
    exploring: int = 0
    settings: dict[str, dict[str, Scalar]] | None = None
    experience: tuple[tuple[Observation, str, Observation], ...] = ()
    operator_counts: tuple[tuple[str | None, Op, int, int], ...] = ()
    rule_operators: tuple[tuple[str, Op], ...] = ()
    environment: EnvironmentState | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.plan, tuple):
            object.__setattr__(self, "plan", tuple(self.plan))
        object.__setattr__(self, "failed_transitions", tuple((obs, tuple(ids)) for obs, ids in self.failed_transitions))
        object.__setattr__(self, "experience", tuple(tuple(instance) for instance in self.experience))
        object.__setattr__(self, "operator_counts", tuple(tuple(entry) for entry in self.operator_counts))
        object.__setattr__(self, "rule_operators", tuple(tuple(entry) for entry in self.rule_operators))
        for field in fields(self):
            value = getattr(self, field.name)
            if field.type == "int" and not _is_int(value):
                raise ModelError(f"learner state: {field.name} must be an integer, not {value!r}")
        if self.settings is not None:
            _check_settings(self.settings)
        for name in ("next_rule_id", "explore_remaining", "setbacks", "exploring", *COUNTED):
            if getattr(self, name) < 0:
                raise ModelError(f"learner state: {name} must not be negative")
        for name, limit in RNG_LIMITS.items():
            if not 0 <= getattr(self, name) < limit:
                raise ModelError(f"learner state: {name} must be at least 0 and below {limit}")
        if self.plan_failed_model is not None and not _is_int(self.plan_failed_model):
            raise ModelError(f"learner state: plan_failed_model must be an integer, not {self.plan_failed_model!r}")
        if (self.plan_failed_at is None) != (self.plan_failed_model is None):
            raise ModelError("learner state: plan_failed_at and plan_failed_model go together")
        if self.goal_scene is not None and self.goal_condition is not None:
            raise ModelError("learner state: a goal is a scene or a condition, not both")
        self._check_parts()

    def _check_parts(self) -> None:
        for name in ("observation", "goal_scene", "plan_failed_at"):
            _check_observation(getattr(self, name), name)
        goal = self.goal_condition
        if goal is not None and (not isinstance(goal, Clause) or goal.kind == "prediction"):
            raise ModelError("learner state: goal_condition must be a condition clause")
        if self.explore_action is not None:
            check_name(self.explore_action, "action")
        for index, step in enumerate(self.plan):
            if not isinstance(step, PlanStep):
                raise ModelError(f"learner state: plan[{index}] must be a PlanStep")
            check_name(step.action, "action")
            _check_observation(step.expected, f"plan[{index}].expected")
            for rule_id in step.rules:
                check_rule_id(rule_id)
            for name in step.uncertain:
                check_name(name)
        for index, (before, ids) in enumerate(self.failed_transitions):
            _check_observation(before, f"failed_transitions[{index}]")
            for rule_id in ids:
                check_rule_id(rule_id)
        for index, instance in enumerate(self.experience):
            if len(instance) != 3:
                raise ModelError(f"learner state: experience[{index}] must be (before, action, after)")
            before, action, after = instance
            _check_observation(before, f"experience[{index}].before")
            check_name(action, "action")
            _check_observation(after, f"experience[{index}].after")
        self._check_operators()
        if self.environment is not None and not isinstance(self.environment, EnvironmentState):
            raise ModelError("learner state: environment must be an EnvironmentState")

    def _check_operators(self) -> None:
        seen: set[object] = set()
        for index, entry in enumerate(self.operator_counts):
            if len(entry) != 4 or not isinstance(entry[1], Op):
                raise ModelError(
                    f"learner state: operator_counts[{index}] must be (action, operator, predictions, surprises)"
                )
            action, op, predictions, surprises = entry
            if action is not None:
                check_name(action, "action")
            if not (_is_int(predictions) and _is_int(surprises) and 0 <= surprises <= predictions):
                raise ModelError(
                    f"learner state: operator_counts[{index}] ({op.symbol}) needs integers "
                    f"0 <= surprises <= predictions, not {predictions!r}, {surprises!r}"
                )
            if (action, op) in seen:
                raise ModelError(f"learner state: operator {op.symbol} is counted twice for action {action}")
            seen.add((action, op))
        named: set[str] = set()
        for index, origin in enumerate(self.rule_operators):
            if len(origin) != 2 or not isinstance(origin[1], Op):
                raise ModelError(f"learner state: rule_operators[{index}] must be (rule id, operator)")
            check_rule_id(origin[0])
            if origin[0] in named:
                raise ModelError(f"learner state: rule {origin[0]} has two operators")
            named.add(origin[0])

    def counters(self) -> dict[str, int]:
        """The counters it carries, by name."""
        return {name: getattr(self, name) for name in COUNTED}


@dataclass(frozen=True, slots=True)
class GeneratorState:
    """A PCG64 generator's state as plain integers, as numpy's ``bit_generator.state`` holds it.

    Attributes:
        state: the 128-bit state.
        inc: the 128-bit increment.
        has_uint32: 1 when half of a 64-bit draw is buffered.
        uinteger: the buffered 32-bit half.

    Raises:
        ModelError: a field is not an integer or out of its range (:data:`RNG_LIMITS`).
    """

    state: int
    inc: int
    has_uint32: int = 0
    uinteger: int = 0

    def __post_init__(self) -> None:
        for field in fields(self):
            value, limit = getattr(self, field.name), RNG_LIMITS[f"rng_{field.name}"]
            if not _is_int(value) or not 0 <= value < limit:
                raise ModelError(
                    f"generator state: {field.name} must be an integer from 0 below {limit}, not {value!r}"
                )


@dataclass(frozen=True, slots=True)
class RememberedFeature:
    """A feature the robot's perceptor remembers: its label and its colour.

    Attributes:
        name: the label (``OBJ1``, ...), given in order of first sight.
        colour: its point of the HSV colour cylinder, the one pixels are matched to.
        rgb: its mean colour, 0-255 a channel (for people; the display alias comes from it).
    """

    name: str
    colour: tuple[float, float, float]
    rgb: tuple[int, int, int]

    def __post_init__(self) -> None:
        check_name(self.name)
        object.__setattr__(self, "colour", _floats(self.colour, 3, f"feature {self.name}: colour"))
        rgb = tuple(self.rgb)
        if len(rgb) != 3 or not all(_is_int(v) and 0 <= v <= 255 for v in rgb):
            raise ModelError(f"feature {self.name}: rgb must be three integers from 0 to 255, not {self.rgb!r}")
        object.__setattr__(self, "rgb", rgb)


@dataclass(frozen=True, slots=True)
class OperatorState:
    """Set E's scripted operator (the stand-in for the person at the keyboard): its stream and plan.

    Attributes:
        rng: its random stream.
        pending: the actions it has decided to repeat next, in order.
    """

    rng: GeneratorState
    pending: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not isinstance(self.rng, GeneratorState):
            raise ModelError("operator state: rng must be a GeneratorState")
        object.__setattr__(self, "pending", tuple(check_name(a, "action") for a in self.pending))


@dataclass(frozen=True, slots=True)
class EnvironmentState:
    """The simulated robot's world as a run left it, so that the run resumes exactly.

    The learner sees only observations; what comes next also depends on where
    the robot is, on its noise, on the labels its perceptor gives, on the
    experimenter's goal assignment and, in set E, on the operator standing in
    for a person. Floats are kept exactly (files write them
    so that they read back to the same bits).

    Attributes:
        x, y: the robot's centre, inches.
        angle: its heading as the physics holds it: radians, counter-clockwise
            from ``+x`` and not wrapped (degrees modulo 360 would lose bits).
        actuation, sensing, placing: the simulator's three noise streams.
        reseeding: the stream that reseeds those three when the robot is placed.
        observation: what the robot perceives now (the range reading included).
        features: what its perceptor remembers, in order of first sight.
        goal_scenes: the goal scenes perceived so far, by name, in the order perceived.
        goal: the goal the run has assigned, as it was given (a goal scene's
            name or a condition clause's text); ``None`` before it is assigned
            or when the run has none.
        operator: set E's scripted operator, when the run has one.
        preset: Table 1's set the run was given, when the run saved it.
        run_goal: the goal the run was given, as given, assigned or not yet; ``None`` when it has none.
        goal_after: the life's action count at which the run assigns ``run_goal``.

    Raises:
        ModelError: a field has the wrong type, a number is not finite, or a
            feature or goal scene is named twice.
    """

    x: float
    y: float
    angle: float
    actuation: GeneratorState
    sensing: GeneratorState
    placing: GeneratorState
    reseeding: GeneratorState
    observation: Observation
    features: tuple[RememberedFeature, ...] = ()
    goal_scenes: tuple[tuple[str, Observation], ...] = ()
    goal: str | None = None
    operator: OperatorState | None = None
    preset: str | None = None
    run_goal: str | None = None
    goal_after: int = 0

    def __post_init__(self) -> None:
        x, y, angle = _floats((self.x, self.y, self.angle), 3, "environment: pose")
        object.__setattr__(self, "x", x)
        object.__setattr__(self, "y", y)
        object.__setattr__(self, "angle", angle)
        for name in ("actuation", "sensing", "placing", "reseeding"):
            if not isinstance(getattr(self, name), GeneratorState):
                raise ModelError(f"environment: {name} must be a GeneratorState")
        _check_observation(self.observation, "environment.observation")
        if self.observation is None:
            raise ModelError("environment: observation is required")
        object.__setattr__(self, "features", tuple(self.features))
        object.__setattr__(self, "goal_scenes", tuple((name, obs) for name, obs in self.goal_scenes))
        self._check_parts()

    def _check_parts(self) -> None:
        if not all(isinstance(feature, RememberedFeature) for feature in self.features):
            raise ModelError("environment: features must be RememberedFeature s")
        _unique([feature.name for feature in self.features], "feature")
        for name, scene in self.goal_scenes:
            if not isinstance(name, str) or not name:
                raise ModelError(f"environment: a goal scene's name must be a non-empty string, not {name!r}")
            _check_observation(scene, f"environment.goal_scenes[{name}]")
        _unique([name for name, _ in self.goal_scenes], "goal scene")
        if self.goal is not None and (not isinstance(self.goal, str) or not self.goal):
            raise ModelError(f"environment: goal must be a non-empty string, not {self.goal!r}")
        if self.operator is not None and not isinstance(self.operator, OperatorState):
            raise ModelError("environment: operator must be an OperatorState")


def _floats(values: object, count: int, what: str) -> tuple[float, ...]:
    items = tuple(values) if isinstance(values, (tuple, list)) else ()
    if len(items) != count or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in items):
        raise ModelError(f"{what} must be {count} numbers, not {values!r}")
    if not all(math.isfinite(v) for v in items):
        raise ModelError(f"{what} must be finite, not {values!r}")
    return tuple(float(v) for v in items)


def _unique(names: list[str], what: str) -> None:
    seen: set[str] = set()
    for name in names:
        if name in seen:
            raise ModelError(f"environment: {what} {name} is named twice")
        seen.add(name)


Scalar = bool | int | float | str | None
"""A saved setting's value."""


def _check_settings(settings: object) -> None:
    """Saved settings are a mapping of section names to mappings of setting names to finite scalars."""
    if not isinstance(settings, dict):
        raise ModelError("learner state: settings must be a mapping of sections")
    for section, values in settings.items():
        if not isinstance(section, str) or not isinstance(values, dict):
            raise ModelError(f"learner state: settings section {section!r} must be a mapping of settings")
        for name, value in values.items():
            finite = not isinstance(value, float) or math.isfinite(value)
            if not isinstance(name, str) or not isinstance(value, Scalar) or not finite:  # type: ignore[arg-type]
                raise ModelError(f"learner state: settings {section}.{name} must be a finite number, text or null")


def _is_int(value: object) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _check_observation(value: object, name: str) -> None:
    if value is not None and not isinstance(value, Observation):
        raise ModelError(f"learner state: {name} must be an Observation")
