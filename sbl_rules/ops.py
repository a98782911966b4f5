"""Comparison operators of the paper (section V) and their exact complements.

Every operator belongs to a *family* naming the attribute it reads: presence
(``%`` present, ``~`` absent), ``size`` (the pixel area of a visual feature or
the reading of a scalar sensor such as the range sensor), ``x`` and ``y`` (the
centroid). Within a family the relations are ``<``, ``<=``, ``=``, ``!=``,
``>=`` and ``>``. ``!=`` is not printed in the paper; it is here so that ``=``
has an exact complement, which rule splitting needs (eq. 6).

>>> Op.GT.complement
<Op.LE: '<='>
>>> Op("x<").family, Op("x<").relation
('x', '<')
"""

from __future__ import annotations

from enum import Enum

__all__ = ["FAMILIES", "RELATIONS", "Op", "parse_op"]

RELATIONS = ("<", "<=", "=", "!=", ">=", ">")
FAMILIES = ("presence", "size", "x", "y")

_COMPLEMENT_RELATION = {"<": ">=", "<=": ">", "=": "!=", "!=": "=", ">=": "<", ">": "<="}
_PREFIX = {"size": "", "x": "x", "y": "y"}


class Op(str, Enum):
    """A comparison operator; its value is the symbol used in the notation."""

    PRESENT = "%"
    ABSENT = "~"
    LT = "<"
    LE = "<="
    EQ = "="
    NE = "!="
    GE = ">="
    GT = ">"
    X_LT = "x<"
    X_LE = "x<="
    X_EQ = "x="
    X_NE = "x!="
    X_GE = "x>="
    X_GT = "x>"
    Y_LT = "y<"
    Y_LE = "y<="
    Y_EQ = "y="
    Y_NE = "y!="
    Y_GE = "y>="
    Y_GT = "y>"

    @property
    def symbol(self) -> str:
        """The operator as written in the notation, e.g. ``x<=``."""
        return self.value

    @property
    def family(self) -> str:
        """``presence``, ``size``, ``x`` or ``y``: the attribute the operator reads."""
        return _FAMILY[self]

    @property
    def relation(self) -> str | None:
        """The numeric relation (``<`` ... ``>``), or ``None`` for ``%`` and ``~``."""
        return _RELATION[self]

    @property
    def is_presence(self) -> bool:
        """True for ``%`` and ``~``, whose value is ignored."""
        return self in (Op.PRESENT, Op.ABSENT)

    @property
    def complement(self) -> Op:
        """The operator that holds exactly when this one does not."""
        return _COMPLEMENT[self]

    @property
    def rank(self) -> int:
        """Position in the canonical order: presence, then size, x and y."""
        return _RANK[self]

    @classmethod
    def of(cls, family: str, relation: str) -> Op:
        """The operator of ``family`` (not presence) with ``relation``."""
        return cls(_PREFIX[family] + relation)

    def __str__(self) -> str:
        return self.value

    def __repr__(self) -> str:
        return f"<Op.{self.name}: {self.value!r}>"


_ALIASES = {"≤": "<=", "≥": ">=", "≠": "!=", "==": "="}


def parse_op(text: str) -> Op:
    """The operator written as ``text``, accepting ``≤ ≥ ≠ ==`` as aliases.

    Raises:
        ValueError: ``text`` names no operator.
    """
    for alias, canonical in _ALIASES.items():
        text = text.replace(alias, canonical)
    return Op(text)


def _family_of(op: Op) -> str:
    if op.value in ("%", "~"):
        return "presence"
    if op.value[0] in "xy":
        return op.value[0]
    return "size"


_FAMILY = {op: _family_of(op) for op in Op}
_RELATION = {op: (None if _FAMILY[op] == "presence" else op.value.lstrip("xy")) for op in Op}
_COMPLEMENT = {Op.PRESENT: Op.ABSENT, Op.ABSENT: Op.PRESENT}
_COMPLEMENT.update(
    {op: Op.of(_FAMILY[op], _COMPLEMENT_RELATION[_RELATION[op]]) for op in Op if not op.is_presence}  # type: ignore[index]
)
_RANK = {op: i for i, op in enumerate(Op)}
