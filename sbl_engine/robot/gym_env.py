"""The box world as a Gymnasium environment: ``gymnasium.make("sbl/BoxWorld-v0")``.

Observations are a dict of the camera image (``uint8``, height x width x 3,
RGB) and the range reading (inches, one ``float32``); actions are the indices
of the world's action set. ``reset(seed=...)`` reseeds every random stream and
places the robot at the world's start pose (random in ``box``), or at
``options["pose"]``: an ``(x, y, heading)`` or ``"random"``.

The environment has two modes:

* **Goal-free** (the default): ``reward`` is always 0 and no episode ever ends
  unless a wrapper (a time limit) says so. Surprise-Based Learning is driven by
  prediction failures, not by reward, and its robot
  (:class:`~sbl_engine.robot.adapter.RobotEnvironment`) uses the environment
  this way.
* **Goal** (``goal_scene=`` one of the world's goal scenes, e.g. ``"red-blue"``):
  the task the experiments of Table 2 measure, rewarded so that reinforcement
  learning baselines can run on it. A step whose observation sees the goal
  scene gives reward 1 and ends the episode (``terminated``); every other
  step gives 0. ``info["is_success"]`` says on every step whether it ended
  that way, as stable-baselines3's ``Monitor`` and ``EvalCallback`` read it.
  "Sees the goal scene" is the learner's own test,
  :func:`~sbl_engine.robot.goals.sees_goal`, on the features the project's
  :class:`~sbl_engine.robot.perceptor.Perceptor` perceives, against the scene
  perceived noise-free at its pose (:func:`~sbl_engine.robot.goals.perceive_goal`).
  The perceptor starts afresh at every reset and perceives the start frame,
  then the goal scene, as the SBL robot does when given the goal at its start;
  so an episode's rewards depend on its seed, options and actions alone, never
  on the episodes before it. Judging draws nothing from the random streams:
  the observations are those of the goal-free environment. A start that
  already sees the scene does not end at ``reset``; the first step that sees
  it does.

Gymnasium 1.x no longer loads environment plugins from package entry points,
so importing :mod:`sbl_engine.robot` registers the environment; without that
import, name the module in the id: ``gymnasium.make("sbl_engine.robot:sbl/BoxWorld-v0")``.

>>> env = BoxWorldEnv(goal_scene="red-blue")
>>> _ = env.reset(seed=0, options={"pose": (37.0, 37.0, 75.0)})
>>> _, reward, terminated, truncated, info = env.step(env.labels.index("RIGHT"))
>>> reward, terminated, truncated, info["is_success"]
(1.0, True, False, True)
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from sbl_rules import Observation

from .geometry import Pose
from .goals import goal_pose, perceive_goal, sees_goal
from .perceptor import Perceptor, perceive_frame
from .simulator import Simulator
from .worldfile import WorldFile, load_world

__all__ = ["ENV_ID", "BoxWorldEnv", "register_envs"]

ENV_ID = "sbl/BoxWorld-v0"
"""The Gymnasium id of the box world."""

ObsType = dict[str, np.ndarray]


class BoxWorldEnv(gymnasium.Env[ObsType, np.int64]):
    """The simulated robot in its box, stepped by action index.

    Args:
        world: a world name (``"box"``), a world file path, or a loaded :class:`WorldFile`.
        action_set: which action set the robot is given (the world's default when ``None``).
        render_mode: ``"rgb_array"`` or ``None``.
        goal_scene: the name of one of the world's goal scenes to reward and end on (see the module
            docstring); ``None`` for the goal-free environment.

    Raises:
        RobotError: (a ``ValueError``) the world has no goal scene ``goal_scene``; the message names its scenes.
    """

    metadata: dict[str, Any] = {"render_modes": ["rgb_array"], "render_fps": 4}  # noqa: RUF012 (Gymnasium API)

    def __init__(
        self,
        world: str | Path | WorldFile = "box",
        action_set: str | None = None,
        render_mode: str | None = None,
        *,
        goal_scene: str | None = None,
    ) -> None:
        self.world = world if isinstance(world, WorldFile) else load_world(world)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']}, not {render_mode!r}")
        self.goal_scene = goal_scene
        """The goal scene rewarded and ended on, or ``None`` in the goal-free mode."""
        self._goal_pose = None if goal_scene is None else goal_pose(self.world, goal_scene)
        self._perceptor = Perceptor(self.world.perceptor)
        self._goal: Observation | None = None
        self.render_mode = render_mode
        self.simulator = Simulator(self.world, action_set, seed=None)
        """The shared simulator core (physics, camera, range sensor)."""
        width, height = self.world.camera.resolution
        self.observation_space: spaces.Dict = spaces.Dict(  # type: ignore[assignment]
            {
                "image": spaces.Box(0, 255, (height, width, 3), np.uint8),
                "range": spaces.Box(0.0, np.float32(self.world.range_sensor.max_range), (1,), np.float32),
            }
        )
        self.action_space: spaces.Discrete = spaces.Discrete(len(self.simulator.labels))  # type: ignore[assignment]
        self._last: ObsType | None = None
        self._reading = 0

    @property
    def labels(self) -> tuple[str, ...]:
        """The label of each action index."""
        return self.simulator.labels

    def _observe(self) -> ObsType:
        reading = self.simulator.range_reading()
        self._reading = reading
        inches = np.array([reading * self.world.range_sensor.resolution], dtype=np.float32)
        high = self.observation_space["range"].high  # type: ignore[attr-defined]
        self._last = {"image": self.simulator.camera_image(), "range": np.minimum(inches, high)}
        return {name: value.copy() for name, value in self._last.items()}

    def _info(self) -> dict[str, Any]:
        return {"pose": tuple(self.simulator.pose)}

    @property
    def last_observation(self) -> ObsType:
        """The observation returned by the latest ``reset`` or ``step`` (copies)."""
        if self._last is None:
            raise gymnasium.error.ResetNeeded("call reset() before reading an observation")
        return {name: value.copy() for name, value in self._last.items()}

    @property
    def last_reading(self) -> int:
        """The range reading of the latest observation, in counts of the sensor's resolution."""
        if self._last is None:
            raise gymnasium.error.ResetNeeded("call reset() before reading an observation")
        return self._reading

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[ObsType, dict[str, Any]]:
        """Reseed (when ``seed`` is given) and place the robot at its start, or at ``options["pose"]``.

        With a goal scene, the perceptor forgets every label and perceives the start frame, then the scene.
        """
        super().reset(seed=seed)
        self.simulator.seed(int(self.np_random.integers(2**63)))
        pose = (options or {}).get("pose")
        if pose is None:
            pose = self.simulator.start_pose()
        elif isinstance(pose, str) and pose == "random":
            pose = self.simulator.random_pose()
        self.simulator.place(Pose(*pose))
        observation = self._observe()
        if self._goal_pose is not None:
            self._perceptor.restore(())
            self._perceive(observation)
            self._goal = perceive_goal(self.simulator, self._perceptor, self._goal_pose)
        return observation, self._info()

    def step(self, action: Any) -> tuple[ObsType, float, bool, bool, dict[str, Any]]:
        """Run the motor command of action index ``action`` and observe; with a goal scene, judge the new frame.

        Raises:
            ValueError: ``action`` is not an action index.
            gymnasium.error.ResetNeeded: a goal scene is given and the environment was never reset.
        """
        if not self.action_space.contains(action):
            raise ValueError(f"action must be an index below {self.action_space.n}, not {action!r}")
        if self._goal_pose is not None and self._goal is None:
            raise gymnasium.error.ResetNeeded("call reset() before step() when there is a goal scene to see")
        self.simulator.perform(int(action))
        observation = self._observe()
        if self._goal is None:
            return observation, 0.0, False, False, self._info()
        seen = sees_goal(self._perceive(observation), self._goal, self.world.goal_tolerance)
        return observation, 1.0 if seen else 0.0, seen, False, {**self._info(), "is_success": seen}

    def _perceive(self, observation: ObsType) -> Observation:
        """The latest frame, ``observation``, as the goal mode's perceptor perceives it."""
        return perceive_frame(self._perceptor, observation["image"], self._reading)

    def render(self) -> np.ndarray | None:  # type: ignore[override]
        """The top-down view beside the camera image, when ``render_mode`` is ``"rgb_array"``."""
        if self.render_mode != "rgb_array":
            return None
        from .show import render_scene

        image = self._last["image"] if self._last is not None else self.simulator.camera_image(noisy=False)
        return render_scene(self.world, self.simulator.pose, image)


def register_envs() -> None:
    """Register :data:`ENV_ID` with Gymnasium (once; importing :mod:`sbl_engine.robot` does it)."""
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point="sbl_engine.robot.gym_env:BoxWorldEnv")
