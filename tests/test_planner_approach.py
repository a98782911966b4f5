"""A search that finds no plan still tells the way to its forecast estimated nearest the goal
(``SearchResult.closest``) and to the nearest that keeps the goal scene in view (``closest_in_view``), and an
agent with ``approach="in-view"`` explores along the latter."""

from dataclasses import replace

import pytest
from hypothesis import given, settings
from paper import PAPER_ROBOT
from pydantic import ValidationError

from sbl_engine.learner import ActionChosen, Agent, PlanNotFound
from sbl_engine.learner.agent import planner_settings
from sbl_engine.learner.evidence import Experience
from sbl_engine.planning import GoalScene, PlannerSettings, search
from sbl_engine.settings import Settings
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import Condition, Observation, Prediction, Rule
from sbl_rules.strategies import observations

RED = Condition("RedWall", "%")


def _wall(size, x=160):
    return Observation({"RedWall": (size, x, 70)})


APPROACH = [
    Rule("1", RED, "F", Prediction("RedWall", ">"), before_past=_wall(1000), after_past=_wall(2000)),
    Rule("2", RED, "L", Prediction("RedWall", "x>"), before_past=_wall(1000), after_past=_wall(1000, 180)),
    Rule("3", RED, "R", Prediction("RedWall", "x<"), before_past=_wall(1000), after_past=_wall(1000, 140)),
]
FAR_GOAL = GoalScene(_wall(12000))

PAPER = PAPER_ROBOT
"""The paper's robot: every action drawn alike, no approach, steps judged by their forecasts, a goal reached
when seen, forecasts from each rule's last success."""


def test_a_search_out_of_budget_gives_the_way_to_its_nearest_forecast():
    """Ten steps forward reach the goal; three expansions find only the start of the approach."""
    found = search(APPROACH, _wall(1000), FAR_GOAL, ("L", "R", "F"), settings=PlannerSettings(budget=3))
    assert found.plan is None and found.closest is not None
    assert found.closest.actions == ("F",) * len(found.closest) and len(found.closest) >= 2
    last = found.closest.steps[-1].expected
    assert FAR_GOAL.estimate(last, _wall(1000)) < FAR_GOAL.estimate(_wall(1000))


def test_a_search_that_finds_a_plan_gives_no_way_but_the_plan():
    found = search(APPROACH, _wall(1000), FAR_GOAL, ("L", "R", "F"), settings=PlannerSettings(budget=30))
    assert found.plan is not None and found.closest is None


def test_no_way_is_given_when_no_forecast_looks_nearer_than_the_start():
    """Only turns, each moving the wall off the scene's place, and a drive that shrinks it."""
    away = [
        APPROACH[1],
        APPROACH[2],
        Rule("4", RED, "B", Prediction("RedWall", "<"), before_past=_wall(2000), after_past=_wall(1000)),
    ]
    found = search(away, _wall(1000), FAR_GOAL, ("L", "R", "B"), settings=PlannerSettings(budget=20))
    assert found.plan is None and found.closest is None


def test_a_way_that_counts_on_a_feature_out_of_view_is_not_given():
    """A turn that makes the goal's wall appear is a hope, not a way, however near it looks (the floor, ten
    times bigger in the scene, is what no forecast brings nearer)."""
    floor = Observation({"WhiteFloor": (20000, 160, 200)})
    scene = GoalScene(Observation({"RedWall": (12000, 160, 70), "WhiteFloor": (200000, 160, 200)}))
    appear = Rule(
        "1",
        Condition("WhiteFloor", "%"),
        "L",
        Prediction("RedWall", "%"),
        before_past=floor,
        after_past=Observation({"RedWall": (1000, 160, 70), "WhiteFloor": (20000, 160, 200)}),
    )
    found = search([appear], floor, scene, ("L",), settings=PlannerSettings(budget=5))
    turned = Observation({"RedWall": (12000, 160, 70), "WhiteFloor": (20000, 160, 200)})
    assert scene.estimate(turned, floor) < scene.estimate(floor)
    assert found.plan is None and found.closest is None


@settings(max_examples=100, deadline=None)
@given(observations(), observations())
def test_the_way_ends_nearer_than_it_starts_and_counts_on_nothing_unseen(start, scene):
    """Whatever the rules, a way given ends at a forecast estimated nearer than the start, with no feature
    that was out of view at the start."""
    goal = GoalScene(scene)
    found = search(APPROACH, start, goal, ("L", "R", "F"), settings=PlannerSettings(budget=4))
    if found.closest is None:
        return
    assert found.plan is None and found.closest.steps
    end = found.closest.steps[-1].expected
    assert goal.estimate(end, start) < goal.estimate(start)
    assert end.features.keys() <= start.features.keys()


