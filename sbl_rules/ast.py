"""The clause AST: conditions, predictions and the connectives over them.

Nodes are immutable, slotted and hashable. Every node caches a deterministic
64-bit structural hash (the same in every process, so sets of clauses iterate
in the same order from run to run) and a canonical sort key. Compound nodes are
only built through smart constructors that normalise on construction:

* ``And()`` is ``TRUE``, ``And(x)`` is ``x``; nested ``And`` are flattened,
  ``TRUE`` is dropped, ``FALSE`` absorbs, duplicates are removed and the
  arguments are put in canonical order (``Or`` dually);
* ``Not(Not(x))`` is ``x``, ``Not(TRUE)`` is ``FALSE``.

Equality is structural and iterative, so clauses nested tens of thousands deep
compare without a ``RecursionError``; nesting beyond :data:`MAX_DEPTH` is
refused with :class:`~sbl_rules.errors.ClauseDepthError`.

>>> red = Condition("RedWall", "%")
>>> floor = Condition("WhiteFloor", "%")
>>> And(floor, And(red, TRUE)) == And(red, floor)
True
>>> Not(Not(red)) is red
True
"""

from __future__ import annotations

import hashlib
import math
import re
from collections.abc import Iterator
from typing import ClassVar, Literal

from .errors import ClauseDepthError, ClauseKindError, ModelError
from .ops import Op, parse_op

__all__ = [
    "FALSE",
    "MAX_DEPTH",
    "TRUE",
    "And",
    "Atom",
    "Clause",
    "Condition",
    "Constant",
    "Kind",
    "Not",
    "Or",
    "Prediction",
    "Value",
    "check_name",
    "iter_nodes",
]

MAX_DEPTH = 20_000
"""The deepest clause accepted (a lone atom has depth 1)."""

Value = int | float
Kind = Literal["condition", "prediction"]

_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
_RESERVED = frozenset({"AND", "OR", "NOT", "TRUE", "FALSE", "RULE", "ABSTRACT"})
_VALID_NAMES: set[str] = set()
"""Names already found valid: the planner builds many observations of the same few names."""
_VALID_NAMES_KEPT = 1 << 16
"""The most names remembered, so that a stream of new names cannot grow the set without bound."""
_MASK = (1 << 63) - 1
_PRIME = 0x100000001B3


def check_name(name: object, what: str = "feature") -> str:
    """Return ``name`` if it is a valid feature, sensor or action name.

    Names are identifiers (letters, digits, underscores, not starting with a
    digit) other than the notation's keywords.

    Raises:
        ModelError: the name is not a string, not an identifier or reserved.
    """
    if type(name) is str and name in _VALID_NAMES:
        return name
    if not isinstance(name, str) or not _NAME.match(name):
        raise ModelError(f"invalid {what} name {name!r}: expected an identifier such as RedWall")
    if name.upper() in _RESERVED:
        raise ModelError(f"invalid {what} name {name!r}: it is a keyword of the notation")
    if type(name) is str and len(_VALID_NAMES) < _VALID_NAMES_KEPT:
        _VALID_NAMES.add(name)
    return name


def _check_value(value: object) -> Value:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ModelError(f"invalid comparison value {value!r}: expected a number")
    if isinstance(value, float) and not math.isfinite(value):
        raise ModelError(f"invalid comparison value {value!r}: must be finite")
    return value


def _digest(text: str) -> int:
    return int.from_bytes(hashlib.blake2b(text.encode(), digest_size=8).digest(), "big") & _MASK


def _mix(seed: int, parts: Iterator[int]) -> int:
    h = seed
    for part in parts:
        h = ((h ^ part) * _PRIME) & _MASK
    return h


class Clause:
    """Base of every clause node. Not instantiated directly."""

    __slots__ = ("_depth", "_hash", "_key", "_kind")
    _hash: int
    _key: tuple[tuple[str, int, tuple[float, ...]], int, int]
    _kind: Kind | None
    _depth: int

    args: tuple[Clause, ...]

    @property
    def kind(self) -> Kind | None:
        """``"condition"``, ``"prediction"``, or ``None`` for ``TRUE`` and ``FALSE``."""
        return self._kind

    @property
    def depth(self) -> int:
        """Nesting depth: 1 for an atom or a constant."""
        return self._depth

    @property
    def sort_key(self) -> tuple[tuple[str, int, tuple[float, ...]], int, int]:
        """The canonical, process-independent order key of this node."""
        return self._key

    @property
    def func(self) -> type[Clause]:
        """The constructor that rebuilds this node: ``x == x.func(*x.args)``."""
        return type(self)

    def __hash__(self) -> int:
        return self._hash

    def __eq__(self, other: object) -> bool:
        if self is other:
            return True
        if not isinstance(other, Clause):
            return NotImplemented
        return _equal(self, other)

    def __ne__(self, other: object) -> bool:
        result = self.__eq__(other)
        return result if result is NotImplemented else not result

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError(f"{type(self).__name__} is immutable")

    def __delattr__(self, name: str) -> None:
        raise AttributeError(f"{type(self).__name__} is immutable")

    def __copy__(self) -> Clause:
        return self

    def __deepcopy__(self, memo: object) -> Clause:
        return self

    def __str__(self) -> str:
        from .notation import format_clause

        return format_clause(self)

    def __repr__(self) -> str:
        if self._depth > 50:
            return f"<{type(self).__name__} of depth {self._depth}>"
        return f"{type(self).__name__}({', '.join(map(repr, self.args))})"

    def atoms(self) -> Iterator[Atom]:
        """Every atom occurrence in the clause, left to right (iterative)."""
        for node in iter_nodes(self):
            if isinstance(node, Atom):
                yield node

    def features(self) -> frozenset[str]:
        """The names of the features this clause mentions."""
        return frozenset(atom.feature for atom in self.atoms())


