"""The meaning of clauses: conditions on one observation, predictions on a pair.

Every attribute is total, so that each operator's complement is exact
(``NOT (F, op, v)`` and ``(F, complement(op), v)`` agree on every
observation, absent features included):

* a visual feature that is present has its perceived ``size``, ``x`` and ``y``;
* a scalar sensor (the range sensor) is present when it has a reading; its
  ``size`` is the reading and its ``x`` and ``y`` are 0;
* an absent feature has ``size``, ``x`` and ``y`` all 0.

A condition ``(F, op, v)`` compares ``F``'s attribute with ``v``; ``%`` and
``~`` test presence. A prediction ``(F, op)`` compares ``F``'s attribute after
the action with the same attribute before it; ``(F, op, v)`` compares the
attribute after the action with ``v``; ``%`` and ``~`` test presence after the
action. ``docs/semantics.md`` states this with examples.

>>> from sbl_rules import Condition, Observation, Prediction
>>> before = Observation({"RedWall": (100, 160, 70)})
>>> after = Observation({"RedWall": (180, 160, 70)})
>>> holds(Condition("RedWall", ">", 50), before), holds_on_pair(Prediction("RedWall", ">"), before, after)
(True, True)
"""

from __future__ import annotations

import operator
from collections.abc import Callable

from sbl_rules import And, Atom, Clause, Condition, Constant, Not, Observation, Or, Prediction
from sbl_rules.ops import Op

__all__ = [
    "ABSENT_STATE",
    "atom_holds",
    "attribute",
    "condition_holds",
    "evaluate",
    "holds",
    "holds_on_pair",
    "is_present",
    "prediction_holds",
]

ABSENT_STATE = (0, 0, 0)
"""The (size, x, y) of a feature that is absent."""

_RELATIONS: dict[str, Callable[[float, float], bool]] = {
    "<": operator.lt,
    "<=": operator.le,
    "=": operator.eq,
    "!=": operator.ne,
    ">=": operator.ge,
    ">": operator.gt,
}
_INDEX = {"size": 0, "x": 1, "y": 2}


def is_present(feature: str, obs: Observation) -> bool:
    """True when ``feature`` is a present visual feature or a sensor with a reading."""
    return obs.feature(feature) is not None or obs.sensor(feature) is not None


def attribute(feature: str, family: str, obs: Observation) -> float:
    """The value of ``feature``'s ``family`` attribute (``size``, ``x``, ``y``) in ``obs``."""
    state = obs.feature(feature)
    if state is not None:
        return state[_INDEX[family]]
    reading = obs.sensor(feature)
    if reading is not None and family == "size":
        return reading
    return 0


def condition_holds(atom: Condition, obs: Observation) -> bool:
    """Whether the condition atom holds on ``obs``."""
    op = atom.op
    if op is Op.PRESENT:
        return is_present(atom.feature, obs)
    if op is Op.ABSENT:
        return not is_present(atom.feature, obs)
    return _RELATIONS[op.relation](attribute(atom.feature, op.family, obs), atom.value)  # type: ignore[index,arg-type]


def prediction_holds(atom: Prediction, before: Observation, after: Observation) -> bool:
    """Whether the prediction atom holds on the (``before``, ``after``) pair."""
    op = atom.op
    if op is Op.PRESENT:
        return is_present(atom.feature, after)
    if op is Op.ABSENT:
        return not is_present(atom.feature, after)
    now = attribute(atom.feature, op.family, after)
    reference = attribute(atom.feature, op.family, before) if atom.value is None else atom.value
    return _RELATIONS[op.relation](now, reference)  # type: ignore[index]


def evaluate(clause: Clause, atom_value: Callable[[Atom], bool]) -> bool:
    """Evaluate ``clause`` with ``atom_value`` giving each atom's truth.

    Shallow clauses are evaluated recursively with short-circuiting; deep ones
    iteratively, so no input depth raises ``RecursionError``.
    """
    if clause.depth <= 64:
        return _evaluate_shallow(clause, atom_value)
    return _evaluate_deep(clause, atom_value)


def _evaluate_shallow(clause: Clause, atom_value: Callable[[Atom], bool]) -> bool:
    if isinstance(clause, Atom):
        return atom_value(clause)
    if isinstance(clause, And):
        return all(_evaluate_shallow(arg, atom_value) for arg in clause.args)
    if isinstance(clause, Or):
        return any(_evaluate_shallow(arg, atom_value) for arg in clause.args)
    if isinstance(clause, Not):
        return not _evaluate_shallow(clause.arg, atom_value)
    if isinstance(clause, Constant):
        return clause.truth
    raise TypeError(f"not a clause: {clause!r}")


def _evaluate_deep(clause: Clause, atom_value: Callable[[Atom], bool]) -> bool:
    values: dict[int, bool] = {}
    stack: list[tuple[Clause, bool]] = [(clause, False)]
    while stack:
        node, expanded = stack.pop()
        if isinstance(node, Atom):
            values[id(node)] = atom_value(node)
        elif isinstance(node, Constant):
            values[id(node)] = node.truth
        elif not expanded:
            stack.append((node, True))
            stack.extend((arg, False) for arg in node.args)
        elif isinstance(node, Not):
            values[id(node)] = not values[id(node.arg)]
        elif isinstance(node, And):
            values[id(node)] = all(values[id(arg)] for arg in node.args)
        else:
            values[id(node)] = any(values[id(arg)] for arg in node.args)
    return values[id(clause)]


def holds(clause: Clause, obs: Observation) -> bool:
    """Whether the condition clause holds on the observation ``obs``."""
    if clause.kind == "prediction":
        raise TypeError("a prediction clause is evaluated on a (before, after) pair: use holds_on_pair")
    return evaluate(clause, lambda atom: condition_holds(atom, obs))  # type: ignore[arg-type]


def holds_on_pair(clause: Clause, before: Observation, after: Observation) -> bool:
    """Whether the prediction clause holds on the (``before``, ``after``) pair."""
    if clause.kind == "condition":
        raise TypeError("a condition clause is evaluated on one observation: use holds")
    return evaluate(clause, lambda atom: prediction_holds(atom, before, after))  # type: ignore[arg-type]


def atom_holds(atom: Atom, before: Observation, after: Observation | None = None) -> bool:
    """Whether an atom holds: a condition on ``before``, a prediction on the pair."""
    if isinstance(atom, Condition):
        return condition_holds(atom, before)
    if after is None:
        raise TypeError("a prediction needs the observation after the action")
    return prediction_holds(atom, before, after)  # type: ignore[arg-type]
