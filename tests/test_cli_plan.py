"""``sbl plan``: going on from a saved model to a goal scene, and its error contract."""

import contextlib
import io
import json

import pytest

from sbl_engine.cli import main
from sbl_engine.experiments.run import run_learning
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
    assert lines[-2].startswith("set A, seed 1: ") and " actions in this run (" in lines[-2]
    assert status == (0 if "reached by a plan" in lines[-1] else 1)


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


def test_the_planner_options_of_learn_reach_the_run(model_file, monkeypatch, capsys):
    """``--magnitudes``, ``--combinations``, ``--support`` and ``--budget`` are ``sbl learn``'s: given, they
    set the robot's planner of the run; left out, the run plans with the robot's planner."""
    from dataclasses import replace

    import sbl_engine.experiments.run as run

    given = []

    def recording(**settings):
        given.append(settings["planner"])
        return run_learning(**settings)

    monkeypatch.setattr(run, "run_learning", recording)
    argv = ["plan", "--model", str(model_file), "--goal-scene", "red-blue", "--max-actions", "1", "--json"]
    main(argv)
    options = ["--magnitudes", "nearest", "--combinations", "2", "--support", "0.5", "--budget", "50"]
    main([*argv, *options])
    capsys.readouterr()
    wanted = replace(run.ROBOT_PLANNER, magnitudes="nearest", combinations=2, support=0.5, budget=50)
    assert given == [run.ROBOT_PLANNER, wanted]


@pytest.mark.parametrize(
    "bad", [["--budget", "0"], ["--support", "1.5"], ["--combinations", "x"], ["--magnitudes", "no"]]
)
def test_bad_planner_options_exit_2_without_a_traceback(model_file, bad, capsys):
    with pytest.raises(SystemExit) as stopped:
        main(["plan", "--model", str(model_file), "--goal-scene", "red-blue", *bad])
    assert stopped.value.code == 2
    err = capsys.readouterr().err
    assert bad[0] in err and "Traceback" not in err


def test_section_viii_switches_of_learn_reach_the_run(model_file, monkeypatch, capsys):
    """``--branching``, ``--learn-priority``, ``--success-rates``, ``--forget``, ``--detour-ends-in-view``,
    ``--approach`` and ``--step-check`` are ``sbl learn``'s: given, they reach the run; left out, the run learns on
    as the paper's learner, with the robot's approach in view and its steps judged by their rules."""
    import sbl_engine.experiments.run as run
    from sbl_engine.learner.branching import Branching
    from sbl_engine.learner.forgetting import Forgetting

    given = []

    def recording(**settings):
        given.append({name: settings[name] for name in SWITCHES})
        return run_learning(**settings)

    monkeypatch.setattr(run, "run_learning", recording)
    argv = ["plan", "--model", str(model_file), "--goal-scene", "red-blue", "--max-actions", "1", "--json"]
    main(argv)
    switches = ["--branching", "--learn-priority", "operator", "--success-rates", "--forget"]
    main(
        [
            *argv,
            *switches,
            "--forget-threshold",
            "0.2",
            "--forget-min-trials",
            "5",
            "--detour-ends-in-view",
            "--approach",
            "--step-check",
            "forecast",
        ]
    )
    figures = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert given[0] == {
        "branching": None,
        "priority_learning": None,
        "success_rates": False,
        "forgetting": None,
        "detour_ends_in_view": False,
        "approach": "in-view",
        "step_check": "rules",
    }
    assert given[1] == {
        "branching": Branching(),
        "priority_learning": "operator",
        "success_rates": True,
        "forgetting": Forgetting(threshold=0.2, min_trials=5),
        "detour_ends_in_view": True,
        "approach": "any",
        "step_check": "forecast",
    }
    assert set(figures["creation_priority"]) == set(load_model(model_file).actions)


SWITCHES = (
    "branching",
    "priority_learning",
    "success_rates",
    "forgetting",
    "detour_ends_in_view",
    "approach",
    "step_check",
)


@pytest.mark.parametrize(("extra", "counted"), [([], False), (["--success-rates"], True)], ids=["without", "with"])
def test_success_rates_go_on_counting_only_when_given_again(extra, counted, tmp_path):
    """A model learned with ``--success-rates`` has every validation on some rule's record; ``sbl plan``
    keeps that true only with the switch (without it the records stay as they were)."""
    learned = tmp_path / "rates.yaml"
    save_model(run_learning(seed=2, max_actions=30, success_rates=True).agent.to_model(), learned)
    argv = ["plan", "--model", str(learned), "--goal-scene", "red-blue", "--max-actions", "45", "--json"]
    out = tmp_path / "planned.yaml"
    with contextlib.redirect_stdout(io.StringIO()):
        main([*argv, *extra, "--out", str(out)])
    model = load_model(out)
    trials = sum(rule.trials for rule in model.rules if not rule.abstract)
    assert model.learner.predictions > load_model(learned).learner.predictions
    assert (trials == model.learner.predictions) is counted


def test_forgetting_tuned_without_forget_exits_2_naming_sbl_plan(model_file, capsys):
    status = main(["plan", "--model", str(model_file), "--goal-scene", "red-blue", "--forget-threshold", "0.5"])
    error = capsys.readouterr().err
    assert status == 2 and "sbl plan: --forget-threshold and --forget-min-trials need --forget" in error
    assert "Traceback" not in error


@pytest.mark.parametrize("command", ["learn", "plan"])
def test_the_learned_creation_priority_is_one_line_of_the_summary(model_file, command, capsys):
    argv = ["learn"] if command == "learn" else ["plan", "--model", str(model_file), "--goal-scene", "red-blue"]
    main([*argv, "--max-actions", "1", "--learn-priority"])
    (line,) = [text for text in capsys.readouterr().out.splitlines() if text.startswith("creation priority learned: ")]
    assert all(f"{action} %" in line for action in load_model(model_file).actions)
