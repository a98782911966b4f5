"""Exploration by alike effects (:mod:`sbl_engine.learner.effects`): effects, groups, draws, the agent's switch."""

import math
import subprocess
import sys
from collections import Counter

import pytest
from hypothesis import given
from hypothesis import strategies as st

from sbl_engine.cli.arguments import EXPLORE_BY as CLI_EXPLORE_BY
from sbl_engine.learner import ActionChosen, Agent, action_effects, by_effect, effect_groups
from sbl_engine.learner.agent import EXPLORE_BY
from sbl_engine.learner.effects import cosine
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import ModelError, Observation


def seen(size, x):
    return Observation({"RedWall": (size, x, 70), "WhiteFloor": (3000, 160, 200)})


NEAR, FAR = seen(6000, 160), seen(3000, 160)
RIGHT, LEFT = seen(4000, 240), seen(4000, 80)
MIDDLE = seen(4000, 160)


def instances():
    """Two drives with opposite effects, and two turns each way of different sizes."""
    return [
        (FAR, "forward", NEAR),
        (NEAR, "back", FAR),
        (MIDDLE, "left", RIGHT),
        (MIDDLE, "left_big", seen(4000, 300)),
        (MIDDLE, "right", LEFT),
        (MIDDLE, "right_big", seen(4000, 20)),
    ]


ACTIONS = ("forward", "back", "left", "left_big", "right", "right_big")


def test_alike_effects_share_a_group_and_opposite_ones_do_not():
    effects = action_effects(ACTIONS, instances())
    assert effects is not None
    assert cosine(effects["forward"], effects["back"]) == pytest.approx(-1)
    assert effect_groups(ACTIONS, effects) == (("forward",), ("back",), ("left", "left_big"), ("right", "right_big"))


def test_every_group_is_drawn_equally_often():
    drawn = Counter(by_effect(ACTIONS, instances()))
    assert drawn == {"forward": 2, "back": 2, "left": 1, "left_big": 1, "right": 1, "right_big": 1}


def test_an_action_not_yet_tried_leaves_the_draws_uniform():
    untried = [instance for instance in instances() if instance[1] != "right_big"]
    assert action_effects(ACTIONS, untried) is None
    assert by_effect(ACTIONS, untried) == ACTIONS
    assert by_effect(ACTIONS, []) == ACTIONS


def test_an_action_whose_features_all_vanish_has_no_effect_to_learn_from():
    vanished = [*instances(), (MIDDLE, "jump", Observation())]
    assert action_effects((*ACTIONS, "jump"), vanished) is None


def test_instances_of_other_actions_are_ignored():
    noisy = [*instances(), (FAR, "teleport", seen(9000, 10))]
    assert action_effects(ACTIONS, noisy) == action_effects(ACTIONS, instances())


def test_sizes_and_positions_are_scaled_to_weigh_alike():
    effects = action_effects(ACTIONS, instances())
    assert effects is not None
    parts = [abs(part) for effect in effects.values() for part in effect]
    assert max(parts) == pytest.approx(1)
    assert max(abs(effect[0]) for effect in effects.values()) == pytest.approx(1)
    assert max(abs(effect[1]) for effect in effects.values()) == pytest.approx(1)


def test_a_feature_an_action_never_kept_counts_as_no_change_for_it():
    extra = [*instances(), (seen(100, 10), "forward", seen(200, 10))]
    effects = action_effects(ACTIONS, extra)
    assert effects is not None
    assert {len(effect) for effect in effects.values()} == {4}


effect_vectors = st.lists(st.floats(-1, 1, allow_nan=False, width=32), min_size=3, max_size=3).map(tuple)


@given(st.lists(effect_vectors, min_size=1, max_size=7), st.floats(-0.9, 0.9))
def test_groups_are_the_connected_components_of_alike(vectors, alike):
    actions = tuple(f"a{i}" for i in range(len(vectors)))
    effects = dict(zip(actions, vectors, strict=True))
    reach = {a: {b for b in actions if a == b or cosine(effects[a], effects[b]) > alike} for a in actions}
    changed = True
    while changed:
        changed = False
        for a in actions:
            wider = set().union(*(reach[b] for b in reach[a]))
            if wider != reach[a]:
                reach[a], changed = wider, True
    groups = effect_groups(actions, effects, alike)
    assert sorted(a for group in groups for a in group) == sorted(actions)
    for group in groups:
        assert set(group) == reach[group[0]]
        assert list(group) == sorted(group, key=actions.index)


