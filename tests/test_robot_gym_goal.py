"""The box world's goal mode: reward 1 and the end of the episode where the goal scene is seen."""

import doctest
import importlib
import re
import warnings
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from sbl_engine.robot import ENV_ID, BoxWorldEnv, RobotEnvironment, goal_pose, load_world

WORLD = load_world("box")
DOCS = Path(__file__).resolve().parents[1] / "docs"
RIGHT = WORLD.actions()[3]
"""The 4-action set's right turn, a clockwise turn of 30 degrees."""


def _one_turn_left_of(name):
    """The pose 30 degrees left of goal scene ``name``'s, from which one right turn faces the scene."""
    pose = goal_pose(WORLD, name)
    return (pose.x, pose.y, pose.heading - RIGHT.turn)


def _walk(env, seed, steps, options=None):
    """Reset ``env`` with ``seed`` and take up to ``steps`` seeded random actions, stopping at the end of the episode.

    Returns:
        The actions, and each step's observation, reward, terminated, truncated and info.
    """
    env.reset(seed=seed, options=options)
    rng = np.random.default_rng(seed)
    actions, outcomes = [], []
    for _ in range(steps):
        actions.append(int(rng.integers(env.action_space.n)))
        outcomes.append(env.step(actions[-1]))
        if outcomes[-1][2] or outcomes[-1][3]:
            break
    return actions, outcomes


def _same(first, second):
    """Whether two lists of step outcomes are equal, images and readings included."""
    return len(first) == len(second) and all(
        np.array_equal(a[0]["image"], b[0]["image"]) and np.array_equal(a[0]["range"], b[0]["range"]) and a[1:] == b[1:]
        for a, b in zip(first, second, strict=True)
    )


def test_check_env_passes_with_a_goal_scene_and_warns_of_nothing():
    env = gymnasium.make(ENV_ID, goal_scene="red-blue", render_mode="rgb_array")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped, skip_render_check=False)
    assert [str(warning.message) for warning in caught] == []


@pytest.mark.parametrize("name", list(WORLD.goals))
def test_the_step_that_sees_the_goal_scene_gives_reward_1_ends_the_episode_and_succeeds(name):
    env = gymnasium.make("sbl_engine.robot:sbl/BoxWorld-v0", goal_scene=name)
    start = _one_turn_left_of(name)
    env.reset(seed=4, options={"pose": start})
    obs, reward, terminated, truncated, info = env.step(env.unwrapped.labels.index(RIGHT.label))
    assert (reward, terminated, truncated, info["is_success"]) == (1.0, True, False, True)
    assert type(info["is_success"]) is bool and type(terminated) is bool
    assert obs in env.observation_space
    ended = env.unwrapped.last_observation
    assert np.array_equal(obs["image"], ended["image"]) and np.array_equal(obs["range"], ended["range"])
    robot = RobotEnvironment(WORLD, seed=4, pose=start)
    assert not robot.sees_goal(name)
    robot.perform(RIGHT.label)
    assert np.array_equal(robot.env.last_observation["image"], obs["image"])
    assert robot.sees_goal(name)


def test_a_walk_ends_exactly_when_the_learners_robot_first_sees_the_goal_and_sees_what_it_sees():
    reached = 0
    for seed in range(3):
        env = BoxWorldEnv(WORLD, goal_scene="red-blue")
        actions, outcomes = _walk(env, seed, 150, {"pose": "random"})
        robot = RobotEnvironment(WORLD, seed=seed)
        robot.place_randomly(seed)
        for action, (obs, reward, terminated, truncated, info) in zip(actions, outcomes, strict=True):
            robot.perform(robot.actions[action])
            assert np.array_equal(robot.env.last_observation["image"], obs["image"])
            seen = robot.sees_goal("red-blue")
            assert (reward, terminated, info["is_success"]) == (float(seen), seen, seen) and not truncated
        reached += outcomes[-1][2]
    assert reached == 3


