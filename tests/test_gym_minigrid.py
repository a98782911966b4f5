"""MiniGrid worlds: the grid view as features named by colour and object, episodes joined into one life."""

import doctest
import json
import sys
from collections import defaultdict

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from minigrid.core.constants import DIR_TO_VEC, IDX_TO_COLOR, IDX_TO_OBJECT, OBJECT_TO_IDX

import sbl_engine.gym.minigrid_view
from sbl_engine.gym import (
    CARRIED,
    HEADING,
    NAVIGATION,
    REWARD,
    GymError,
    MiniGridPerceptor,
    gym_world,
    minigrid_world,
    run_gym,
)
from sbl_engine.learner import GoalSet, PlanFound, PlanNotFound
from sbl_engine.settings import Settings
from sbl_rules import ModelError, Observation, SblError

PERCEPTOR = MiniGridPerceptor()
SPEC = "minigrid:MiniGrid-Empty-5x5-v0"

OBJECTS = [index for name, index in OBJECT_TO_IDX.items() if name not in ("agent",)]
cells = st.tuples(st.sampled_from(OBJECTS), st.sampled_from(sorted(IDX_TO_COLOR)), st.integers(0, 2)).map(
    lambda cell: cell if IDX_TO_OBJECT[cell[0]] == "door" else (cell[0], cell[1], 0)
)
views = st.sampled_from([3, 5, 7, 9]).flatmap(
    lambda size: st.lists(cells, min_size=size * size, max_size=size * size).map(
        lambda flat: np.array(flat, dtype=np.uint8).reshape(size, size, 3)
    )
)


