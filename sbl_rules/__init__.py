"""sbl_rules: the language of Surprise-Based Learning world models.

Conditions, predictions and clauses (:mod:`sbl_rules.ast`), rules and world
models (:mod:`sbl_rules.model`), the saved state of a learner
(:mod:`sbl_rules.learning`), observations (:mod:`sbl_rules.observation`),
operators (:mod:`sbl_rules.ops`), the paper's notation
(:mod:`sbl_rules.notation`), files (:mod:`sbl_rules.io`), transformations
(:mod:`sbl_rules.walkers`) and hypothesis strategies
(:mod:`sbl_rules.strategies`, imported on demand). Pure Python: it imports no numpy, simulator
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
from .io import dumps_json, dumps_yaml, load_model, loads_json, loads_yaml, save_model
from .learning import LearnerState, PlanStep
from .model import DEFAULT_PRIORITY, FORMAT_VERSION, Branch, ModelIssue, Provenance, Rule, WorldModel, model_issues
from .notation import (
    dumps_sbl,
    format_clause,
    format_observation,
    format_rule,
    loads_sbl,
    parse_clause,
    parse_condition,
    parse_observation,
    parse_prediction,
    parse_rule,
)
from .observation import FeatureState, Observation
from .ops import Op, parse_op
from .walkers import negate, nnf, normalise, simplify

__all__ = [
    "DEFAULT_PRIORITY",
    "FALSE",
    "FORMAT_VERSION",
    "MAX_DEPTH",
    "TRUE",
    "And",
    "Atom",
    "Branch",
    "Clause",
    "ClauseDepthError",
    "ClauseKindError",
    "Condition",
    "Constant",
    "FeatureState",
    "LearnerState",
    "LocatedError",
    "ModelError",
    "ModelFileError",
    "ModelIssue",
    "Not",
    "NotationError",
    "Observation",
    "Op",
    "Or",
    "PlanStep",
    "Prediction",
    "Problem",
    "Provenance",
    "Rule",
    "SblError",
    "WorldModel",
    "__version__",
    "dumps_json",
    "dumps_sbl",
    "dumps_yaml",
    "format_clause",
    "format_observation",
    "format_rule",
    "iter_nodes",
    "load_model",
    "loads_json",
    "loads_sbl",
    "loads_yaml",
    "model_issues",
    "negate",
    "nnf",
    "normalise",
    "parse_clause",
    "parse_condition",
    "parse_observation",
    "parse_op",
    "parse_prediction",
    "parse_rule",
    "save_model",
    "simplify",
]
