"""``sbl check`` on world files: told from model files by content, every problem located."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from sbl_engine.cli import main
from sbl_engine.cli.check import check_file, file_kind
from sbl_rules import ModelFileError
from sbl_rules.io import load_located

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data"
WORLDS = sorted((ROOT / "worlds").glob("*.yaml"))
BAD_WORLDS = sorted((DATA / "bad").glob("world_*"))

EXPECTED = {
    "world_alias_bomb.yaml": "26:20: aliases expand to more than 100000 nodes (an alias bomb?)",
    "world_bad_colour.yaml": "7:18: walls.east[2]: input should be less than or equal to 255",
    "world_bad_swap.yaml": "17:21: noise.swapped_actions[0]: needs two different labels of the action_sets",
    "world_colour_name.yaml": "8:10: walls.south: expected a list, not string 'green'",
    "world_duplicate_key.yaml": "11:1: duplicate key 'floor' (first at line 10)",
    "world_empty.yaml": "1:1: the file is empty: no YAML document in it",
    "world_duplicate_label.yaml": "14:15: action_sets.two[1].label: an action set lists the label FORWARD twice",
    "world_empty_walls.yaml": "5:8: walls: missing field 'east'",
    "world_infinite.yaml": "14:27: action_sets.two[1].turn: must be a finite number, not -inf",
    "world_goal_outside.yaml": "17:13: goals.red-blue: goal 'red-blue' puts the robot outside the box",
    "world_missing_default.yaml": "15:21: default_action_set: 'four' is not among the action_sets",
    "world_nan.yaml": "13:31: action_sets.two[0].drive: must be a finite number, not nan",
    "world_negative_size.yaml": "4:14: box.width: input should be greater than 0",
    "world_no_walls.yaml": "2:1: missing field 'walls'",
    "world_non_utf8.yaml": "1:54: not UTF-8 text: byte 0xe9 cannot be decoded",
    "world_one_action.yaml": "13:5: action_sets.two: an action set needs at least two actions: "
    "with one there is nothing to choose",
    "world_robot_too_big.yaml": "17:11: robot.radius: a robot of radius 30.0 does not fit in the 48.0 x 48.0 box",
    "world_start_outside.yaml": "17:10: robot.start: the start pose puts the robot outside the box",
    "world_unknown_field.json": "4:62: unknown field 'colour' (expected one of: width, depth, wall_height)",
    "world_unknown_field.yaml": "5:1: unknown field 'roof' (did you mean 'robot'?)",
    "world_untagged.yaml": "2:1: neither a world-model file (sbl: world-model) nor a world file (kind: world): "
    "it has neither key",
    "world_wrong_kind.yaml": "2:7: not a world file: kind is 'robot', a world file has kind: world",
    "world_wrong_version.yaml": "4:17: unsupported world format version 2: this sbl reads version 1",
    "world_zero_turn.yaml": "14:27: action_sets.two[1].turn: action LEFT: a turn of 0 does nothing",
}


def run(capsys, *argv: str) -> tuple[int, str, str]:
    status = main(list(argv))
    captured = capsys.readouterr()
    return status, captured.out, captured.err


def test_the_world_corpus_is_large_enough_and_fully_expected():
    assert len(BAD_WORLDS) >= 10
    assert sorted(EXPECTED) == [p.name for p in BAD_WORLDS]


@pytest.mark.parametrize("path", BAD_WORLDS, ids=lambda p: p.name)
def test_every_bad_world_gives_one_located_line_and_exit_1(capsys, path):
    status, out, err = run(capsys, "check", str(path))
    assert status == 1 and err == ""
    lines = out.splitlines()
    assert all(re.fullmatch(rf"{re.escape(str(path))}:\d+:\d+: \S.*", line) for line in lines), lines
    assert lines[0] == f"{path}:{EXPECTED[path.name]}"
    assert len(lines) == (4 if path.name == "world_empty_walls.yaml" else 1), lines


def test_an_empty_walls_mapping_names_each_missing_wall(capsys):
    path = DATA / "bad" / "world_empty_walls.yaml"
    _, out, _ = run(capsys, "check", str(path))
    assert [line.removeprefix(f"{path}:") for line in out.splitlines()] == [
        f"5:8: walls: missing field '{side}'" for side in ("east", "north", "south", "west")
    ]


@pytest.mark.parametrize("path", WORLDS, ids=lambda p: p.name)
def test_the_shipped_worlds_pass(capsys, path):
    assert run(capsys, "check", str(path)) == (0, f"{path}: ok\n", "")


def test_models_and_worlds_are_checked_together(capsys):
    model, world, bad = DATA / "models" / "paper_box.yaml", WORLDS[0], DATA / "bad" / "world_nan.yaml"
    status, out, _ = run(capsys, "check", str(model), str(world), str(bad))
    assert status == 1
    assert out.splitlines() == [f"{model}: ok", f"{world}: ok", f"{bad}:{EXPECTED['world_nan.yaml']}"]


def test_the_kind_is_told_by_content_not_by_extension(tmp_path, capsys):
    data = yaml.safe_load((ROOT / "worlds" / "box.yaml").read_text(encoding="utf-8"))
    as_json = tmp_path / "box.json"
    as_json.write_text(json.dumps(data, indent=2), encoding="utf-8")
    as_yml = tmp_path / "box.yml"
    as_yml.write_text((ROOT / "worlds" / "box.yaml").read_text(encoding="utf-8"), encoding="utf-8")
    assert run(capsys, "check", str(as_json), str(as_yml)) == (0, f"{as_json}: ok\n{as_yml}: ok\n", "")
    model_text = (DATA / "models" / "paper_box.yaml").read_text(encoding="utf-8")
    assert file_kind(*load_located(model_text)) == "model"
    assert file_kind(*load_located(as_yml.read_text(encoding="utf-8"))) == "world"


def test_a_file_tagged_as_both_is_read_as_a_model(tmp_path):
    world_text = (ROOT / "worlds" / "box.yaml").read_text(encoding="utf-8")
    both = tmp_path / "both.yaml"
    both.write_text(world_text.replace("kind: world\n", "kind: world\nsbl: world-model\n"), encoding="utf-8")
    data, locator = load_located(both.read_text(encoding="utf-8"), str(both))
    assert file_kind(data, locator) == "model"
    messages = [p.message for p in check_file(str(both))]
    assert "missing field 'version'" in messages and any("unknown field 'kind'" in m for m in messages)


def test_a_list_or_scalar_is_neither_kind_and_says_so(tmp_path):
    listing = tmp_path / "list.yaml"
    listing.write_text("- kind: world\n", encoding="utf-8")
    scalar = tmp_path / "scalar.json"
    scalar.write_text("42\n", encoding="utf-8")
    [problem] = check_file(str(listing))
    assert (problem.line, problem.column) == (1, 1)
    assert "world-model file holds a mapping" in problem.message and "world file (kind: world" in problem.message
    assert problem.message.endswith("not a list")
    [problem] = check_file(str(scalar))
    assert problem.message.endswith("not the value 42")
    with pytest.raises(ModelFileError):
        file_kind(*load_located("[1, 2]\n"))


def test_a_world_problem_inside_a_shipped_world_is_located_exactly(tmp_path):
    text = (ROOT / "worlds" / "box.yaml").read_text(encoding="utf-8")
    broken = tmp_path / "box.yaml"
    broken.write_text(text.replace("    - {label: RIGHT, turn: -30.0}\n", "", 1).replace("fov: 60.0", "fov: 0"))
    problems = [(p.line, p.column, p.message) for p in check_file(str(broken))]
    fov_line = next(i for i, line in enumerate(broken.read_text().splitlines(), 1) if "fov: 0" in line)
    assert problems == [(fov_line, 8, "camera.fov: input should be greater than 0")]


def test_checking_a_model_does_not_load_the_simulator():
    model = DATA / "models" / "paper_box.yaml"
    code = (
        "import sys; from sbl_engine.cli import main; "
        f"status = main(['check', '-q', {str(model)!r}]); "
        "print(status, ' '.join(sorted({m.split('.')[0] for m in sys.modules})), "
        "' '.join(m for m in sys.modules if m.startswith('sbl_engine.robot')))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split(" ")
    assert out[0] == "0"
    assert not {"pymunk", "cv2", "gymnasium"} & set(out)
    assert not [name for name in out if name.startswith("sbl_engine.robot")]


def test_checking_bad_worlds_as_a_process_prints_no_traceback():
    paths = [str(DATA / "bad" / name) for name in ("world_nan.yaml", "world_untagged.yaml", "world_one_action.yaml")]
    result = subprocess.run(
        [sys.executable, "-m", "sbl_engine.cli", "check", *paths], capture_output=True, text=True, check=False
    )
    assert result.returncode == 1 and result.stderr == ""
    assert "Traceback" not in result.stdout and len(result.stdout.splitlines()) == 3
