"""Writing the notation: the canonical text of clauses, rules and observations.

Canonical means one text per value: atoms as ``(Feature, op, value)`` for
conditions (presence operators print the value ``0``, as the paper does) and
``(Feature, op)`` or ``(Feature, op, value)`` for predictions; the keywords
``AND``, ``OR`` and ``NOT``; the arrow ``→`` (``->`` with ``ascii=True``);
integers as integers and floats by ``repr``, so that reading the text back
gives exactly the same number. Parentheses appear only where precedence
(``NOT`` over ``AND`` over ``OR``) needs them. Clauses are printed in the
order the smart constructors already gave their arguments, by an iterative
walk that is safe on any depth.

>>> from sbl_rules.ast import And, Condition, Not
>>> format_clause(And(Condition("RedWall", "%"), Not(Condition("WhiteFloor", "%"))))
'(RedWall, %, 0) AND NOT (WhiteFloor, %, 0)'
"""

from __future__ import annotations

from ..ast import And, Atom, Clause, Constant, Not, Or, Prediction, Value
from ..model import Rule
from ..observation import Observation

__all__ = [
    "format_atom",
    "format_branches",
    "format_clause",
    "format_label",
    "format_observation",
    "format_rule",
    "format_value",
]

_KEYWORD = {And: " AND ", Or: " OR "}


def format_value(value: Value) -> str:
    """A number as the notation writes it: ``120``, ``0.5``, ``1e-07``."""
    if isinstance(value, float):
        return repr(value)
    return str(int(value))


def format_atom(atom: Atom) -> str:
    """``(Feature, op, value)``, or ``(Feature, op)`` for a prediction without a value."""
    if isinstance(atom, Prediction) and atom.value is None:
        return f"({atom.feature}, {atom.op.value})"
    return f"({atom.feature}, {atom.op.value}, {format_value(atom.value)})"  # type: ignore[arg-type]


def _needs_brackets(parent: type, child: Clause) -> bool:
    if parent is Not:
        return isinstance(child, (And, Or))
    return parent is And and isinstance(child, Or)


def format_clause(clause: Clause, *, ascii: bool = False) -> str:
    """The canonical text of ``clause``.

    Args:
        clause: any clause, of any depth.
        ascii: accepted for symmetry with :func:`format_rule`; clause text is
            always ASCII.
    """
    parts: list[str] = []
    stack: list[Clause | str] = [clause]
    while stack:
        item = stack.pop()
        if isinstance(item, str):
            parts.append(item)
        elif isinstance(item, Atom):
            parts.append(format_atom(item))
        elif isinstance(item, Constant):
            parts.append("TRUE" if item.truth else "FALSE")
        elif isinstance(item, Not):
            parts.append("NOT ")
            stack.extend(_wrapped(Not, item.arg))
        else:
            keyword = _KEYWORD[type(item)]
            for index in range(len(item.args) - 1, -1, -1):
                stack.extend(_wrapped(type(item), item.args[index]))
                if index:
                    stack.append(keyword)
    return "".join(parts)


def _wrapped(parent: type, child: Clause) -> list[Clause | str]:
    """Stack entries (pushed in reverse) that print ``child`` under ``parent``."""
    if _needs_brackets(parent, child):
        return [")", child, "("]
    return [child]


def format_label(rule: Rule) -> str:
    """``Rule 1 ~ 3 [explore]:`` or ``Abstract Rule 5 from 1, 3:``."""
    words = ["Abstract Rule" if rule.abstract else "Rule", rule.id]
    if rule.complement is not None:
        words += ["~", rule.complement]
    if rule.sources:
        words += ["from", ", ".join(rule.sources)]
    if rule.explore:
        words.append("[explore]")
    return " ".join(words) + ":"


def format_branches(rule: Rule) -> str:
    """A probabilistic rule's predictions: ``(RedWall, >) [7] | (RedWall, <=) [3]``, in branch order."""
    return " | ".join(f"{format_clause(branch.prediction)} [{branch.count}]" for branch in rule.branches)


def format_rule(rule: Rule, *, ascii: bool = False) -> str:
    """The rule as one line of notation, label included.

    A probabilistic rule prints its branches (:func:`format_branches`) as its
    predictions. The last successful instance is not part of a rule's line; ``.sbl`` files
    carry it on an ``@instance`` line (see :func:`~sbl_rules.notation.dumps_sbl`).

    Args:
        rule: the rule.
        ascii: write the arrows as ``->`` instead of ``→``.
    """
    arrow = " -> " if ascii else " → "
    conditions = format_clause(rule.conditions)
    predictions = format_branches(rule) if rule.branches else format_clause(rule.predictions)
    return f"{format_label(rule)} {conditions}{arrow}{rule.action}{arrow}{predictions}"


def format_observation(obs: Observation) -> str:
    """``{RedWall: 1200 160 70, Range: 190}``: features ``size x y``, then sensors."""
    entries = [f"{name}: {' '.join(format_value(v) for v in state)}" for name, state in obs.features.items()]
    entries += [f"{name}: {format_value(reading)}" for name, reading in obs.sensors.items()]
    return "{" + ", ".join(entries) + "}"
