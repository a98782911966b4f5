"""The ``learner:`` section of a world-model file: the saved state of the learner.

:class:`LearnerV1` describes a :class:`~sbl_rules.learning.LearnerState` in a
file, field for field with the same names: integers of any size (the PCG64
state is 128 bits; YAML and JSON integers are exact), observations in the
shape of a rule's ``before_past``, the goal clause as a notation string,
plan steps and failed transitions as mappings, and the optional
``environment`` (:class:`EnvironmentV1`: the robot's exact pose, its random
streams as mappings of the same integers, its perceptor's memory, the goal
scenes it has perceived, the goal the run assigned, set E's scripted
operator). It refuses exactly what
:class:`~sbl_rules.learning.LearnerState` refuses, each problem located.
"""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import Field, PlainValidator, StrictBool, StrictInt, StrictStr, WithJsonSchema, model_validator

from ..learning import (
    COUNTED,
    RNG_LIMITS,
    EnvironmentState,
    GeneratorState,
    LearnerState,
    OperatorState,
    PlanStep,
    RememberedFeature,
)
from .clauses import clause_to_data
from .filetypes import ConditionClause, Name, Number, ObservationV1, Operator, RuleId, StrictModel
from .located import _type_name, custom_error

__all__ = [
    "EnvironmentV1",
    "FailedTransitionV1",
    "GeneratorV1",
    "InstanceV1",
    "LearnerV1",
    "OperatorCountV1",
    "OperatorV1",
    "PlanStepV1",
    "RememberedFeatureV1",
]


def _integer(value: object) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise custom_error(f"expected an integer, not {_type_name(value)}")
    return value


def _count(value: object) -> int:
    number = _integer(value)
    if number < 0:
        raise custom_error(f"must not be negative, not {number}")
    return number


def _below(limit: int) -> Any:
    def validate(value: object) -> int:
        number = _integer(value)
        if not 0 <= number < limit:
            raise custom_error(f"must be at least 0 and below {limit}, not {number}")
        return number

    return validate


Integer = Annotated[int, PlainValidator(_integer), WithJsonSchema({"type": "integer"})]
Count = Annotated[int, PlainValidator(_count), WithJsonSchema({"type": "integer", "minimum": 0})]
U128 = Annotated[
    int,
    PlainValidator(_below(RNG_LIMITS["rng_state"])),
    WithJsonSchema({"type": "integer", "minimum": 0, "maximum": RNG_LIMITS["rng_state"] - 1}),
]
Bit = Annotated[
    int, PlainValidator(_below(RNG_LIMITS["rng_has_uint32"])), WithJsonSchema({"type": "integer", "enum": [0, 1]})
]
U32 = Annotated[
    int,
    PlainValidator(_below(RNG_LIMITS["rng_uinteger"])),
    WithJsonSchema({"type": "integer", "minimum": 0, "maximum": RNG_LIMITS["rng_uinteger"] - 1}),
]


def _text(value: object) -> str:
    if not isinstance(value, str) or not value:
        raise custom_error(f"expected a non-empty string, not {_type_name(value)}")
    return value


Text = Annotated[str, PlainValidator(_text), WithJsonSchema({"type": "string", "minLength": 1})]
Channel = Annotated[int, PlainValidator(_below(256)), WithJsonSchema({"type": "integer", "minimum": 0, "maximum": 255})]


class PlanStepV1(StrictModel):
    """One step of the current plan."""

    action: Name
    """The action to perform."""
    rules: tuple[RuleId, ...] = ()
    """The rules that predict its outcome."""
    expected: ObservationV1
    """The observation expected after it."""
    uncertain: tuple[Name, ...] = ()
    """The features of ``expected`` whose attributes are only a guess."""

    def to_ast(self) -> PlanStep:
        """The :class:`~sbl_rules.learning.PlanStep` this describes."""
        return PlanStep(self.action, self.rules, self.expected.to_ast(), self.uncertain)

    def to_data(self) -> dict[str, Any]:
        """Plain data in file order; an empty ``uncertain`` is left out."""
        data: dict[str, Any] = {"action": self.action, "rules": list(self.rules), "expected": self.expected.to_data()}
        if self.uncertain:
            data["uncertain"] = list(self.uncertain)
        return data