def test_without_a_goal_scene_no_step_is_rewarded_or_ends_even_where_the_goal_is_seen():
    goal_env = BoxWorldEnv(WORLD, goal_scene="red-blue")
    actions, goal_run = _walk(goal_env, 0, 150, {"pose": "random"})
    assert goal_run[-1][2]
    plain = gymnasium.make(ENV_ID, world=WORLD)
    plain.reset(seed=0, options={"pose": "random"})
    rng = np.random.default_rng(1)
    steps = [plain.step(action) for action in actions]
    steps += [plain.step(int(rng.integers(plain.action_space.n))) for _ in range(40)]
    assert all((reward, terminated, truncated) == (0.0, False, False) for _, reward, terminated, truncated, _ in steps)
    assert all(set(info) == {"pose"} for *_, info in steps)
    assert all(
        np.array_equal(free[0]["image"], goal[0]["image"]) and free[4]["pose"] == goal[4]["pose"]
        for free, goal in zip(steps, goal_run, strict=False)
    )


def test_the_same_seed_gives_the_same_episode_whatever_came_before():
    first = BoxWorldEnv(WORLD, goal_scene="red-blue")
    actions, episode = _walk(first, 1, 150, {"pose": "random"})
    assert episode[-1][2] and len(episode) > 1
    again = BoxWorldEnv(WORLD, goal_scene="red-blue")
    _walk(again, 2, 30)
    _walk(again, 3, 30, {"pose": _one_turn_left_of("yellow-red")})
    assert _same(_walk(again, 1, 150, {"pose": "random"})[1], episode)
    assert _same(_walk(first, 1, 150, {"pose": "random"})[1], episode)
    assert not _same(_walk(first, 2, len(actions), {"pose": "random"})[1], episode)


def test_an_unknown_goal_scene_is_refused_naming_the_worlds_scenes():
    known = ", ".join(WORLD.goals)
    with pytest.raises(ValueError, match=f"world box: no goal scene 'red-green' \\(known: {re.escape(known)}\\)"):
        gymnasium.make(ENV_ID, goal_scene="red-green")
    with pytest.raises(ValueError, match="no goal scene 'RED-BLUE'"):
        BoxWorldEnv(goal_scene="RED-BLUE")
    bare = WORLD.model_copy(update={"goals": {}})
    with pytest.raises(ValueError, match=r"no goal scene 'red-blue' \(known: none\)"):
        BoxWorldEnv(bare, goal_scene="red-blue")


def test_a_goal_scene_needs_a_reset_before_the_first_step_and_the_robot_stays_put():
    env = BoxWorldEnv(WORLD, goal_scene="red-blue")
    pose = env.simulator.pose
    with pytest.raises(gymnasium.error.ResetNeeded):
        env.step(0)
    assert env.simulator.pose == pose


def test_an_episode_cut_by_the_time_limit_is_truncated_and_no_success():
    env = gymnasium.make(ENV_ID, goal_scene="red-blue", max_episode_steps=3)
    env.reset(seed=0, options={"pose": tuple(goal_pose(WORLD, "green-yellow"))})
    steps = [env.step(0) for _ in range(3)]
    assert [(reward, terminated, truncated) for _, reward, terminated, truncated, _ in steps] == [
        (0.0, False, False),
        (0.0, False, False),
        (0.0, False, True),
    ]
    assert [info["is_success"] for *_, info in steps] == [False, False, False]


def test_the_gymnasium_example_of_the_robot_docs_runs_and_reaches_its_goal():
    section = (DOCS / "robot.md").read_text(encoding="utf-8").split("## Gymnasium", 1)[1]
    block = re.search(r"```python\n(.*?)```", section, re.DOTALL)
    assert block is not None
    names: dict[str, object] = {}
    exec(compile(block.group(1), "docs/robot.md Gymnasium example", "exec"), names)
    assert (names["reward"], names["terminated"], names["info"]["is_success"]) == (1.0, True, True)


@pytest.mark.parametrize("name", ["sbl_engine.robot.gym_env", "sbl_engine.robot.goals"])
def test_the_docstring_examples_run(name):
    result = doctest.testmod(importlib.import_module(name))
    assert result.attempted > 0 and result.failed == 0
