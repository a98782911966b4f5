"""World files: the shipped box, the strict format, located errors, the JSON Schema."""

import json
import math
import subprocess
import sys
from pathlib import Path

import jsonschema
import pytest
import yaml

from sbl_engine.robot import (
    Pose,
    RobotError,
    Simulator,
    WorldFile,
    load_world,
    parse_world,
    world_json_schema,
    world_names,
)
from sbl_engine.robot.worldfile import WORLD_SCHEMA_FILE, find_world, world_schema_text
from sbl_rules import ModelFileError

ROOT = Path(__file__).resolve().parent.parent
BOX = find_world("box")


def box_text() -> str:
    return BOX.read_text(encoding="utf-8")


def problems_of(text: str) -> list[tuple[int, int, str]]:
    with pytest.raises(ModelFileError) as caught:
        parse_world(text, "w.yaml")
    assert all(p.source == "w.yaml" for p in caught.value.problems)
    return [(p.line, p.column, p.message) for p in caught.value.problems]


def line_of(text: str, needle: str) -> int:
    return next(i for i, line in enumerate(text.splitlines(), 1) if needle in line)


def test_box_is_the_papers_box():
    world = load_world("box")
    assert world.kind == "world" and world.name == "box"
    assert (world.walls.north, world.walls.east, world.walls.south, world.walls.west) == (
        (210, 40, 40),
        (40, 70, 210),
        (40, 160, 60),
        (230, 200, 40),
    )
    assert world.floor == (235, 235, 235)
    assert [a.label for a in world.actions("four")] == ["FORWARD", "BACKWARD", "LEFT", "RIGHT"]
    six = {a.label: a for a in world.actions("six")}
    assert [six[n].turn for n in ("LEFTSMALL", "LEFTLARGE", "RIGHTSMALL", "RIGHTLARGE")] == [30.0, 45.0, -30.0, -45.0]
    assert set(world.goals) == {"red-blue", "blue-green", "green-yellow", "yellow-red"}
    assert world.range_sensor.max_range == 10.0


def test_worlds_are_found_by_name_or_path(tmp_path):
    assert "box" in world_names()
    assert load_world(BOX) == load_world("box")
    copy = tmp_path / "mine.yaml"
    copy.write_text(box_text(), encoding="utf-8")
    assert load_world(str(copy)) == load_world("box")
    with pytest.raises(RobotError, match="no world named 'nowhere'"):
        load_world("nowhere")
    with pytest.raises(RobotError, match="no such world file"):
        load_world(tmp_path / "missing.yaml")


def test_unknown_action_set_is_an_error():
    with pytest.raises(RobotError, match="no action set 'seven'"):
        load_world("box").actions("seven")


def test_unknown_key_is_located_at_the_key():
    text = box_text().replace("  wall_height: 24.0", "  wall_height: 24.0\n  roof: true")
    [(line, column, message)] = problems_of(text)
    assert (line, column) == (line_of(text, "roof:"), 3)
    assert message == "unknown field 'roof' (expected one of: width, depth, wall_height)"


def test_wrong_type_is_located_at_the_value():
    text = box_text().replace("  width: 48.0", "  width: wide")
    [(line, column, message)] = problems_of(text)
    assert (line, column) == (line_of(text, "width: wide"), 10)
    assert message.startswith("box.width:")


def test_walls_stop_unless_the_world_says_they_slide():
    assert load_world("box").physics.walls == "stop"
    sliding = parse_world(box_text().replace("  substeps: 4", "  substeps: 4\n  walls: slide"), "w.yaml")
    assert sliding.physics.walls == "slide"
    text = box_text().replace("  substeps: 4", "  substeps: 4\n  walls: glide")
    [(line, column, message)] = problems_of(text)
    assert (line, column) == (line_of(text, "walls: glide"), 10)
    assert message.startswith("physics.walls:") and "'stop'" in message and "'slide'" in message


def test_several_problems_are_reported_together_in_file_order():
    text = box_text().replace("fov: 60.0", "fov: 200.0").replace("north: [210, 40, 40]", "north: [210, 40, 400]")
    found = problems_of(text)
    assert [line for line, _, _ in found] == sorted([line_of(text, "north: [210"), line_of(text, "fov: 200")])


def test_nan_is_rejected():
    text = box_text().replace("falloff: 0.004", "falloff: .nan")
    [(line, _, message)] = problems_of(text)
    assert line == line_of(text, "falloff:") and "finite" in message


def test_yaml_syntax_error_is_located():
    text = box_text().replace("  depth: 48.0", "  depth: [48.0")
    [(line, column, message)] = problems_of(text)
    assert message.startswith("YAML syntax error:") and line >= line_of(text, "depth: [48.0") and column >= 1


