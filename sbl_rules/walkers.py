"""Transformations of clauses: negation normal form, negation, substitution.

Every walker is iterative (an explicit stack with a memo keyed by node
identity), so clauses nested up to :data:`~sbl_rules.ast.MAX_DEPTH` deep are
transformed without a ``RecursionError``. They are purely syntactic and rely on
one fact of the semantics: every operator has an exact complement
(``NOT (F, op, v)`` is ``(F, complement(op), v)``), so negation can always be
pushed into the atoms.

>>> from sbl_rules import And, Condition, Not, Or, Prediction
>>> p1, p2 = Prediction("RedWall", ">"), Prediction("WhiteFloor", "~")
>>> print(nnf(Not(Or(p1, Not(p2)))))
(RedWall, <=) AND (WhiteFloor, ~)
"""

from __future__ import annotations

from collections.abc import Callable

from .ast import FALSE, TRUE, And, Atom, Clause, Constant, Not, Or

__all__ = ["conjuncts", "disjuncts", "negate", "nnf", "substitute", "transform"]


def transform(clause: Clause, leaf: Callable[[Clause, bool], Clause]) -> Clause:
    """Rebuild ``clause`` in negation normal form, mapping each leaf through ``leaf``.

    ``leaf(node, negated)`` receives each atom or constant with the parity of
    the negations above it and returns its replacement; connectives are
    rebuilt with De Morgan's laws, so no ``Not`` remains above a compound node.
    """
    done: dict[tuple[int, bool], Clause] = {}
    stack: list[tuple[Clause, bool, bool]] = [(clause, False, False)]
    while stack:
        node, negated, expanded = stack.pop()
        key = (id(node), negated)
        if key in done:
            continue
        if isinstance(node, (Atom, Constant)):
            done[key] = leaf(node, negated)
        elif isinstance(node, Not):
            child = (id(node.arg), not negated)
            if child in done:
                done[key] = done[child]
            else:
                stack.append((node, negated, True))
                stack.append((node.arg, not negated, False))
        elif not expanded:
            stack.append((node, negated, True))
            stack.extend((arg, negated, False) for arg in node.args)
        else:
            parts = [done[(id(arg), negated)] for arg in node.args]
            conjunctive = isinstance(node, And) != negated
            done[key] = And(*parts) if conjunctive else Or(*parts)
    return done[(id(clause), False)]


def _complement_leaf(node: Clause, negated: bool) -> Clause:
    if not negated:
        return node
    if isinstance(node, Constant):
        return FALSE if node.truth else TRUE
    return node.negated  # type: ignore[attr-defined,no-any-return]


def nnf(clause: Clause) -> Clause:
    """Negation normal form with negations pushed into the atoms' operators.

    The result has no ``Not`` at all: ``NOT (F, op, v)`` becomes
    ``(F, complement(op), v)``. It is equivalent to ``clause`` on every
    observation (see ``docs/semantics.md``).
    """
    return transform(clause, _complement_leaf)


def negate(clause: Clause) -> Clause:
    """The complement of ``clause`` in negation normal form: ``nnf(Not(clause))``."""
    return nnf(Not(clause))


def substitute(clause: Clause, mapping: dict[Clause, Clause]) -> Clause:
    """Replace every occurrence of each key of ``mapping`` (atoms or subclauses).

    Substitution happens top-down: a replaced subclause is not searched
    further. Negations are kept as they are (the result is not in NNF).
    """
    done: dict[int, Clause] = {}
    stack: list[tuple[Clause, bool]] = [(clause, False)]
    while stack:
        node, expanded = stack.pop()
        if id(node) in done:
            continue
        if node in mapping:
            done[id(node)] = mapping[node]
        elif not node.args:
            done[id(node)] = node
        elif not expanded:
            stack.append((node, True))
            stack.extend((arg, False) for arg in node.args)
        else:
            done[id(node)] = node.func(*(done[id(arg)] for arg in node.args))
    return done[id(clause)]


def conjuncts(clause: Clause) -> tuple[Clause, ...]:
    """The arguments of a conjunction, ``()`` for ``TRUE``, else ``(clause,)``."""
    if isinstance(clause, And):
        return clause.args
    return () if clause is TRUE else (clause,)


def disjuncts(clause: Clause) -> tuple[Clause, ...]:
    """The arguments of a disjunction, ``()`` for ``FALSE``, else ``(clause,)``."""
    if isinstance(clause, Or):
        return clause.args
    return () if clause is FALSE else (clause,)