def _init(node: Clause, h: int, key: tuple, kind: Kind | None, depth: int) -> None:
    if depth > MAX_DEPTH:
        raise ClauseDepthError(f"clause nested {depth} deep: the limit is {MAX_DEPTH}")
    object.__setattr__(node, "_hash", h)
    object.__setattr__(node, "_key", key)
    object.__setattr__(node, "_kind", kind)
    object.__setattr__(node, "_depth", depth)


def _equal(a: Clause, b: Clause) -> bool:
    stack = [(a, b)]
    while stack:
        x, y = stack.pop()
        if x is y:
            continue
        if type(x) is not type(y) or x._hash != y._hash:
            return False
        if isinstance(x, Atom):
            if x._fields() != y._fields():  # type: ignore[attr-defined]
                return False
            continue
        if len(x.args) != len(y.args):
            return False
        stack.extend(zip(x.args, y.args, strict=True))
    return True


def iter_nodes(clause: Clause) -> Iterator[Clause]:
    """Every node of ``clause`` in pre-order, left to right, without recursion."""
    stack = [clause]
    while stack:
        node = stack.pop()
        yield node
        stack.extend(reversed(node.args))


class Atom(Clause):
    """An atom: a :class:`Condition` or a :class:`Prediction`."""

    __slots__ = ("feature", "op", "value")
    feature: str
    op: Op
    value: Value | None
    _KIND: ClassVar[Kind]
    _RANK: ClassVar[int]

    args: tuple[Clause, ...] = ()

    def _setup(self, feature: object, op: Op, value: Value | None) -> None:
        object.__setattr__(self, "feature", check_name(feature))
        object.__setattr__(self, "op", op)
        object.__setattr__(self, "value", value)
        vkey: tuple[float, ...] = () if value is None else (float(value),)
        text = f"{self._KIND}|{feature}|{op.value}|{value!r}"
        atom_key = (self.feature, self.op.rank, vkey)
        h = _digest(text)
        _init(self, h, (atom_key, 0, h), self._KIND, 1)

    def _fields(self) -> tuple[str, Op, Value | None]:
        return (self.feature, self.op, self.value)

    def __reduce__(self) -> tuple[type, tuple[str, Op, Value | None]]:
        return (type(self), self._fields())

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.feature!r}, {self.op.value!r}, {self.value!r})"


def _as_op(op: object) -> Op:
    if isinstance(op, Op):
        return op
    if isinstance(op, str):
        try:
            return parse_op(op)
        except ValueError:
            pass
    raise ModelError(f"unknown operator {op!r}")


class Condition(Atom):
    """``(feature, op, value)``: a test on one observation (eq. 2).

    For ``%`` and ``~`` the value is ignored and normalised to ``0``, as the
    paper writes it: ``(RedWall, %, 0)``.

    >>> Condition("RedWall", ">", 100)
    Condition('RedWall', '>', 100)
    """

    __slots__ = ()
    _KIND: ClassVar[Kind] = "condition"

    def __new__(cls, feature: str, op: Op | str, value: Value = 0) -> Condition:
        self = object.__new__(cls)
        operator = _as_op(op)
        self._setup(feature, operator, 0 if operator.is_presence else _check_value(value))
        return self

    @property
    def negated(self) -> Condition:
        """The exact complement ``(feature, complement(op), value)``."""
        return Condition(self.feature, self.op.complement, self.value)  # type: ignore[arg-type]


