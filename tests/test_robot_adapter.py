"""The SBL environment the learner uses, and the pictures for people."""

import cv2
import numpy as np
import pytest

from sbl_engine.robot import RANGE_SENSOR, RobotEnvironment, RobotError, load_world
from sbl_engine.robot.show import render_panels, save_gif, save_png
from sbl_rules import Observation

WORLD = load_world("box")
QUIET = WORLD.model_copy(
    update={"noise": WORLD.noise.model_copy(update={"actuation": type(WORLD.noise.actuation)(), "image": 0.0})}
)


def test_the_learner_sees_labels_and_observations_only():
    env = RobotEnvironment("box", seed=1)
    assert env.actions == ("FORWARD", "BACKWARD", "LEFT", "RIGHT")
    assert RobotEnvironment("box", seed=1, action_set="six").actions[3] == "LEFTLARGE"
    obs = env.observe()
    assert isinstance(obs, Observation) and obs.sensor(RANGE_SENSOR) is not None
    assert all(name.startswith("OBJ") for name in obs.features)
    assert env.observe() is obs


def test_perform_changes_what_is_observed_and_rejects_unknown_labels():
    env = RobotEnvironment("box", seed=2)
    before = env.observe()
    env.perform("LEFT")
    assert env.observe() != before
    with pytest.raises(RobotError, match="unknown action 'JUMP'"):
        env.perform("JUMP")


def test_backing_into_a_wall_changes_nothing_observed():
    env = RobotEnvironment(QUIET, seed=0, pose=(24.0, 4.0, 90.0))
    env.perform("BACKWARD")
    against = env.observe()
    pose = env.pose
    env.perform("BACKWARD")
    assert env.pose == pose and env.observe() == against


def test_the_range_sensor_reads_near_max_far_from_walls_and_small_near_one():
    far = RobotEnvironment(QUIET, seed=0, pose=(24.0, 24.0, 90.0))
    near = RobotEnvironment(QUIET, seed=0, pose=(24.0, 43.0, 90.0))
    assert far.observe().sensor(RANGE_SENSOR) == 100
    assert near.observe().sensor(RANGE_SENSOR) <= 20


def test_runs_are_reproducible_for_a_seed():
    def run(seed: int) -> list[Observation]:
        env = RobotEnvironment("box", seed=seed)
        seen = [env.observe()]
        for action in ["FORWARD", "LEFT", "FORWARD", "RIGHT", "BACKWARD"]:
            env.perform(action)
            seen.append(env.observe())
        return seen

    assert run(4) == run(4)
    assert run(4) != run(5)


def test_random_placement_is_seeded():
    env = RobotEnvironment("box", seed=0)
    first = env.place_randomly(77)
    env.perform("FORWARD")
    assert env.place_randomly(77) == first
    assert env.place_randomly(78) != first


def test_unknown_goal_is_an_error():
    with pytest.raises(RobotError, match="no goal scene 'kitchen'"):
        RobotEnvironment("box").goal_observation("kitchen")


def test_panels_show_top_down_camera_and_segmentation(tmp_path):
    env = RobotEnvironment("box", seed=0)
    pose = env.goal_pose("red-blue")
    panels = render_panels(env.world, pose, env.perceptor)
    assert panels.shape[0] == 240 and panels.shape[1] == 240 + 320 + 320 + 8 and panels.dtype == np.uint8
    path = tmp_path / "panels.png"
    save_png(path, panels)
    back = cv2.cvtColor(cv2.imread(str(path)), cv2.COLOR_BGR2RGB)
    assert np.array_equal(back, panels)
    assert [p.name for p in tmp_path.iterdir()] == ["panels.png"]


def test_gif_holds_every_frame(tmp_path):
    env = RobotEnvironment("box", seed=0)
    frames = []
    for action in ["LEFT", "LEFT", "FORWARD"]:
        env.perform(action)
        frames.append(render_panels(env.world, env.pose, env.perceptor))
    path = tmp_path / "run.gif"
    save_gif(path, frames, frame_ms=200)
    ok, animation = cv2.imreadanimation(str(path))
    assert ok and len(animation.frames) == 3 and list(animation.durations) == [200, 200, 200]
    with pytest.raises(ValueError):
        save_gif(tmp_path / "none.gif", [])


def test_the_robot_satisfies_the_learners_environment_protocol():
    from sbl_engine.environment import Environment, check_actions

    env = RobotEnvironment("box", seed=0, action_set="six")
    assert isinstance(env, Environment)
    assert check_actions(env) == ("FORWARD", "BACKWARD", "LEFTSMALL", "LEFTLARGE", "RIGHTSMALL", "RIGHTLARGE")


def test_the_inverted_box_swaps_forward_and_backward_and_mirrors_the_image():
    plain = RobotEnvironment("box", seed=0, pose=(24.0, 24.0, 90.0))
    inverted = RobotEnvironment("box-inverted", seed=0, pose=(24.0, 24.0, 90.0))
    plain.perform("FORWARD")
    inverted.perform("FORWARD")
    assert plain.pose.y > 26.5 and inverted.pose.y < 21.5
    left = {plain.perceptor.alias(n): s.x for n, s in plain.goal_observation("red-blue").features.items()}
    right = {inverted.perceptor.alias(n): s.x for n, s in inverted.goal_observation("red-blue").features.items()}
    assert left["red"] < 160 < right["red"] and left["blue"] > 160 > right["blue"]