class InstanceV1(StrictModel):
    """One remembered instance: the observation before, the action, the observation after."""

    before: ObservationV1
    """What was seen before the action."""
    action: Name
    """The action."""
    after: ObservationV1
    """What was seen after it."""

    def to_data(self) -> dict[str, Any]:
        """Plain data in file order."""
        return {"before": self.before.to_data(), "action": self.action, "after": self.after.to_data()}


class OperatorCountV1(StrictModel):
    """The validations and surprises of the rules one operator made (a learner that learns its priority)."""

    action: Name | None = None
    """The action whose rules are counted; absent: the rules of every action."""
    operator: Operator
    """The operator that found the rules' ``P1``."""
    predictions: Count = 0
    """How often those rules were validated."""
    surprises: Count = 0
    """How often they were surprised (at most ``predictions``)."""

    @model_validator(mode="after")
    def _at_most(self) -> OperatorCountV1:
        if self.surprises > self.predictions:
            message = f"must not exceed predictions ({self.predictions}), not {self.surprises}"
            raise custom_error("", [(("surprises",), message, None, None)])
        return self

    def to_data(self) -> dict[str, Any]:
        """Plain data in file order."""
        data: dict[str, Any] = {} if self.action is None else {"action": self.action}
        return {**data, "operator": self.operator.symbol, "predictions": self.predictions, "surprises": self.surprises}


class FailedTransitionV1(StrictModel):
    """A plan step that diverged: the planner avoids it from that observation."""

    before: ObservationV1
    """The observation the step was taken from."""
    rules: tuple[RuleId, ...] = ()
    """The rules of the step."""

    def to_data(self) -> dict[str, Any]:
        """Plain data in file order."""
        return {"before": self.before.to_data(), "rules": list(self.rules)}


class GeneratorV1(StrictModel):
    """A PCG64 random stream: numpy's ``bit_generator.state`` as exact integers."""

    state: U128
    """The 128-bit state."""
    inc: U128
    """The 128-bit increment."""
    has_uint32: Bit = 0
    """1 when half of a 64-bit draw is buffered."""
    uinteger: U32 = 0
    """The buffered 32-bit half."""

    def to_ast(self) -> GeneratorState:
        """The :class:`~sbl_rules.learning.GeneratorState` this describes."""
        return GeneratorState(self.state, self.inc, self.has_uint32, self.uinteger)

    @classmethod
    def from_ast(cls, state: GeneratorState) -> GeneratorV1:
        """The file form of ``state``."""
        return cls(state=state.state, inc=state.inc, has_uint32=state.has_uint32, uinteger=state.uinteger)

    def to_data(self) -> dict[str, Any]:
        """Plain data in file order, every field written."""
        return {"state": self.state, "inc": self.inc, "has_uint32": self.has_uint32, "uinteger": self.uinteger}


class RememberedFeatureV1(StrictModel):
    """A feature the perceptor remembers: its label and its colour."""

    name: Name
    """The label, ``OBJ1``, ``OBJ2``, ... in order of first sight."""
    colour: tuple[Number, Number, Number]
    """Its point of the HSV colour cylinder, which pixels are matched to."""
    rgb: tuple[Channel, Channel, Channel]
    """Its mean colour, 0-255 a channel."""

    def to_data(self) -> dict[str, Any]:
        """Plain data in file order."""
        return {"name": self.name, "colour": list(self.colour), "rgb": list(self.rgb)}


class OperatorV1(StrictModel):
    """Set E's scripted operator: its random stream and the actions it will repeat next."""

    rng: GeneratorV1
    """Its random stream."""
    pending: tuple[Name, ...] = ()
    """The actions it has decided to repeat next, in order."""

    def to_data(self) -> dict[str, Any]:
        """Plain data in file order; no pending actions are left out."""
        data: dict[str, Any] = {"rng": self.rng.to_data()}
        if self.pending:
            data["pending"] = list(self.pending)
        return data