def expected_cells(view):
    """Each feature's cells, named independently of the perceptor: colour, object, a door's state first."""
    size = view.shape[0]
    named = defaultdict(list)
    for i in range(size):
        for j in range(view.shape[1]):
            obj, colour, state = (int(v) for v in view[i, j])
            kind = IDX_TO_OBJECT[obj]
            if kind in ("unseen", "empty"):
                continue
            name = IDX_TO_COLOR[colour].capitalize() + kind.capitalize()
            if kind == "door":
                name = ("Open", "Closed", "Locked")[state] + name
            if (i, j) == (size // 2, view.shape[1] - 1):
                name = CARRIED + name
            named[name].append((i, j))
    return named


@settings(max_examples=60, deadline=None)
@given(views)
def test_each_feature_covers_the_cells_of_its_kind_and_its_centroid_is_theirs(view):
    features = PERCEPTOR.perceive({"image": view, "direction": 0}).features
    named = expected_cells(view)
    assert set(features) == set(named)
    size = view.shape[0]
    for name, (count, x, y) in features.items():
        where = named[name]
        assert count == len(where)
        assert 0 <= x <= size - 1 and 0 <= y <= size - 1
        assert x == pytest.approx(np.mean([i for i, _ in where]), abs=1e-3)
        assert y == pytest.approx(np.mean([j for _, j in where]), abs=1e-3)
    seen = sum(1 for column in view for cell in column if IDX_TO_OBJECT[int(cell[0])] not in ("unseen", "empty"))
    assert sum(count for count, _, _ in features.values()) == seen


@settings(max_examples=30, deadline=None)
@given(views)
def test_every_view_is_an_observation_and_only_the_agents_cell_is_carried(view):
    features = PERCEPTOR.perceive({"image": view, "direction": 0}).features
    Observation(features, {REWARD: 0})
    carried = [name for name in features if name.startswith(CARRIED)]
    assert len(carried) <= 1
    for name in carried:
        assert features[name] == (1, view.shape[0] // 2, view.shape[1] - 1)


def test_an_empty_view_has_no_feature_and_the_heading_is_a_sensor_when_asked_for():
    view = np.zeros((7, 7, 3), dtype=np.uint8)
    view[:, 3:, 0] = OBJECT_TO_IDX["empty"]
    assert PERCEPTOR.perceive({"image": view, "direction": 2}) == ({}, {})
    assert MiniGridPerceptor(heading=True).perceive({"image": view, "direction": 2}).sensors == {HEADING: 2}


@pytest.mark.parametrize(
    ("observation", "message"),
    [
        (np.zeros((7, 7, 3)), "a mapping with an 'image'"),
        ({"image": np.zeros((7, 7))}, "shape \\(width, height, 3\\)"),
        ({"image": np.full((3, 3, 3), 11)}, "cell \\(11, 11, 11\\) names no known object"),
        ({"image": np.full((3, 3, 3), (2, 9, 0))}, "cell \\(2, 9, 0\\)"),
        ({"image": np.full((3, 3, 3), (4, 1, 3))}, "cell \\(4, 1, 3\\)"),
    ],
)
def test_what_is_no_minigrid_observation_is_refused(observation, message):
    with pytest.raises(GymError, match=message):
        PERCEPTOR.perceive(observation)


def test_a_bad_heading_is_refused():
    view = np.ones((3, 3, 3), dtype=np.uint8)
    with pytest.raises(GymError, match="direction is 0, 1, 2 or 3, not 4"):
        MiniGridPerceptor(heading=True).perceive({"image": view, "direction": 4})


def test_empty_offers_navigation_and_doorkey_also_carrying_and_toggling():
    assert minigrid_world("MiniGrid-Empty-5x5-v0").actions == NAVIGATION
    assert gym_world("minigrid:MiniGrid-DoorKey-5x5-v0").actions == (*NAVIGATION, "PICKUP", "DROP", "TOGGLE")
    every = minigrid_world("MiniGrid-Empty-5x5-v0", actions=["FORWARD", "DONE", "LEFT"])
    assert every.actions == ("LEFT", "FORWARD", "DONE")


def test_the_goal_step_is_seen_with_its_reward_then_the_next_episode_begins():
    world = minigrid_world("MiniGrid-Empty-5x5-v0", seed=0)
    start = world.observe()
    assert start.sensor(REWARD) == 0 and start.feature("GreyWall") is not None
    for action in ("FORWARD", "FORWARD", "RIGHT", "FORWARD"):
        world.perform(action)
    assert world.observe().feature("GreenGoal") == (1, 3, 5), "the goal is one cell straight ahead"
    world.perform("FORWARD")
    ending = world.observe()
    assert world.ended and ending.sensor(REWARD) > 0 and ending.feature("GreenGoal") is None
    world.perform("LEFT")
    assert not world.ended and world.observe() == start, "the next episode starts where this one did"
    for action in ("RIGHT", "FORWARD", "FORWARD"):
        world.perform(action)
    assert world.observe().sensor(REWARD) == 0 and world.episodes == 1


def test_truncation_ends_an_episode_and_the_life_goes_on():
    world = minigrid_world("MiniGrid-Empty-5x5-v0", seed=0)
    limit = world.env.unwrapped.max_steps
    for _ in range(limit):
        world.perform("LEFT")
    assert world.ended and world.episodes == 1 and world.observe().sensor(REWARD) == 0
    world.perform("FORWARD")
    world.perform("FORWARD")
    assert not world.ended and world.steps == limit + 1


def test_the_heading_follows_the_turns():
    world = minigrid_world("MiniGrid-Empty-5x5-v0", heading=True)
    assert world.observe().sensor(HEADING) == 0
    world.perform("RIGHT")
    assert world.observe().sensor(HEADING) == 1


def _face(world, kind):
    """Put the agent on an empty cell beside the object of ``kind``, facing it, and look."""
    env = world.env.unwrapped
    (x, y), obj = next(((x, y), obj) for x, y, obj in _objects(env) if obj.type == kind)
    side, (dx, dy) = next(
        (side, vector) for side, vector in enumerate(DIR_TO_VEC) if env.grid.get(x - vector[0], y - vector[1]) is None
    )
    env.agent_pos, env.agent_dir = (int(x - dx), int(y - dy)), side
    world.perform("LEFT")
    world.perform("RIGHT")
    return obj


def _objects(env):
    grid = env.grid
    return [(x, y, grid.get(x, y)) for x in range(grid.width) for y in range(grid.height) if grid.get(x, y)]


def test_carrying_the_key_and_unlocking_the_door_are_perceived():
    world = minigrid_world("MiniGrid-DoorKey-5x5-v0", seed=1)
    key = _face(world, "key")
    assert world.observe().feature(key.color.capitalize() + "Key") == (1, 3, 5)
    world.perform("PICKUP")
    assert world.observe().feature("CarriedYellowKey") == (1, 3, 6)
    assert world.observe().feature("YellowKey") is None
    _face(world, "door")
    assert world.observe().feature("LockedYellowDoor") is not None
    world.perform("TOGGLE")
    opened = world.observe()
    assert opened.feature("LockedYellowDoor") is None and opened.feature("OpenYellowDoor")[1:] == (3, 5)


def test_the_same_seed_gives_the_same_life_and_seeds_differ():
    def life(seed):
        world = minigrid_world("MiniGrid-DoorKey-5x5-v0", seed=seed)
        seen = [world.observe()]
        for i in range(300):
            world.perform(world.actions[(i * i + i // 3) % len(world.actions)])
            seen.append(world.observe())
        return seen, world.episodes

    first, episodes = life(4)
    assert episodes >= 1
    assert life(4) == (first, episodes)
    assert len({minigrid_world("MiniGrid-DoorKey-5x5-v0", seed=seed).observe() for seed in range(6)}) > 1


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("minigrid:MiniGrid-Nowhere-v0", "world minigrid:MiniGrid-Nowhere-v0: no environment 'MiniGrid-Nowhere-v0'"),
        ("minigrid:CartPole-v1", "world minigrid:CartPole-v1: CartPole-v1 is not a MiniGrid environment"),
        (SPEC, "unknown action 'JUMP'.*LEFT, RIGHT, FORWARD"),
    ],
)
def test_a_bad_minigrid_world_is_refused_naming_it(spec, message):
    with pytest.raises(GymError, match=message):
        gym_world(spec, actions=["JUMP"] if spec.endswith("5x5-v0") else None)


def test_without_minigrid_the_error_names_the_world_and_the_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "minigrid", None)
    monkeypatch.setitem(sys.modules, "minigrid.core.constants", None)
    with pytest.raises(
        GymError, match=r"world minigrid:MiniGrid-Empty-8x8-v0 needs MiniGrid: pip install 'sbl\[minigrid\]'"
    ):
        gym_world("minigrid:MiniGrid-Empty-8x8-v0")
    with pytest.raises(GymError, match=r"pip install 'sbl\[minigrid\]'"):
        MiniGridPerceptor()


def test_a_short_life_in_empty_learns_rules_that_predict():
    run = run_gym(SPEC, seed=2, max_actions=120)
    summary = run.summary()
    assert summary["actions"] == 120 and summary["world"] == SPEC
    assert summary["rules"] > 0 and summary["predictions"] > 0 and not summary["goal_reached"]
    forward = [rule for rule in run.agent.rules if rule.action == "FORWARD"]
    assert forward, "moving forward changes the view, so it has rules"
    assert {rule.action for rule in run.agent.rules} <= set(NAVIGATION)
    model = run.agent.to_model()
    assert model.provenance.world == SPEC and model.actions == NAVIGATION


def test_a_goal_given_later_ends_the_life_when_seen_unless_it_must_be_reached_by_a_plan():
    seen = run_gym(
        SPEC, seed=1, max_actions=50, goal="(GreyWall, %, 0)", goal_after=5, settings=Settings.of(until="seen")
    )
    summary = seen.summary()
    assert summary["goal_reached"] and not summary["reached_by_plan"]
    assert summary["goal_at"] == summary["actions"] == 5
    pursued = run_gym(SPEC, seed=1, max_actions=50, goal="(GreyWall, %, 0)", goal_after=5).summary()
    assert not pursued["goal_reached"] and pursued["seen_by_chance"] >= 1 and pursued["actions"] == 50


def test_a_life_seeking_the_reward_plans_and_stops_only_at_a_planned_reward():
    events = []
    run = run_gym(SPEC, seed=0, max_actions=60, goal="(Reward, >, 0)", on_event=events.append)
    summary = run.summary()
    assert any(isinstance(event, GoalSet) for event in events)
    assert any(isinstance(event, (PlanFound, PlanNotFound)) for event in events)
    assert summary["reached_by_plan"] == summary["goal_reached"]
    if summary["goal_reached"]:
        assert run.environment.observe().sensor(REWARD) > 0 and summary["goal_at"] == summary["actions"]
    else:
        assert summary["actions"] == 60


@pytest.mark.parametrize(
    ("kwargs", "error", "message"),
    [
        ({"max_actions": -1}, ModelError, "must not be negative"),
        ({"goal": "(Reward, >"}, SblError, "<goal>"),
        ({"goal_after": -2}, ModelError, "must not be negative"),
    ],
)
def test_bad_run_arguments_are_refused(kwargs, error, message):
    with pytest.raises(error, match=message):
        run_gym(SPEC, **kwargs)


@pytest.mark.parametrize("module", [sbl_engine.gym.minigrid_view, sbl_engine.gym.run])
def test_the_examples_in_the_docstrings_hold(module):
    result = doctest.testmod(module)
    assert result.attempted and not result.failed


def test_sbl_learn_lives_in_a_minigrid_world(tmp_path, capsys):
    from sbl_engine.cli import main
    from sbl_rules.io.formats import load_model

    out = tmp_path / "grid.yaml"
    argv = ["learn", "--world", SPEC, "--seed", "2", "--max-actions", "25", "--goal", "(Reward, >, 0)", "--json"]
    assert main([*argv, "--out", str(out)]) == 0
    figures = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert figures["world"] == SPEC and (figures["goal_reached"] or figures["actions"] == 25)
    assert figures["environment_seconds"] <= figures["seconds"]
    assert load_model(out).rules
    assert main(["learn", "--world", SPEC, "--goal-scene", "red-blue", "--max-actions", "2"]) == 2
    assert "takes --seed" in capsys.readouterr().err
