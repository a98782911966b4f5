"""The simulated robot: physics, camera and range sensor, with the world's noise.

:class:`Simulator` is the one shared core under both front ends: the
Gymnasium environment (:mod:`sbl_engine.robot.gym_env`) steps it by action
index, and the SBL adapter (:mod:`sbl_engine.robot.adapter`) drives that
environment by action label. It knows nothing of perception.

It owns the wiring from action labels to motor commands (where
``swapped_actions`` exchanges two commands) and three seeded random streams,
split from one seed so that how often the robot looks never changes how it
moves: actuation noise, sensor noise, and random poses. :meth:`Simulator.state`
and :meth:`Simulator.restore` save and restore the pose and the streams
exactly, so that a saved run goes on as if never stopped.

The world may also change while the robot lives in it (the experiments of
:mod:`sbl_engine.experiments.changes`): :meth:`Simulator.set_lighting` dims or
brightens the light and :meth:`Simulator.repaint` repaints a wall. These
changes are not part of :meth:`Simulator.state`.

>>> from sbl_engine.robot.worldfile import load_world
>>> sim = Simulator(load_world("box"), seed=7)
>>> sim.labels, sim.camera_image().shape, sim.range_reading() <= 100
(('FORWARD', 'BACKWARD', 'LEFT', 'RIGHT'), (240, 320, 3), True)
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any, NamedTuple

import numpy as np

from .camera import Camera
from .errors import RobotError
from .geometry import Pose
from .physics import RobotBody
from .range_sensor import RangeSensor
from .worldfile import Action, WorldFile

__all__ = ["Simulator", "SimulatorState", "wire_actions"]


class SimulatorState(NamedTuple):
    """The simulator's changing part: the exact pose and the three streams' numpy states.

    ``angle`` is the body's heading in radians, not wrapped (see
    :meth:`~sbl_engine.robot.physics.RobotBody.exact_pose`); each stream is
    its PCG64 ``bit_generator.state`` mapping.
    """

    x: float
    y: float
    angle: float
    actuation: Mapping[str, Any]
    sensing: Mapping[str, Any]
    placing: Mapping[str, Any]


def wire_actions(world: WorldFile, action_set: str | None = None) -> tuple[tuple[str, Action], ...]:
    """Each label of ``action_set`` with the motor command it runs, after the world's swaps.

    A swap whose labels are both outside the set leaves it alone.

    Raises:
        RobotError: no such action set, or a swap names one label of the set and one outside it.
    """
    actions = world.actions(action_set)
    by_label = {action.label: action for action in actions}
    wired = dict(by_label)
    for first, second in world.noise.swapped_actions:
        if first not in by_label and second not in by_label:
            continue
        if first not in by_label or second not in by_label:
            raise RobotError(f"world {world.name}: swapped_actions {first}/{second} are not both in this action set")
        wired[first], wired[second] = by_label[second], by_label[first]
    return tuple((action.label, wired[action.label]) for action in actions)


class Simulator:
    """The robot in its box.

    Args:
        world: the world to simulate.
        action_set: which of the world's action sets the robot is given (its default when ``None``).
        seed: seed of the random streams; ``None`` draws fresh entropy.
        pose: the start pose; ``None`` uses the world's start (a random pose when it says ``random``).
    """

    def __init__(
        self, world: WorldFile, action_set: str | None = None, seed: int | None = None, pose: Pose | None = None
    ) -> None:
        self.world = world
        self._wiring = wire_actions(world, action_set)
        self.labels: tuple[str, ...] = tuple(label for label, _ in self._wiring)
        """The action labels, in the world file's order; all the learner knows of the actions."""
        self.camera = Camera(world)
        self.range_sensor = RangeSensor(world)
        self._lighting = 1.0
        self.seed(seed)
        self._body = RobotBody(world, self.start_pose() if pose is None else self.check_pose(pose))

    def seed(self, seed: int | None) -> None:
        """Restart the actuation, sensor and placement streams from ``seed``."""
        streams = np.random.SeedSequence(seed).spawn(3)
        self._actuation, self._sensing, self._placing = (np.random.Generator(np.random.PCG64(s)) for s in streams)

    @property
    def pose(self) -> Pose:
        """Where the robot is now."""
        return self._body.pose

    def state(self) -> SimulatorState:
        """The exact pose and the streams' states, for :meth:`restore`."""
        streams = (self._actuation, self._sensing, self._placing)
        return SimulatorState(*self._body.exact_pose(), *(stream.bit_generator.state for stream in streams))

    def restore(self, state: SimulatorState) -> None:
        """Put the robot and the streams back exactly as :meth:`state` found them.

        Raises:
            RobotError: the pose puts the robot outside the box.
        """
        self.check_pose(Pose(state.x, state.y, 0.0))
        self._body.place_exactly(state.x, state.y, state.angle)
        for stream, saved in zip((self._actuation, self._sensing, self._placing), state[3:], strict=True):
            stream.bit_generator.state = saved

    @property
    def lighting(self) -> float:
        """How bright the light is now, relative to the world file's (1 unless :meth:`set_lighting` changed it)."""
        return self._lighting

    def set_lighting(self, factor: float) -> None:
        """Light the box at ``factor`` times the world file's brightness from the next frame on.

        A change of the world, not noise: clean renders (goal scenes) are lit
        the same way, and the world's per-frame lighting noise still applies on top.

        Raises:
            RobotError: ``factor`` is negative or not finite.
        """
        if not (math.isfinite(factor) and factor >= 0):
            raise RobotError(f"a lighting factor must be finite and not negative, not {factor!r}")
        self._lighting = float(factor)

    def repaint(self, surface: str, rgb: tuple[int, int, int]) -> None:
        """Paint ``surface`` (``north``, ``east``, ``south``, ``west`` or ``floor``) ``rgb`` from the next frame on.

        Raises:
            RobotError: no such surface, or not an RGB colour.
        """
        self.camera.repaint(surface, rgb)

    def check_pose(self, pose: Pose) -> Pose:
        """``pose`` as a :class:`Pose`, if the robot fits inside the box there.

        Raises:
            RobotError: the robot would overlap a wall.
        """
        pose = Pose(float(pose[0]), float(pose[1]), float(pose[2]))
        r, box = self.world.robot.radius, self.world.box
        if not (r <= pose.x <= box.width - r and r <= pose.y <= box.depth - r):
            raise RobotError(f"pose {tuple(pose)} puts the robot (radius {r}) outside the {box.width}x{box.depth} box")
        return pose

    def random_pose(self) -> Pose:
        """A uniformly random pose with the robot clear of the walls, from the placement stream."""
        r, box = self.world.robot.radius, self.world.box
        margin = r + 0.01
        x = float(self._placing.uniform(margin, box.width - margin))
        y = float(self._placing.uniform(margin, box.depth - margin))
        return Pose(x, y, float(self._placing.uniform(0.0, 360.0)))

    def start_pose(self) -> Pose:
        """The world's start pose, or a random one when the world says ``random``."""
        start = self.world.robot.start
        if start == "random":
            return self.random_pose()
        return self.check_pose(Pose(start.x, start.y, start.heading))

    def place(self, pose: Pose) -> None:
        """Put the robot at ``pose`` (it must fit in the box)."""
        self._body.place(self.check_pose(pose))

    def command(self, index: int) -> Action:
        """The motor command that action ``index`` runs."""
        return self._wiring[index][1]

    def perform(self, index: int) -> None:
        """Run the motor command of action ``index``, with the world's actuation noise."""
        action = self.command(index)
        noise = self.world.noise.actuation
        if action.drive is not None:
            distance = action.drive * (1.0 + noise.drive * self._actuation.standard_normal())
            drift = noise.drift * self._actuation.standard_normal()
            self._body.drive(distance, drift)
        else:
            assert action.turn is not None
            self._body.turn(action.turn * (1.0 + noise.turn * self._actuation.standard_normal()))

    def camera_image(self, pose: Pose | None = None, noisy: bool = True) -> np.ndarray:
        """The camera's RGB image from ``pose`` (the robot's by default), mirrored when the world says so.

        The light is :attr:`lighting` times the world file's. With ``noisy`` the
        world's lighting change and pixel noise (one draw a pixel, added to all
        three channels) come from the sensor stream; without, the image is the
        clean render.
        """
        noise = self.world.noise
        brightness = self._lighting
        if noisy and noise.lighting > 0:
            brightness *= max(0.0, 1.0 + noise.lighting * float(self._sensing.standard_normal()))
        image = self.camera.render(self.pose if pose is None else pose, brightness)
        if noisy and noise.image > 0:
            grain = self._sensing.standard_normal((*image.shape[:2], 1), dtype=np.float32) * np.float32(noise.image)
            image = np.clip(image + grain, 0, 255).astype(np.uint8)
        return image[:, ::-1].copy() if noise.mirrored_image else image

    def range_reading(self, pose: Pose | None = None, noisy: bool = True) -> int:
        """The range sensor's reading (counts) from ``pose`` (the robot's by default)."""
        sigma = self.world.noise.range
        error = sigma * float(self._sensing.standard_normal()) if noisy and sigma > 0 else 0.0
        return self.range_sensor.read(self.pose if pose is None else pose, error)
