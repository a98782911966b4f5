"""The box world as a Gymnasium environment."""

import subprocess
import sys

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import sbl_engine.robot
from sbl_engine.robot import ENV_ID, BoxWorldEnv, register_envs


def test_check_env_passes():
    check_env(gymnasium.make(ENV_ID, render_mode="rgb_array").unwrapped, skip_render_check=False)


def test_make_by_id_after_import_and_by_module_prefix():
    assert sbl_engine.robot.ENV_ID == "sbl/BoxWorld-v0"
    env = gymnasium.make(ENV_ID)
    assert isinstance(env.unwrapped, BoxWorldEnv)
    again = gymnasium.make("sbl_engine.robot:sbl/BoxWorld-v0", action_set="six")
    assert again.action_space.n == 6 and again.unwrapped.labels[2] == "LEFTSMALL"


def test_spaces_and_observations():
    env = BoxWorldEnv()
    obs, info = env.reset(seed=3)
    assert env.action_space.n == 4
    assert obs["image"].shape == (240, 320, 3) and obs["image"].dtype == np.uint8
    assert obs["range"].shape == (1,) and 0.0 <= obs["range"][0] <= 10.0
    assert obs in env.observation_space and set(info) == {"pose"}
    obs, reward, terminated, truncated, info = env.step(0)
    assert (reward, terminated, truncated) == (0.0, False, False)
    with pytest.raises(ValueError, match="index below 4"):
        env.step(7)


def test_reset_with_a_seed_is_deterministic_and_seeds_differ():
    env = BoxWorldEnv()
    first, info_a = env.reset(seed=11)
    second, info_b = env.reset(seed=11)
    assert info_a == info_b and np.array_equal(first["image"], second["image"])
    _, info_c = env.reset(seed=12)
    assert info_c != info_a


def test_reset_can_place_the_robot():
    env = BoxWorldEnv()
    obs, info = env.reset(seed=0, options={"pose": (24.0, 40.0, 90.0)})
    assert info["pose"] == (24.0, 40.0, 90.0)
    assert obs["range"][0] == pytest.approx(5.0)


def test_render_draws_the_top_down_view_beside_the_camera():
    env = BoxWorldEnv(render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    assert frame.ndim == 3 and frame.shape[0] == 240 and frame.shape[1] > 320
    assert BoxWorldEnv().render() is None
    with pytest.raises(ValueError):
        BoxWorldEnv(render_mode="human")


def test_gymnasium_reads_no_plugins_so_the_module_prefix_makes_the_env_without_an_import():
    code = (
        "import sys, gymnasium; "
        f"print({ENV_ID!r} in gymnasium.registry, 'sbl_engine.robot' in sys.modules); "
        f"env = gymnasium.make('sbl_engine.robot:{ENV_ID}'); "
        "print(type(env.unwrapped).__name__, env.action_space.n)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["False", "False", "BoxWorldEnv", "4"]


def test_registering_twice_is_harmless_and_register_envs_accepts_the_package():
    register_envs()
    gymnasium.register_envs(sbl_engine.robot)
    assert gymnasium.spec(ENV_ID).entry_point == "sbl_engine.robot.gym_env:BoxWorldEnv"
