"""Transformations of clauses: negation normal form, negation, substitution, simplification.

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
from fractions import Fraction

from .ast import FALSE, TRUE, And, Atom, Clause, Condition, Constant, Not, Or

__all__ = ["conjuncts", "disjuncts", "negate", "nnf", "normalise", "simplify", "substitute", "transform"]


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


def simplify(clause: Clause) -> Clause:
    """An equivalent clause with redundant parts removed, bottom-up and iteratively.

    At each ``AND`` (dually ``OR``) node, until nothing changes:

    * ``x AND NOT x`` is ``FALSE`` (``x OR NOT x`` is ``TRUE``), for any subclause ``x``;
    * literals (atoms and negated atoms) on one feature are compared through
      the operators' meaning: a conjunct implied by another is dropped
      (``(Red, >, 100) AND (Red, >, 50)`` is ``(Red, >, 100)``), two that
      exclude each other make ``FALSE`` (``(Red, >, 100) AND (Red, <, 50)``),
      and an absent feature has every attribute 0, so ``(Red, ~, 0) AND
      (Red, >, 5)`` is ``FALSE`` and ``(Red, %, 0) AND (Red, >, 5)`` is
      ``(Red, >, 5)``;
    * absorption: ``a AND (a OR b)`` is ``a``, also when ``a`` implies a
      disjunct; ``(a OR b) AND (a OR b OR c)`` is ``a OR b``.

    Negations are kept where they are (use :func:`normalise` for negation
    normal form as well). The rules are sound for every observation, but not
    complete: the prover decides equivalence, this only tidies. Literals are
    compared pairwise only in groups of up to 48 a feature, so wide clauses
    stay fast.

    >>> from sbl_rules import And, Condition
    >>> red = Condition("RedWall", ">", 100)
    >>> simplify(And(red, Condition("RedWall", ">", 50))) == red
    True
    """
    done: dict[int, Clause] = {}
    stack: list[tuple[Clause, bool]] = [(clause, False)]
    while stack:
        node, expanded = stack.pop()
        if id(node) in done:
            continue
        if not node.args:
            done[id(node)] = node
        elif not expanded:
            stack.append((node, True))
            stack.extend((arg, False) for arg in node.args if id(arg) not in done)
        elif isinstance(node, Not):
            done[id(node)] = Not(done[id(node.arg)])
        else:
            done[id(node)] = _simplify_junction(isinstance(node, And), [done[id(arg)] for arg in node.args])
    return done[id(clause)]


def normalise(clause: Clause) -> Clause:
    """Negation normal form, then :func:`simplify`: the form a complement is printed in.

    ``normalise(Not(Or(p1, Not(p2))))`` is ``NOT p1 AND p2`` with ``¬p1`` written
    with the complemented operator, as the paper prints Rule 3.
    """
    return simplify(nnf(clause))


_PAIRWISE_LIMIT = 48
"""Literals of one feature (and compound args) compared pairwise at one junction, at most.

