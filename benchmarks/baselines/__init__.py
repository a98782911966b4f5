"""Baselines for Surprise-Based Learning on the Gymnasium box world.

Users choose SBL over reinforcement learning because it needs few actions and
transfers to new goals without relearning; these modules measure it side by
side, on the same world, the same perception and the same seeds:

* :mod:`.perception` — the Gymnasium environment seen through the SBL robot's perceptor, and the discretiser;
* :mod:`.random_walk` — the floor: actions until the goal scene is first seen;
* :mod:`.qlearning` — tabular Q-learning, online, without resets, rewarded at the goal;
* :mod:`.oracle` — the shortest path, by breadth-first search over the simulator's poses;
* :mod:`.sbl_learner` — the SBL agent given the goals one after another;
* :mod:`.legs` and :mod:`.transfer` — the multi-goal protocol, each learner through it;
* :mod:`.summary` and :mod:`.compare` — the figures, the tables and the command line.

Run ``python benchmarks/baselines/compare.py --help``; the figures and how to read
them are in ``docs/baselines.md``.
"""

from .legs import Leg, goal_order
from .oracle import Oracle, OraclePath, OracleSettings
from .perception import Discretiser, PerceivedEnv
from .qlearning import QResult, QSettings, QTable, q_learn
from .random_walk import WalkResult, random_walk
from .sbl_learner import SblRun, sbl_legs

__all__ = [
    "Discretiser",
    "Leg",
    "Oracle",
    "OraclePath",
    "OracleSettings",
    "PerceivedEnv",
    "QResult",
    "QSettings",
    "QTable",
    "SblRun",
    "WalkResult",
    "goal_order",
    "q_learn",
    "random_walk",
    "sbl_legs",
]
