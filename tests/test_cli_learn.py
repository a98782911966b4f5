"""``sbl learn``: the public command-line contract."""

import io
import json
from dataclasses import replace

import pytest

from sbl_engine.cli import main
from sbl_engine.experiments.run import run_learning
from sbl_rules.io.formats import load_model

KEYS = {
    "preset",
    "seed",
    "actions",
    "predictions",
    "surprises",
    "rules",
    "goal_reached",
    "reached_by_plan",
    "plan_length",
    "seconds",
}


def test_json_prints_the_runs_figures_as_the_last_line(capsys):
    assert main(["learn", "--world", "box", "--preset", "A", "--seed", "2", "--max-actions", "25", "--json"]) == 0
    last = capsys.readouterr().out.splitlines()[-1]
    figures = json.loads(last)
    assert set(figures) >= KEYS
    assert (figures["preset"], figures["seed"], figures["actions"]) == ("A", 2, 25)
    assert figures["rules"] > 0 and 0 <= figures["surprises"] <= figures["predictions"]
    assert figures["goal_reached"] is False and figures["plan_length"] is None


def test_a_goal_in_view_when_given_counts_only_once_a_plan_reaches_it(capsys):
    """Seed 9 already sees red-blue at action 60: by default the run goes on until a plan brings it back;
    ``--until seen`` ends the run there, not by a plan (the paper's trial). Exploring by action, the plan
    comes within seven actions (by effect, at 167)."""
    argv = ["learn", "--seed", "9", "--goal-scene", "red-blue", "--goal-after", "60", "--max-actions", "100", "--json"]
    argv += ["--explore-by", "action"]
    assert main(argv) == 0
    pursued = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert pursued["seen_by_chance"] >= 1 and pursued["reached_by_plan"] is True
    assert 60 < pursued["goal_at"] == pursued["actions"] <= 100
    assert main([*argv, "--until", "seen"]) == 0
    first = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert (first["goal_at"], first["actions"], first["reached_by_plan"], first["seen_by_chance"]) == (60, 60, False, 0)


