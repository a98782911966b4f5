"""sbl_rules: the language of Surprise-Based Learning world models.

Conditions, predictions and clauses (:mod:`sbl_rules.ast`), rules and world
models (:mod:`sbl_rules.model`), observations (:mod:`sbl_rules.observation`),
operators (:mod:`sbl_rules.ops`). Pure Python: it imports no numpy, simulator
or engine, so rule files can be authored and checked anywhere.
"""

from ._version import __version__
from .ast import FALSE, MAX_DEPTH, TRUE, And, Atom, Clause, Condition, Constant, Not, Or, Prediction, iter_nodes
from .errors import (
    ClauseDepthError,
    ClauseKindError,
    LocatedError,
    ModelError,
    ModelFileError,
    NotationError,
    Problem,
    SblError,
)
from .model import DEFAULT_PRIORITY, FORMAT_VERSION, ModelIssue, Provenance, Rule, WorldModel, model_issues
from .observation import FeatureState, Observation
from .ops import Op, parse_op

__all__ = [
    "DEFAULT_PRIORITY",
    "FALSE",
    "FORMAT_VERSION",
    "MAX_DEPTH",
    "TRUE",
    "And",
    "Atom",
    "Clause",
    "ClauseDepthError",
    "ClauseKindError",
    "Condition",
    "Constant",
    "FeatureState",
    "LocatedError",
    "ModelError",
    "ModelFileError",
    "ModelIssue",
    "Not",
    "NotationError",
    "Observation",
    "Op",
    "Or",
    "Prediction",
    "Problem",
    "Provenance",
    "Rule",
    "SblError",
    "WorldModel",
    "__version__",
    "iter_nodes",
    "model_issues",
    "parse_op",
]
