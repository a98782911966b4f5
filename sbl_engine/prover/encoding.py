"""The z3 encoding of clauses under the operators' numeric meaning.

Each name ``F`` read by a formula becomes, in each observation it is read in
(``before``; and ``after`` for predictions), a Boolean ``present`` and the
reals ``size``, ``x`` and ``y`` it is compared on, with the world constraint
that an absent name has all its attributes 0 (the convention of
:mod:`sbl_engine.semantics` that makes every complement exact).

What a name *is* is not written in a clause. A name declared a sensor has
``x = y = 0`` and any reading as its ``size``. Any other name may be a visual
feature (``size >= 0``, any centroid) or a sensor (``x = y = 0``): the
encoding allows exactly those two, ``size >= 0 or (x = 0 and y = 0)``, so a
proof holds on every observation the evaluator accepts, and every model is an
observation. The assumption literal :attr:`Encoding.prefer` adds ``size >= 0``
for those names; the solver tries it first, so witnesses are visual features
unless only a (negative) sensor reading will do.

Terms are built through z3's C API (``z3core``) rather than its operator
overloads, iteratively and with a memo by node and by atom, because that is
20 to 40 times faster and no clause depth can overflow Python's stack. z3's
own printing and simplification recurse; nothing here calls them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

import z3
from z3 import z3core

from sbl_rules import Atom, Clause, Condition, Constant, Not, Prediction
from sbl_rules.ast import And

from .formula import AllOf, Formula, Holds, Neg, Same

__all__ = [
    "AFTER",
    "ATTRIBUTES",
    "BEFORE",
    "Encoder",
    "Encoding",
    "compare",
    "conjunction",
    "disjunction",
    "encode",
    "implies",
    "is_integer",
    "negation",
    "rational",
]

BEFORE = "before"
AFTER = "after"
ATTRIBUTES = ("size", "x", "y")

_CTX = z3.main_ctx()
_REF = _CTX.ref()
_REAL = z3core.Z3_mk_real_sort(_REF)
_BOOL = z3core.Z3_mk_bool_sort(_REF)
_VARS: dict[str, z3.ExprRef] = {}
_NUMERALS: dict[Fraction, z3.ArithRef] = {}


def _wrap_bool(ast: object) -> z3.BoolRef:
    return z3.BoolRef(ast, _CTX)


def _variable(name: str, sort: object) -> z3.ExprRef:
    ref = _VARS.get(name)
    if ref is None:
        ast = z3core.Z3_mk_const(_REF, z3core.Z3_mk_string_symbol(_REF, name), sort)
        ref = _wrap_bool(ast) if sort is _BOOL else z3.ArithRef(ast, _CTX)
        _VARS[name] = ref
    return ref


def rational(value: int | float) -> Fraction:
    """The exact rational value of a number (a float's binary value, as Python compares it)."""
    return Fraction(value)


def _numeral(value: Fraction) -> z3.ArithRef:
    ref = _NUMERALS.get(value)
    if ref is None:
        text = str(value.numerator) if value.denominator == 1 else f"{value.numerator}/{value.denominator}"
        ref = z3.ArithRef(z3core.Z3_mk_numeral(_REF, text, _REAL), _CTX)
        if len(_NUMERALS) < 100_000:
            _NUMERALS[value] = ref
    return ref


_ZERO = _numeral(Fraction(0))
_TRUE = _wrap_bool(z3core.Z3_mk_true(_REF))
_FALSE = _wrap_bool(z3core.Z3_mk_false(_REF))


def _nary(make: object, empty: z3.BoolRef, terms: list[z3.BoolRef]) -> z3.BoolRef:
    if not terms:
        return empty
    if len(terms) == 1:
        return terms[0]
    array = (z3.Ast * len(terms))(*(t.as_ast() for t in terms))
    return _wrap_bool(make(_REF, len(terms), array))  # type: ignore[operator]


def conjunction(terms: list[z3.BoolRef]) -> z3.BoolRef:
    """``AND`` of z3 terms (``true`` of none)."""
    return _nary(z3core.Z3_mk_and, _TRUE, terms)


def disjunction(terms: list[z3.BoolRef]) -> z3.BoolRef:
    """``OR`` of z3 terms (``false`` of none)."""
    return _nary(z3core.Z3_mk_or, _FALSE, terms)


def negation(term: z3.BoolRef) -> z3.BoolRef:
    """``NOT`` of a z3 term."""
    return _wrap_bool(z3core.Z3_mk_not(_REF, term.as_ast()))


def _binary(make: object, left: z3.ExprRef, right: z3.ExprRef) -> z3.BoolRef:
    return _wrap_bool(make(_REF, left.as_ast(), right.as_ast()))  # type: ignore[operator]


def compare(relation: str, left: z3.ExprRef, right: z3.ExprRef) -> z3.BoolRef:
    """``left relation right`` for a relation of :data:`sbl_rules.ops.RELATIONS`."""
    if relation == "!=":
        return negation(_binary(z3core.Z3_mk_eq, left, right))
    return _binary(_COMPARE[relation], left, right)


_COMPARE = {
    "<": z3core.Z3_mk_lt,
    "<=": z3core.Z3_mk_le,
    "=": z3core.Z3_mk_eq,
    ">=": z3core.Z3_mk_ge,
    ">": z3core.Z3_mk_gt,
}


def implies(premise: z3.BoolRef, conclusion: z3.BoolRef) -> z3.BoolRef:
    """``premise → conclusion`` of z3 terms."""
    return _binary(z3core.Z3_mk_implies, premise, conclusion)


def is_integer(term: z3.ArithRef) -> z3.BoolRef:
    """The real term has an integer value."""
    return _wrap_bool(z3core.Z3_mk_is_int(_REF, term.as_ast()))


@dataclass
class Encoding:
    """One formula in z3: the goal, the world constraints and the variables read.

    Attributes:
        goal: the formula's term.
        world: the constraints every observation satisfies (absent names are 0, ...).
        prefer: assumption literal under which default names are visual features.
        presence: ``(name, copy)`` to its ``present`` variable, for every name read.
        numbers: ``(name, copy, attribute)`` to its real variable, for those compared.
        sensors: the names declared sensors.
        pair: True when the formula reads predictions, so a model is a (before, after) pair.
    """

    goal: z3.BoolRef
    world: list[z3.BoolRef]
    prefer: z3.BoolRef
    presence: dict[tuple[str, str], z3.BoolRef]
    numbers: dict[tuple[str, str, str], z3.ArithRef]
    sensors: frozenset[str]
    pair: bool

    @property
    def names(self) -> frozenset[str]:
        """Every name the formula reads."""
        return frozenset(name for name, _ in self.presence)


@dataclass
class Encoder:
    """Builds z3 terms for clauses and formulas, each atom once (see the module docstring)."""

    sensors: frozenset[str] = frozenset()
    presence: dict[tuple[str, str], z3.BoolRef] = field(default_factory=dict)
    numbers: dict[tuple[str, str, str], z3.ArithRef] = field(default_factory=dict)
    _atoms: dict[Atom, z3.BoolRef] = field(default_factory=dict)
    _nodes: dict[int, tuple[Clause, z3.BoolRef]] = field(default_factory=dict)
    pair: bool = False

    def _present(self, name: str, copy: str) -> z3.BoolRef:
        key = (name, copy)
        ref = self.presence.get(key)
        if ref is None:
            ref = self.presence[key] = _variable(f"{name}!{copy}!present", _BOOL)  # type: ignore[assignment]
        return ref  # type: ignore[return-value]

    def _attribute(self, name: str, copy: str, family: str) -> z3.ArithRef:
        self._present(name, copy)
        if family != "size" and name in self.sensors:
            return _ZERO
        key = (name, copy, family)
        ref = self.numbers.get(key)
        if ref is None:
            ref = self.numbers[key] = _variable(f"{name}!{copy}!{family}", _REAL)  # type: ignore[assignment]
        return ref  # type: ignore[return-value]

    def _atom(self, atom: Atom) -> z3.BoolRef:
        cached = self._atoms.get(atom)
        if cached is not None:
            return cached
        op = atom.op
        copy = AFTER if isinstance(atom, Prediction) else BEFORE
        if op.is_presence:
            term = self._present(atom.feature, copy)
            if op.value == "~":
                term = negation(term)
        else:
            now = self._attribute(atom.feature, copy, op.family)
            if isinstance(atom, Condition) or atom.value is not None:
                reference = _numeral(rational(atom.value))  # type: ignore[arg-type]
            else:
                reference = self._attribute(atom.feature, BEFORE, op.family)
            term = compare(op.relation, now, reference)  # type: ignore[arg-type]
        if isinstance(atom, Prediction):
            self.pair = True
        self._atoms[atom] = term
        return term

    def clause(self, root: Clause) -> z3.BoolRef:
        """The z3 term of ``root``, built bottom-up without recursion."""
        nodes = self._nodes
        stack: list[tuple[Clause, bool]] = [(root, False)]
        while stack:
            node, expanded = stack.pop()
            if id(node) in nodes:
                continue
            if isinstance(node, Atom):
                nodes[id(node)] = (node, self._atom(node))
            elif isinstance(node, Constant):
                nodes[id(node)] = (node, _TRUE if node.truth else _FALSE)
            elif not expanded:
                stack.append((node, True))
                stack.extend((arg, False) for arg in node.args if id(arg) not in nodes)
            else:
                terms = [nodes[id(arg)][1] for arg in node.args]
                if isinstance(node, Not):
                    term = negation(terms[0])
                elif isinstance(node, And):
                    term = conjunction(terms)
                else:
                    term = disjunction(terms)
                nodes[id(node)] = (node, term)
        return nodes[id(root)][1]

    def formula(self, formula: Formula) -> z3.BoolRef:
        """The z3 term of a property over clauses (formulas are shallow)."""
        if isinstance(formula, Holds):
            return self.clause(formula.clause)
        if isinstance(formula, Neg):
            return negation(self.formula(formula.arg))
        if isinstance(formula, Same):
            return _binary(z3core.Z3_mk_iff, self.formula(formula.left), self.formula(formula.right))
        terms = [self.formula(arg) for arg in formula.args]
        return conjunction(terms) if isinstance(formula, AllOf) else disjunction(terms)

    def world(self, prefer: z3.BoolRef) -> list[z3.BoolRef]:
        """The constraints on every name read so far (see the module docstring)."""
        constraints: list[z3.BoolRef] = []
        for name, copy in self.presence:
            read = tuple(a for a in ATTRIBUTES if (name, copy, a) in self.numbers)
            constraints.extend(_name_constraints(name, copy, read, name in self.sensors, prefer))
        return constraints


_WORLD: dict[tuple[str, str, tuple[str, ...], bool], list[z3.BoolRef]] = {}


def _name_constraints(
    name: str, copy: str, read: tuple[str, ...], sensor: bool, prefer: z3.BoolRef
) -> list[z3.BoolRef]:
    """The world constraints of one name in one copy, built once per shape (z3 terms are immutable)."""
    key = (name, copy, read, sensor)
    cached = _WORLD.get(key)
    if cached is not None:
        return cached
    absent = negation(_variable(f"{name}!{copy}!present", _BOOL))  # type: ignore[arg-type]
    attrs = {a: _variable(f"{name}!{copy}!{a}", _REAL) for a in read if not (sensor and a != "size")}
    constraints = [implies(absent, compare("=", ref, _ZERO)) for ref in attrs.values()]
    size = attrs.get("size")
    if not sensor and size is not None:
        constraints.append(implies(prefer, compare(">=", size, _ZERO)))
        centroid = [compare("=", ref, _ZERO) for a, ref in attrs.items() if a != "size"]
        if centroid:
            constraints.append(implies(compare("<", size, _ZERO), conjunction(centroid)))  # type: ignore[arg-type]
    if len(_WORLD) < 100_000:
        _WORLD[key] = constraints
    return constraints


_PREFER = _variable("sbl!prefer_visual_features", _BOOL)


def encode(formula: Formula, sensors: frozenset[str] = frozenset()) -> Encoding:
    """Encode ``formula`` with its world constraints; ``sensors`` names the declared sensors."""
    encoder = Encoder(frozenset(sensors))
    goal = encoder.formula(formula)
    prefer: z3.BoolRef = _PREFER  # type: ignore[assignment]
    return Encoding(
        goal=goal,
        world=encoder.world(prefer),
        prefer=prefer,
        presence=encoder.presence,
        numbers=encoder.numbers,
        sensors=encoder.sensors,
        pair=encoder.pair,
    )
