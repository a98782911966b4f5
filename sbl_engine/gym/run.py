"""Learning lives in Gymnasium worlds: :func:`run_gym`, as ``sbl learn`` runs a symbolic world.

The world is named by a spec string (:func:`~.specs.gym_world`), the agent is
the engine's :class:`~sbl_engine.learner.Agent` with the given
:class:`~sbl_engine.settings.Settings` (the defaults when ``None``), and a goal,
a condition clause such as ``(Reward, >, 0)``, is given after ``goal_after``
actions. The life ends when the goal is reached or after ``max_actions``. By
default a goal is reached only by a plan (``acting.until: plan``): an episode
won by exploration is seen, learned from and counted (``seen_by_chance``), and
the life goes on into the next episode.

>>> run = run_gym("minigrid:MiniGrid-Empty-5x5-v0", seed=0, max_actions=30)
>>> run.summary()["world"], run.summary()["actions"]
('minigrid:MiniGrid-Empty-5x5-v0', 30)
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from sbl_engine.environment import Environment, TimedEnvironment
from sbl_engine.learner import Agent, Event, GoalReached, GoalSeen, PlanFound
from sbl_engine.settings import Settings
from sbl_rules import Clause, ModelError
from sbl_rules.notation import parse_condition

from .specs import gym_world
from .world import GymWorld

__all__ = ["GymRun", "gym_agent", "run_gym"]


def gym_agent(
    world: GymWorld,
    spec: str,
    seed: int,
    settings: Settings | None = None,
    environment: Environment | None = None,
) -> Agent:
    """The agent of a life in ``world`` (made from ``spec``): seeded with ``seed``, with the operator
    priority and the significance the world asks for, acting on ``environment`` (``world`` itself when
    ``None``, or a wrapper of it such as a :class:`~sbl_engine.environment.TimedEnvironment`)."""
    extra: dict[str, object] = {"priority": world.priority} if world.priority is not None else {}
    if world.significance is not None:
        extra["significance"] = world.significance
    acted_on = world if environment is None else environment
    return Agent(acted_on, seed=seed, world=spec, settings=settings, **extra)  # type: ignore[arg-type]


@dataclass
class GymRun:
    """One life in a Gymnasium world: the agent, the world and what they did."""

    world: str
    seed: int
    agent: Agent
    environment: GymWorld
    seconds: float
    goal_at: int | None
    reached_by_plan: bool
    plan_length: int | None
    seen_by_chance: int
    environment_seconds: float = 0.0

    def summary(self) -> dict[str, object]:
        """The run's figures as plain JSON data."""
        counters = self.agent.counters
        return {
            "world": self.world,
            "seed": self.seed,
            "actions": counters.actions,
            "predictions": counters.predictions,
            "surprises": counters.surprises,
            "rules": counters.rules,
            "abstract_rules": counters.abstract_rules,
            "goal_reached": self.goal_at is not None,
            "reached_by_plan": self.reached_by_plan,
            "plan_length": self.plan_length,
            "goal_at": self.goal_at,
            "seen_by_chance": self.seen_by_chance,
            "episodes": self.environment.episodes,
            "seconds": round(self.seconds, 3),
            "environment_seconds": round(self.environment_seconds, 3),
        }


def run_gym(
    spec: str,
    seed: int = 0,
    max_actions: int = 1500,
    goal: str | Clause | None = None,
    on_event: Callable[[Event], None] | None = None,
    *,
    goal_after: int = 0,
    actions: Sequence[str] | None = None,
    settings: Settings | None = None,
) -> GymRun:
    """Learn in the world ``spec`` for up to ``max_actions`` actions, or until ``goal`` is reached.

    Args:
        spec: the world, ``FAMILY:ENV_ID`` (:func:`~.specs.gym_world`).
        seed: seeds the world's first episode and the agent.
        max_actions: the most actions performed.
        goal: a condition clause (text or parsed), e.g. ``"(Reward, >, 0)"``.
        on_event: called with every event, as it happens.
        goal_after: the goal is given after this many actions.
        actions: the action labels to offer (the family's default when ``None``).
        settings: the learner's and the planner's settings (the defaults when ``None``).

    Raises:
        GymError: the world cannot be made (:func:`~.specs.gym_world`).
        NotationError: the goal is not a condition clause.
        ModelError: a prediction clause as goal, ``max_actions`` or ``goal_after`` negative, or a bad setting.
    """
    if max_actions < 0 or goal_after < 0:
        raise ModelError("max_actions and goal_after must not be negative")
    target = parse_condition(goal, source="<goal>") if isinstance(goal, str) else goal
    world = gym_world(spec, seed, actions=actions)
    environment = TimedEnvironment(world)
    agent = gym_agent(world, spec, seed, settings, environment)
    plan_lengths: list[int] = []
    reached: list[GoalReached] = []
    seen: list[GoalSeen] = []
    agent.subscribe(lambda event: reached.append(event) if isinstance(event, GoalReached) else None)
    agent.subscribe(lambda event: seen.append(event) if isinstance(event, GoalSeen) else None)
    agent.subscribe(lambda event: plan_lengths.append(len(event.plan)) if isinstance(event, PlanFound) else None)
    if on_event is not None:
        agent.subscribe(on_event)
    start = time.perf_counter()
    for done in range(max_actions):
        if target is not None and done == goal_after:
            agent.set_goal(target)
        if reached:
            break
        agent.step()
        if reached:
            break
    last = reached[-1] if reached else None
    by_plan = last is not None and last.by_plan
    return GymRun(
        world=spec,
        seed=seed,
        agent=agent,
        environment=world,
        seconds=time.perf_counter() - start,
        environment_seconds=environment.seconds,
        goal_at=agent.counters.actions if last is not None else None,
        reached_by_plan=by_plan,
        plan_length=plan_lengths[-1] if by_plan and plan_lengths else None,
        seen_by_chance=len(seen),
    )
