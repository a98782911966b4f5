"""Experiments on the simulated robot: Table 1's presets and one learning run (section VII).

* :mod:`.presets` — the sets A-H as data;
* :mod:`.run` — :func:`run_learning`, one seeded run with runtime goal assignment.

This package sits above the robot adapter, beside the CLI; the engine core never
imports it. The names of :mod:`.run` are loaded on first use, so that reading
the presets (as ``sbl --help`` does) does not load the simulator.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

from .presets import PRESETS, Preset, preset

if TYPE_CHECKING:
    from .run import RunResult, VisionOnly, environment_for, robot_significance, run_learning, scripted_operator

__all__ = [
    "PRESETS",
    "Preset",
    "RunResult",
    "VisionOnly",
    "environment_for",
    "preset",
    "robot_significance",
    "run_learning",
    "scripted_operator",
]

_RUN = frozenset(
    {"RunResult", "VisionOnly", "environment_for", "robot_significance", "run_learning", "scripted_operator"}
)


def __getattr__(name: str) -> object:
    if name in _RUN:
        return getattr(importlib.import_module(".run", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
