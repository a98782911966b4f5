"""The SBL side of the comparison: one agent, the goals one after another, its model kept.

The robot and the agent are built as :func:`sbl_engine.experiments.run.run_learning`
builds them (the preset's actions, sensors, priority and selection; the
robot's noise thresholds; its goal test as the scene matcher; set E's scripted
operator; the robot's settings, with :data:`SETTINGS`), and the first goal scene
is perceived before the agent's first look, as there; so with one goal the agent
acts exactly as ``run_learning(..., settings=SETTINGS)`` with ``goal_after=0``
does (a test checks it).

A leg is reached when the goal is seen at the end of a plan's action
(``GoalReached.by_plan``). When it is seen by chance first, the agent has no
goal for a while: it explores until it no longer sees the scene and is then
given the goal again. The leg's count goes on through all of that.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import partial

from sbl_engine.experiments.presets import Preset, preset
from sbl_engine.experiments.run import Robot, environment_for, robot_significance, scripted_operator
from sbl_engine.learner import Agent, Event, GoalReached, NoChange, PlanFound, Surprise
from sbl_engine.planning.goals import GoalScene
from sbl_engine.robot.goals import sees_goal
from sbl_engine.settings import Settings
from sbl_rules import Observation

from .legs import Leg, pose_tuple

__all__ = ["SETTINGS", "SblRun", "sbl_agent", "sbl_legs"]

SETTINGS = Settings.of(until="seen")
"""The SBL agent's settings: the robot's, but a goal is reached whenever it is seen, by plan or not, so that a
leg can tell the first sighting from the plan that reaches the goal (the goal cleared at a sighting by
chance is given again, see the module docstring)."""


def _sees(robot: Robot, observation: Observation, scene: Observation) -> bool:
    return sees_goal(observation, scene, robot.world.goal_tolerance)


def sbl_agent(robot: Robot, chosen: Preset, seed: int) -> Agent:
    """The agent ``run_learning`` would make for ``robot`` with :data:`SETTINGS` (a goal-scene run, no model to
    resume)."""
    operator = scripted_operator(seed) if chosen.selection == "human" else None
    return Agent(
        robot,  # type: ignore[arg-type]
        seed=seed,
        priority=chosen.priority,
        exploration="random" if chosen.selection == "random" else "biased",
        operator=operator,
        significance=robot_significance(robot),
        matcher=partial(_sees, robot),
        world=robot.world.name,
        settings=SETTINGS,
    )


@dataclass(slots=True)
class _Plan:
    step: int
    length: int
    start: tuple[float, float, float]


class SblRun:
    """One SBL agent on one seed's robot, given goal scenes one after another.

    Args:
        world: the world's name or file.
        preset_name: the preset (Table 1's letter).
        seed: seeds the start pose, the noise and the agent.

    Each goal scene is perceived when its leg gives it, after the agent's first look, as in ``run_learning``.
    """

    def __init__(self, world: str, preset_name: str, seed: int) -> None:
        self.preset = preset(preset_name)
        self.robot = environment_for(world, self.preset, seed)
        self.agent = sbl_agent(self.robot, self.preset, seed)
        self._plan: _Plan | None = None
        self._reached: list[GoalReached] = []
        self._counts = {"surprises": 0, "no_change": 0, "plans": 0}
        self.agent.subscribe(self._on_event)

    def _on_event(self, event: Event) -> None:
        if isinstance(event, Surprise):
            self._counts["surprises"] += 1
        elif isinstance(event, NoChange):
            self._counts["no_change"] += 1
        if isinstance(event, PlanFound):
            self._counts["plans"] += 1
            self._plan = _Plan(event.step, len(event.plan.steps), pose_tuple(self.robot.pose))
        elif isinstance(event, GoalReached):
            self._reached.append(event)

    def leg(self, goal: str, budget: int) -> Leg:
        """Give goal scene ``goal`` from where the robot stands and act until it is reached by plan or ``budget``."""
        robot, agent = self.robot, self.agent
        scene = GoalScene(robot.goal_observation(goal))
        start, begin = pose_tuple(robot.pose), agent.counters.actions
        if robot.sees_goal(goal):
            return Leg(goal, start, True, 0, 0, {"plan_length": 0, "plan_actions": 0, "rules": agent.counters.rules})
        self._reached.clear()
        self._counts = dict.fromkeys(self._counts, 0)
        first_seen: int | None = None
        agent.set_goal(scene)
        while agent.counters.actions - begin < budget:
            if agent.goal is None and not robot.sees_goal(goal):
                agent.set_goal(scene)
            agent.step()
            done = agent.counters.actions - begin
            if self._reached and first_seen is None:
                first_seen = done
            by_plan = next((event for event in self._reached if event.by_plan), None)
            self._reached.clear()
            if by_plan is not None:
                return Leg(goal, start, True, done, first_seen, self._plan_details(by_plan))
        agent.set_goal(None)
        return Leg(goal, start, False, budget, first_seen, self._figures())

    def _figures(self) -> dict[str, object]:
        """The leg's surprises, ``NoChange`` events (a rule was due, nothing changed), plans found, rules."""
        return {**self._counts, "rules": self.agent.counters.rules}

    def _plan_details(self, reached: GoalReached) -> dict[str, object]:
        plan = self._plan
        assert plan is not None, "a goal reached by plan follows a plan found"
        return {
            **self._figures(),
            "plan_length": plan.length,
            "plan_actions": reached.step + 1 - plan.step,
            "plan_start": list(plan.start),
        }


def sbl_legs(world: str, preset_name: str, seed: int, goals: tuple[str, ...], budget: int) -> list[Leg]:
    """The legs of one SBL agent given ``goals`` in order, ``budget`` actions at most a leg."""
    run = SblRun(world, preset_name, seed)
    return [run.leg(goal, budget) for goal in goals]
