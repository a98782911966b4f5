"""Witnesses and counterexamples: z3 models turned into observations people read.

A model of an :class:`~sbl_engine.prover.encoding.Encoding` gives each name
read, in each copy (``before``, ``after``), its presence and its attribute
values as exact rationals. :func:`example_from` turns such a valuation into
an :class:`~sbl_rules.Observation` (or a (before, after) pair): a present
declared sensor, or a name whose size is negative (which only a sensor can
have), becomes a sensor reading; any other present name a visual feature.

:func:`describe` prints an example one line per name, absent names included::

    RedWall: present, size=120, x=0, y=0
    Range: present, reading=40
    WhiteFloor: absent
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from fractions import Fraction

from sbl_rules import Observation

from .encoding import AFTER, BEFORE, Encoding

__all__ = [
    "Example",
    "Valuation",
    "describe",
    "describe_inline",
    "exact_number",
    "example_from",
    "example_json",
    "observation_json",
    "rounded_number",
]

Example = Observation | tuple[Observation, Observation]
"""One observation for condition properties, a (before, after) pair when predictions are read."""

Number = int | float
Valuation = tuple[dict[tuple[str, str], bool], dict[tuple[str, str, str], Fraction]]
"""Presence by ``(name, copy)`` and values by ``(name, copy, attribute)``."""


def exact_number(value: Fraction) -> Number:
    """An integer when ``value`` is one, else the nearest float."""
    return value.numerator if value.denominator == 1 else value.numerator / value.denominator


def rounded_number(value: Fraction) -> Number:
    """The nearest integer (halves round up)."""
    floor = value.numerator // value.denominator
    return floor + 1 if value - floor >= Fraction(1, 2) else floor


def _observation(
    valuation: Valuation, encoding: Encoding, copy: str, number: Callable[[Fraction], Number]
) -> Observation:
    presence, values = valuation
    features: dict[str, tuple[Number, Number, Number]] = {}
    sensors: dict[str, Number] = {}
    for (name, where), present in presence.items():
        if where != copy or not present:
            continue
        size, x, y = (number(values.get((name, copy, a), Fraction(0))) for a in ("size", "x", "y"))
        if name in encoding.sensors or size < 0:
            sensors[name] = size
        else:
            features[name] = (size, x, y)
    return Observation(features, sensors)


def example_from(
    valuation: Valuation, encoding: Encoding, number: Callable[[Fraction], Number] = exact_number
) -> Example:
    """The observation (or pair) of a valuation, its values converted by ``number``."""
    before = _observation(valuation, encoding, BEFORE, number)
    if not encoding.pair:
        return before
    return before, _observation(valuation, encoding, AFTER, number)


def _text(value: Number) -> str:
    return repr(value)


def _lines(obs: Observation, names: Iterable[str]) -> list[str]:
    lines = []
    for name in sorted(set(names) | set(obs.names())):
        state, reading = obs.feature(name), obs.sensor(name)
        if state is not None:
            lines.append(f"{name}: present, size={_text(state.size)}, x={_text(state.x)}, y={_text(state.y)}")
        elif reading is not None:
            lines.append(f"{name}: present, reading={_text(reading)}")
        else:
            lines.append(f"{name}: absent")
    return lines


def describe(example: Example, names: Iterable[str] = ()) -> str:
    """The example one line per name (``names`` lists those to show even when absent).

    A pair prints ``before:`` and ``after:``, each followed by its lines indented.
    """
    names = tuple(names)
    if isinstance(example, Observation):
        return "\n".join(_lines(example, names)) or "(no feature is present)"
    before, after = example
    parts = ["before:", *(f"  {line}" for line in _lines(before, names) or ["(no feature is present)"])]
    parts += ["after:", *(f"  {line}" for line in _lines(after, names) or ["(no feature is present)"])]
    return "\n".join(parts)


def observation_json(obs: Observation, names: Iterable[str] = ()) -> dict[str, dict[str, object]]:
    """``{name: {"present": ..., "size"/"x"/"y" or "reading": ...}}`` in name order."""
    result: dict[str, dict[str, object]] = {}
    for name in sorted(set(names) | set(obs.names())):
        state, reading = obs.feature(name), obs.sensor(name)
        if state is not None:
            result[name] = {"present": True, "size": state.size, "x": state.x, "y": state.y}
        elif reading is not None:
            result[name] = {"present": True, "reading": reading}
        else:
            result[name] = {"present": False}
    return result


def example_json(example: Example, names: Iterable[str] = ()) -> dict[str, object]:
    """``{"observation": ...}`` or ``{"before": ..., "after": ...}`` (see :func:`observation_json`)."""
    names = tuple(names)
    if isinstance(example, Observation):
        return {"observation": observation_json(example, names)}
    before, after = example
    return {"before": observation_json(before, names), "after": observation_json(after, names)}


def describe_inline(example: Example, names: Iterable[str] = ()) -> str:
    """The example on one line: ``A: ...; B: absent``, or ``before {...}, after {...}`` for a pair."""
    names = tuple(names)
    if isinstance(example, Observation):
        return "; ".join(_lines(example, names))
    before, after = example
    return f"before {{{'; '.join(_lines(before, names))}}}, after {{{'; '.join(_lines(after, names))}}}"
