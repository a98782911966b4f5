"""The performance suite behind ``sbl bench``: engine, planner, prover, files, memory and robot.

One module a measurement, each a plain function returning its figures:

* :mod:`.rooms` — large models, the box learned in many renamed rooms;
* :mod:`.engine` — one learning cycle, and indexed rule selection against a naive scan;
* :mod:`.planner` — planning to goal scenes;
* :mod:`.prover` — a split identity and a model check against building their formulas;
* :mod:`.files` — model files against PyYAML's C parser and emitters, and memory;
* :mod:`.world` — the robot per frame, and whole learning cycles per action;
* :mod:`.suite` — all of them as one flat mapping of figures (see its docstring for the keys);
* :mod:`.machine` and :mod:`.timing` — the machine block and the timing helpers.

It sits beside the CLI: it imports the learner, the planner, the prover and
the robot; nothing in the engine core imports it.
"""

from .engine import measure_cycle, measure_selection
from .files import measure_files, measure_memory, model_for
from .machine import machine
from .planner import measure_planner
from .prover import build_model, measure_model, measure_split
from .rooms import START, Room, learned_rooms, model_of, trajectory
from .suite import FULL, LIMITS, QUICK, Sizes, limits_met, run_suite
from .timing import median_seconds, one_core, percentile, samples
from .world import DEMO, PAPER_MS_PER_ACTION, DemoSettings, measure_frames, measure_learning

__all__ = [
    "DEMO",
    "FULL",
    "LIMITS",
    "PAPER_MS_PER_ACTION",
    "QUICK",
    "START",
    "DemoSettings",
    "Room",
    "Sizes",
    "build_model",
    "learned_rooms",
    "limits_met",
    "machine",
    "measure_cycle",
    "measure_files",
    "measure_frames",
    "measure_learning",
    "measure_memory",
    "measure_model",
    "measure_planner",
    "measure_selection",
    "measure_split",
    "median_seconds",
    "model_for",
    "model_of",
    "one_core",
    "percentile",
    "run_suite",
    "samples",
    "trajectory",
]