def test_duplicate_key_is_located():
    text = box_text().replace("  depth: 48.0", "  depth: 48.0\n  depth: 50.0")
    [(line, column, message)] = problems_of(text)
    assert (line, column) == (line_of(text, "depth: 50.0"), 3) and "duplicate key 'depth'" in message


def test_an_action_needs_exactly_one_command():
    text = box_text().replace("{label: FORWARD, drive: 3.0}", "{label: FORWARD, drive: 3.0, turn: 5.0}", 1)
    [(line, _, message)] = problems_of(text)
    assert line == line_of(text, "turn: 5.0") and "exactly one of drive and turn" in message


def test_action_labels_must_be_names():
    text = box_text().replace("{label: LEFT, turn: 30.0}", "{label: turn left, turn: 30.0}")
    [(line, _, message)] = problems_of(text)
    assert line == line_of(text, "turn left") and "invalid action name" in message


def test_cross_field_rules_are_located_at_the_offending_node():
    bad_default = box_text().replace("default_action_set: four", "default_action_set: five")
    [(line, column, message)] = problems_of(bad_default)
    assert (line, column) == (line_of(bad_default, "default_action_set:"), 21) and "'five' is not among" in message
    bad_swap = box_text().replace("swapped_actions: []", "swapped_actions: [[FORWARD, UPWARD]]")
    [(line, _, message)] = problems_of(bad_swap)
    assert line == line_of(bad_swap, "UPWARD") and message.startswith("noise.swapped_actions[0]:")
    outside = box_text().replace("red-blue: {x: 37.0", "red-blue: {x: 47.0")
    [(line, _, message)] = problems_of(outside)
    assert line == line_of(outside, "red-blue:") and "goal 'red-blue' puts the robot outside the box" in message
    empty = box_text().replace("  six:\n", "  six: []\n  seven:\n")
    [(line, _, message)] = problems_of(empty)
    assert line == line_of(empty, "six: []") and "at least two actions" in message


def test_swaps_name_both_labels_of_a_set_or_neither():
    text = box_text().replace("swapped_actions: []", "swapped_actions: [[LEFT, LEFTSMALL]]")
    found = problems_of(text)
    assert {line for line, _, _ in found} == {line_of(text, "[[LEFT, LEFTSMALL]]")}
    assert sorted(message.split(": ", 1)[1] for _, _, message in found) == [
        "swaps LEFT with LEFTSMALL, but action set 'four' has only LEFT",
        "swaps LEFT with LEFTSMALL, but action set 'six' has only LEFTSMALL",
    ]
    only_six = parse_world(box_text().replace("swapped_actions: []", "swapped_actions: [[LEFTSMALL, RIGHTLARGE]]"))
    four = Simulator(only_six, "four", seed=0, pose=Pose(24.0, 24.0, 90.0))
    six = Simulator(only_six, "six", seed=0, pose=Pose(24.0, 24.0, 90.0))
    assert [four.command(i) for i in range(4)] == list(only_six.actions("four"))
    assert six.command(six.labels.index("LEFTSMALL")).turn == -45.0


def test_nonsense_worlds_are_refused_where_they_go_wrong():
    cases = {
        "{label: LEFT, turn: 30.0}": ("{label: LEFT, turn: 0.0}", "action LEFT: a turn of 0 does nothing"),
        "radius: 3.0": ("radius: 24.0", "robot.radius: a robot of radius 24.0 does not fit in the 48.0 x 48.0 box"),
        "start: random": ("start: {x: 2.0, y: 24.0, heading: 0.0}", "robot.start: the start pose puts the robot"),
        "resolution: 0.1": ("resolution: 10.0", "range_sensor.resolution: the resolution must be finer than"),
    }
    for old, (new, complaint) in cases.items():
        text = box_text().replace(old, new, 1)
        found = problems_of(text)
        assert found[0][0] == line_of(text, new) and complaint in found[0][2], (new, found)


def test_what_the_learner_notices_is_declared_beside_the_rounding_and_checked():
    default = parse_world(box_text(), "w.yaml").perceptor
    assert (default.noticed_position, default.noticed_size) == (None, 0.0)
    noticed = "  position_quantum: 1\n  noticed_position: 8.0\n  noticed_size: 0.05"
    text = box_text().replace("  position_quantum: 1", noticed)
    declared = parse_world(text, "w.yaml").perceptor
    assert (declared.noticed_position, declared.noticed_size) == (8.0, 0.05)
    whole = box_text().replace("  position_quantum: 1", "  position_quantum: 1\n  noticed_size: 1.0")
    [(line, column, message)] = problems_of(whole)
    assert (line, column) == (line_of(whole, "noticed_size:"), 17)
    assert message.startswith("perceptor.noticed_size:")