@given(effect_vectors, effect_vectors)
def test_cosine_is_symmetric_and_bounded(p, q):
    assert cosine(p, q) == pytest.approx(cosine(q, p))
    assert -1 - 1e-9 <= cosine(p, q) <= 1 + 1e-9
    if not any(p):
        assert cosine(p, q) == 0


@given(
    st.lists(
        st.tuples(st.integers(0, 5), *(st.integers(1, 9000), st.integers(0, 320)) * 2),
        min_size=1,
        max_size=30,
    )
)
def test_a_uniform_draw_over_the_result_draws_each_group_equally_often(rows):
    experience = [(seen(s0, x0), ACTIONS[a], seen(s1, x1)) for a, s0, x0, s1, x1 in rows]
    drawn = Counter(by_effect(ACTIONS, experience))
    effects = action_effects(ACTIONS, experience)
    if effects is None:
        assert drawn == Counter(ACTIONS)
        return
    groups = effect_groups(ACTIONS, effects)
    weights = {sum(drawn[a] for a in group) for group in groups}
    assert len(weights) == 1
    for group in groups:
        assert len({drawn[a] for a in group}) == 1
    assert sum(drawn.values()) == len(groups) * weights.pop()
    assert math.gcd(*drawn.values()) == 1


def set_a(seed, **settings):
    world = SymbolicWorld(headings=8, action_set="6", pose=(2, 3, 0))
    return world, Agent(world, seed=seed, **settings)


@pytest.mark.parametrize("seed", [3, 4, 5, 6])
def test_on_set_a_the_drives_stay_apart_and_no_turn_joins_the_other_side(seed):
    world, agent = set_a(seed)
    agent.run(200)
    effects = action_effects(agent.actions, agent.state().experience)
    assert effects is not None
    groups = [{world.meaning(a) for a in group} for group in effect_groups(agent.actions, effects)]
    assert {"forward"} in groups and {"backward"} in groups
    for group in groups:
        assert not ({"left_small", "left_large"} & group and {"right_small", "right_large"} & group)
    assert len(groups) in (4, 5, 6)


def chosen(agent, actions):
    return [e.action for _ in range(actions) for e in agent.step() if isinstance(e, ActionChosen)]


def test_without_a_goal_the_switch_changes_nothing():
    _, by_action = set_a(6)
    _, by_effect_agent = set_a(6, explore_by="effect")
    assert chosen(by_action, 150) == chosen(by_effect_agent, 150)
    assert by_action.to_model() == by_effect_agent.to_model()


def drive_share(explore_by):
    """The share of drives among the exploratory actions while a goal stands (each draw is repeated 2 or 3 times)."""
    world, agent = set_a(6, explore_by=explore_by, patience=1, detour=1000)
    agent.run(200)
    agent.set_goal(Observation({"BlueWall": (9999, 1, 1)}))
    drives = {world.label("forward"), world.label("backward")}
    events = [e for _ in range(600) for e in agent.step() if isinstance(e, ActionChosen)]
    explored = [e.action for e in events if e.source == "explore"]
    assert len(explored) > 500
    return sum(a in drives for a in explored) / len(explored)


def test_while_a_goal_stands_the_drives_get_half_of_the_draws():
    # By action, two actions in six; by effect, two groups in four (in five when one side's turns part).
    by_action, by_effect_share = drive_share("action"), drive_share("effect")
    assert 0.25 < by_action < 0.42
    assert 0.37 < by_effect_share < 0.6
    assert by_effect_share > by_action + 0.04


def test_the_same_seed_explores_by_effect_the_same_way():
    settings = {"explore_by": "effect", "patience": 1, "detour": 1000}
    first, second = set_a(9, **settings)[1], set_a(9, **settings)[1]
    for agent in (first, second):
        agent.run(100)
        agent.set_goal(Observation({"BlueWall": (9999, 1, 1)}))
    assert chosen(first, 200) == chosen(second, 200)
    assert first.state() == second.state()


def test_the_choices_of_the_cli_are_the_agents():
    assert set(CLI_EXPLORE_BY) == set(EXPLORE_BY)
    with pytest.raises(ModelError, match="explore_by"):
        set_a(1, explore_by="label")


def test_sbl_learn_rejects_an_unknown_explore_by():
    result = subprocess.run(
        [sys.executable, "-m", "sbl_engine.cli", "learn", "--explore-by", "label"], capture_output=True, text=True
    )
    assert result.returncode == 2
    assert "--explore-by" in result.stderr and "Traceback" not in result.stderr
