"""The ``learner:`` section of a world-model file: the saved state of the learner.

:class:`LearnerV1` describes a :class:`~sbl_rules.learning.LearnerState` in a
file, field for field with the same names: integers of any size (the PCG64
state is 128 bits; YAML and JSON integers are exact), observations in the
shape of a rule's ``before_past``, the goal clause as a notation string,
plan steps and failed transitions as mappings. It refuses exactly what
:class:`~sbl_rules.learning.LearnerState` refuses, each problem located.
"""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import PlainValidator, WithJsonSchema, model_validator

from ..learning import COUNTED, RNG_LIMITS, LearnerState, PlanStep
from .clauses import clause_to_data
from .filetypes import ConditionClause, Name, ObservationV1, RuleId, StrictModel
from .located import _type_name, custom_error

__all__ = ["FailedTransitionV1", "LearnerV1", "PlanStepV1"]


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


class FailedTransitionV1(StrictModel):
    """A plan step that diverged: the planner avoids it from that observation."""

    before: ObservationV1
    """The observation the step was taken from."""
    rules: tuple[RuleId, ...] = ()
    """The rules of the step."""

    def to_data(self) -> dict[str, Any]:
        """Plain data in file order."""
        return {"before": self.before.to_data(), "rules": list(self.rules)}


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

    @model_validator(mode="after")
    def _consistent(self) -> LearnerV1:
        problems: list[tuple[tuple[str, ...], str, None, None]] = []
        if self.goal_scene is not None and self.goal_condition is not None:
            problems.append((("goal_condition",), "a goal is a scene or a condition, not both", None, None))
        if (self.plan_failed_at is None) != (self.plan_failed_model is None):
            present = "plan_failed_at" if self.plan_failed_at is not None else "plan_failed_model"
            problems.append(((present,), "plan_failed_at and plan_failed_model go together", None, None))
        if problems:
            raise custom_error("", problems)
        return self

    def to_ast(self) -> LearnerState:
        """The :class:`~sbl_rules.learning.LearnerState` this describes."""
        return LearnerState(
            **{name: getattr(self, name) for name in _INTEGERS},
            observation=_observation(self.observation),
            goal_scene=_observation(self.goal_scene),
            goal_condition=self.goal_condition,
            plan=tuple(step.to_ast() for step in self.plan),
            explore_action=self.explore_action,
            plan_failed_at=_observation(self.plan_failed_at),
            plan_failed_model=self.plan_failed_model,
            failed_transitions=tuple((t.before.to_ast(), t.rules) for t in self.failed_transitions),
        )

    @classmethod
    def from_ast(cls, state: LearnerState) -> LearnerV1:
        """The file form of ``state``."""
        return cls(
            **{name: getattr(state, name) for name in _INTEGERS},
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
        )

    def to_data(self) -> dict[str, Any]:
        """Plain data in field order: every integer always; a value that is absent or empty left out."""
        data: dict[str, Any] = {}
        for name in LearnerV1.model_fields:
            value = getattr(self, name)
            if value is None or value == ():
                continue
            if name in ("observation", "goal_scene", "plan_failed_at"):
                value = value.to_data()
            elif name == "goal_condition":
                value = clause_to_data(value)
            elif name in ("plan", "failed_transitions"):
                value = [item.to_data() for item in value]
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
