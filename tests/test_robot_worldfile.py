"""World files: the shipped box, the strict format, located errors, the JSON Schema."""

import json
import math
from pathlib import Path

import jsonschema
import pytest
import yaml

from sbl_engine.robot import RobotError, WorldFile, load_world, parse_world, world_json_schema, world_names
from sbl_engine.robot.worldfile import find_world
from sbl_rules import ModelFileError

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
    assert line == line_of(empty, "six: []") and "at least one action" in message


def test_the_kind_tag_is_required():
    text = box_text().replace("kind: world\n", "kind: model\n")
    assert any("kind" in message for _, _, message in problems_of(text))
    assert "expected a mapping" in problems_of("- just\n- a list\n")[0][2]


def test_a_dumped_world_loads_back_equal():
    world = load_world("box")
    again = parse_world(yaml.safe_dump(world.model_dump(mode="json"), sort_keys=False))
    assert again == world


def test_world_files_validate_against_the_json_schema():
    schema = world_json_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    for name in world_names():
        data = yaml.safe_load(find_world(name).read_text(encoding="utf-8"))
        jsonschema.validate(data, schema)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({**yaml.safe_load(box_text()), "colour": "red"}, schema)
    assert json.loads(json.dumps(schema)) == schema


def test_models_are_frozen_and_strict():
    world = load_world("box")
    with pytest.raises(Exception, match="frozen"):
        world.name = "other"  # type: ignore[misc]
    assert WorldFile.model_config["extra"] == "forbid"
    assert math.isclose(world.physics.time_step, 1 / 60)
    assert isinstance(find_world("box"), Path)
