"""``sbl learn``: the public command-line contract."""

import io
import json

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


def test_a_goal_in_view_when_given_counts_only_once_a_plan_reaches_it(capsys, tmp_path):
    """Seed 9 already sees red-blue at action 60: by default the run goes on until a plan brings it back;
    ``acting.until: seen`` ends the run there, not by a plan (the paper's trial)."""
    by_action, seen = tmp_path / "action.yaml", tmp_path / "seen.yaml"
    by_action.write_text("acting:\n  explore_by: action\n", encoding="utf-8")
    seen.write_text("acting:\n  explore_by: action\n  until: seen\n", encoding="utf-8")
    argv = ["learn", "--seed", "9", "--goal-scene", "red-blue", "--goal-after", "60", "--max-actions", "100", "--json"]
    assert main([*argv, "--settings", str(by_action)]) == 0
    pursued = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert pursued["seen_by_chance"] >= 1 and pursued["reached_by_plan"] is True
    assert 60 < pursued["goal_at"] == pursued["actions"] <= 100
    assert main([*argv, "--settings", str(seen)]) == 0
    first = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert (first["goal_at"], first["actions"], first["reached_by_plan"], first["seen_by_chance"]) == (60, 60, False, 0)


def test_without_json_the_trace_and_a_summary_are_printed(capsys):
    assert main(["learn", "--preset", "b", "--seed", "1", "--max-actions", "15"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert any("New rule: Rule 1" in line for line in lines)
    assert lines[-2].startswith("set B, seed 1: 15 actions, ")
    assert lines[-1].endswith(" s of them in the world")
    assert max(len(line) for line in lines) <= 100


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
        (["--goal", "(OBJ1, %, 0)", "--goal-scene", "red-blue"], "not allowed with argument"),
        (["--budget", "600"], "unrecognized arguments: --budget"),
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
        (["--settings", "missing.yaml"], "missing.yaml"),
    ],
)
def test_bad_requests_exit_2_with_one_message(argv, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["learn", "--max-actions", "2", *argv]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_a_settings_file_reaches_the_run(monkeypatch, capsys, tmp_path):
    """Every section of ``--settings`` reaches the agent; left out, the defaults; section VIII's extensions
    print what they learned (the creation priority)."""
    import sbl_engine.experiments.run as run
    from sbl_engine.settings import Settings

    given = []

    def recording(**arguments):
        result = run_learning(**arguments)
        given.append(result.agent.settings)
        return result

    monkeypatch.setattr(run, "run_learning", recording)
    mine = tmp_path / "mine.yaml"
    mine.write_text(
        "beyond:\n  priority_learning: action\n  success_rates: true\n  forget: true\n  forget_min_trials: 4\n"
        'acting:\n  approach: "off"\n  step_check: forecast\nplanner:\n  budget: 90\n',
        encoding="utf-8",
    )
    argv = ["learn", "--max-actions", "1", "--json"]
    assert main(argv) == main([*argv, "--settings", str(mine)]) == 0
    printed = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert set(printed["creation_priority"]) == {
        "FORWARD",
        "BACKWARD",
        "LEFTSMALL",
        "LEFTLARGE",
        "RIGHTSMALL",
        "RIGHTLARGE",
    }
    expected = Settings.of(
        priority_learning="action",
        success_rates=True,
        forget=True,
        forget_min_trials=4,
        approach="off",
        step_check="forecast",
        budget=90,
    )
    assert given == [Settings(), expected]
