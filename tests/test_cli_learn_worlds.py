"""``sbl learn --world`` in the symbolic grid and the quiet box, and ``--trace``: every event a JSON line."""

import json

import pytest

from sbl_engine.cli import main
from sbl_engine.experiments.symbolic import GRID_WORLDS, grid_world, run_symbolic
from sbl_engine.reporting import read_trace
from sbl_engine.symbolic_world import POSE_SENSORS
from sbl_rules.io.formats import load_model


@pytest.mark.parametrize("world", sorted(GRID_WORLDS))
def test_a_grid_life_prints_its_figures_saves_its_model_and_traces_every_action(world, tmp_path, capsys):
    trace, model = tmp_path / "trace.jsonl", tmp_path / "model.yaml"
    argv = ["learn", "--world", world, "--seed", "3", "--max-actions", "40", "--trace", str(trace)]
    assert main([*argv, "--out", str(model), "--json"]) == 0
    figures = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert (figures["world"], figures["seed"], figures["actions"]) == (world, 3, 40)
    records = read_trace(trace)
    assert [r["step"] for r in records if r["event"] == "ActionChosen"] == list(range(40))
    assert all(set(r) >= {"step", "event"} for r in records)
    assert sum(r["event"] == "Surprise" for r in records) == figures["surprises"]
    assert len(load_model(model).rules) == figures["rules"]


def test_the_observed_grid_perceives_the_pose_and_the_grid_does_not():
    observed, hidden = grid_world("grid-observed", 4), grid_world("grid", 4)
    assert observed.pose == hidden.pose
    assert set(POSE_SENSORS) <= set(observed.observe().sensors)
    assert not set(POSE_SENSORS) & set(hidden.observe().sensors)
    assert tuple(observed.observe().sensors[name] for name in POSE_SENSORS) == tuple(observed.pose)


def test_a_grid_life_is_the_same_for_the_same_seed_and_reaches_a_goal_clause():
    first, second = run_symbolic("grid-observed", 8, 300), run_symbolic("grid-observed", 8, 300)
    assert first.agent.to_model() == second.agent.to_model()
    reached = run_symbolic("grid-observed", 8, 400, goal="(RedWall, %, 0)")
    assert reached.goal_at is not None and reached.summary()["goal_reached"]


def test_the_quiet_box_is_a_world_of_its_own_and_a_trace_names_the_same_figures(tmp_path, capsys):
    trace = tmp_path / "box.jsonl"
    assert main(["learn", "--world", "box-quiet", "--max-actions", "20", "--trace", str(trace), "--json"]) == 0
    figures = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert figures["world"] == "box-quiet" and figures["actions"] == 20
    records = read_trace(trace)
    assert sum(r["event"] == "Surprise" for r in records) == figures["surprises"]


def test_a_grid_world_refuses_the_robots_options_with_one_line(capsys):
    assert main(["learn", "--world", "grid", "--goal-scene", "red-blue"]) != 0
    err = capsys.readouterr().err
    assert "--world grid takes" in err and "Traceback" not in err


def test_an_unknown_world_is_refused_naming_the_robot_s_and_the_symbolic_worlds(capsys):
    assert main(["learn", "--world", "nowhere"]) == 2
    err = capsys.readouterr().err
    assert "box-quiet" in err and "grid-observed" in err and "Traceback" not in err


def test_a_trace_into_a_missing_folder_is_refused_naming_the_trace(tmp_path, capsys):
    missing = tmp_path / "nowhere" / "trace.jsonl"
    assert main(["learn", "--world", "grid", "--max-actions", "5", "--trace", str(missing)]) != 0
    err = capsys.readouterr().err
    assert str(missing) in err and ".partial" not in err and "Traceback" not in err
