"""``sbl world show``: the picture and the printed observation."""

import argparse

import cv2
import pytest

from sbl_engine.cli import world
from sbl_engine.robot import RobotError


def run(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="sbl")
    world.register(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(argv)
    return args.handler(args)


def test_show_a_goal_scene_writes_the_panels_and_prints_the_observation(tmp_path, capsys):
    out = tmp_path / "goal.png"
    assert run(["world", "show", "box", "--goal", "red-blue", "-o", str(out)]) == 0
    picture = cv2.imread(str(out))
    assert picture.shape == (240, 888, 3)
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith(f"wrote {out}: world box, pose x=37.00 y=37.00 heading=45.0")
    assert sorted(line.split(" ", 2)[1] for line in lines[1:4]) == ["(blue):", "(red):", "(white):"]
    assert lines[4] == "Range: 100"


def test_show_a_pose(tmp_path, capsys):
    assert run(["world", "show", "--pose", "24", "40", "90", "-o", str(tmp_path / "near.png")]) == 0
    assert capsys.readouterr().out.splitlines()[-1] == "Range: 50"


def test_bad_goal_or_pose_is_an_sbl_error(tmp_path):
    with pytest.raises(RobotError, match="no goal scene"):
        run(["world", "show", "--goal", "kitchen", "-o", str(tmp_path / "x.png")])
    with pytest.raises(RobotError, match="outside"):
        run(["world", "show", "--pose", "0", "0", "0", "-o", str(tmp_path / "x.png")])
    assert not (tmp_path / "x.png").exists()
