"""The detour of exploration after failed plans, and ``detour_ends_in_view``: a detour that ends when a plan
is found with every feature of the goal scene in view."""

from dataclasses import replace
from itertools import product

import pytest

from sbl_engine.learner import ActionChosen, Agent, PlanFound, PlanNotFound
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import Observation
from sbl_rules.io.formats import dumps, loads

POSES = [(x, y, h) for x, y, h in product(range(5), range(6), range(0, 8, 2))]


@pytest.fixture(scope="module")
def learned():
    world = SymbolicWorld(pose=(2, 3, 0))
    agent = Agent(world, seed=0)
    agent.run(400)
    return world, agent


def on_detour(learned, start, scene, **settings):
    """An agent resumed from the learned one at ``start``, with ``scene`` the goal, at the start of a detour
    (reached only by plan, so that a scene seen while exploring does not end the detour)."""
    world, agent = learned
    world.pose = start
    agent.observe()
    agent.set_goal(scene)
    state = replace(agent.state(), exploring=3, setbacks=0)
    return Agent.resume(agent.to_model(), state, world, reach_by_plan=True, **settings)


def steps(agent, count):
    return [event for _ in range(count) for event in agent.step()]


def view_at(world, pose):
    world.pose = pose
    return world.observe()


def in_view_goals(learned):
    """(start, goal scene) pairs whose scene's features are all in view at the start, not matched there."""
    world, _ = learned
    for start, goal in product(POSES[::5], POSES[::7]):
        seen, scene = view_at(world, start), world.scene_at(goal)
        if scene.features and scene.features.keys() <= seen.features.keys() and seen != scene:
            yield start, scene


def test_a_detour_ends_at_a_plan_found_with_the_goals_features_in_view(learned):
    ended = 0
    for start, scene in in_view_goals(learned):
        watchful = on_detour(learned, start, scene, detour_ends_in_view=True)
        first = watchful.step()
        (chosen,) = [e for e in first if isinstance(e, ActionChosen)]
        if any(isinstance(e, PlanFound) for e in first):
            assert chosen.source == "plan" and watchful.state().exploring == 0
            ended += 1
        plain = on_detour(learned, start, scene)
        (explored,) = [e for e in plain.step() if isinstance(e, ActionChosen)]
        assert explored.source == "explore" and plain.state().exploring == 2
    assert ended >= 3


def test_out_of_view_the_detour_is_taken_whole_and_is_the_same_run(learned):
    world, _ = learned
    away = world.scene_at((4, 5, 4))
    start = next(pose for pose in POSES if not away.features.keys() <= view_at(world, pose).features.keys())
    watchful = on_detour(learned, start, away, detour_ends_in_view=True)
    events = steps(watchful, 3)
    assert not any(isinstance(e, (PlanFound, PlanNotFound)) for e in events)
    assert all(e.source == "explore" for e in events if isinstance(e, ActionChosen))
    plain = on_detour(learned, start, away)
    assert [e for e in steps(plain, 3) if isinstance(e, ActionChosen)] == [
        e for e in events if isinstance(e, ActionChosen)
    ]


def test_a_search_that_finds_nothing_on_a_detour_is_no_setback(learned):
    start, scene = next(in_view_goals(learned))
    beyond = Observation({name: (10**9, 1, 1) for name in scene.features}, scene.sensors)
    watchful = on_detour(learned, start, beyond, detour_ends_in_view=True)
    events = watchful.step()
    assert any(isinstance(e, PlanNotFound) for e in events)
    assert (watchful.state().exploring, watchful.state().setbacks) == (2, 0)


def test_a_detour_that_began_with_the_goal_in_view_is_taken_whole(learned):
    """Plans that failed with the goal's features in view are not ended by another such plan: a search that finds
    none there starts the detour (``patience`` 1), which is marked and taken whole, and saved so."""
    world, agent = learned
    start, scene = next(in_view_goals(learned))
    beyond = Observation({name: (10**9, 1, 1) for name in scene.features}, scene.sensors)
    world.pose = start
    agent.observe()
    agent.set_goal(beyond)
    model, state = agent.to_model(), agent.state()
    patient = Agent.resume(model, state, world, reach_by_plan=True, patience=1, detour_ends_in_view=True)
    assert any(isinstance(e, PlanNotFound) for e in patient.step())
    began = patient.state()
    assert began.detour_began_in_view and began.exploring == 3
    assert loads(dumps(patient.to_model(), "yaml"), "yaml").learner == began
    events = steps(patient, 3)
    assert not any(isinstance(e, (PlanFound, PlanNotFound)) for e in events)
    plain = Agent.resume(model, state, world, reach_by_plan=True, patience=1)
    world.pose = start
    plain.step()
    assert plain.state().exploring == 3 and not plain.state().detour_began_in_view


def test_a_marked_detour_is_not_ended_by_a_plan_in_view(learned):
    for start, scene in in_view_goals(learned):
        ended = on_detour(learned, start, scene, detour_ends_in_view=True)
        if any(isinstance(e, PlanFound) for e in ended.step()):
            break
    world, agent = learned
    world.pose = start
    agent.observe()
    agent.set_goal(scene)
    marked = replace(agent.state(), exploring=3, setbacks=0, detour_began_in_view=True)
    whole = Agent.resume(agent.to_model(), marked, world, reach_by_plan=True, detour_ends_in_view=True)
    (chosen,) = [e for e in whole.step() if isinstance(e, ActionChosen)]
    assert chosen.source == "explore" and whole.state().exploring == 2
