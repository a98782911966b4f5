"""Exploration by alike effects (:mod:`sbl_engine.learner.effects`): effects, groups, draws, the agent's switch."""

import math
import subprocess
import sys
from collections import Counter
from typing import get_args

import pytest
from hypothesis import given
from hypothesis import strategies as st
from paper import PAPER_ROBOT
from pydantic import ValidationError

from sbl_engine.learner import ActionChosen, Agent, Significance, action_effects, by_effect, effect_groups, futile
from sbl_engine.learner.effects import cosine
from sbl_engine.learner.surprise import change
from sbl_engine.settings import ActingSettings, Settings
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import DEFAULT_PRIORITY, Observation

PAPER = PAPER_ROBOT
"""The paper's robot: every action drawn alike, no approach, steps judged by their forecasts, a goal reached
when seen, forecasts from each rule's last success."""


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


def test_futile_are_the_actions_tried_in_vain_from_this_view_back_to_the_last_change():
    pressed = seen(9000, 160)
    experience = [
        (FAR, "forward", NEAR),
        (NEAR, "forward", pressed),
        (pressed, "forward", pressed),
        (pressed, "back", pressed),
    ]
    assert futile(experience, pressed, DEFAULT_PRIORITY) == {"forward", "back"}
    assert futile(experience[:2], pressed, DEFAULT_PRIORITY) == frozenset()
    assert futile(experience, NEAR, DEFAULT_PRIORITY) == frozenset()
    assert futile([], pressed, DEFAULT_PRIORITY) == frozenset()


def test_a_difference_too_small_to_notice_is_no_change():
    jittered = seen(6016, 161)
    experience = [(NEAR, "forward", jittered)]
    assert futile(experience, jittered, DEFAULT_PRIORITY) == frozenset()
    noticing = Significance(size=0.01, position=1.0)
    assert futile(experience, jittered, DEFAULT_PRIORITY, noticing) == {"forward"}


observations = st.builds(seen, st.integers(1000, 9000), st.integers(0, 320))
instances_ = st.lists(st.tuples(observations, st.sampled_from(ACTIONS), observations), max_size=8)


@given(instances_, observations)
def test_every_futile_action_changed_nothing_on_its_latest_try(experience, now):
    vain = futile(experience, now, DEFAULT_PRIORITY)
    assert vain <= {action for _, action, _ in experience}
    if vain:
        assert experience[-1][2] == now
    tail = []
    for before, action, after in reversed(experience):
        if change(before, after, DEFAULT_PRIORITY) is not None:
            break
        tail.append(action)
    assert vain == (frozenset(tail) if experience and experience[-1][2] == now else frozenset())


def vain_retries(explore_by):
    """How often an exploratory action, while a goal stands, was the one just tried in vain from the same view."""
    _, agent = set_a(6, explore_by=explore_by, patience=1, detour=1000)
    agent.run(200)
    agent.set_goal(Observation({"BlueWall": (9999, 1, 1)}))
    sources, experience = [], []
    for _ in range(200):
        before = agent.observation
        chosen = next(e for e in agent.step() if isinstance(e, ActionChosen))
        sources.append(chosen.source)
        experience.append((before, chosen.action, agent.observation))
    retries = 0
    for index, (before, action, after) in enumerate(experience[:-1]):
        retried = sources[index + 1] == "explore" and experience[index + 1][1] == action
        if retried and change(before, after, DEFAULT_PRIORITY) is None:
            retries += 1
    return retries


def test_while_a_goal_stands_an_action_tried_in_vain_is_not_drawn_again_from_the_same_view():
    assert vain_retries("action") > 5
    assert vain_retries("effect") == 0


def set_a(seed, **settings):
    """An agent in set A's world, with the paper's robot's settings but for ``settings``."""
    world = SymbolicWorld(headings=8, action_set="6", pose=(2, 3, 0))
    return world, Agent(world, seed=seed, settings=PAPER.replace(**settings))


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


@pytest.mark.parametrize("seed", [6, 7])
def test_without_a_goal_only_drawing_by_effect_tries_first_what_was_never_tried_from_the_view(seed):
    for explore_by, retries in (("action", True), ("effect", False)):
        _, agent = set_a(seed, explore_by=explore_by)
        tried: dict[Observation, set[str]] = {}
        retried = False
        for _ in range(150):
            before = agent.observation
            (action,) = chosen(agent, 1)
            done = tried.setdefault(before, set())
            retried |= action in done and not done >= set(agent.actions)
            done.add(action)
        assert retried is retries


def drives(explore_by, seed):
    """Of the exploratory actions while a goal stands, the shares of drives that moved the robot and of drives
    tried in vain (each draw is repeated 2 or 3 times, unless it was in vain)."""
    world, agent = set_a(seed, explore_by=explore_by, patience=1, detour=1000)
    agent.run(200)
    agent.set_goal(Observation({"BlueWall": (9999, 1, 1)}))
    labels = {world.label("forward"), world.label("backward")}
    moved = vain = explored = 0
    for _ in range(600):
        if not any(isinstance(e, ActionChosen) and e.source == "explore" for e in agent.step()):
            continue
        explored += 1
        before, action, after = agent.state().experience[-1]
        if action in labels:
            if change(before, after, DEFAULT_PRIORITY) is None:
                vain += 1
            else:
                moved += 1
    assert explored > 500
    return moved / explored, vain / explored


@pytest.mark.parametrize("seed", [6, 7])
def test_while_a_goal_stands_more_drives_move_the_robot_and_fewer_press_in_vain(seed):
    # By action, two actions in six are drives, and a drive into a wall is repeated; by effect, the drives are
    # two groups in four, and a drive that changed nothing is not tried again from the same view.
    moved_by_action, vain_by_action = drives("action", seed)
    moved_by_effect, vain_by_effect = drives("effect", seed)
    assert moved_by_effect > moved_by_action + 0.04
    assert vain_by_effect < vain_by_action - 0.02


def test_the_same_seed_explores_by_effect_the_same_way():
    settings = {"explore_by": "effect", "patience": 1, "detour": 1000}
    first, second = set_a(9, **settings)[1], set_a(9, **settings)[1]
    for agent in (first, second):
        agent.run(100)
        agent.set_goal(Observation({"BlueWall": (9999, 1, 1)}))
    assert chosen(first, 200) == chosen(second, 200)
    assert first.state() == second.state()


def test_the_choices_are_the_settings():
    assert set(get_args(ActingSettings.model_fields["explore_by"].annotation)) == {"effect", "action"}
    assert Settings().acting.explore_by == "effect"
    with pytest.raises(ValidationError, match="explore_by"):
        set_a(1, explore_by="label")


def test_sbl_learn_rejects_an_unknown_explore_by(tmp_path):
    path = tmp_path / "label.yaml"
    path.write_text("acting:\n  explore_by: label\n")
    result = subprocess.run(
        [sys.executable, "-m", "sbl_engine.cli", "learn", "--settings", str(path), "--max-actions", "1"],
        capture_output=True,
        text=True,
    )
    assert result.returncode == 2
    assert "acting.explore_by" in result.stderr and "Traceback" not in result.stderr
