"""The robot's body: motor commands, walls that stop it (or that it slides along), determinism under a seed."""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_engine.robot import Pose, RobotError, Simulator, load_world
from sbl_engine.robot.physics import RobotBody

WORLD = load_world("box")
SLIDING = WORLD.model_copy(update={"physics": WORLD.physics.model_copy(update={"walls": "slide"})})
STOPPING = WORLD.model_copy(update={"physics": WORLD.physics.model_copy(update={"walls": "stop"})})
QUIET = WORLD.model_copy(update={"noise": WORLD.noise.model_copy(update={"actuation": type(WORLD.noise.actuation)()})})


def close(a: Pose, b: Pose, tol: float = 1e-6) -> bool:
    turn = (a.heading - b.heading + 180) % 360 - 180
    return math.hypot(a.x - b.x, a.y - b.y) < tol and abs(turn) < tol


def test_drive_covers_the_commanded_distance_along_the_heading():
    body = RobotBody(WORLD, Pose(24.0, 24.0, 30.0))
    assert math.isclose(body.drive(3.0), 3.0, rel_tol=1e-9)
    expected = Pose(24 + 3 * math.cos(math.radians(30)), 24 + 3 * math.sin(math.radians(30)), 30.0)
    assert close(body.pose, expected)
    assert math.isclose(body.drive(-3.0), -3.0, rel_tol=1e-9)
    assert close(body.pose, Pose(24.0, 24.0, 30.0))


def test_turn_changes_only_the_heading():
    body = RobotBody(WORLD, Pose(10.0, 20.0, 350.0))
    body.turn(45.0)
    assert close(body.pose, Pose(10.0, 20.0, 35.0))
    body.turn(-30.0)
    assert close(body.pose, Pose(10.0, 20.0, 5.0))


def test_a_wall_stops_the_robot_before_it_overlaps():
    body = RobotBody(WORLD, Pose(24.0, 40.0, 90.0))
    moved = body.drive(20.0)
    assert 4.9 < moved < 5.0
    assert 44.9 < body.pose.y <= 45.0 and not body.touches_wall()


def test_backing_into_a_wall_leaves_the_robot_where_it_is():
    body = RobotBody(WORLD, Pose(24.0, 10.0, 90.0))
    body.drive(-20.0)
    against = body.pose
    assert against.y < 3.1
    for _ in range(3):
        assert body.drive(-3.0) == 0.0
        assert body.pose == against


def test_driving_at_a_slant_into_a_wall_does_not_slide_along_it_when_walls_stop():
    body = RobotBody(STOPPING, Pose(10.0, 10.0, 200.0))
    body.drive(30.0)
    stopped = body.pose
    body.drive(3.0)
    assert body.pose == stopped and stopped.x < 3.1


@pytest.mark.parametrize("heading", [30.0, 60.0, 120.0, 150.0])
def test_driving_at_a_slant_into_a_sliding_wall_moves_along_it_by_the_drive_s_share_along_the_wall(heading):
    body = RobotBody(SLIDING, Pose(24.0, 44.9, heading))
    moved = body.drive(3.0)
    along = 3.0 * math.cos(math.radians(heading))
    assert 44.9 <= body.pose.y <= 45.0 and not body.touches_wall()
    assert body.pose.x - 24.0 == pytest.approx(along, abs=0.03)
    assert moved == pytest.approx(abs(along), abs=0.03)


def test_a_sliding_wall_still_holds_a_robot_backed_square_against_it():
    body = RobotBody(SLIDING, Pose(24.0, 10.0, 90.0))
    body.drive(-20.0)
    against = body.pose
    for _ in range(3):
        assert abs(body.drive(-3.0)) < 1e-9
        assert close(body.pose, against, 1e-9)


def test_a_corner_stops_a_robot_that_slides_into_it():
    body = RobotBody(SLIDING, Pose(40.0, 40.0, 30.0))
    body.drive(30.0)
    cornered = body.pose
    assert cornered.x > 44.9 and cornered.y > 44.9
    assert body.drive(3.0) == 0.0 and body.pose == cornered


@pytest.mark.parametrize("world", [STOPPING, SLIDING], ids=["stop", "slide"])
@settings(max_examples=25, deadline=None)
@given(
    st.floats(3.5, 44.5),
    st.floats(3.5, 44.5),
    st.floats(0, 360),
    st.lists(st.sampled_from([3.0, -3.0, 30.0, -45.0, 25.0]), min_size=1, max_size=6),
)
def test_the_robot_never_leaves_the_box(world, x, y, heading, commands):
    body = RobotBody(world, Pose(x, y, heading))
    for command in commands:
        if abs(command) > 5:
            body.turn(command)
        else:
            body.drive(command * 4)
        pose = body.pose
        assert 3.0 - 1e-6 <= pose.x <= 45.0 + 1e-6 and 3.0 - 1e-6 <= pose.y <= 45.0 + 1e-6


def test_swapped_actions_exchange_motor_commands():
    swaps = {"swapped_actions": (("FORWARD", "BACKWARD"),)}
    swapped = QUIET.model_copy(update={"noise": QUIET.noise.model_copy(update=swaps)})
    plain, crossed = Simulator(QUIET, pose=Pose(24, 24, 90)), Simulator(swapped, pose=Pose(24, 24, 90))
    assert crossed.labels == plain.labels
    plain.perform(plain.labels.index("BACKWARD"))
    crossed.perform(crossed.labels.index("FORWARD"))
    assert close(plain.pose, crossed.pose) and crossed.pose.y < 24


def test_actuation_noise_is_deterministic_for_a_seed():
    def walk(seed: int) -> list[Pose]:
        sim = Simulator(WORLD, seed=seed)
        poses = [sim.pose]
        for index in [0, 2, 0, 3, 1, 0]:
            sim.perform(index)
            poses.append(sim.pose)
        return poses

    assert walk(5) == walk(5)
    assert walk(5) != walk(6)
    first = walk(5)
    assert math.hypot(first[1].x - first[0].x, first[1].y - first[0].y) != pytest.approx(3.0, abs=1e-9)


def test_looking_does_not_change_how_the_robot_moves():
    quiet_eyes, busy_eyes = Simulator(WORLD, seed=9), Simulator(WORLD, seed=9)
    for index in [0, 2, 0]:
        quiet_eyes.perform(index)
        busy_eyes.camera_image()
        busy_eyes.range_reading()
        busy_eyes.perform(index)
    assert quiet_eyes.pose == busy_eyes.pose


def test_poses_outside_the_box_are_refused():
    sim = Simulator(WORLD, seed=0)
    with pytest.raises(RobotError, match="outside"):
        sim.place(Pose(1.0, 24.0, 0.0))
    for _ in range(50):
        pose = sim.random_pose()
        assert 3.0 < pose.x < 45.0 and 3.0 < pose.y < 45.0 and 0 <= pose.heading < 360