class Prediction(Atom):
    """``(feature, op)``: a forecast on a (before, after) pair (eq. 3).

    Without a value, the attribute after the action is compared with the same
    attribute before it: ``(RedWall, >)`` says the red wall grows. With a value,
    as in the paper's Rules 8 and 9 (``(GreenWall, x<, 0)``), the attribute
    after the action is compared with that value. For ``%`` and ``~`` the value
    is ignored: the feature is present (absent) after the action.

    >>> Prediction("RedWall", ">").negated
    Prediction('RedWall', '<=', None)
    """

    __slots__ = ()
    _KIND: ClassVar[Kind] = "prediction"

    def __new__(cls, feature: str, op: Op | str, value: Value | None = None) -> Prediction:
        self = object.__new__(cls)
        operator = _as_op(op)
        if operator.is_presence or value is None:
            checked = None
        else:
            checked = _check_value(value)
        self._setup(feature, operator, checked)
        return self

    @property
    def negated(self) -> Prediction:
        """The exact complement ``(feature, complement(op)[, value])``."""
        return Prediction(self.feature, self.op.complement, self.value)


class Constant(Clause):
    """``TRUE`` or ``FALSE``; the two instances are singletons."""

    __slots__ = ("truth",)
    truth: bool
    args: tuple[Clause, ...] = ()
    _instances: ClassVar[dict[bool, Constant]] = {}

    def __new__(cls, truth: bool) -> Constant:
        truth = bool(truth)
        existing = cls._instances.get(truth)
        if existing is not None:
            return existing
        self = object.__new__(cls)
        object.__setattr__(self, "truth", truth)
        h = _digest(f"const|{truth}")
        _init(self, h, (("", -1, (float(truth),)), 0, h), None, 1)
        cls._instances[truth] = self
        return self

    def __reduce__(self) -> tuple[type, tuple[bool]]:
        return (Constant, (self.truth,))

    def __bool__(self) -> bool:
        return self.truth

    def __repr__(self) -> str:
        return "TRUE" if self.truth else "FALSE"


TRUE = Constant(True)
FALSE = Constant(False)


def _kind_of(args: tuple[Clause, ...]) -> Kind | None:
    kind: Kind | None = None
    for arg in args:
        if arg._kind is None:
            continue
        if kind is None:
            kind = arg._kind
        elif arg._kind != kind:
            raise ClauseKindError("a clause cannot mix conditions and predictions")
    return kind


def _check_clauses(args: tuple[object, ...], where: str) -> tuple[Clause, ...]:
    for arg in args:
        if not isinstance(arg, Clause):
            raise TypeError(f"{where} takes clauses, not {type(arg).__name__}")
    return args  # type: ignore[return-value]


class Not(Clause):
    """Negation. ``Not(Not(x))`` is ``x``; constants are negated at once."""

    __slots__ = ("arg", "args")
    arg: Clause

    def __new__(cls, arg: Clause) -> Clause:  # type: ignore[misc]
        _check_clauses((arg,), "Not")
        if isinstance(arg, Not):
            return arg.arg
        if isinstance(arg, Constant):
            return FALSE if arg.truth else TRUE
        self = object.__new__(cls)
        object.__setattr__(self, "arg", arg)
        object.__setattr__(self, "args", (arg,))
        h = _mix(0x4E4F54, iter((arg._hash,)))
        _init(self, h, (arg._key[0], 1, h), arg._kind, arg._depth + 1)
        return self

    def __reduce__(self) -> tuple[type, tuple[Clause]]:
        return (Not, (self.arg,))


class _Junction(Clause):
    """Shared construction of ``And`` and ``Or``."""

    __slots__ = ("args",)
    _UNIT: ClassVar[Constant]
    _ZERO: ClassVar[Constant]
    _SEED: ClassVar[int]
    _RANK: ClassVar[int]

    def __new__(cls, *args: Clause) -> Clause:  # type: ignore[misc]
        _check_clauses(args, cls.__name__)
        flat: list[Clause] = []
        for arg in args:
            if type(arg) is cls:
                flat.extend(arg.args)
            elif arg is cls._ZERO:
                return cls._ZERO
            elif arg is not cls._UNIT:
                flat.append(arg)
        unique = sorted(set(flat), key=_sort_key)
        if not unique:
            return cls._UNIT
        if len(unique) == 1:
            return unique[0]
        children = tuple(unique)
        kind = _kind_of(children)
        self = object.__new__(cls)
        object.__setattr__(self, "args", children)
        h = _mix(cls._SEED, (c._hash for c in children))
        depth = 1 + max(c._depth for c in children)
        _init(self, h, (children[0]._key[0], cls._RANK, h), kind, depth)
        return self

    def __reduce__(self) -> tuple[type, tuple[Clause, ...]]:
        return (type(self), self.args)


def _sort_key(node: Clause) -> tuple:
    return node._key


class And(_Junction):
    """Conjunction, normalised on construction (see the module docstring)."""

    __slots__ = ()
    _UNIT = TRUE
    _ZERO = FALSE
    _SEED = 0x414E44
    _RANK = 2


class Or(_Junction):
    """Disjunction, normalised on construction (see the module docstring)."""

    __slots__ = ()
    _UNIT = FALSE
    _ZERO = TRUE
    _SEED = 0x4F52
    _RANK = 3