def _far_goal_agent(approach, start=(0, 0, 0), at=(4, 5, 4)):
    """An agent that learned the symbolic world, put at ``start`` and given the scene at ``at``, beyond any
    plan its tiny budget can find (from the default start, facing the red wall, the scene's green wall is
    out of view); with the search's settings."""
    world = SymbolicWorld(pose=(2, 3, 0))
    chosen = PAPER.replace(budget=2, approach=approach)
    learner = Agent(world, seed=2, settings=chosen)
    learner.run(200)
    goal = world.scene_at(at)
    world.pose = start
    learner.observe()
    agent = Agent.resume(learner.to_model(), learner.state(), world)
    assert agent.settings == chosen
    agent.set_goal(goal)
    tight = planner_settings(agent.settings)
    assert tight == PlannerSettings(budget=2)
    return agent, goal, tight


def test_a_failed_search_is_a_setback_with_or_without_approach():
    """The switch changes which action follows a failed search, not how failures are counted."""
    plain, _, _ = _far_goal_agent(approach="off", start=(0, 5, 0), at=(0, 1, 0))
    toward, goal, tight = _far_goal_agent(approach="in-view", start=(0, 5, 0), at=(0, 1, 0))
    assert _search_from(toward, goal, tight).closest_in_view is not None
    plain_events, toward_events = plain.step(), toward.step()
    assert any(isinstance(e, PlanNotFound) for e in plain_events)
    assert any(isinstance(e, PlanNotFound) for e in toward_events)
    assert plain.state().setbacks == toward.state().setbacks == 1


def test_with_the_goal_scene_in_view_the_way_in_view_is_the_nearest_way():
    found = search(APPROACH, _wall(1000), FAR_GOAL, ("L", "R", "F"), settings=PlannerSettings(budget=3))
    assert found.closest_in_view is not None and found.closest_in_view == found.closest


def test_without_the_goal_scene_in_view_a_turn_from_walls_it_has_not_is_no_way_in_view():
    """Facing a green wall, with the scene's red one out of view: turning the green wall out of view is
    estimated a step nearer (one feature fewer that the scene has not): a way, but none in view."""
    green = Observation({"GreenWall": (3000, 160, 70)})
    turn = Rule(
        "1",
        Condition("GreenWall", "%"),
        "L",
        Prediction("GreenWall", "~"),
        before_past=green,
        after_past=Observation({}),
    )
    found = search([turn], green, FAR_GOAL, ("L",), settings=PlannerSettings(budget=5))
    assert found.plan is None and found.closest is not None and found.closest.actions == ("L",)
    assert found.closest_in_view is None


@settings(max_examples=100, deadline=None)
@given(observations(), observations())
def test_the_way_in_view_keeps_the_scene_in_view_and_is_no_nearer_than_the_nearest_way(start, scene):
    goal = GoalScene(scene)
    found = search(APPROACH, start, goal, ("L", "R", "F"), settings=PlannerSettings(budget=4))
    if found.closest_in_view is None:
        return
    assert found.closest is not None and found.plan is None
    end = found.closest_in_view.steps[-1].expected
    assert scene.features.keys() <= start.features.keys() and scene.features.keys() <= end.features.keys()
    assert goal.estimate(found.closest.steps[-1].expected, start) <= goal.estimate(end, start) < goal.estimate(start)


def _search_from(agent, goal, tight):
    """The agent's own search from where it stands, as its next step will make it."""
    return search(
        agent.memory,
        agent.observation,
        GoalScene(goal),
        agent.actions,
        settings=tight,
        experience=Experience(agent.state().experience).recent(),
    )


def _first_action(agent):
    (chosen,) = [e for e in agent.step() if isinstance(e, ActionChosen)]
    return chosen


def test_with_the_goal_scene_out_of_view_the_agent_approaching_in_view_draws_as_without_approach():
    """The nearest forecast turns the red wall out of view; ``in-view`` draws instead, as ``off`` does."""
    agent, goal, tight = _far_goal_agent(approach="in-view")
    found = _search_from(agent, goal, tight)
    assert found.closest is not None and found.closest_in_view is None
    plain, _, _ = _far_goal_agent(approach="off")
    assert plain.observation == agent.observation
    chosen, drawn = _first_action(agent), _first_action(plain)
    assert (chosen.source, chosen.action) == ("explore", drawn.action)
    assert replace(agent.state(), settings=None) == replace(plain.state(), settings=None)


def test_with_the_goal_scene_in_view_the_agent_approaching_in_view_steps_along_the_way_in_view():
    """Four cells from the red wall, the scene one cell from it: the way in view drives at the wall."""
    agent, goal, tight = _far_goal_agent(approach="in-view", start=(0, 5, 0), at=(0, 1, 0))
    found = _search_from(agent, goal, tight)
    assert found.plan is None and found.closest_in_view is not None
    chosen = _first_action(agent)
    assert (chosen.source, chosen.action) == ("explore", found.closest_in_view.steps[0].action)
    assert chosen.action == SymbolicWorld().label("forward")


@pytest.mark.parametrize("approach", [True, "any", "on"])
def test_an_unknown_approach_is_refused(approach):
    with pytest.raises(ValidationError, match="approach"):
        Settings.of(approach=approach)
