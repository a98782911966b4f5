"""The box world as a Gymnasium environment: ``gymnasium.make("sbl/BoxWorld-v0")``.

Observations are a dict of the camera image (``uint8``, height x width x 3,
RGB) and the range reading (inches, one ``float32``); actions are the indices
of the world's action set. There is no reward and no end: Surprise-Based
Learning is driven by prediction failures, not by reward, so ``reward`` is 0
and an episode ends only when a wrapper (a time limit, a goal) says so.
``reset(seed=...)`` reseeds every random stream and places the robot at the
world's start pose (random in ``box``), or at ``options["pose"]``: an
``(x, y, heading)`` or ``"random"``.

Gymnasium 1.x no longer loads environment plugins from package entry points,
so importing :mod:`sbl_engine.robot` registers the environment; without that
import, name the module in the id: ``gymnasium.make("sbl_engine.robot:sbl/BoxWorld-v0")``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from .geometry import Pose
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
    """

    metadata: dict[str, Any] = {"render_modes": ["rgb_array"], "render_fps": 4}  # noqa: RUF012 (Gymnasium API)

    def __init__(
        self, world: str | Path | WorldFile = "box", action_set: str | None = None, render_mode: str | None = None
    ) -> None:
        self.world = world if isinstance(world, WorldFile) else load_world(world)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']}, not {render_mode!r}")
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
        """Reseed (when ``seed`` is given) and place the robot at its start, or at ``options["pose"]``."""
        super().reset(seed=seed)
        self.simulator.seed(int(self.np_random.integers(2**63)))
        pose = (options or {}).get("pose")
        if pose is None:
            pose = self.simulator.start_pose()
        elif isinstance(pose, str) and pose == "random":
            pose = self.simulator.random_pose()
        self.simulator.place(Pose(*pose))
        return self._observe(), self._info()

    def step(self, action: Any) -> tuple[ObsType, float, bool, bool, dict[str, Any]]:
        """Run the motor command of action index ``action`` and observe."""
        if not self.action_space.contains(action):
            raise ValueError(f"action must be an index below {self.action_space.n}, not {action!r}")
        self.simulator.perform(int(action))
        return self._observe(), 0.0, False, False, self._info()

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
