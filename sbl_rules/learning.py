"""The learner's whole state as plain data, saved with the model it learned.

A learner is its world model (rules with their last successful instances)
plus a :class:`LearnerState`: counters, the random generator's state, the
next rule id, the last observation, the goal, the current plan
(:class:`PlanStep` s), and the memory of the biased exploration and of the
last planning failure. A :class:`~sbl_rules.model.WorldModel` carries it in
its ``learner`` field, and the file formats save it, so that a life stopped
and resumed on an environment restored to the same pose continues exactly as
if never stopped. Everything here is pure data: the engine turns the
generator's integers back into a generator.

>>> state = LearnerState(seed=7, rng_state=2**100, rng_inc=3)
>>> state.counters()["actions"]
0
"""

from __future__ import annotations

from dataclasses import dataclass, fields

from .ast import Clause, check_name
from .errors import ModelError
from .model import check_rule_id
from .observation import Observation

__all__ = ["COUNTED", "RNG_LIMITS", "LearnerState", "PlanStep"]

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

    def __post_init__(self) -> None:
        if not isinstance(self.plan, tuple):
            object.__setattr__(self, "plan", tuple(self.plan))
        object.__setattr__(self, "failed_transitions", tuple((obs, tuple(ids)) for obs, ids in self.failed_transitions))
        for field in fields(self):
            value = getattr(self, field.name)
            if field.type == "int" and not _is_int(value):
                raise ModelError(f"learner state: {field.name} must be an integer, not {value!r}")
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

    def counters(self) -> dict[str, int]:
        """The counters it carries, by name."""
        return {name: getattr(self, name) for name in COUNTED}


def _is_int(value: object) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _check_observation(value: object, name: str) -> None:
    if value is not None and not isinstance(value, Observation):
        raise ModelError(f"learner state: {name} must be an Observation")