class EnvironmentV1(StrictModel):
    """The simulated robot's world as the run left it: resuming from it goes on exactly."""

    x: Number
    """The robot's centre, inches from the west wall."""
    y: Number
    """The robot's centre, inches from the south wall."""
    angle: Number
    """Its heading in radians, counter-clockwise from east, not wrapped (as the physics holds it)."""
    actuation: GeneratorV1
    """The actuation noise stream."""
    sensing: GeneratorV1
    """The sensor noise stream."""
    placing: GeneratorV1
    """The random-pose stream."""
    reseeding: GeneratorV1
    """The stream that reseeds the other three when the robot is placed."""
    observation: ObservationV1
    """What the robot perceives now, the range reading included."""
    features: tuple[RememberedFeatureV1, ...] = ()
    """What its perceptor remembers, in order of first sight."""
    goal_scenes: dict[Text, ObservationV1] = Field(default_factory=dict)
    """The goal scenes perceived so far, by name."""
    goal: Text | None = None
    """The goal the run has assigned, as given: a goal scene's name or a condition clause's text."""
    operator: OperatorV1 | None = None
    """Set E's scripted operator, when the run has one."""
    preset: Text | None = None
    """Table 1's set the run was given (``"A"`` ... ``"H"``), when the run saved it."""
    run_goal: Text | None = None
    """The goal the run was given, assigned or not yet (a goal scene's name or a condition clause's text)."""
    goal_after: Count = 0
    """The life's action count at which the run assigns ``run_goal``."""

    @model_validator(mode="after")
    def _features_unique(self) -> EnvironmentV1:
        seen: set[str] = set()
        problems: list[tuple[tuple[str | int, ...], str, None, None]] = []
        for index, feature in enumerate(self.features):
            if feature.name in seen:
                problems.append((("features", index, "name"), f"feature {feature.name} is named twice", None, None))
            seen.add(feature.name)
        if problems:
            raise custom_error("", problems)
        return self

    def to_ast(self) -> EnvironmentState:
        """The :class:`~sbl_rules.learning.EnvironmentState` this describes."""
        operator = self.operator
        return EnvironmentState(
            x=self.x,
            y=self.y,
            angle=self.angle,
            **{name: getattr(self, name).to_ast() for name in _STREAMS},
            observation=self.observation.to_ast(),
            features=tuple(RememberedFeature(f.name, f.colour, f.rgb) for f in self.features),
            goal_scenes=tuple((name, scene.to_ast()) for name, scene in self.goal_scenes.items()),
            goal=self.goal,
            operator=OperatorState(operator.rng.to_ast(), operator.pending) if operator is not None else None,
            preset=self.preset,
            run_goal=self.run_goal,
            goal_after=self.goal_after,
        )

    @classmethod
    def from_ast(cls, state: EnvironmentState) -> EnvironmentV1:
        """The file form of ``state``."""
        operator = state.operator
        return cls(
            x=state.x,
            y=state.y,
            angle=state.angle,
            **{name: GeneratorV1.from_ast(getattr(state, name)) for name in _STREAMS},
            observation=ObservationV1.from_ast(state.observation),
            features=tuple(RememberedFeatureV1(name=f.name, colour=f.colour, rgb=f.rgb) for f in state.features),
            goal_scenes={name: ObservationV1.from_ast(scene) for name, scene in state.goal_scenes},
            goal=state.goal,
            operator=(
                OperatorV1(rng=GeneratorV1.from_ast(operator.rng), pending=operator.pending)
                if operator is not None
                else None
            ),
            preset=state.preset,
            run_goal=state.run_goal,
            goal_after=state.goal_after,
        )

    def to_data(self) -> dict[str, Any]:
        """Plain data in field order; what is absent or empty is left out."""
        data: dict[str, Any] = {"x": self.x, "y": self.y, "angle": self.angle}
        data.update((name, getattr(self, name).to_data()) for name in _STREAMS)
        data["observation"] = self.observation.to_data()
        if self.features:
            data["features"] = [feature.to_data() for feature in self.features]
        if self.goal_scenes:
            data["goal_scenes"] = {name: scene.to_data() for name, scene in self.goal_scenes.items()}
        if self.goal is not None:
            data["goal"] = self.goal
        if self.operator is not None:
            data["operator"] = self.operator.to_data()
        if self.preset is not None:
            data["preset"] = self.preset
        if self.run_goal is not None:
            data["run_goal"] = self.run_goal
        if self.goal_after:
            data["goal_after"] = self.goal_after
        return data


