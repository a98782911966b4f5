"""The prover's queries, all on the one primitive :func:`~sbl_engine.prover.solver.decide`.

``valid(c)`` is "``NOT c`` is unsatisfiable", ``equivalent(a, b)`` is
``valid(a ⇔ b)``, ``implies(a, b)`` is ``valid(NOT a OR b)``, ``disjoint``
is ``valid(NOT (a AND b))`` and ``partitions(parent, parts)`` is "pairwise
disjoint, and ``OR`` of the parts ⇔ ``parent``". Each answer is a
:class:`Result`: a :class:`Proof` (z3 found the negated property
unsatisfiable) or a counterexample the evaluator has confirmed; for
``satisfiable``, a confirmed witness or a proof that there is none.

Clauses may be conditions or predictions, and a query may mix them: a
condition reads the observation before the action, a prediction the
(before, after) pair, and the example is then a pair.

>>> from sbl_rules import And, Condition
>>> red = Condition("RedWall", ">", 100)
>>> equivalent(And(red, Condition("RedWall", ">", 50)), red).holds
True
>>> satisfiable(And(red, Condition("RedWall", "<", 50))).holds
False
"""

from __future__ import annotations

import builtins
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from sbl_rules import Clause

from .formula import Formula, Holds, Neg, disjointness, equivalence, implication, partition
from .solver import decide, solver_version
from .witness import Example, describe, example_json

__all__ = [
    "Proof",
    "Result",
    "disjoint",
    "equivalent",
    "implies",
    "partitions",
    "prove",
    "satisfiable",
    "valid",
]


@dataclass(frozen=True, slots=True)
class Proof:
    """A proof: the solver found the negation of the property unsatisfiable.

    Attributes:
        solver: the decision procedure, e.g. ``z3 4.13.0``.
        refuted: what was shown not to exist, e.g. ``an observation on which the property fails``.
    """

    solver: str
    refuted: str


@dataclass(frozen=True, slots=True)
class Result:
    """The answer to one query: a proof or a confirmed counterexample (or witness).

    Attributes:
        holds: whether the property holds.
        property: the query, e.g. ``"equivalent"``.
        clauses: the clauses it is about, in the order given.
        proof: when the property holds (for ``satisfiable``: when it does not).
        counterexample: an observation (or pair) refuting the property.
        witness: for ``satisfiable``, an observation (or pair) satisfying the clause.
        names: every name the clauses read, to show absent ones in examples.
    """

    holds: bool
    property: str
    clauses: tuple[Clause, ...]
    proof: Proof | None = None
    counterexample: Example | None = None
    witness: Example | None = None
    names: frozenset[str] = frozenset()

    @builtins.property
    def example(self) -> Example | None:
        """The counterexample or the witness, whichever there is."""
        return self.counterexample if self.counterexample is not None else self.witness

    def statement(self) -> str:
        """The property in the notation, e.g. ``(RedWall, >, 100) ≡ (RedWall, >, 50)``."""
        texts = [str(c) for c in self.clauses]
        if self.property in _INFIX:
            return f" {_INFIX[self.property]} ".join(texts)
        if self.property == "partitions":
            return f"{texts[0]} is partitioned by " + "; ".join(texts[1:])
        return f"{self.property}: " + "; ".join(texts)

    def describe(self) -> str:
        """``proved``, ``unsatisfiable``, or ``witness:``/``counterexample:`` and the example indented."""
        example = self.example
        if example is None:
            return "proved" if self.holds else "unsatisfiable"
        heading = "witness:" if self.witness is not None else "counterexample:"
        lines = describe(example, sorted(self.names)).splitlines()
        return "\n".join([heading, *(f"  {line}" for line in lines)])

    def as_dict(self) -> dict[str, object]:
        """A JSON-ready summary: property, holds, clauses (in the notation) and the proof or example."""
        data: dict[str, object] = {"property": self.property, "holds": self.holds}
        data["clauses"] = [str(c) for c in self.clauses]
        if self.proof is not None:
            data["proof"] = {"solver": self.proof.solver, "refuted": self.proof.refuted}
        if self.counterexample is not None:
            data["counterexample"] = example_json(self.counterexample, sorted(self.names))
        if self.witness is not None:
            data["witness"] = example_json(self.witness, sorted(self.names))
        return data


_INFIX = {"equivalent": "≡", "implies": "⇒", "disjoint": "disjoint from"}


def _world(pair: bool) -> str:
    return "a (before, after) pair" if pair else "an observation"


def _sensors(sensors: Iterable[str]) -> frozenset[str]:
    return frozenset(sensors)


def prove(formula: Formula, property: str, clauses: Sequence[Clause], sensors: Iterable[str] = ()) -> Result:
    """Prove ``formula`` valid, or refute it with a confirmed counterexample."""
    decision = decide(Neg(formula), _sensors(sensors))
    if decision.satisfiable:
        return Result(False, property, tuple(clauses), counterexample=decision.example, names=decision.names)
    proof = Proof(solver_version(), f"{_world(decision.pair)} on which the property fails")
    return Result(True, property, tuple(clauses), proof=proof, names=decision.names)


def satisfiable(clause: Clause, *, sensors: Iterable[str] = ()) -> Result:
    """Whether some observation (pair, for predictions) satisfies ``clause``, with a witness."""
    decision = decide(Holds(clause), _sensors(sensors))
    if decision.satisfiable:
        return Result(True, "satisfiable", (clause,), witness=decision.example, names=decision.names)
    proof = Proof(solver_version(), f"{_world(decision.pair)} satisfying the clause")
    return Result(False, "satisfiable", (clause,), proof=proof, names=decision.names)


def valid(clause: Clause, *, sensors: Iterable[str] = ()) -> Result:
    """Whether ``clause`` holds on every observation (pair, for predictions)."""
    return prove(Holds(clause), "valid", (clause,), sensors)


def equivalent(left: Clause, right: Clause, *, sensors: Iterable[str] = ()) -> Result:
    """Whether ``left`` and ``right`` hold on exactly the same observations."""
    return prove(equivalence(left, right), "equivalent", (left, right), sensors)


def implies(premise: Clause, conclusion: Clause, *, sensors: Iterable[str] = ()) -> Result:
    """Whether ``conclusion`` holds wherever ``premise`` does."""
    return prove(implication(premise, conclusion), "implies", (premise, conclusion), sensors)


def disjoint(left: Clause, right: Clause, *, sensors: Iterable[str] = ()) -> Result:
    """Whether ``left`` and ``right`` never hold together."""
    return prove(disjointness(left, right), "disjoint", (left, right), sensors)


def partitions(parent: Clause, parts: Sequence[Clause], *, sensors: Iterable[str] = ()) -> Result:
    """Whether ``parts`` are pairwise disjoint and their union is equivalent to ``parent``."""
    return prove(partition(parent, tuple(parts)), "partitions", (parent, *parts), sensors)
