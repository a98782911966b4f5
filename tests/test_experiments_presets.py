"""Table 1's presets as data, and the robot without its range sensor."""

import pytest

from sbl_engine.experiments import PRESETS, VisionOnly, environment_for, preset
from sbl_engine.robot import RobotEnvironment
from sbl_rules.ops import parse_op


def ops(text: str) -> tuple:
    return tuple(parse_op(symbol) for symbol in text.split())


@pytest.mark.parametrize(
    ("name", "actions", "sensors", "priority", "selection"),
    [
        ("A", "six", ("vision", "range"), "% ~ x> x< > < =", "biased"),
        ("B", "four", ("vision", "range"), "% ~ x> x< > < =", "biased"),
        ("C", "four", ("vision", "range"), "% ~ > < = x> x<", "biased"),
        ("D", "four", ("vision", "range"), "% ~ > < =", "biased"),
        ("E", "four", ("vision", "range"), "% ~ > < =", "human"),
        ("F", "four", ("vision", "range"), "% ~ > < =", "random"),
        ("G", "four", ("vision",), "% ~ > < =", "random"),
        ("H", "four", ("vision",), "% ~", "random"),
    ],
)
def test_each_set_is_the_row_of_table_1(name, actions, sensors, priority, selection):
    row = PRESETS[name]
    assert (row.name, row.action_set, row.sensors, row.priority, row.selection) == (
        name,
        actions,
        sensors,
        ops(priority),
        selection,
    )


def test_presets_are_found_by_letter_in_either_case():
    assert preset("c") is PRESETS["C"]
    with pytest.raises(KeyError, match="unknown preset 'Z': expected one of A, B, C, D, E, F, G, H"):
        preset("Z")


def test_a_robot_without_range_sees_no_range_reading_anywhere():
    robot = environment_for("box", PRESETS["G"], seed=2)
    assert isinstance(robot, VisionOnly)
    assert robot.actions == ("FORWARD", "BACKWARD", "LEFT", "RIGHT")
    first = robot.observe()
    assert first.sensors == {} and first.features
    robot.perform("FORWARD")
    assert "Range" not in robot.observe().sensors
    goal = robot.goal_observation("red-blue")
    assert goal.sensors == {} and len(goal.features) == 3
    assert robot.sees_goal("red-blue", goal)


def test_a_robot_with_range_has_the_preset_action_set_and_the_seed_pose():
    robot = environment_for("box", PRESETS["A"], seed=4)
    assert isinstance(robot, RobotEnvironment)
    assert len(robot.actions) == 6 and "Range" in robot.observe().sensors
    again = environment_for("box", PRESETS["A"], seed=4)
    assert again.pose == robot.pose
    assert environment_for("box", PRESETS["A"], seed=5).pose != robot.pose
