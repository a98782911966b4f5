"""``sbl world show``: the picture and the printed observation, with the documented arguments."""

import argparse

import cv2
import pytest

from sbl_engine.cli import main, world
from sbl_engine.robot import RobotError


def run(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="sbl")
    world.register(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(argv)
    return args.handler(args)


def test_show_a_goal_scene_writes_the_panels_and_prints_the_observation(tmp_path, capsys):
    out = tmp_path / "goal.png"
    assert run(["world", "show", "box", "--goal", "red-blue", "--out", str(out)]) == 0
    picture = cv2.imread(str(out))
    assert picture.shape == (240, 888, 3)
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith(f"wrote {out}: world box, pose x=37.00 y=37.00 heading=45.0")
    assert sorted(line.split(" ", 2)[1] for line in lines[1:4]) == ["(blue):", "(red):", "(white):"]
    assert lines[4] == "Range: 100"


def test_show_a_pose_given_as_x_y_theta(tmp_path, capsys):
    out = tmp_path / "pose.png"
    assert main(["world", "show", "box", "--pose", "10,20,45", "--out", str(out)]) == 0
    assert cv2.imread(str(out)).shape == (240, 888, 3)
    assert capsys.readouterr().out.splitlines()[0] == f"wrote {out}: world box, pose x=10.00 y=20.00 heading=45.0"
    assert run(["world", "show", "--pose", "24,40,90", "-o", str(tmp_path / "near.png")]) == 0
    assert capsys.readouterr().out.splitlines()[-1] == "Range: 50"


def test_the_same_request_writes_the_same_bytes(tmp_path):
    first, second = tmp_path / "a.png", tmp_path / "b.png"
    for out in (first, second):
        assert main(["world", "show", "--pose", "30,12.5,-30", "--seed", "4", "--out", str(out)]) == 0
    assert first.read_bytes() == second.read_bytes()


def test_pose_parsing():
    assert world.parse_pose("10,20,45") == (10.0, 20.0, 45.0)
    assert world.parse_pose(" 1.5, 2 ,-90") == (1.5, 2.0, -90.0)
    for bad in ("10,20", "10,20,45,1", "a,b,c", "10 20 45", "1,nan,3", "1,2,inf"):
        with pytest.raises(argparse.ArgumentTypeError, match="expected X,Y,THETA"):
            world.parse_pose(bad)


@pytest.mark.parametrize("argv", [["--pose", "10,20"], ["--pose", "10", "20", "45"], []])
def test_a_malformed_request_is_a_usage_error(tmp_path, capsys, argv):
    with pytest.raises(SystemExit) as caught:
        main(["world", "show", *argv, *(["--out", str(tmp_path / "x.png")] if argv else [])])
    assert caught.value.code == 2
    assert "usage: sbl world show" in capsys.readouterr().err
    assert not (tmp_path / "x.png").exists()


def test_bad_goal_or_pose_is_an_sbl_error(tmp_path):
    with pytest.raises(RobotError, match="no goal scene"):
        run(["world", "show", "--goal", "kitchen", "--out", str(tmp_path / "x.png")])
    with pytest.raises(RobotError, match="outside"):
        run(["world", "show", "--pose", "0,0,0", "--out", str(tmp_path / "x.png")])
    assert not (tmp_path / "x.png").exists()


def test_a_bad_world_or_output_exits_2_with_a_message(tmp_path, capsys):
    broken = tmp_path / "broken.yaml"
    broken.write_text("kind: world\nname: broken\n", encoding="utf-8")
    assert main(["world", "show", str(broken), "--out", str(tmp_path / "x.png")]) == 2
    assert f"{broken}:1:1: missing field 'box'" in capsys.readouterr().err
    assert main(["world", "show", "--out", str(tmp_path / "no" / "such" / "dir.png")]) == 2
    assert "cannot write the picture" in capsys.readouterr().err
