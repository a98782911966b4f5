"""The learner's whole state as plain data, to save and resume a life exactly.

A learner is its world model (rules with their last successful instances,
:meth:`Agent.to_model <sbl_engine.learner.agent.Agent.to_model>`) plus a
:class:`LearnerState`: counters, the random generator's state, the next rule
id, the last observation, the goal, the current plan, and the memory of the
biased exploration and of the last planning failure. Resuming both on an
environment restored to the same pose continues exactly as if never stopped.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from sbl_rules import Clause, ModelError, Observation

from ..planning.planner import PlanStep

__all__ = ["Counters", "LearnerState", "generator", "generator_fields"]


@dataclass(frozen=True, slots=True)
class Counters:
    """The counts of Table 2 and a few more.

    Attributes:
        actions: actions performed.
        predictions: rules validated (each selected rule counts once per action).
        surprises: validations that failed.
        rules: rules in the model, abstract ones included.
        abstract_rules: abstract rules in the model.
        created: rules created (eq. 4).
        splits: splits (eqs. 5, 6).
        refinements: refinements (eqs. 7-10).
        unexplained: surprises with no reason found.
        plans: plans found.
        goals_reached: goals reached.
    """

    actions: int = 0
    predictions: int = 0
    surprises: int = 0
    rules: int = 0
    abstract_rules: int = 0
    created: int = 0
    splits: int = 0
    refinements: int = 0
    unexplained: int = 0
    plans: int = 0
    goals_reached: int = 0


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
"""The counters a :class:`LearnerState` carries (``rules`` and ``abstract_rules`` come from the model)."""


@dataclass(frozen=True, slots=True)
class LearnerState:
    """Everything but the model that a learner needs to go on exactly where it stopped.

    Attributes:
        seed: the seed the learner started from.
        rng_state, rng_inc, rng_has_uint32, rng_uinteger: the PCG64 generator's state.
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
            if field.type == "int" and (isinstance(value, bool) or not isinstance(value, int)):
                raise ModelError(f"learner state: {field.name} must be an integer, not {value!r}")
        for name in ("next_rule_id", "explore_remaining", "setbacks", "exploring", *COUNTED):
            if getattr(self, name) < 0:
                raise ModelError(f"learner state: {name} must not be negative")
        if self.goal_scene is not None and self.goal_condition is not None:
            raise ModelError("learner state: a goal is a scene or a condition, not both")

    def counters(self) -> dict[str, int]:
        """The counters it carries, by name."""
        return {name: getattr(self, name) for name in COUNTED}


def generator_fields(rng: np.random.Generator) -> dict[str, int]:
    """The PCG64 state of ``rng`` as the four integer fields of :class:`LearnerState`."""
    state = rng.bit_generator.state
    if state["bit_generator"] != "PCG64":
        raise ModelError(f"the learner's generator must be PCG64, not {state['bit_generator']}")
    return {
        "rng_state": int(state["state"]["state"]),
        "rng_inc": int(state["state"]["inc"]),
        "rng_has_uint32": int(state["has_uint32"]),
        "rng_uinteger": int(state["uinteger"]),
    }


def generator(state: LearnerState) -> np.random.Generator:
    """A PCG64 generator in the state ``state`` records."""
    bits = np.random.PCG64()
    bits.state = {
        "bit_generator": "PCG64",
        "state": {"state": state.rng_state, "inc": state.rng_inc},
        "has_uint32": state.rng_has_uint32,
        "uinteger": state.rng_uinteger,
    }
    return np.random.Generator(bits)
