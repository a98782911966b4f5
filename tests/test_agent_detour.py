"""The detour of exploration after failed plans: ``patience`` plans dropped or not found in a row start it, and
its ``detour`` actions are explored whole, with no search for a plan."""

from dataclasses import replace
from itertools import product

import pytest
from paper import PAPER_ROBOT

from sbl_engine.learner import ActionChosen, Agent, PlanFound, PlanNotFound
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import Observation

POSES = [(x, y, h) for x, y, h in product(range(5), range(6), range(0, 8, 2))]

PAPER = PAPER_ROBOT
"""The paper's robot: every action drawn alike, no approach, steps judged by their forecasts, a goal reached
when seen, forecasts from each rule's last success."""

BY_PLAN = PAPER.replace(until="plan")
"""The paper's robot, reaching a goal only by plan, so that a scene seen while exploring does not end a detour."""


@pytest.fixture(scope="module")
def learned():
    world = SymbolicWorld(pose=(2, 3, 0))
    agent = Agent(world, seed=0, settings=PAPER)
    agent.run(400)
    return world, agent


def on_detour(learned, start, scene):
    """An agent resumed from the learned one at ``start``, with ``scene`` the goal, at the start of a detour,
    reaching the goal only by plan."""
    world, agent = learned
    world.pose = start
    agent.observe()
    agent.set_goal(scene)
    state = replace(agent.state(), exploring=3, setbacks=0, settings=BY_PLAN.to_data())
    return Agent.resume(agent.to_model(), state, world)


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


def test_with_the_goals_features_in_view_a_detour_explores(learned):
    tried = 0
    for start, scene in in_view_goals(learned):
        plain = on_detour(learned, start, scene)
        assert plain.settings == BY_PLAN
        (explored,) = [e for e in plain.step() if isinstance(e, ActionChosen)]
        assert explored.source == "explore" and plain.state().exploring == 2
        tried += 1
    assert tried >= 3


def test_out_of_view_the_detour_is_taken_whole(learned):
    world, _ = learned
    away = world.scene_at((4, 5, 4))
    start = next(pose for pose in POSES if not away.features.keys() <= view_at(world, pose).features.keys())
    plain = on_detour(learned, start, away)
    events = steps(plain, 3)
    assert not any(isinstance(e, (PlanFound, PlanNotFound)) for e in events)
    chosen = [e for e in events if isinstance(e, ActionChosen)]
    assert len(chosen) == 3 and all(e.source == "explore" for e in chosen)
    assert plain.state().exploring == 0


def test_with_patience_1_a_search_that_finds_nothing_starts_the_detour(learned):
    world, agent = learned
    start, scene = next(in_view_goals(learned))
    beyond = Observation({name: (10**9, 1, 1) for name in scene.features}, scene.sensors)
    world.pose = start
    agent.observe()
    agent.set_goal(beyond)
    state = replace(agent.state(), settings=BY_PLAN.replace(patience=1).to_data())
    patient = Agent.resume(agent.to_model(), state, world)
    assert any(isinstance(e, PlanNotFound) for e in patient.step())
    assert patient.state().exploring == 3
    events = steps(patient, 3)
    assert not any(isinstance(e, (PlanFound, PlanNotFound)) for e in events)
