"""The Gymnasium adapter: any environment with discrete actions as the learner's world."""

import doctest
import importlib
import math

import gymnasium
import numpy as np
import pytest
from gymnasium import spaces

from sbl_engine.environment import Environment, check_actions
from sbl_engine.gym import (
    REWARD,
    TERMINATED,
    TRUNCATED,
    GymError,
    GymWorld,
    Percept,
    Perceptor,
    VectorPerceptor,
    env_labels,
    gym_world,
    is_gym_spec,
)
from sbl_engine.learner import Agent
from sbl_rules import Observation


class Corridor(gymnasium.Env):
    """Cells 0 to ``length``: ``0`` steps back, ``1`` steps on; the last cell ends the episode with reward 1.

    An episode is truncated after ``limit`` steps. The start cell is drawn from the reset's seed.
    """

    def __init__(self, length=3, limit=20, meanings=None):
        self.length, self.limit, self.meanings = length, limit, meanings
        self.action_space = spaces.Discrete(2)
        self.observation_space = spaces.Box(0, length, (1,), np.float32)
        self.resets = 0

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.resets += 1
        self.cell, self.count = int(self.np_random.integers(self.length)), 0
        return np.array([self.cell], dtype=np.float32), {}

    def step(self, action):
        self.cell = max(0, self.cell + (1 if action == 1 else -1))
        self.count += 1
        arrived = self.cell == self.length
        return np.array([self.cell], dtype=np.float32), 1.0 if arrived else 0.0, arrived, self.count >= self.limit, {}

    def get_action_meanings(self):
        return self.meanings if self.meanings is not None else ["BACK", "ON"]


def corridor(seed=0, **kwargs):
    return GymWorld(Corridor(**kwargs), VectorPerceptor(("Cell",)), seed=seed)


def walk_to_the_end(world):
    while not world.ended:
        world.perform("ON")


def test_the_adapter_is_an_environment_the_agent_can_learn_in():
    world = corridor()
    assert isinstance(world, Environment)
    assert isinstance(world.perceptor, Perceptor)
    assert check_actions(world) == ("BACK", "ON")
    agent = Agent(world, seed=1)
    agent.run(40)
    assert agent.counters.actions == 40 and agent.rules


def test_the_reward_is_a_sensor_zero_until_a_rewarded_step():
    world = corridor(seed=3)
    assert world.observe().sensor(REWARD) == 0.0
    walk_to_the_end(world)
    ending = world.observe()
    assert ending.sensor(REWARD) == 1.0 and ending.sensor("Cell") == 3
    assert (ending.sensor(TERMINATED), ending.sensor(TRUNCATED)) == (1, 0)
    assert world.episodes == 1


def test_the_step_after_an_episode_ends_resets_and_the_life_goes_on():
    world = corridor(seed=3)
    walk_to_the_end(world)
    steps, resets = world.steps, world.env.resets
    world.perform("ON")
    restarted = world.observe()
    assert world.env.resets == resets + 1 and world.steps == steps, "the reset is not a step"
    assert not world.ended and restarted.sensor(REWARD) == 0.0 and restarted.sensor("Cell") < 3
    assert restarted.sensor(TERMINATED) == restarted.sensor(TRUNCATED) == 0
    for _ in range(10):
        world.perform("BACK")
    assert world.steps == steps + 10 and world.observe().sensor("Cell") == 0


def test_truncation_resets_too():
    world = corridor(seed=0, limit=4)
    for _ in range(4):
        world.perform("BACK")
    assert world.ended and world.episodes == 1 and world.observe().sensor(REWARD) == 0.0
    assert (world.observe().sensor(TERMINATED), world.observe().sensor(TRUNCATED)) == (0, 1)
    world.perform("BACK")
    assert not world.ended and world.env.resets == 2 and world.observe().sensor(TRUNCATED) == 0


def test_the_endings_need_not_be_perceived():
    world = GymWorld(Corridor(limit=2), VectorPerceptor(("Cell",)), endings=False)
    world.perform("BACK")
    world.perform("BACK")
    assert world.ended and set(world.observe().sensors) == {"Cell", REWARD}


def test_the_same_seed_gives_the_same_life_across_episodes():
    def life(seed):
        world = gym_world("gym:CartPole-v1", seed)
        seen = [world.observe()]
        for i in range(120):
            world.perform(world.actions[(i * 7 // 5) % 2])
            seen.append(world.observe())
        return seen, world.episodes

    first, episodes = life(5)
    assert episodes >= 2, "the life should cross episode ends"
    assert life(5) == (first, episodes)
    assert life(6)[0] != first


def test_labels_come_from_the_environment_or_are_numbered():
    assert env_labels(Corridor()) == ("BACK", "ON")
    assert env_labels(gymnasium.make("CartPole-v1")) == ("A0", "A1")
    for unusable in (["UP-LEFT", "ON"], ["NOT", "ON"], ["ON", "on"]):
        assert env_labels(Corridor(meanings=unusable)) == ("A0", "A1")
    given = GymWorld(Corridor(), VectorPerceptor(), labels=("Back", "Forth"))
    assert given.actions == ("Back", "Forth")


def test_the_actions_can_be_restricted_in_the_environments_order():
    world = GymWorld(Corridor(), VectorPerceptor(), actions=["ON"])
    assert world.actions == ("ON",)
    with pytest.raises(GymError, match=r"unknown action 'BACK'.*ON"):
        world.perform("BACK")
    assert GymWorld(Corridor(), VectorPerceptor(), actions=["ON", "BACK"]).actions == ("BACK", "ON")


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"actions": ["JUMP"]}, "unknown action 'JUMP': the environment's actions are BACK, ON"),
        ({"actions": []}, "at least one action"),
        ({"actions": ["ON", "ON"]}, "asked for twice"),
        ({"labels": ["A"]}, "2 actions, but 1 labels"),
        ({"labels": ["A", "A"]}, "given twice"),
        ({"labels": ["A", "and"]}, "keyword"),
    ],
)
def test_bad_actions_are_refused_clearly(kwargs, message):
    with pytest.raises(GymError, match=message):
        GymWorld(Corridor(), VectorPerceptor(), **kwargs)


