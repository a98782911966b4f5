"""SBL on the same environments and seeds: one life, never reset, counted as the RL learners are.

**MiniGrid.** The agent is built as :func:`sbl_engine.gym.run_gym` builds it, in the world
``minigrid:ENV_ID`` seeded with the seed, and given the goal ``(Reward, >, 0)`` from its first action.
The world resets the environment itself when an episode ends (the next action starts the next
episode), so the life goes on across episodes. The goal is reached only by a plan (``acting.until:
plan``, the default); an episode won by exploration is counted as a success all the same, as an RL
learner's episode is, whatever chose its actions. When a plan reaches the goal the agent has no goal
any more: it is given the goal again as soon as the next episode has begun. So the agent pursues the
goal in every episode, and every episode that ends is counted by :class:`~.window.SuccessWindow`,
exactly as the RL learners' are (success: the episode ended with a positive reward). Steps are the
environment's steps (:attr:`~sbl_engine.gym.GymWorld.steps`; the action that resets it is not one, as
a vector environment's automatic reset is not). The life ends when the rate is reached or after the
budget of actions.

**The box world.** The robot's life never resets and no episode ends in it: the run is
``run_learning(preset="A", goal="red-blue", goal_after=0)``, which ends when a plan reaches the goal
scene. It gives the first success by plan and the first sighting by any means; the rate over a window
of episodes has no meaning there and is left out (``None``).
"""

from __future__ import annotations

import time

from sbl_engine.environment import TimedEnvironment
from sbl_engine.experiments.run import run_learning
from sbl_engine.gym import REWARD, gym_agent, gym_world
from sbl_engine.learner import Event, GoalReached, GoalSeen
from sbl_engine.settings import Settings
from sbl_rules.notation import parse_condition

from .envs import EnvSpec
from .window import RATE, WINDOW, SuccessWindow

__all__ = ["GOAL", "sbl_run"]

GOAL = "(Reward, >, 0)"
"""SBL's goal in a MiniGrid world: an episode won."""


def sbl_run(
    spec: EnvSpec,
    seed: int,
    budget: int,
    *,
    window: int = WINDOW,
    rate: float = RATE,
    settings: Settings | None = None,
) -> dict[str, object]:
    """SBL's life in ``spec`` from ``seed``, at most ``budget`` actions; its figures as plain JSON data.

    The figures are those of :meth:`SuccessWindow.figures` (``None`` for the box world's rate), with
    ``first_by_plan`` (environment steps by the first goal reached by plan), ``actions``, ``steps``,
    ``seconds`` (wall time of the life) and ``environment_seconds`` (its part in the world).
    """
    if spec.family == "box":
        return _box(spec, seed, budget)
    world = gym_world(spec.sbl_world, seed)
    environment = TimedEnvironment(world)
    agent = gym_agent(world, spec.sbl_world, seed, settings, environment)
    goal = parse_condition(GOAL, source="<goal>")
    by_plan: list[GoalReached] = []
    agent.subscribe(lambda event: by_plan.append(event) if isinstance(event, GoalReached) and event.by_plan else None)
    counting = SuccessWindow(window, rate)
    first_by_plan: int | None = None
    plans_reached = 0
    ended = 0
    start = time.perf_counter()
    while agent.counters.actions < budget and not counting.reached:
        if agent.goal is None and not world.ended:
            agent.set_goal(goal)
        agent.step()
        if by_plan:
            plans_reached += len(by_plan)
            by_plan.clear()
            if first_by_plan is None:
                first_by_plan = world.steps
        if world.episodes > ended:
            ended = world.episodes
            counting.record(world.observe().sensors[REWARD] > 0, world.steps)
    return {
        **counting.figures(),
        "first_by_plan": first_by_plan,
        "reached_by_plan": plans_reached,
        "actions": agent.counters.actions,
        "steps": world.steps,
        "seconds": round(time.perf_counter() - start, 3),
        "environment_seconds": round(environment.seconds, 3),
    }


def _box(spec: EnvSpec, seed: int, budget: int) -> dict[str, object]:
    """Preset A's robot with the goal scene from its first action, until a plan reaches it or ``budget``."""
    sightings: list[int] = []

    def on_event(event: Event) -> None:
        if isinstance(event, GoalSeen | GoalReached):
            sightings.append(event.step + 1)

    start = time.perf_counter()
    result = run_learning(
        world=spec.sbl_world,
        preset="A",
        seed=seed,
        max_actions=budget,
        goal=spec.env_id,
        goal_after=0,
        on_event=on_event,
    )
    return {
        "episodes": None,
        "successes": len(sightings),
        "first_success": sightings[0] if sightings else None,
        "rate_reached": None,
        "best_rate": None,
        "curve": [],
        "first_by_plan": result.goal_at if result.reached_by_plan else None,
        "reached_by_plan": int(result.reached_by_plan),
        "actions": result.actions,
        "steps": result.actions,
        "seconds": round(time.perf_counter() - start, 3),
        "environment_seconds": round(result.environment_seconds, 3),
    }