def test_the_kind_tag_is_required():
    text = box_text().replace("kind: world\n", "kind: model\n")
    assert any("kind" in message for _, _, message in problems_of(text))
    assert "expected a mapping" in problems_of("- just\n- a list\n")[0][2]


def test_a_dumped_world_loads_back_equal():
    world = load_world("box")
    again = parse_world(yaml.safe_dump(world.model_dump(mode="json"), sort_keys=False))
    assert again == world


def committed_schema() -> dict:
    return json.loads((ROOT / "schemas" / WORLD_SCHEMA_FILE).read_text(encoding="utf-8"))


def test_the_committed_world_schema_is_current():
    committed = (ROOT / "schemas" / WORLD_SCHEMA_FILE).read_text(encoding="utf-8")
    assert committed == world_schema_text(), "regenerate: python scripts/generate_schemas.py"
    assert json.loads(committed) == world_json_schema()


def test_the_schema_script_checks_and_writes_every_schema(tmp_path):
    script = [sys.executable, str(ROOT / "scripts" / "generate_schemas.py")]
    assert subprocess.run([*script, "--check"], capture_output=True, check=False).returncode == 0
    stale = subprocess.run([*script, "--check", "--dir", str(tmp_path)], capture_output=True, text=True, check=False)
    assert stale.returncode == 1 and stale.stdout.count("out of date") == 3
    subprocess.run([*script, "--dir", str(tmp_path)], capture_output=True, check=True)
    assert (tmp_path / WORLD_SCHEMA_FILE).read_text(encoding="utf-8") == world_schema_text()
    assert (tmp_path / "world-model.schema.json").read_text(encoding="utf-8") == (
        ROOT / "schemas" / "world-model.schema.json"
    ).read_text(encoding="utf-8")
    assert subprocess.run([*script, "--check", "--dir", str(tmp_path)], capture_output=True).returncode == 0


@pytest.mark.parametrize("path", sorted((ROOT / "worlds").glob("*.yaml")), ids=lambda p: p.name)
def test_shipped_worlds_meet_the_committed_schema_and_name_it(path):
    schema = committed_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    text = path.read_text(encoding="utf-8")
    assert list(jsonschema.Draft202012Validator(schema).iter_errors(yaml.safe_load(text))) == []
    assert text.splitlines()[0] == f"# yaml-language-server: $schema=../schemas/{WORLD_SCHEMA_FILE}"
    assert (path.parent / f"../schemas/{WORLD_SCHEMA_FILE}").resolve().is_file()


@pytest.mark.parametrize("path", sorted((ROOT / "docs" / "results").glob("*.yaml")), ids=lambda p: p.name)
def test_the_worlds_measurements_ran_on_still_load_and_meet_the_committed_schema(path):
    assert load_world(path).name.startswith("box-")
    assert list(jsonschema.Draft202012Validator(committed_schema()).iter_errors(yaml.safe_load(path.read_text()))) == []
    assert (path.parent / f"../../schemas/{WORLD_SCHEMA_FILE}").resolve().is_file()


@pytest.mark.parametrize(
    ("name", "complaint"),
    [
        ("world_unknown_field.yaml", "'roof' was unexpected"),
        ("world_bad_colour.yaml", "300 is greater than the maximum of 255"),
        ("world_colour_name.yaml", "'green' is not of type 'array'"),
        ("world_negative_size.yaml", "-48.0 is less than or equal to the minimum of 0"),
        ("world_no_walls.yaml", "'walls' is a required property"),
        ("world_one_action.yaml", "is too short"),
        ("world_wrong_version.yaml", "1 was expected"),
        ("world_wrong_kind.yaml", "'world' was expected"),
        ("world_duplicate_label.yaml", None),
        ("world_goal_outside.yaml", None),
    ],
)
def test_the_schema_refuses_what_it_can_and_sbl_check_the_rest(name, complaint):
    data = yaml.safe_load((ROOT / "tests" / "data" / "bad" / name).read_text(encoding="utf-8"))
    messages = [error.message for error in jsonschema.Draft202012Validator(committed_schema()).iter_errors(data)]
    if complaint is None:
        assert messages == []
    else:
        assert any(complaint in message for message in messages), messages


def test_models_are_frozen_and_strict():
    world = load_world("box")
    with pytest.raises(Exception, match="frozen"):
        world.name = "other"  # type: ignore[misc]
    assert WorldFile.model_config["extra"] == "forbid"
    assert math.isclose(world.physics.time_step, 1 / 60)
    assert isinstance(find_world("box"), Path)
