"""What the baselines perceive: the Gymnasium box world seen through the SBL robot's perceptor.

:class:`PerceivedEnv` acts through ``gymnasium.make("sbl/BoxWorld-v0")`` by
action index and turns every frame into an :class:`~sbl_rules.Observation`
with the very perceptor the SBL robot uses
(:class:`~sbl_engine.robot.perceptor.Perceptor`, the world's settings), so a
baseline sees exactly what the learner sees: features ``OBJ1``, ``OBJ2``, ...
and the ``Range`` reading in counts. "The goal scene is seen" is the robot's
own test, :func:`~sbl_engine.robot.goals.sees_goal`, against the goal scene
perceived noise-free at the goal's pose, as
:meth:`~sbl_engine.robot.adapter.RobotEnvironment.goal_observation` does.

:class:`Discretiser` turns an observation into the hashable state of the
tabular learner. Per present colour feature: its label, a size bucket and an
``x`` bucket (absent features are simply not in the state); then the range
bucket. The defaults:

* size, pixels of the 320x240 frame: ``< 2000``, ``< 8000``, ``< 20000``,
  ``< 40000``, more (a far wall, a wall across part of the view, most of it);
* ``x``, pixels: four columns of 80 (left, centre-left, centre-right, right);
* range, counts of 0.1 inch: ``< 25``, ``< 50``, ``< 75``, ``< 100``, and the
  sensor's maximum (100: nothing within 10 inches) on its own.

``y`` is left out: walls sit on the horizon and the floor below it whatever
the pose, so ``y`` tells the state little and would only multiply it.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium

import sbl_engine.robot  # noqa: F401 (registers sbl/BoxWorld-v0)
from sbl_engine.robot.adapter import RANGE_SENSOR
from sbl_engine.robot.geometry import Pose
from sbl_engine.robot.goals import sees_goal
from sbl_engine.robot.gym_env import ENV_ID, BoxWorldEnv
from sbl_engine.robot.perceptor import Perceptor
from sbl_engine.robot.worldfile import WorldFile, load_world
from sbl_rules import Observation

__all__ = ["Discretiser", "PerceivedEnv", "State"]

State = tuple[tuple[Any, ...], ...]
"""A discretised observation: ``(name, size bucket, x bucket)`` per feature, then ``("range", bucket)``."""


@dataclass(frozen=True, slots=True)
class Discretiser:
    """Buckets of the perceived features for the tabular learner (see the module docstring).

    Attributes:
        size_edges: upper bounds (exclusive) of the size buckets, pixels; one more bucket above.
        x_edges: upper bounds of the ``x`` buckets, pixels.
        range_edges: upper bounds of the range buckets, counts; readings at or above the last share one bucket.

    >>> Discretiser()(Observation({"OBJ2": (28720, 76, 90), "OBJ1": (1500, 300, 90)}, {"Range": 100}))
    (('OBJ1', 0, 3), ('OBJ2', 3, 0), ('range', 4))
    """

    size_edges: tuple[int, ...] = (2000, 8000, 20000, 40000)
    x_edges: tuple[int, ...] = (80, 160, 240)
    range_edges: tuple[int, ...] = (25, 50, 75, 100)

    def __call__(self, observation: Observation) -> State:
        """The state of ``observation``: features in name order, then the range bucket when there is a reading."""
        state: list[tuple[Any, ...]] = [
            (name, bisect.bisect_right(self.size_edges, f.size), bisect.bisect_right(self.x_edges, f.x))
            for name, f in sorted(observation.features.items())
        ]
        reading = observation.sensor(RANGE_SENSOR)
        if reading is not None:
            state.append(("range", bisect.bisect_right(self.range_edges, reading)))
        return tuple(state)


class PerceivedEnv:
    """The Gymnasium box world with the SBL robot's perception and goal test.

    Args:
        world: a world name (``"box"``), a world file path, or a loaded :class:`WorldFile`.
        action_set: the robot's action set (the world's default when ``None``).
        has_range: whether observations carry the range reading (``False`` for the vision-only sets G, H).
    """

    def __init__(
        self, world: str | Path | WorldFile = "box", action_set: str | None = None, has_range: bool = True
    ) -> None:
        loaded = world if isinstance(world, WorldFile) else load_world(world)
        self.gym = gymnasium.make(ENV_ID, world=loaded, action_set=action_set)
        """The Gymnasium environment the baseline acts through."""
        self.world: WorldFile = loaded
        self.action_set = action_set
        self.has_range = has_range
        self.perceptor = Perceptor(loaded.perceptor)
        """The perceptor, with its memory of the features seen so far (labels in order of first sight)."""
        self._goals: dict[str, Observation] = {}
        self._observation: Observation | None = None

    @property
    def core(self) -> BoxWorldEnv:
        """The unwrapped environment (for tooling: the simulator, the pose)."""
        return self.gym.unwrapped  # type: ignore[return-value]

    @property
    def n_actions(self) -> int:
        """How many actions there are; actions are the indices below."""
        return int(self.gym.action_space.n)  # type: ignore[attr-defined]

    @property
    def labels(self) -> tuple[str, ...]:
        """The label of each action index."""
        return self.core.labels

    @property
    def pose(self) -> Pose:
        """Where the robot is (tooling only; no baseline learner reads it)."""
        return self.core.simulator.pose

    @property
    def observation(self) -> Observation:
        """The latest observation.

        Raises:
            gymnasium.error.ResetNeeded: before the first :meth:`reset`.
        """
        if self._observation is None:
            raise gymnasium.error.ResetNeeded("call reset() before reading an observation")
        return self._observation

    def reset(self, seed: int, pose: Pose | tuple[float, float, float] | None = None) -> Observation:
        """Reseed every random stream and place the robot: at ``pose``, or at the random pose drawn from ``seed``.

        Without ``pose`` this is the start of the SBL run of ``seed``
        (:func:`sbl_engine.experiments.run.environment_for` places the robot
        the same way), with the same noise streams.
        """
        options = {"pose": "random" if pose is None else tuple(pose)}
        frame, _ = self.gym.reset(seed=seed, options=options)
        return self._perceive(frame)

    def step(self, action: int) -> Observation:
        """Perform action index ``action`` and perceive."""
        frame, _, _, _, _ = self.gym.step(action)
        return self._perceive(frame)

    def goal_observation(self, name: str) -> Observation:
        """Goal scene ``name`` perceived noise-free at its pose through this perceptor (kept once perceived).

        Raises:
            KeyError: the world has no such goal.
        """
        if name not in self._goals:
            spec = self.world.goals[name]
            pose = Pose(spec.x, spec.y, spec.heading)
            simulator = self.core.simulator
            image = simulator.camera_image(pose, noisy=False)
            self._goals[name] = self._view(image, simulator.range_reading(pose, noisy=False))
        return self._goals[name]

    def sees_goal(self, name: str, observation: Observation | None = None) -> bool:
        """Whether ``observation`` (the latest by default) counts as seeing goal scene ``name``."""
        current = self.observation if observation is None else observation
        return sees_goal(current, self.goal_observation(name), self.world.goal_tolerance)

    def fork(self) -> PerceivedEnv:
        """A second environment on the same world with a copy of the perceptor and the goal scenes.

        What the copy perceives never changes this one's labels: an
        evaluation run on the fork leaves the learner's perception untouched.
        """
        twin = PerceivedEnv(self.world, self.action_set, self.has_range)
        twin.adopt(self)
        return twin

    def adopt(self, other: PerceivedEnv) -> None:
        """Take a copy of ``other``'s perceptor and goal scenes, so that both name features alike."""
        self.perceptor = other.perceptor.copy()
        self._goals = dict(other._goals)

    def _perceive(self, frame: dict[str, Any]) -> Observation:
        reading = round(float(frame["range"][0]) / self.world.range_sensor.resolution)
        self._observation = self._view(frame["image"], reading)
        return self._observation

    def _view(self, image: Any, reading: int) -> Observation:
        sensors = {RANGE_SENSOR: reading} if self.has_range else {}
        return self.perceptor.perceive(image, sensors)
