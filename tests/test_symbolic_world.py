"""The symbolic box world: what the camera sees, how actions move the robot."""

import pytest

from sbl_engine.environment import Environment, check_actions
from sbl_engine.symbolic_world import FLOOR, FULL, RANGE, Pose, SymbolicWorld, wall_size
from sbl_rules import ModelError, Observation


def test_facing_a_wall_squarely_shows_it_centred_with_the_floor_and_a_range_reading():
    world = SymbolicWorld(pose=(2, 4, 0))
    assert world.observe() == Observation({"RedWall": (3600, 160, 70), "WhiteFloor": (3000, 160, 200)}, {"Range": 30})


def test_the_wall_grows_nearer_and_fills_the_view_within_one_cell():
    sizes = [wall_size(d) for d in range(7)]
    assert sizes == [FULL, FULL, 6000, 4800, 3600, 2400, 1200]


def test_the_floor_vanishes_within_one_cell_of_the_wall_ahead():
    world = SymbolicWorld()
    seen = {y: FLOOR in world.scene_at((2, y, 0)).features for y in range(6)}
    assert seen == {0: False, 1: False, 2: True, 3: True, 4: True, 5: True}


def test_the_range_sensor_reads_near_walls_and_saturates_beyond():
    world = SymbolicWorld()
    readings = [world.scene_at((2, y, 0)).sensor(RANGE) for y in range(6)]
    assert readings == [0, 10, 20, 30, 30, 30]


def test_each_heading_faces_its_wall():
    world = SymbolicWorld()
    walls = {h: set(world.scene_at((2, 2, h)).features) - {FLOOR} for h in (0, 2, 4, 6)}
    assert walls == {0: {"RedWall"}, 2: {"BlueWall"}, 4: {"GreenWall"}, 6: {"YellowWall"}}


def test_a_corner_shows_both_walls_left_and_right_at_half_size():
    world = SymbolicWorld(headings=8, action_set="6")
    scene = world.scene_at((3, 2, 1))
    assert scene.feature("RedWall") == (wall_size(2) // 2, 80, 70)
    assert scene.feature("BlueWall") == (wall_size(1) // 2, 240, 70)
    assert scene.sensor(RANGE) == 10


def test_forward_and_backward_move_along_the_heading_and_stop_at_walls():
    world = SymbolicWorld(pose=(2, 1, 0))
    forward, backward = world.label("forward"), world.label("backward")
    world.perform(forward)
    assert world.pose == Pose(2, 0, 0)
    world.perform(forward)
    assert world.pose == Pose(2, 0, 0)
    world.pose = (2, 5, 0)
    world.perform(backward)
    assert world.pose == Pose(2, 5, 0)


def test_turns_change_the_heading_by_a_quarter_or_an_eighth():
    four = SymbolicWorld(pose=(1, 1, 0))
    four.perform(four.label("right"))
    assert four.pose.heading == 2
    four.perform(four.label("left"))
    four.perform(four.label("left"))
    assert four.pose.heading == 6
    six = SymbolicWorld(headings=8, action_set="6", pose=(1, 1, 0))
    six.perform(six.label("right_small"))
    assert six.pose.heading == 1
    six.perform(six.label("left_large"))
    assert six.pose.heading == 7


def test_diagonal_moves_change_both_coordinates():
    world = SymbolicWorld(headings=8, action_set="6", pose=(2, 2, 1))
    world.perform(world.label("forward"))
    assert world.pose == Pose(3, 1, 1)


def test_labels_tell_nothing_and_map_to_meanings():
    world = SymbolicWorld()
    assert world.actions == ("a1", "a2", "a3", "a4")
    assert {world.meaning(a) for a in world.actions} == {"forward", "backward", "left", "right"}
    assert world.meaning(world.label("left")) == "left"
    assert len(SymbolicWorld(headings=8, action_set="6").actions) == 6


def test_it_satisfies_the_environment_protocol():
    world = SymbolicWorld()
    assert isinstance(world, Environment)
    assert check_actions(world) == world.actions


def test_it_is_deterministic():
    first, second = SymbolicWorld(pose=(1, 3, 2)), SymbolicWorld(pose=(1, 3, 2))
    for label in ("a1", "a2", "a2", "a4", "a3", "a2"):
        first.perform(label)
        second.perform(label)
        assert first.observe() == second.observe()


def test_every_pose_has_a_scene_and_poses_are_listed_once():
    world = SymbolicWorld(width=3, depth=3)
    poses = world.poses()
    assert len(poses) == len(set(poses)) == 3 * 3 * 4
    assert all(isinstance(world.scene_at(pose), Observation) for pose in poses)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"width": 1}, "at least 2"),
        ({"headings": 6}, "headings"),
        ({"action_set": "9"}, "unknown action set"),
        ({"action_set": "6"}, "needs 8 headings"),
        ({"pose": (9, 0, 0)}, "outside"),
        ({"pose": (0, 0, 1)}, "not one of"),
    ],
)
def test_bad_parameters_are_refused(kwargs, message):
    with pytest.raises(ModelError, match=message):
        SymbolicWorld(**kwargs)


def test_unknown_actions_and_meanings_are_refused():
    world = SymbolicWorld()
    with pytest.raises(ModelError, match="unknown action"):
        world.perform("FORWARD")
    with pytest.raises(ModelError, match="no action means"):
        world.label("right_small")


def test_check_actions_refuses_unusable_labels():
    class Bad:
        actions = ("go", "go")

        def observe(self):
            return Observation()

        def perform(self, action):
            pass

    with pytest.raises(ModelError, match="twice"):
        check_actions(Bad())
    Bad.actions = ()
    with pytest.raises(ModelError, match="no action"):
        check_actions(Bad())