def test_without_json_the_trace_and_a_summary_are_printed(capsys):
    assert main(["learn", "--preset", "b", "--seed", "1", "--max-actions", "15"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert any("New rule: Rule 1" in line for line in lines)
    assert lines[-1].startswith("set B, seed 1: 15 actions, ")


def test_out_saves_the_same_bytes_for_the_same_seed_and_resume_goes_on(tmp_path, capsys):
    first, second = tmp_path / "a.yaml", tmp_path / "b.sbl"
    assert main(["learn", "--seed", "4", "--max-actions", "20", "--out", str(first), "--json"]) == 0
    again = tmp_path / "again.yaml"
    assert main(["learn", "--seed", "4", "--max-actions", "20", "--out", str(again), "--json"]) == 0
    assert first.read_bytes() == again.read_bytes()
    model = load_model(first)
    assert model.rules and model.learner is not None and model.learner.actions == 20
    capsys.readouterr()
    assert (
        main(["learn", "--seed", "4", "--max-actions", "30", "--resume", str(first), "--out", str(second), "--json"])
        == 0
    )
    figures = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert figures["actions"] == 30
    resumed = load_model(second)
    assert {rule.id for rule in model.rules} <= {rule.id for rule in resumed.rules}


def test_interactive_asks_for_each_action_and_obeys_overrides(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr("sys.stdin", io.StringIO("BACKWARD\n" * 12))
    out = tmp_path / "m.json"
    assert (
        main(["learn", "--preset", "E", "--seed", "0", "--max-actions", "12", "--interactive", "--out", str(out)]) == 0
    )
    assert capsys.readouterr().err.count("recommends") == 12
    assert {rule.action for rule in load_model(out).rules} == {"BACKWARD"}


def test_interactive_enter_confirms_the_recommended_action(monkeypatch, capsys):
    monkeypatch.setattr("sys.stdin", io.StringIO(""))
    assert main(["learn", "--preset", "E", "--seed", "0", "--max-actions", "5", "--interactive", "--json"]) == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out.splitlines()[-1])["actions"] == 5
    assert captured.err.count("action> ") == 5


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--preset", "Z"], "invalid choice"),
        (["--max-actions", "-3"], "expected a whole number"),
        (["--seed", "x"], "expected a whole number"),
        (["--combinations", "0"], "expected a whole number 1 or more"),
        (["--combinations", "x"], "expected a whole number 1 or more"),
        (["--budget", "0"], "expected a whole number 1 or more"),
        (["--budget", "many"], "expected a whole number 1 or more"),
        (["--goal", "(OBJ1, %, 0)", "--goal-scene", "red-blue"], "not allowed with argument"),
        (["--approach", "yes"], "invalid choice"),
        (["--step-check", "luck"], "invalid choice"),
    ],
)
def test_bad_arguments_are_usage_errors(argv, message, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["learn", *argv])
    assert exit_info.value.code == 2
    assert message in capsys.readouterr().err


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--goal-scene", "nowhere"], "neither a goal scene"),
        (["--goal", "(OBJ1, %"], "neither a goal scene"),
        (["--goal-after", "5"], "--goal-after needs --goal or --goal-scene"),
        (["--out", "model.txt"], "expected .yaml, .yml, .json or .sbl"),
        (["--world", "nowhere"], "nowhere"),
        (["--resume", "missing.yaml"], "missing.yaml"),
    ],
)
def test_bad_requests_exit_2_with_one_message(argv, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["learn", "--max-actions", "2", *argv]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_combinations_defaults_to_the_robots_planner():
    import argparse

    from sbl_engine.cli.arguments import robot_planner
    from sbl_engine.cli.learn import register
    from sbl_engine.experiments.run import ROBOT_PLANNER
    from sbl_engine.planning.planner import DEFAULT_SETTINGS

    parser = argparse.ArgumentParser()
    register(parser.add_subparsers())
    assert robot_planner(parser.parse_args(["learn"])) == ROBOT_PLANNER and ROBOT_PLANNER.combinations == 1
    assert ROBOT_PLANNER.magnitudes == "feature"
    chosen = robot_planner(parser.parse_args(["learn", "--combinations", "3", "--magnitudes", "last"]))
    assert (chosen.combinations, chosen.magnitudes) == (3, "last")
    assert ROBOT_PLANNER.support == 0 and robot_planner(parser.parse_args(["learn", "--support", "0.5"])).support == 0.5
    for bad in ("1.5", "-0.1", "half"):
        with pytest.raises(SystemExit):
            parser.parse_args(["learn", "--support", bad])
    assert robot_planner(parser.parse_args(["learn", "--budget", "1200"])) == replace(ROBOT_PLANNER, budget=1200)
    assert ROBOT_PLANNER.budget == DEFAULT_SETTINGS.budget, "--help names the engine's budget as the default"
    learned = robot_planner(parser.parse_args(["learn", "--size-steps", "learned"]))
    assert learned == replace(ROBOT_PLANNER, size_steps="learned") and ROBOT_PLANNER.size_steps == "fixed"
    with pytest.raises(SystemExit):
        parser.parse_args(["learn", "--size-steps", "25%"])


def test_section_viii_switches_and_the_detour_reach_the_run(monkeypatch, capsys):
    """``sbl learn``'s ``--branching``, ``--learn-priority``, ``--success-rates``, ``--forget`` (tuned),
    ``--detour-ends-in-view``, ``--approach`` and ``--step-check`` reach ``run_learning``; left out, the paper's
    learner, a whole detour, the robot's approach in view and its steps judged by their rules."""
    import sbl_engine.experiments.run as run
    from sbl_engine.learner.branching import Branching
    from sbl_engine.learner.forgetting import Forgetting

    names = (
        "branching",
        "priority_learning",
        "success_rates",
        "forgetting",
        "detour_ends_in_view",
        "approach",
        "step_check",
    )
    given = []

    def recording(**settings):
        given.append(tuple(settings[name] for name in names))
        return run_learning(**settings)

    monkeypatch.setattr(run, "run_learning", recording)
    argv = ["learn", "--max-actions", "1", "--json"]
    switches = ["--branching", "--learn-priority", "--success-rates", "--forget", "--forget-min-trials", "4"]
    assert main(argv) == main([*argv, *switches, "--detour-ends-in-view", "--approach"]) == 0
    assert main([*argv, "--approach", "off", "--step-check", "forecast"]) == 0
    capsys.readouterr()
    assert given == [
        (None, None, False, None, False, "in-view", "rules"),
        (Branching(), "action", True, Forgetting(min_trials=4), True, "any", "rules"),
        (None, None, False, None, False, "off", "forecast"),
    ]
