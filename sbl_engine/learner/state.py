"""The learner's counters, and its random generator as the plain integers of its state.

A learner is its world model (rules with their last successful instances,
:meth:`Agent.to_model <sbl_engine.learner.agent.Agent.to_model>`) plus a
:class:`~sbl_rules.learning.LearnerState` (defined in the language package,
since model files carry it; re-exported here): counters, the random
generator's state, the next rule id, the last observation, the goal, the
current plan, and the memory of the biased exploration and of the last
planning failure. Resuming both on an environment restored to the same pose
continues exactly as if never stopped. :func:`generator_fields` and
:func:`generator` turn the PCG64 generator into those integers and back.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sbl_rules import ModelError
from sbl_rules.learning import COUNTED, LearnerState

__all__ = ["COUNTED", "Counters", "LearnerState", "generator", "generator_fields"]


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
