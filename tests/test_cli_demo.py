"""``sbl demo``: the project's main job writes its four files and says whether the goal was reached by plan."""

import re

import cv2
import pytest

from sbl_engine.cli import main
from sbl_engine.cli.check import check_file
from sbl_engine.cli.demo import FILES, record_replay
from sbl_engine.experiments.run import run_learning
from sbl_engine.learner import ActionChosen
from sbl_engine.reporting import read_trace
from sbl_rules import SblError
from sbl_rules.io.formats import load_model


def test_the_default_seed_reaches_the_goal_by_plan_and_writes_valid_files(tmp_path, capsys):
    status = main(["demo", "--out", str(tmp_path)])
    out = capsys.readouterr().out
    assert status == 0
    assert "Goal set: red-blue, the scene {OBJ" in out and "Plan found: " in out
    assert "Goal red-blue reached by the plan" in out
    assert "reached by a plan of" in out and "exit status  0" in out.splitlines()[-1]
    assert re.search(r"OBJ\d \((red|blue|green|yellow|white|grey|gray)[a-z ]*\)", out), "features show their colour"
    assert re.search(r"wants +OBJ\d \([a-z ]+\): \d+ pixels at", out), "the summary says what the goal wants"
    assert max(len(line) for line in out.splitlines()) <= 100
    model = load_model(tmp_path / FILES["model"])
    assert model.rules and model.learner is not None
    assert check_file(str(tmp_path / FILES["model"])) == []
    records = read_trace(tmp_path / FILES["trace"])
    assert records[-1]["event"] == "GoalReached" and records[-1]["by_plan"] is True
    assert sum(record["event"] == "ActionChosen" for record in records) == model.learner.actions
    plot = cv2.imread(str(tmp_path / FILES["plot"]))
    assert plot is not None and plot.shape[2] == 3
    ok, frames = cv2.imreadmulti(str(tmp_path / FILES["animation"]))
    assert ok and 2 <= len(frames) <= model.learner.actions // 2 + 2
    assert sorted(path.name for path in tmp_path.iterdir()) == sorted(FILES.values())


def test_a_budget_too_short_for_the_goal_exits_1_and_still_writes_every_file(tmp_path, capsys):
    assert main(["demo", "--out", str(tmp_path / "run"), "--seed", "3", "--max-actions", "8"]) == 1
    lines = capsys.readouterr().out.splitlines()
    assert "red-blue: not reached within 8 actions" in "\n".join(lines)
    assert lines[-1].endswith("exit status  1 (the goal was not reached by a plan)")
    assert len(read_trace(tmp_path / "run" / FILES["trace"])) > 8
    ok, frames = cv2.imreadmulti(str(tmp_path / "run" / FILES["animation"]))
    assert ok and len(frames) == 1 + 8 // 2
    assert main(["demo", "--out", str(tmp_path / "again"), "--seed", "3", "--max-actions", "8"]) == 1
    for name in FILES.values():
        assert (tmp_path / "run" / name).read_bytes() == (tmp_path / "again" / name).read_bytes()


def test_the_animation_refuses_a_replay_that_does_not_end_where_the_run_did(tmp_path):
    actions: list[str] = []
    result = run_learning(
        seed=3, max_actions=6, on_event=lambda e: actions.append(e.action) if isinstance(e, ActionChosen) else None
    )
    assert record_replay(result, actions, tmp_path / "run.gif", goal=None) == 1 + 6 // 2
    with pytest.raises(SblError, match="did not end where the run did"):
        record_replay(result, actions[1:], tmp_path / "short.gif", goal=None)
    assert not (tmp_path / "short.gif").exists()


def test_bad_arguments_exit_2(tmp_path, capsys):
    with pytest.raises(SystemExit) as stopped:
        main(["demo", "--seed", "-1"])
    assert stopped.value.code == 2
    blocker = tmp_path / "file"
    blocker.write_text("")
    assert main(["demo", "--out", str(blocker / "sub"), "--max-actions", "1"]) == 2
    assert "cannot make the folder" in capsys.readouterr().err
