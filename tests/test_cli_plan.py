"""``sbl plan``: going on from a saved model to a goal scene, and its error contract."""

import contextlib
import io
import json

import pytest

from sbl_engine.cli import main
from sbl_engine.experiments.run import run_learning
from sbl_engine.settings import Settings
from sbl_rules.io.formats import load_model, save_model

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


@pytest.fixture(scope="module")
def model_file(tmp_path_factory):
    """A model learned by a short run, with the learner's state."""
    path = tmp_path_factory.mktemp("plan") / "box.yaml"
    save_model(run_learning(seed=0, max_actions=30).agent.to_model(), path)
    return path


def test_json_has_the_keys_of_learn_and_the_counters_go_on_from_the_model(model_file, tmp_path, capsys):
    out = tmp_path / "on.json"
    argv = ["plan", "--model", str(model_file), "--world", "box", "--goal-scene", "red-blue"]
    status = main([*argv, "--seed", "5", "--max-actions", "6", "--json", "--out", str(out)])
    figures = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert set(figures) >= KEYS
    assert status == (0 if figures["reached_by_plan"] else 1)
    assert (figures["preset"], figures["seed"]) == ("A", 5)
    assert 30 < figures["actions"] <= 36
    assert figures["goal_reached"] or figures["actions"] == 36
    saved = load_model(out)
    assert saved.learner is not None and saved.learner.actions == figures["actions"]
    assert {rule.id for rule in load_model(model_file).rules} <= {rule.id for rule in saved.rules}


def test_the_default_seed_is_the_models_plus_one_and_a_summary_is_printed(model_file, capsys):
    status = main(["plan", "--model", str(model_file), "--goal-scene", "red-blue", "--max-actions", "3"])
    lines = capsys.readouterr().out.splitlines()
    assert lines[-3].startswith("set A, seed 1: ") and " actions in this run (" in lines[-3]
    assert lines[-2].endswith(" s of them in the world")
    assert status == (0 if "reached by a plan" in lines[-1] else 1)
    assert max(len(line) for line in lines) <= 100


def test_a_bad_model_file_is_located_and_exits_1(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("sbl: world-model\nversion: 1\nrules:\n  - id: 1\n    action: [\n")
    assert main(["plan", "--model", str(bad), "--goal-scene", "red-blue"]) == 1
    error = capsys.readouterr().err
    assert error.startswith(f"{bad}:") and error.split(":")[1].isdigit() and "Traceback" not in error
    assert main(["plan", "--model", str(tmp_path / "missing.yaml"), "--goal-scene", "red-blue"]) == 1
    assert "missing.yaml" in capsys.readouterr().err


@pytest.mark.parametrize(
    "extra",
    [
        ["--goal-scene", "nowhere"],
        ["--goal-scene", "red-blue", "--out", "x.txt"],
        ["--goal-scene", "red-blue", "--world", "atlantis"],
    ],
)
def test_bad_arguments_exit_2_without_a_traceback(model_file, extra, capsys):
    assert main(["plan", "--model", str(model_file), "--max-actions", "2", *extra]) == 2
    error = capsys.readouterr().err
    assert error and "Traceback" not in error


def test_missing_arguments_exit_2(model_file):
    with pytest.raises(SystemExit) as stopped:
        main(["plan", "--model", str(model_file)])
    assert stopped.value.code == 2


def test_plan_uses_the_models_settings_or_the_file_given(tmp_path, monkeypatch, capsys):
    """Without ``--settings`` the run plans and learns on with the settings the model saved; with a file, with
    the file's (any subset, the rest the defaults): a new run from a model may be given other settings."""
    import sbl_engine.experiments.run as run

    learned = tmp_path / "learned.yaml"
    chosen = Settings.of(budget=80, explore_by="action")
    save_model(run_learning(seed=0, max_actions=20, settings=chosen).agent.to_model(), learned)
    given = []

    def recording(**arguments):
        result = run_learning(**arguments)
        given.append(result.agent.settings)
        return result

    monkeypatch.setattr(run, "run_learning", recording)
    argv = ["plan", "--model", str(learned), "--goal-scene", "red-blue", "--max-actions", "1", "--json"]
    mine = tmp_path / "mine.yaml"
    mine.write_text("beyond:\n  priority_learning: operator\n  success_rates: true\nplanner:\n  budget: 50\n")
    main(argv)
    main([*argv, "--settings", str(mine)])
    figures = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert given == [chosen, Settings.of(priority_learning="operator", success_rates=True, budget=50)]
    assert set(figures["creation_priority"]) == set(load_model(learned).actions)


@pytest.mark.parametrize("bad", [["--budget", "50"], ["--settings"], ["--approach"]])
def test_bad_planner_options_exit_2_without_a_traceback(model_file, bad, capsys):
    with pytest.raises(SystemExit) as stopped:
        main(["plan", "--model", str(model_file), "--goal-scene", "red-blue", *bad])
    assert stopped.value.code == 2
    err = capsys.readouterr().err
    assert bad[0] in err and "Traceback" not in err


def test_a_bad_settings_file_exits_2_naming_its_line(model_file, tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("planner:\n  budget: -1\n", encoding="utf-8")
    status = main(["plan", "--model", str(model_file), "--goal-scene", "red-blue", "--settings", str(bad)])
    error = capsys.readouterr().err
    assert status == 2 and error.startswith(f"{bad}:2:11: ") and "Traceback" not in error


@pytest.mark.parametrize(("rates", "counted"), [(False, False), (True, True)], ids=["without", "with"])
def test_success_rates_go_on_counting_as_the_model_was_learned(rates, counted, tmp_path):
    """A model learned with success rates has every validation on some rule's record; ``sbl plan`` goes on
    with the model's settings, so the records keep counting; planning with settings that turn them off,
    the records stay as they were."""
    learned = tmp_path / "rates.yaml"
    save_model(run_learning(seed=2, max_actions=30, settings=Settings.of(success_rates=True)).agent.to_model(), learned)
    argv = ["plan", "--model", str(learned), "--goal-scene", "red-blue", "--max-actions", "45", "--json"]
    off = tmp_path / "off.yaml"
    off.write_text("beyond:\n  success_rates: false\n", encoding="utf-8")
    out = tmp_path / "planned.yaml"
    with contextlib.redirect_stdout(io.StringIO()):
        main([*argv, *([] if rates else ["--settings", str(off)]), "--out", str(out)])
    model = load_model(out)
    trials = sum(rule.trials for rule in model.rules if not rule.abstract)
    assert model.learner.predictions > load_model(learned).learner.predictions
    assert (trials == model.learner.predictions) is counted


@pytest.mark.parametrize("command", ["learn", "plan"])
def test_the_learned_creation_priority_is_one_line_of_the_summary(model_file, command, capsys, tmp_path):
    argv = ["learn"] if command == "learn" else ["plan", "--model", str(model_file), "--goal-scene", "red-blue"]
    learning = tmp_path / "priority.yaml"
    learning.write_text("beyond:\n  priority_learning: action\n", encoding="utf-8")
    main([*argv, "--max-actions", "1", "--settings", str(learning)])
    (line,) = [text for text in capsys.readouterr().out.splitlines() if text.startswith("creation priority learned: ")]
    assert all(f"{action} %" in line for action in load_model(model_file).actions)
