"""The environments of the comparison, by name, as the RL learners and SBL meet them.

* ``MiniGrid-Empty-8x8-v0`` and ``MiniGrid-DoorKey-5x5-v0`` (and ``MiniGrid-Empty-5x5-v0``, a check of the
  counting where every learner succeeds often): for PPO and DQN the MiniGrid environment with
  ``minigrid.wrappers.FlatObsWrapper`` (the grid view and the mission as one flat vector, as the RL Zoo
  does for MiniGrid); MiniGrid's own time limit (``max_steps``) ends an episode unsolved. SBL gets the
  world ``minigrid:ENV_ID`` (:func:`sbl_engine.gym.gym_world`) and the goal ``(Reward, >, 0)``.
* ``BoxWorld-red-blue``: ``gymnasium.make("sbl_engine.robot:sbl/BoxWorld-v0", goal_scene="red-blue")``,
  reward 1 and ``info["is_success"]`` when the goal scene is seen. For PPO and DQN its camera image is
  shrunk to 60 by 80 pixels (:class:`SmallImage`) and an episode is cut after :data:`BOX_EPISODE` steps,
  the environment having no time limit of its own. SBL is preset A's robot with the goal scene
  ``red-blue`` (:func:`sbl_engine.experiments.run.run_learning`).

Every environment is made by :func:`rl_env` for the learners of stable-baselines3; nothing here imports
stable-baselines3 or torch.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

__all__ = ["BOX_EPISODE", "DEFAULT_ENVS", "ENVS", "EnvSpec", "SmallImage", "env_spec", "rl_env"]

BOX_EPISODE = 100
"""The steps after which an RL learner's episode in the box world is cut (truncated)."""

BOX_IMAGE = (60, 80)
"""The height and width the box world's camera image is shrunk to for the RL learners."""


@dataclass(frozen=True)
class EnvSpec:
    """One environment of the comparison.

    Attributes:
        name: its name on the command line and in the report.
        family: ``"minigrid"`` or ``"box"``.
        env_id: the Gymnasium id (MiniGrid's) or the goal scene (the box's).
    """

    name: str
    family: str
    env_id: str

    @property
    def sbl_world(self) -> str:
        """The world SBL learns in: a spec string for MiniGrid, the world's name for the box."""
        return f"minigrid:{self.env_id}" if self.family == "minigrid" else "box"


ENVS = (
    EnvSpec("MiniGrid-Empty-8x8-v0", "minigrid", "MiniGrid-Empty-8x8-v0"),
    EnvSpec("MiniGrid-DoorKey-5x5-v0", "minigrid", "MiniGrid-DoorKey-5x5-v0"),
    EnvSpec("BoxWorld-red-blue", "box", "red-blue"),
    EnvSpec("MiniGrid-Empty-5x5-v0", "minigrid", "MiniGrid-Empty-5x5-v0"),
)
"""The environments, in the order they are run."""

DEFAULT_ENVS = ENVS[:3]
"""The environments run unless others are named: the comparison's. ``MiniGrid-Empty-5x5-v0``, small enough for
every learner to succeed often, checks the counting end to end."""


def env_spec(name: str) -> EnvSpec:
    """The environment named ``name``.

    Raises:
        ValueError: no environment has that name; the message lists them.
    """
    for spec in ENVS:
        if spec.name == name:
            return spec
    raise ValueError(f"unknown environment {name!r}: expected one of {', '.join(spec.name for spec in ENVS)}")


class SmallImage(gymnasium.ObservationWrapper[dict[str, np.ndarray], Any, dict[str, np.ndarray]]):
    """The box world's observation with its camera image shrunk by area averaging (the range reading kept)."""

    def __init__(self, env: gymnasium.Env[Any, Any], size: tuple[int, int] = BOX_IMAGE) -> None:
        super().__init__(env)
        self.size = size
        height, width = size
        self.observation_space = spaces.Dict(
            {
                "image": spaces.Box(0, 255, (height, width, 3), np.uint8),
                "range": env.observation_space["range"],  # type: ignore[index]
            }
        )

    def observation(self, observation: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        import cv2

        height, width = self.size
        image = cv2.resize(observation["image"], (width, height), interpolation=cv2.INTER_AREA)
        return {"image": image, "range": observation["range"]}


def rl_env(spec: EnvSpec) -> gymnasium.Env[Any, Any]:
    """A fresh environment ``spec`` as PPO and DQN learn in it (unseeded: the learner seeds it).

    Raises:
        ImportError: MiniGrid is missing for a MiniGrid environment.
    """
    if spec.family == "minigrid":
        import minigrid  # noqa: F401 (registers the environments)
        from minigrid.wrappers import FlatObsWrapper

        return FlatObsWrapper(gymnasium.make(spec.env_id))
    env = gymnasium.make("sbl_engine.robot:sbl/BoxWorld-v0", goal_scene=spec.env_id)
    return gymnasium.wrappers.TimeLimit(SmallImage(env), max_episode_steps=BOX_EPISODE)
