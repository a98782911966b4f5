"""The eight experimental settings of the paper's Table 1, as data.

Each set names the robot's action set, its sensors, the surprise-analysis
priority and how actions are selected:

=====  =======  ==============  ====================  =========
set    actions  sensors         priority              selection
=====  =======  ==============  ====================  =========
A      6        vision + range  ``% ~ x> x< > < =``   biased
B      4        vision + range  ``% ~ x> x< > < =``   biased
C      4        vision + range  ``% ~ > < = x> x<``   biased
D      4        vision + range  ``% ~ > < =``         biased
E      4        vision + range  ``% ~ > < =``         human
F      4        vision + range  ``% ~ > < =``         random
G      4        vision          ``% ~ > < =``         random
H      4        vision          ``% ~``               random
=====  =======  ==============  ====================  =========

``human`` is the paper's operator at the keyboard; without one at hand it is
stood in for by a scripted operator that repeats each action two or three
times (:func:`sbl_engine.experiments.run.scripted_operator`).

>>> PRESETS["A"].action_set, [op.symbol for op in PRESETS["H"].priority]
('six', ['%', '~'])
"""

from __future__ import annotations

from dataclasses import dataclass

from sbl_rules.ops import Op, parse_op

__all__ = ["PRESETS", "SELECTIONS", "SENSORS", "Preset", "preset"]

SENSORS = ("vision", "range")
"""The sensors a preset may give the robot."""

SELECTIONS = ("biased", "random", "human")
"""How a preset selects actions."""


@dataclass(frozen=True, slots=True)
class Preset:
    """One row of Table 1.

    Attributes:
        name: the set's letter.
        action_set: the robot's action set in the world file (``"six"`` or ``"four"``).
        sensors: the sensors the robot has (``"vision"``, ``"range"``).
        priority: the surprise-analysis priority.
        selection: ``"biased"``, ``"random"`` or ``"human"``.
    """

    name: str
    action_set: str
    sensors: tuple[str, ...]
    priority: tuple[Op, ...]
    selection: str

    @property
    def has_range(self) -> bool:
        """Whether the robot has its range sensor."""
        return "range" in self.sensors

    def describe(self) -> str:
        """One line for people: ``A: six actions, vision+range, % ~ x> x< > < =, biased``."""
        ops = " ".join(op.symbol for op in self.priority)
        return f"{self.name}: {self.action_set} actions, {'+'.join(self.sensors)}, {ops}, {self.selection}"


def _priority(text: str) -> tuple[Op, ...]:
    return tuple(parse_op(symbol) for symbol in text.split())


_BOTH = ("vision", "range")
_VISION = ("vision",)

PRESETS: dict[str, Preset] = {
    p.name: p
    for p in (
        Preset("A", "six", _BOTH, _priority("% ~ x> x< > < ="), "biased"),
        Preset("B", "four", _BOTH, _priority("% ~ x> x< > < ="), "biased"),
        Preset("C", "four", _BOTH, _priority("% ~ > < = x> x<"), "biased"),
        Preset("D", "four", _BOTH, _priority("% ~ > < ="), "biased"),
        Preset("E", "four", _BOTH, _priority("% ~ > < ="), "human"),
        Preset("F", "four", _BOTH, _priority("% ~ > < ="), "random"),
        Preset("G", "four", _VISION, _priority("% ~ > < ="), "random"),
        Preset("H", "four", _VISION, _priority("% ~"), "random"),
    )
}
"""Table 1's sets A-H by letter."""


def preset(name: str) -> Preset:
    """The preset called ``name`` (a letter, either case).

    Raises:
        KeyError: no such preset; the message lists the known ones.
    """
    try:
        return PRESETS[name.upper()]
    except KeyError:
        raise KeyError(f"unknown preset {name!r}: expected one of {', '.join(PRESETS)}") from None
