"""One learning run on the simulated robot, as in the paper's section VII.

:func:`run_learning` puts the robot of a world at a random pose drawn from the
seed, gives it a preset's actions, sensors, priority and action selection
(:mod:`.presets`), and lets the agent learn for up to ``max_actions``. A goal —
a condition clause or one of the world's goal scenes — is assigned after
``goal_after`` actions (runtime goal assignment, section VII.A); the run stops
when it is reached or at ``max_actions``. Everything is drawn from the seed, so
a run is the same for the same arguments.

A run can be checkpointed and continued (``continue_run=True``, as
``sbl learn --resume`` does): :meth:`RunResult.model` saves the robot's world
with the learner (:class:`~sbl_rules.learning.EnvironmentState`), a
``checkpoint`` hook is offered that model after every action and may stop the
run, and a continued run restores the robot and counts ``max_actions`` and
``goal_after`` over the whole life, so that it ends exactly where the run
would have ended had it never stopped (see ``docs/checkpoints.md``).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from functools import partial
from typing import Any

import numpy as np

from sbl_engine.environment import TimedEnvironment
from sbl_engine.learner import Agent, Event, GoalReached, GoalSeen, Operator, PlanFound, Surprise
from sbl_engine.learner.acting import ActionContext
from sbl_engine.learner.agent import resumed_settings
from sbl_engine.learner.surprise import Significance
from sbl_engine.planning.goals import GoalScene
from sbl_engine.robot import RobotEnvironment
from sbl_engine.robot.adapter import RANGE_SENSOR, generator_state, numpy_state
from sbl_engine.robot.goals import sees_goal
from sbl_engine.robot.worldfile import WorldFile
from sbl_engine.settings import Settings
from sbl_rules import Clause, ModelError, Observation, WorldModel
from sbl_rules.learning import EnvironmentState, OperatorState
from sbl_rules.notation.parser import parse_condition

from .presets import Preset
from .presets import preset as find_preset

__all__ = [
    "RANGE_NOISE_NOTICED",
    "CheckpointHook",
    "RunResult",
    "ScriptedOperator",
    "VisionOnly",
    "environment_for",
    "robot_significance",
    "run_learning",
    "scripted_operator",
]

EventSink = Callable[[Event], None]

StepHook = Callable[[Agent, tuple[Event, ...]], None]
"""Called after every action with the agent and the events of that action."""

CheckpointHook = Callable[[int, Callable[[], WorldModel]], bool]
"""Offered, after every action, the life's action count and a function that builds the model to save
(rules, learner state and the robot's world, as :meth:`RunResult.model`); returning ``True`` stops the run."""


class VisionOnly:
    """A robot without its range sensor: every observation lacks ``Range``.

    Every other attribute is the wrapped :class:`RobotEnvironment`'s, and the
    goal scenes lose the reading too, so they ask only what the camera sees.
    """

    def __init__(self, robot: RobotEnvironment) -> None:
        self.robot = robot

    def __getattr__(self, name: str) -> Any:
        return getattr(self.robot, name)

    @property
    def world(self) -> WorldFile:
        """The robot's world file."""
        return self.robot.world

    @property
    def goal_names(self) -> tuple[str, ...]:
        """The world's goal scenes, by name."""
        return self.robot.goal_names

    @property
    def actions(self) -> tuple[str, ...]:
        """The robot's action labels."""
        return self.robot.actions

    def observe(self) -> Observation:
        """The robot's observation without the range reading."""
        return _without_range(self.robot.observe())

    def perform(self, action: str) -> None:
        """Perform ``action`` on the robot."""
        self.robot.perform(action)

    def goal_observation(self, name: str) -> Observation:
        """Goal scene ``name`` without the range reading."""
        return _without_range(self.robot.goal_observation(name))

    def sees_goal(self, name: str, observation: Observation | None = None) -> bool:
        """Whether ``observation`` (the current one by default) sees goal scene ``name``."""
        current = self.observe() if observation is None else observation
        return sees_goal(current, self.goal_observation(name), self.robot.world.goal_tolerance)

    def state(self) -> EnvironmentState:
        """The wrapped robot's whole state (:meth:`RobotEnvironment.state`), its range reading included."""
        return self.robot.state()

    def restore(self, state: EnvironmentState) -> None:
        """Restore the wrapped robot (:meth:`RobotEnvironment.restore`)."""
        self.robot.restore(state)


def _without_range(observation: Observation) -> Observation:
    sensors = {name: value for name, value in observation.sensors.items() if name != RANGE_SENSOR}
    return Observation(observation.features, sensors)


Robot = RobotEnvironment | VisionOnly


def environment_for(world: str, chosen: Preset, seed: int) -> Robot:
    """The robot of ``world`` with the preset's actions and sensors, at a random pose drawn from ``seed``."""
    robot = RobotEnvironment(world, seed=seed, action_set=chosen.action_set)
    robot.place_randomly(seed)
    return robot if chosen.has_range else VisionOnly(robot)


RANGE_NOISE_NOTICED = 2.0 * math.sqrt(2.0)
"""A range difference is noticed beyond this many standard deviations of the range noise: twice the spread
of the difference of two noisy readings of one distance (about 95 % of pure-noise differences are smaller)."""


def robot_significance(robot: Robot) -> Significance:
    """The smallest differences the learner notices on ``robot``: its perceptor's rounding (or the larger
    ``noticed_position`` and ``noticed_size`` its world declares), and a range difference within the range
    noise the world declares (none in ``box``, whose range finder is exact).

    See ``docs/robot.md`` (*What the learner notices*).
    """
    world = robot.world
    perceptor = world.perceptor
    counts = world.noise.range / world.range_sensor.resolution
    position = perceptor.position_quantum if perceptor.noticed_position is None else perceptor.noticed_position
    return Significance(size=perceptor.noticed_size, position=float(position), sensor=RANGE_NOISE_NOTICED * counts)


class ScriptedOperator:
    """The stand-in for set E's human: each action chosen at random and repeated two or three times.

    It follows the agent's plan when there is one (a person watching the robot
    would let it go to its goal) and otherwise picks an action, uniformly, and
    repeats it two or three times, as the paper's operator did to test a new
    rule at once. Its stream and the actions it means to repeat save and
    restore exactly (:meth:`state`, :meth:`restore`).
    """

    def __init__(self, seed: int) -> None:
        self._rng = np.random.Generator(np.random.PCG64(seed + 7919))
        self._pending: list[str] = []

    def __call__(self, recommended: str, context: ActionContext) -> str:
        """The action to perform instead of (or as) ``recommended``."""
        if context.source == "plan":
            self._pending.clear()
            return recommended
        if not self._pending:
            action = context.actions[int(self._rng.integers(len(context.actions)))]
            self._pending.extend([action] * int(self._rng.integers(2, 4)))
        return self._pending.pop(0)

    def state(self) -> OperatorState:
        """Its stream and pending actions as plain data."""
        return OperatorState(generator_state(self._rng.bit_generator.state), tuple(self._pending))

    def restore(self, state: OperatorState) -> None:
        """Go on exactly from ``state``."""
        self._rng.bit_generator.state = numpy_state(state.rng)
        self._pending = list(state.pending)


def scripted_operator(seed: int) -> ScriptedOperator:
    """Set E's scripted stand-in for a person, seeded from ``seed`` (:class:`ScriptedOperator`)."""
    return ScriptedOperator(seed)


@dataclass(frozen=True, slots=True)
class RunResult:
    """What one learning run did (Table 2's counters and the goal's fate).

    Attributes:
        preset: the preset's letter.
        seed: the seed.
        world: the world's name.
        actions: actions performed.
        predictions: rule validations.
        surprises: failed validations.
        rules: rules learned, abstract ones included.
        goal_reached: whether the goal was reached (with ``acting.until`` ``"plan"``, only by a plan).
        reached_by_plan: whether the action that reached it came from a plan.
        plan_length: the length of the plan that reached the goal, or ``None``.
        goal_at: how many actions had been performed when the goal was reached, or ``None``.
        seconds: wall-clock time of the run.
        goal: the run's goal as it was given (a goal scene's name or a condition clause), or ``None``.
        environment_seconds: the part of ``seconds`` spent in the world's ``observe`` and ``perform`` (physics,
            rendering, sensing, perception); the rest is the learner's and the planner's.
        surprises_by_third: surprises in each third of the actions performed.
        agent: the agent, with its model (``agent.to_model()``).
        environment: the robot's world as the run left it (see :meth:`model`).
        interrupted: whether the ``checkpoint`` hook stopped the run.
        seen_by_chance: with ``acting.until`` ``"plan"``, how often the goal came into view after an action no
            plan chose, before it was reached (counted in this run only: a resumed run counts its own).
    """

    preset: str
    seed: int
    world: str
    actions: int
    predictions: int
    surprises: int
    rules: int
    goal_reached: bool
    reached_by_plan: bool
    plan_length: int | None
    goal_at: int | None
    seconds: float
    surprises_by_third: tuple[int, int, int]
    agent: Agent = field(repr=False, compare=False)
    environment: EnvironmentState | None = field(default=None, repr=False, compare=False)
    interrupted: bool = False
    seen_by_chance: int = 0
    environment_seconds: float = 0.0
    goal: str | None = None

    def model(self) -> WorldModel:
        """The model to save: ``agent.to_model()`` with the robot's world in its learner state.

        ``run_learning(..., resume=model, continue_run=True)`` goes on from it exactly.
        """
        return _with_environment(self.agent.to_model(), self.environment)

    def summary(self) -> dict[str, object]:
        """The result as plain JSON data (without the agent)."""
        return {
            "preset": self.preset,
            "seed": self.seed,
            "world": self.world,
            "goal": self.goal,
            "actions": self.actions,
            "predictions": self.predictions,
            "surprises": self.surprises,
            "rules": self.rules,
            "goal_reached": self.goal_reached,
            "reached_by_plan": self.reached_by_plan,
            "plan_length": self.plan_length,
            "goal_at": self.goal_at,
            "seconds": round(self.seconds, 3),
            "environment_seconds": round(self.environment_seconds, 3),
            "surprises_by_third": list(self.surprises_by_third),
            "seen_by_chance": self.seen_by_chance,
        }


def _goal(robot: Robot, goal: str | Clause | None) -> tuple[Clause | None, str | None]:
    """The goal's condition clause, or the name of the world's goal scene it is (perceived only when the
    goal is assigned: ``docs/algorithm.md``, *When a goal scene is perceived*)."""
    if goal is None or isinstance(goal, Clause):
        return goal, None
    if goal in robot.goal_names:
        return None, goal
    try:
        return parse_condition(goal, source="<goal>"), None
    except Exception as error:
        known = ", ".join(robot.goal_names)
        raise ModelError(f"goal {goal!r} is neither a goal scene ({known}) nor a condition clause: {error}") from None


def run_learning(
    world: str = "box",
    preset: str | Preset = "A",
    seed: int = 0,
    max_actions: int = 400,
    goal: str | Clause | None = None,
    goal_after: int | None = None,
    resume: WorldModel | None = None,
    operator: Operator | None = None,
    on_event: EventSink | None = None,
    *,
    settings: Settings | None = None,
    continue_run: bool = False,
    checkpoint: CheckpointHook | None = None,
    on_step: StepHook | None = None,
    on_world: Callable[[Robot], None] | None = None,
) -> RunResult:
    """Learn on the robot of ``world`` with ``preset`` for up to ``max_actions`` actions.

    Args:
        world: the world's name or file.
        preset: a preset letter (Table 1) or a :class:`Preset`.
        seed: seeds the start pose, every noise stream and the agent.
        max_actions: the most actions performed.
        goal: a condition clause (text or :class:`Clause`) or the name of one of the world's goal scenes
            (perceived when the goal is assigned, with the labels the robot has given by then).
        goal_after: the goal is assigned after this many actions (``None``: 0).
        resume: a model to go on from: its rules, and its learner state when it carries one
            (``WorldModel.learner``; the agent then resumes its counters, random stream and goal).
            Unless the run is continued, the robot is put at the seed's pose all the same, and the
            agent re-reads what it sees, as after being moved by hand; the robot's perceptor is
            given the features the model's robot had named (when the state carries its
            environment), so that the rules' labels mean the same colours here.
        operator: who confirms or overrides each action; set E's scripted stand-in when the
            preset's selection is ``human`` and none is given.
        on_event: called with every event, as it happens.
        settings: the learner's and the planner's settings (:class:`~sbl_engine.settings.Settings`).
            ``None``: the defaults, or, from a model that saved its settings, those.
        continue_run: go on with the run that saved ``resume`` (``sbl learn --resume``): the robot's
            world is restored when the learner state carries it (``environment``, as
            :meth:`RunResult.model` saves it), and ``max_actions`` and ``goal_after`` count the
            life's actions, the resumed ones included. The goal is then assigned when the life
            reaches ``goal_after`` actions (at once when it is past them), unless the saved run
            had assigned that very goal already; if the agent no longer pursues it, it was
            reached and the run is over: nothing more is done. Without a ``goal``, the saved run's
            goal and ``goal_after`` are taken, unless that goal was reached (the life then goes on
            learning without one); the settings are the saved ones (``settings``, when
            given, must equal them). So a run resumed from any of its checkpoints with no more than
            ``max_actions`` ends exactly as it would have without stopping.
        on_step: called after every action with the agent and the events of that action, to measure
            what the events alone do not show (the observation, the rules in memory).
        checkpoint: offered the model after every action (:data:`CheckpointHook`); returning
            ``True`` stops the run there (``RunResult.interrupted``).
        on_world: called with the robot once it is placed, before the first action: the console
            names each feature with its colour from ``robot.perceptor.alias``.

    Raises:
        ModelError: an unknown preset, a bad goal, ``max_actions``/``goal_after`` negative, or, continuing
            a run, settings or a preset other than the saved ones.
        RobotError: the saved pose does not fit in this world's box.
    """
    chosen = preset if isinstance(preset, Preset) else _preset(preset)
    if max_actions < 0 or (goal_after is not None and goal_after < 0):
        raise ModelError("max_actions and goal_after must not be negative")
    start = time.perf_counter()
    robot = environment_for(world, chosen, seed)
    state = resume.learner if resume is not None else None
    remembered = state.environment if state is not None else None
    saved = remembered if continue_run else None
    if saved is not None:
        if saved.preset is not None and saved.preset != chosen.name:
            raise ModelError(f"preset is {chosen.name}, but the model was learned with set {saved.preset}")
        robot.restore(saved)
        pursued = state is not None and (state.goal_scene is not None or state.goal_condition is not None)
        if goal is None and (saved.goal is None or pursued):
            goal, goal_after = saved.run_goal, saved.goal_after if goal_after is None else goal_after
    elif remembered is not None:
        robot.remember(remembered.features)
    goal_after = 0 if goal_after is None else goal_after
    if on_world is not None:
        on_world(robot)
    target, scene = _goal(robot, goal)
    if operator is None and chosen.selection == "human":
        operator = scripted_operator(seed)
        if saved is not None and saved.operator is not None:
            operator.restore(saved.operator)
    if state is not None:
        settings = resumed_settings(state, settings) if continue_run or settings is None else settings
    timed = TimedEnvironment(robot)
    arguments: dict[str, Any] = {
        "exploration": "random" if chosen.selection == "random" else "biased",
        "operator": operator,
        "significance": robot_significance(robot),
        "settings": settings,
    }
    if scene is not None:
        arguments["matcher"] = partial(_sees, robot)
    if state is not None:
        agent = Agent(timed, model=resume, state=state, **arguments)
        if saved is None:
            agent.observe()
    else:
        agent = Agent(timed, seed=seed, priority=chosen.priority, model=resume, world=robot.world.name, **arguments)
    text = scene if scene is not None else (str(target) if target is not None else None)
    run = _Run(chosen, seed, robot, operator, target, scene, text, goal_after, max_actions, timed)
    run.assigned = saved is not None and text is not None and saved.goal == text
    first = agent.counters.actions if continue_run else 0
    if run.assigned and agent.goal is None:
        first = max_actions
    return _live(agent, run, first, on_event, checkpoint, start, on_step)


@dataclass(slots=True)
class _Run:
    """What a run was asked to do, beside its agent, and whether its goal is assigned yet."""

    chosen: Preset
    seed: int
    robot: Robot
    operator: Operator | None
    goal: Clause | None
    scene: str | None
    goal_text: str | None
    goal_after: int
    max_actions: int
    timed: TimedEnvironment
    assigned: bool = False

    def wanted(self) -> bool:
        """Whether the run has a goal to assign."""
        return self.goal is not None or self.scene is not None

    def assignment(self) -> GoalScene | Clause | None:
        """The goal to give the agent now: a goal scene is perceived now, as the world looks now."""
        if self.scene is not None:
            return GoalScene(self.robot.goal_observation(self.scene), self.scene)
        return self.goal

    def environment(self) -> EnvironmentState:
        """The robot's world now, with the goal assigned and set E's scripted operator."""
        operator = self.operator.state() if isinstance(self.operator, ScriptedOperator) else None
        goal = self.goal_text if self.assigned else None
        return replace(
            self.robot.state(),
            goal=goal,
            operator=operator,
            preset=self.chosen.name,
            run_goal=self.goal_text,
            goal_after=self.goal_after if self.goal_text is not None else 0,
        )


def _with_environment(model: WorldModel, environment: EnvironmentState | None) -> WorldModel:
    if environment is None or model.learner is None:
        return model
    return replace(model, learner=replace(model.learner, environment=environment))


def _preset(name: str) -> Preset:
    try:
        return find_preset(name)
    except KeyError as error:
        raise ModelError(str(error.args[0])) from None


def _sees(robot: Robot, observation: Observation, scene: Observation) -> bool:
    return sees_goal(observation, scene, robot.world.goal_tolerance)


def _live(
    agent: Agent,
    run: _Run,
    first: int,
    on_event: EventSink | None,
    checkpoint: CheckpointHook | None,
    start: float,
    on_step: StepHook | None = None,
) -> RunResult:
    surprised: list[int] = []
    plan_lengths: list[int] = []
    reached: list[GoalReached] = []
    seen: list[GoalSeen] = []
    agent.subscribe(lambda event: reached.append(event) if isinstance(event, GoalReached) else None)
    agent.subscribe(lambda event: seen.append(event) if isinstance(event, GoalSeen) else None)
    if on_event is not None:
        agent.subscribe(on_event)
    interrupted = False
    for done in range(first, run.max_actions):
        if run.wanted() and not run.assigned and done >= run.goal_after:
            agent.set_goal(run.assignment())
            run.assigned = True
            if reached:
                break
        events = agent.step()
        if on_step is not None:
            on_step(agent, events)
        surprised.append(sum(1 for event in events if isinstance(event, Surprise)))
        plan_lengths.extend(len(event.plan.steps) for event in events if isinstance(event, PlanFound))
        if reached:
            break
        if checkpoint is not None and checkpoint(
            agent.counters.actions, lambda: _with_environment(agent.to_model(), run.environment())
        ):
            interrupted = True
            break
    return _result(agent, run, surprised, plan_lengths, reached, len(seen), interrupted, start)


def _result(
    agent: Agent,
    run: _Run,
    surprised: list[int],
    plan_lengths: list[int],
    reached: list[GoalReached],
    seen: int,
    interrupted: bool,
    start: float,
) -> RunResult:
    last = reached[-1] if reached else None
    counters = agent.counters
    return RunResult(
        preset=run.chosen.name,
        seed=run.seed,
        world=run.robot.world.name,
        actions=counters.actions,
        predictions=counters.predictions,
        surprises=counters.surprises,
        rules=counters.rules,
        goal_reached=last is not None,
        reached_by_plan=last is not None and last.by_plan,
        plan_length=plan_lengths[-1] if last is not None and last.by_plan and plan_lengths else None,
        goal_at=counters.actions if last is not None else None,
        seconds=time.perf_counter() - start,
        environment_seconds=run.timed.seconds,
        goal=run.goal_text,
        surprises_by_third=_thirds(surprised),
        agent=agent,
        environment=run.environment(),
        interrupted=interrupted,
        seen_by_chance=seen,
    )


def _thirds(counts: list[int]) -> tuple[int, int, int]:
    size = len(counts)
    cuts = [0, size // 3, 2 * size // 3, size]
    return (sum(counts[cuts[0] : cuts[1]]), sum(counts[cuts[1] : cuts[2]]), sum(counts[cuts[2] : cuts[3]]))
