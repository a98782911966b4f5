"""sbl_engine: semantics, prover, learner and planner of Surprise-Based Learning.

The core knows no simulator: it sees observations and action labels only.
The simulated robot lives in :mod:`sbl_engine.robot`, which only the command
line and the tests import.
"""

from sbl_rules import Observation

from .semantics import attribute, condition_holds, evaluate, holds, holds_on_pair, is_present, prediction_holds
from .settings import Settings

__all__ = [
    "Observation",
    "Settings",
    "attribute",
    "condition_holds",
    "evaluate",
    "holds",
    "holds_on_pair",
    "is_present",
    "prediction_holds",
]
