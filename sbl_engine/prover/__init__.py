"""The symbolic prover: SBL's identities, machine-checked.

Everything rests on one primitive, satisfiability of a property over clauses
under the operators' numeric meaning, decided by z3 in linear real arithmetic
(:mod:`~sbl_engine.prover.solver`). Each answer is a proof (z3 found the
negated property unsatisfiable) or a counterexample that the evaluator of
:mod:`sbl_engine.semantics` has confirmed:

* :mod:`~sbl_engine.prover.queries`: ``satisfiable``, ``valid``, ``equivalent``,
  ``implies``, ``disjoint``, ``partitions``;
* :mod:`~sbl_engine.prover.theorems`: the identities of rule splitting,
  refinement and abstraction on concrete rules, and model checking;
* :mod:`~sbl_engine.prover.forgetting`: the identity of forgetting a rule.

``docs/semantics.md`` states what is decided and how.

>>> from sbl_rules import And, Condition
>>> satisfiable(And(Condition("RedWall", "%"), Condition("RedWall", "~"))).holds
False
"""

from .forgetting import forgetting_identity
from .formula import AllOf, AnyOf, Formula, Holds, Neg, Same, evaluate
from .queries import Proof, Result, disjoint, equivalent, implies, partitions, prove, satisfiable, valid
from .solver import Decision, ProverError, decide
from .theorems import (
    IdentityViolation,
    Verdict,
    abstraction_identity,
    branch_identity,
    branches_identity,
    check_model,
    joint_identity,
    model_problems,
    pair_identity,
    refinement_identity,
    split_identity,
)
from .witness import Example, describe

__all__ = [
    "AllOf",
    "AnyOf",
    "Decision",
    "Example",
    "Formula",
    "Holds",
    "IdentityViolation",
    "Neg",
    "Proof",
    "ProverError",
    "Result",
    "Same",
    "Verdict",
    "abstraction_identity",
    "branch_identity",
    "branches_identity",
    "check_model",
    "decide",
    "describe",
    "disjoint",
    "equivalent",
    "evaluate",
    "forgetting_identity",
    "implies",
    "joint_identity",
    "model_problems",
    "pair_identity",
    "partitions",
    "prove",
    "refinement_identity",
    "satisfiable",
    "split_identity",
    "valid",
]
