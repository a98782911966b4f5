"""Gymnasium environments as worlds of the learner: a thin adapter and its perceptors.

* :mod:`.world` — :class:`GymWorld`, any Gymnasium environment with discrete actions as an
  :class:`~sbl_engine.environment.Environment`, its reward the sensor ``Reward``, its episodes
  joined into one life, their ends perceived as ``Terminated`` and ``Truncated``;
* :mod:`.perceptor` — the :class:`Perceptor` protocol (an observation to features and sensors)
  and :class:`VectorPerceptor` for flat numeric observations;
* :mod:`.actions` — action labels from the environment's own names, or ``A0``, ``A1``, ...;
* :mod:`.minigrid_view` and :mod:`.minigrid_world` — MiniGrid's grid view as features named by
  colour and object, and MiniGrid environments as worlds;
* :mod:`.miniworld_view` and :mod:`.miniworld_world` — MiniWorld's first-person camera frame as one
  feature per class of surface (boxes by colour, floor, wall, ceiling), and MiniWorld environments as worlds;
* :mod:`.specs` — worlds named ``minigrid:ENV_ID``, ``miniworld:ENV_ID`` or ``gym:ENV_ID``;
* :mod:`.run` — :func:`run_gym`, one learning life in such a world, and :func:`gym_agent`, the
  agent it lives with.

This package sits above the engine core, beside the robot adapter; the engine core never
imports it, MiniGrid is imported only when a MiniGrid world or perceptor is made
(``pip install 'sbl[minigrid]'``), and MiniWorld only when a MiniWorld world is made
(``pip install 'sbl[miniworld]'``); the MiniWorld perceptor needs only OpenCV.
"""

from .actions import env_labels
from .errors import GymError
from .minigrid_view import CARRIED, HEADING, VIEW_PRIORITY, MiniGridPerceptor
from .minigrid_world import NAVIGATION, minigrid_actions, minigrid_world
from .miniworld_view import MiniWorldPerceptor
from .miniworld_world import miniworld_world
from .perceptor import Percept, Perceptor, VectorPerceptor
from .run import GymRun, gym_agent, run_gym
from .specs import FAMILIES, gym_world, is_gym_spec
from .world import ENDINGS, REWARD, TERMINATED, TRUNCATED, GymWorld

__all__ = [
    "CARRIED",
    "ENDINGS",
    "FAMILIES",
    "HEADING",
    "NAVIGATION",
    "REWARD",
    "TERMINATED",
    "TRUNCATED",
    "VIEW_PRIORITY",
    "GymError",
    "GymRun",
    "GymWorld",
    "MiniGridPerceptor",
    "MiniWorldPerceptor",
    "Percept",
    "Perceptor",
    "VectorPerceptor",
    "env_labels",
    "gym_agent",
    "gym_world",
    "is_gym_spec",
    "minigrid_actions",
    "minigrid_world",
    "miniworld_world",
    "run_gym",
]