_STREAMS = ("actuation", "sensing", "placing", "reseeding")


class LearnerV1(StrictModel):
    """The saved state of the learner that made the model, to resume it exactly."""

    seed: Integer
    """The seed the learner started from."""
    rng_state: U128
    """The PCG64 generator's 128-bit state."""
    rng_inc: U128
    """The PCG64 generator's 128-bit increment."""
    rng_has_uint32: Bit = 0
    """1 when half of a 64-bit draw is buffered."""
    rng_uinteger: U32 = 0
    """The buffered 32-bit half."""
    next_rule_id: Count = 1
    """The number of the next rule id."""
    actions: Count = 0
    """Actions performed."""
    predictions: Count = 0
    """Rules validated."""
    surprises: Count = 0
    """Validations that failed."""
    created: Count = 0
    """Rules created."""
    splits: Count = 0
    """Splits."""
    refinements: Count = 0
    """Refinements."""
    unexplained: Count = 0
    """Surprises with no reason found."""
    plans: Count = 0
    """Plans found."""
    goals_reached: Count = 0
    """Goals reached."""
    observation: ObservationV1 | None = None
    """The last observation."""
    goal_scene: ObservationV1 | None = None
    """The goal scene, if the goal is one."""
    goal_condition: ConditionClause | None = None
    """The goal condition clause, if the goal is one."""
    plan: tuple[PlanStepV1, ...] = ()
    """The remaining steps of the current plan."""
    explore_action: Name | None = None
    """The action the biased exploration is repeating, if any."""
    explore_remaining: Count = 0
    """How many more times it repeats it."""
    plan_failed_at: ObservationV1 | None = None
    """Where the last planning attempt failed, if the model has not changed since."""
    plan_failed_model: Integer | None = None
    """The model's fingerprint at that failure."""
    failed_transitions: tuple[FailedTransitionV1, ...] = ()
    """Plan steps that diverged, oldest first."""
    setbacks: Count = 0
    """Plans dropped in a row since the last detour."""
    exploring: Count = 0
    """Exploratory actions left in the current detour."""
    settings: dict[str, dict[str, StrictBool | StrictInt | float | StrictStr | None]] | None = None
    """The settings the learner ran with, by section (``sbl_engine.settings.Settings``)."""
    experience: tuple[InstanceV1, ...] = ()
    """The learner's recent instances, oldest first (they choose the reasons of splits and refinements)."""
    operator_counts: tuple[OperatorCountV1, ...] = ()
    """When the learner learns its priority: per operator, the validations and surprises of its rules."""
    rule_operators: dict[RuleId, Operator] = Field(default_factory=dict)
    """When the learner learns its priority: per rule id, the operator of the rule's ``P1``."""
    environment: EnvironmentV1 | None = None
    """The simulated robot's world as the run left it (``sbl learn``), to resume the run exactly."""

    @model_validator(mode="after")
    def _consistent(self) -> LearnerV1:
        problems: list[tuple[tuple[str | int, ...], str, None, None]] = []
        if self.goal_scene is not None and self.goal_condition is not None:
            problems.append((("goal_condition",), "a goal is a scene or a condition, not both", None, None))
        if (self.plan_failed_at is None) != (self.plan_failed_model is None):
            present = "plan_failed_at" if self.plan_failed_at is not None else "plan_failed_model"
            problems.append(((present,), "plan_failed_at and plan_failed_model go together", None, None))
        counted = [(count.action, count.operator) for count in self.operator_counts]
        for index, (action, op) in enumerate(counted):
            if (action, op) in counted[:index]:
                message = f"operator {op.symbol} is counted twice" + (f" for {action}" if action else "")
                problems.append((("operator_counts", index), message, None, None))
        if problems:
            raise custom_error("", problems)
        return self

    def to_ast(self) -> LearnerState:
        """The :class:`~sbl_rules.learning.LearnerState` this describes."""
        return LearnerState(
            **{name: getattr(self, name) for name in _INTEGERS},
            settings=self.settings,
            observation=_observation(self.observation),
            goal_scene=_observation(self.goal_scene),
            goal_condition=self.goal_condition,
            plan=tuple(step.to_ast() for step in self.plan),
            explore_action=self.explore_action,
            plan_failed_at=_observation(self.plan_failed_at),
            plan_failed_model=self.plan_failed_model,
            failed_transitions=tuple((t.before.to_ast(), t.rules) for t in self.failed_transitions),
            experience=tuple((i.before.to_ast(), i.action, i.after.to_ast()) for i in self.experience),
            operator_counts=tuple((c.action, c.operator, c.predictions, c.surprises) for c in self.operator_counts),
            rule_operators=tuple(self.rule_operators.items()),
            environment=self.environment.to_ast() if self.environment is not None else None,
        )

    @classmethod
    def from_ast(cls, state: LearnerState) -> LearnerV1:
        """The file form of ``state``."""
        return cls(
            **{name: getattr(state, name) for name in _INTEGERS},
            settings=state.settings,
            observation=_file_observation(state.observation),
            goal_scene=_file_observation(state.goal_scene),
            goal_condition=state.goal_condition,
            plan=tuple(
                PlanStepV1(
                    action=step.action,
                    rules=step.rules,
                    expected=ObservationV1.from_ast(step.expected),
                    uncertain=step.uncertain,
                )
                for step in state.plan
            ),
            explore_action=state.explore_action,
            plan_failed_at=_file_observation(state.plan_failed_at),
            plan_failed_model=state.plan_failed_model,
            failed_transitions=tuple(
                FailedTransitionV1(before=ObservationV1.from_ast(before), rules=ids)
                for before, ids in state.failed_transitions
            ),
            experience=tuple(
                InstanceV1(before=ObservationV1.from_ast(before), action=action, after=ObservationV1.from_ast(after))
                for before, action, after in state.experience
            ),
            operator_counts=tuple(
                OperatorCountV1(action=action, operator=op, predictions=predictions, surprises=surprises)
                for action, op, predictions, surprises in state.operator_counts
            ),
            rule_operators=dict(state.rule_operators),
            environment=EnvironmentV1.from_ast(state.environment) if state.environment is not None else None,
        )

    def to_data(self) -> dict[str, Any]:
        """Plain data in field order: every integer always; a value that is absent, empty or false left out."""
        data: dict[str, Any] = {}
        for name in LearnerV1.model_fields:
            value = getattr(self, name)
            if value is None or value is False or value == () or value == {}:
                continue
            if name in ("observation", "goal_scene", "plan_failed_at"):
                value = value.to_data()
            elif name == "goal_condition":
                value = clause_to_data(value)
            elif name in ("plan", "failed_transitions", "experience", "operator_counts"):
                value = [item.to_data() for item in value]
            elif name == "rule_operators":
                value = {rule_id: op.symbol for rule_id, op in value.items()}
            elif name == "environment":
                value = value.to_data()
            data[name] = value
        return data


_INTEGERS = (
    "seed",
    *RNG_LIMITS,
    "next_rule_id",
    *COUNTED,
    "explore_remaining",
    "setbacks",
    "exploring",
)


def _observation(value: ObservationV1 | None) -> Any:
    return value.to_ast() if value is not None else None


def _file_observation(value: Any) -> ObservationV1 | None:
    return ObservationV1.from_ast(value) if value is not None else None