Larger groups are left as they are, which keeps :func:`simplify` near-linear on
wide clauses; the result is still equivalent, only less simplified.
"""


def _simplify_junction(conjunctive: bool, args: list[Clause]) -> Clause:
    kind = And if conjunctive else Or
    node = kind(*args)
    while isinstance(node, kind):
        reduced = _reduce(conjunctive, node.args)
        if reduced is None:
            return node
        node = kind(*reduced) if isinstance(reduced, list) else reduced
    return node


def _literal(node: Clause) -> Atom | None:
    if isinstance(node, Atom):
        return node
    if isinstance(node, Not) and isinstance(node.arg, Atom):
        return node.arg.negated  # type: ignore[attr-defined,no-any-return]
    return None


def _reduce(conjunctive: bool, args: tuple[Clause, ...]) -> list[Clause] | Clause | None:
    """One round of the rules at a junction: the kept args, the absorbing constant, or None if unchanged."""
    zero = FALSE if conjunctive else TRUE
    present = set(args)
    if any(_contradicts(conjunctive, a, present) for a in args):
        return zero
    literals = {i: lit for i, a in enumerate(args) if (lit := _literal(a)) is not None}
    dropped = _redundant_literals(conjunctive, args, literals)
    if dropped is None:
        return zero
    dropped |= _absorbed(conjunctive, args, literals, present)
    if not dropped:
        return None
    return [a for i, a in enumerate(args) if i not in dropped]


def _contradicts(conjunctive: bool, arg: Clause, present: set[Clause]) -> bool:
    """``arg`` is the complement of the other args, or of some of them: ``x AND NOT x``."""
    if not isinstance(arg, Not):
        return False
    inner = arg.arg
    if inner in present:
        return True
    if isinstance(inner, And if conjunctive else Or):
        return all(x in present for x in inner.args)
    if isinstance(inner, Or if conjunctive else And):
        return any(x in present for x in inner.args)
    return False


def _redundant_literals(conjunctive: bool, args: tuple[Clause, ...], literals: dict[int, Atom]) -> set[int] | None:
    """Indices of literals implied by (dually: implying) another; None when two clash."""
    groups: dict[tuple[type, str], list[int]] = {}
    for i, lit in literals.items():
        groups.setdefault((type(lit), lit.feature), []).append(i)
    dropped: set[int] = set()
    for members in groups.values():
        if len(members) > _PAIRWISE_LIMIT:
            continue
        kept: list[int] = []
        for i in sorted(members, key=lambda i: (isinstance(args[i], Not), i)):
            a = literals[i]
            for j in kept:
                b = literals[j]
                if _atom_implies(a, b.negated) if conjunctive else _atom_implies(a.negated, b):  # type: ignore[attr-defined]
                    return None
            if any(_atom_implies(literals[j], a) if conjunctive else _atom_implies(a, literals[j]) for j in kept):
                dropped.add(i)
                continue
            weaker = [j for j in kept if _atom_implies(*((a, literals[j]) if conjunctive else (literals[j], a)))]
            dropped.update(weaker)
            kept = [j for j in kept if j not in weaker] + [i]
    return dropped


def _absorbed(conjunctive: bool, args: tuple[Clause, ...], literals: dict[int, Atom], present: set[Clause]) -> set[int]:
    """Indices of compound args absorbed by another arg (``a AND (a OR b)`` is ``a``)."""
    dual = Or if conjunctive else And
    inner = {i: set(a.args) for i, a in enumerate(args) if isinstance(a, dual)}
    by_feature: dict[tuple[type, str], list[Atom]] = {}
    for lit in literals.values():
        by_feature.setdefault((type(lit), lit.feature), []).append(lit)
    dropped: set[int] = set()
    for i, parts in inner.items():
        if parts & present:
            dropped.add(i)
            continue
        for part in parts:
            inner_literal = _literal(part)
            if inner_literal is None:
                continue
            others = by_feature.get((type(inner_literal), inner_literal.feature), [])[:_PAIRWISE_LIMIT]
            pairs = ((o, inner_literal) if conjunctive else (inner_literal, o) for o in others)
            if any(_atom_implies(*pair) for pair in pairs):
                dropped.add(i)
                break
    compounds = [i for i in inner if i not in dropped]
    if len(compounds) > _PAIRWISE_LIMIT:
        return dropped
    for i in compounds:
        if any(j != i and j not in dropped and inner[j] < inner[i] for j in compounds):
            dropped.add(i)
    return dropped


_TESTS = {
    "<": lambda t, v: t < v,
    "<=": lambda t, v: t <= v,
    "=": lambda t, v: t == v,
    "!=": lambda t, v: t != v,
    ">=": lambda t, v: t >= v,
    ">": lambda t, v: t > v,
}


def _relation_implies(first: tuple[str, Fraction], second: tuple[str, Fraction]) -> bool:
    """Whether ``t r1 v1`` implies ``t r2 v2`` for every real ``t``.

    Both sides are constant between and beyond the two thresholds, so testing
    the thresholds, the point between them and one point beyond each is exact.
    """
    (r1, v1), (r2, v2) = first, second
    low, high = min(v1, v2), max(v1, v2)
    points = (low - 1, low, (low + high) / 2, high, high + 1)
    return all(_TESTS[r2](t, v2) for t in points if _TESTS[r1](t, v1))


def _zero_satisfies(atom: Atom) -> bool:
    return _TESTS[atom.op.relation](0, atom.value)  # type: ignore[index]


def _atom_implies(a: Atom, b: Atom) -> bool:
    """Whether literal ``a`` implies literal ``b`` (same atom type and feature), soundly.

    Attributes of one feature are treated as independent reals, except that an
    absent feature has them all 0. A prediction without a value compares the
    attribute after the action with the one before, so only such predictions of
    one family are compared with each other.
    """
    if a == b:
        return True
    if a.op.is_presence and b.op.is_presence:
        return False
    valued = isinstance(a, Condition) or a.value is not None
    other_valued = isinstance(b, Condition) or b.value is not None
    if a.op.is_presence:
        return a.op.value == "~" and other_valued and _zero_satisfies(b)
    if b.op.is_presence:
        return b.op.value == "%" and valued and not _zero_satisfies(a)
    if a.op.family != b.op.family or valued != other_valued:
        return False
    first = (a.op.relation, Fraction(a.value or 0))
    second = (b.op.relation, Fraction(b.value or 0))
    return _relation_implies(first, second)  # type: ignore[arg-type]