def test_a_continuous_action_space_is_refused():
    with pytest.raises(GymError, match="must be discrete"):
        GymWorld(gymnasium.make("Pendulum-v1"), VectorPerceptor())


class Naming:
    def __init__(self, percept):
        self.percept = percept

    def perceive(self, observation):
        return self.percept


@pytest.mark.parametrize(
    ("percept", "message"),
    [
        (Percept({}, {REWARD: 1.0}), "may not name 'Reward'"),
        (Percept({REWARD: (1, 0, 0)}, {}), "may not name 'Reward'"),
        (Percept({}, {TRUNCATED: 0}), "may not name 'Truncated'"),
        (Percept({"Cell": (1, 0, 0)}, {"Cell": 2}), "both a feature and a sensor"),
        (Percept({"Cell": (-1, 0, 0)}, {}), "must not be negative"),
        (Percept({"2Cell": (1, 0, 0)}, {}), "invalid feature name"),
    ],
)
def test_a_percept_that_is_no_observation_is_refused(percept, message):
    with pytest.raises(GymError, match=message):
        GymWorld(Corridor(), Naming(percept))


def test_a_reward_that_is_not_finite_is_refused():
    class Wild(Corridor):
        def step(self, action):
            obs, _, terminated, truncated, info = super().step(action)
            return obs, math.nan, terminated, truncated, info

    world = GymWorld(Wild(), VectorPerceptor())
    with pytest.raises(GymError, match="reward nan"):
        world.perform("ON")


def test_the_vector_perceptor_reads_components_and_refuses_what_it_cannot():
    assert VectorPerceptor().perceive(np.array([1.5, -2.0])) == Percept({}, {"S0": 1.5, "S1": -2.0})
    assert VectorPerceptor(("Cell",)).perceive(np.int64(5)) == Percept({}, {"Cell": 5})
    with pytest.raises(GymError, match="flat numeric vector"):
        VectorPerceptor().perceive(np.zeros((2, 2)))
    with pytest.raises(GymError, match="3 components, but 2"):
        VectorPerceptor(("A", "B")).perceive(np.zeros(3))
    with pytest.raises(GymError, match="finite"):
        VectorPerceptor().perceive(np.array([np.inf]))
    with pytest.raises(GymError, match="named twice"):
        VectorPerceptor(("A", "A"))
    with pytest.raises(GymError, match="invalid sensor name"):
        VectorPerceptor(("A B",))


def test_observations_are_the_learners_observations():
    world = gym_world("gym:CartPole-v1", 0)
    obs = world.observe()
    assert isinstance(obs, Observation) and not obs.features
    assert set(obs.sensors) == {"S0", "S1", "S2", "S3", REWARD, TERMINATED, TRUNCATED}
    assert world.observe() is obs
    world.perform("A1")
    assert world.observe() != obs and world.observe().sensor(REWARD) == 1.0


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("CartPole-v1", "expected FAMILY:ENV_ID"),
        ("atari:Pong-v5", "expected FAMILY:ENV_ID"),
        ("gym:", "expected FAMILY:ENV_ID"),
        ("gym:NoSuchWorld-v0", "world gym:NoSuchWorld-v0: no environment 'NoSuchWorld-v0'"),
        ("gym:nosuchmodule:World-v0", "world gym:nosuchmodule:World-v0: no environment"),
        ("gym:Blackjack-v1", "neither a flat vector nor a number"),
    ],
)
def test_a_bad_spec_is_refused_naming_it(spec, message):
    with pytest.raises(GymError, match=message):
        gym_world(spec)


def test_a_numbered_state_is_one_sensor():
    world = gym_world("gym:FrozenLake-v1", 0)
    assert world.actions == ("A0", "A1", "A2", "A3") and world.observe().sensor("S0") == 0


def test_specs_are_recognised_by_their_family():
    assert is_gym_spec("minigrid:MiniGrid-Empty-8x8-v0") and is_gym_spec("gym:CartPole-v1")
    assert not is_gym_spec("box") and not is_gym_spec("grid-observed") and not is_gym_spec("atari:Pong-v5")


@pytest.mark.parametrize("name", ["world", "perceptor"])
def test_the_examples_in_the_docstrings_hold(name):
    result = doctest.testmod(importlib.import_module(f"sbl_engine.gym.{name}"))
    assert result.attempted and not result.failed
