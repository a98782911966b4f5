"""The SBL environment: the robot as the learner meets it, action labels in, observations out.

:class:`RobotEnvironment` is a thin adapter over the Gymnasium environment
(:class:`~sbl_engine.robot.gym_env.BoxWorldEnv`), so the learner and any
baseline drive the very same simulation. It adds only perception: a stateful
:class:`~sbl_engine.robot.perceptor.Perceptor` turns each camera frame and the
range reading into an :class:`~sbl_rules.Observation` with features
``OBJ1``, ``OBJ2``, ... and the scalar sensor ``Range`` (counts of 0.1 inch
in ``box``). The learner sees the labels and the observations, nothing else;
``pose``, the goal helpers and the changes of the world (:meth:`RobotEnvironment.place`,
:meth:`~RobotEnvironment.set_lighting`, :meth:`~RobotEnvironment.repaint`) are for
tooling and experiments. :meth:`RobotEnvironment.state`
and :meth:`RobotEnvironment.restore` save and restore the whole robot exactly
(pose, random streams, the perceptor's memory, the goal scenes) as plain data,
an :class:`~sbl_rules.learning.EnvironmentState`.

>>> env = RobotEnvironment("box", seed=3)
>>> env.actions
('FORWARD', 'BACKWARD', 'LEFT', 'RIGHT')
>>> before = env.observe(); env.perform("LEFT"); env.observe() != before
True
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from sbl_rules import Observation
from sbl_rules.learning import EnvironmentState, GeneratorState, RememberedFeature

from .errors import RobotError
from .geometry import Pose
from .goals import goal_pose, perceive_goal, sees_goal
from .gym_env import BoxWorldEnv
from .perceptor import RANGE_SENSOR, Perceptor, Prototype, colour_alias, perceive_frame
from .simulator import SimulatorState
from .worldfile import WorldFile

__all__ = ["RANGE_SENSOR", "RobotEnvironment", "generator_state", "numpy_state"]


class RobotEnvironment:
    """The simulated robot for the learner: ``actions``, ``observe()``, ``perform(action)``.

    Args:
        world: a world name (``"box"``), a world file path, or a loaded :class:`WorldFile`.
        seed: seed of every random stream and of the start pose.
        action_set: which action set the robot is given (the world's default when ``None``).
        pose: a start pose instead of the world's (random in ``box``).
    """

    def __init__(
        self,
        world: str | Path | WorldFile = "box",
        *,
        seed: int | None = 0,
        action_set: str | None = None,
        pose: Pose | tuple[float, float, float] | None = None,
    ) -> None:
        self.env = BoxWorldEnv(world, action_set)
        """The Gymnasium environment underneath."""
        self.world = self.env.world
        self.perceptor = Perceptor(self.world.perceptor)
        """The perceptor, with its memory of the features seen so far."""
        self.env.reset(seed=seed, options=None if pose is None else {"pose": tuple(pose)})
        self._observation: Observation | None = None
        self._goals: dict[str, Observation] = {}

    @property
    def actions(self) -> tuple[str, ...]:
        """The action labels; they tell the learner nothing about the motor commands."""
        return self.env.labels

    @property
    def pose(self) -> Pose:
        """Where the robot is (for tooling; the learner never reads it)."""
        return self.env.simulator.pose

    def observe(self) -> Observation:
        """What the robot perceives now; the same observation until the next action."""
        if self._observation is None:
            frame = self.env.last_observation
            self._observation = perceive_frame(self.perceptor, frame["image"], self.env.last_reading)
        return self._observation

    def perform(self, action: str) -> None:
        """Run the motor command behind the label ``action``.

        Raises:
            RobotError: ``action`` is not one of :attr:`actions`.
        """
        try:
            index = self.actions.index(action)
        except ValueError:
            raise RobotError(f"unknown action {action!r}; the robot's actions are {', '.join(self.actions)}") from None
        self.env.step(index)
        self._observation = None

    def place(self, pose: Pose | tuple[float, float, float]) -> None:
        """Put the robot at ``pose`` without moving there (for tooling and experiments)."""
        self.env.reset(options={"pose": tuple(pose)})
        self._observation = None

    def place_randomly(self, seed: int) -> Pose:
        """Reseed every random stream with ``seed`` and put the robot at a random pose; returns it."""
        self.env.reset(seed=seed, options={"pose": "random"})
        self._observation = None
        return self.pose

    def set_lighting(self, factor: float) -> None:
        """Light the box at ``factor`` times the world file's brightness, from the next frame on.

        The goal scenes perceived so far are kept: a scene given in one light
        is still the goal in another, and recognising it is the robot's task.

        Raises:
            RobotError: ``factor`` is negative or not finite.
        """
        self.env.simulator.set_lighting(factor)

    def repaint(self, surface: str, rgb: tuple[int, int, int]) -> None:
        """Paint ``surface`` (a wall's side or ``"floor"``) ``rgb``, from the next frame on.

        The goal scenes perceived so far are forgotten, since they showed the
        old paint and no longer exist: the next :meth:`goal_observation`
        perceives the scene at its pose as it looks now.

        Raises:
            RobotError: no such surface, or not an RGB colour.
        """
        self.env.simulator.repaint(surface, rgb)
        self._goals.clear()

    @property
    def goal_names(self) -> tuple[str, ...]:
        """The world's goal scenes, by name."""
        return tuple(self.world.goals)

    def goal_pose(self, name: str) -> Pose:
        """The pose of goal scene ``name``.

        Raises:
            RobotError: the world has no such goal.
        """
        return goal_pose(self.world, name)

    def goal_observation(self, name: str) -> Observation:
        """The goal scene ``name``: what the robot perceives at its pose, without noise.

        The scene is perceived through the robot's own perceptor, so its
        features carry the labels the robot uses (an unfamiliar scene may add
        labels to its memory). The result is kept: asking again gives the same
        observation.
        """
        if name not in self._goals:
            self._goals[name] = perceive_goal(self.env.simulator, self.perceptor, self.goal_pose(name))
        return self._goals[name]

    def sees_goal(self, name: str, observation: Observation | None = None) -> bool:
        """Whether ``observation`` (the current one by default) counts as seeing goal scene ``name``."""
        current = self.observe() if observation is None else observation
        return sees_goal(current, self.goal_observation(name), self.world.goal_tolerance)

    def state(self) -> EnvironmentState:
        """The whole robot as plain data: exact pose, random streams, perceptor memory, current observation.

        The current frame is perceived first if it has not been yet. The
        goal scenes perceived so far are kept (a scene's labels depend on what
        the perceptor remembered when it saw it); ``goal`` and ``operator``
        are left for the run to fill in.
        """
        observation = self.observe()
        sim = self.env.simulator.state()
        return EnvironmentState(
            x=sim.x,
            y=sim.y,
            angle=sim.angle,
            actuation=generator_state(sim.actuation),
            sensing=generator_state(sim.sensing),
            placing=generator_state(sim.placing),
            reseeding=generator_state(self.env.np_random.bit_generator.state),
            observation=observation,
            features=tuple(RememberedFeature(p.name, p.vector, p.rgb) for p in self.perceptor.memory),
            goal_scenes=tuple(self._goals.items()),
        )

    def restore(self, state: EnvironmentState) -> None:
        """Put the robot back exactly as :meth:`state` found it; it goes on as if never stopped.

        The Gymnasium layer's last frame is not saved: :meth:`observe` gives
        the saved observation until the next action renders a new frame.

        Raises:
            RobotError: the pose puts the robot outside this world's box.
        """
        self.env.simulator.restore(
            SimulatorState(
                state.x,
                state.y,
                state.angle,
                numpy_state(state.actuation),
                numpy_state(state.sensing),
                numpy_state(state.placing),
            )
        )
        self.env.np_random.bit_generator.state = numpy_state(state.reseeding)
        self.perceptor.restore(tuple(Prototype(f.name, f.colour, f.rgb, colour_alias(f.rgb)) for f in state.features))
        self._observation = state.observation
        self._goals = dict(state.goal_scenes)

    def remember(self, features: Sequence[RememberedFeature]) -> None:
        """Give the perceptor the features a learner named before, as a saved model remembers them.

        Labels are dynamic (``OBJ1`` is the first colour seen), so a model's
        rules speak of the colours its own robot named; a robot that goes on
        from the model somewhere else must call the same colours by the same
        names, and name only new ones anew. What was perceived here so far
        (the current observation, the goal scenes) is perceived again.
        """
        self.perceptor.restore(tuple(Prototype(f.name, f.colour, f.rgb, colour_alias(f.rgb)) for f in features))
        self._observation = None
        self._goals.clear()


def generator_state(state: Mapping[str, Any]) -> GeneratorState:
    """A PCG64 ``bit_generator.state`` mapping as plain integers.

    Raises:
        RobotError: the stream is not PCG64.
    """
    if state.get("bit_generator") != "PCG64":
        raise RobotError(f"the robot's random streams must be PCG64, not {state.get('bit_generator')}")
    inner = state["state"]
    return GeneratorState(int(inner["state"]), int(inner["inc"]), int(state["has_uint32"]), int(state["uinteger"]))


def numpy_state(state: GeneratorState) -> dict[str, Any]:
    """The PCG64 ``bit_generator.state`` mapping of ``state``."""
    return {
        "bit_generator": "PCG64",
        "state": {"state": state.state, "inc": state.inc},
        "has_uint32": state.has_uint32,
        "uinteger": state.uinteger,
    }
