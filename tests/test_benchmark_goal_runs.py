"""``benchmarks/goal_runs.py``: the end-to-end goal run over seeds, as ``sbl learn`` runs it, and its "9 of any 10"."""

import argparse
import functools
import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.goal_runs import (
    GOAL_RUN,
    GoalRun,
    band,
    by_distance,
    cell,
    distance_at_assignment,
    main,
    markdown,
    report,
    run_seed,
    screen,
    seed_range,
    summarise,
    worst_window,
)
from sbl_engine.cli import main as sbl
from sbl_engine.settings import Settings, load_settings


def run(seed, reached=True, at=70, seen=0, distance=20.0):
    """A run's summary as far as the report reads it."""
    return {
        "seed": seed,
        "goal_reached": reached,
        "reached_by_plan": reached,
        "goal_at": at if reached else None,
        "seen_by_chance": seen,
        "distance_at_goal": distance,
    }


SEED = 5
"""A seed whose first 80 actions every setting of :data:`FLIPS` changes."""

FLIPS = (
    {"explore_by": "action"},
    {"reasons": "first"},
    {"approach": "off"},
    {"step_check": "forecast"},
    {"magnitudes": "last"},
)
"""Settings of the learner, the planner and the robot's acting, each set against its default."""

TIMES = ("seconds", "environment_seconds")
"""The figures of a summary that are wall-clock time, never the same twice."""


def figures(run):
    return run["goal_at"], run["actions"], run["surprises"]


@functools.cache
def default_figures():
    """The figures of :data:`SEED`'s first 80 actions with the default settings (run once)."""
    return figures(run_seed((GoalRun(max_actions=80), SEED)))


def same_run(printed, ours):
    """``sbl learn --json``'s figures are ``run_seed``'s (less the times, and the distance it alone reports)."""
    assert {k: v for k, v in ours.items() if k not in (*TIMES, "distance_at_goal")} == {
        k: v for k, v in printed.items() if k not in TIMES
    }


def settings_file(folder, text):
    path = folder / "mine.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def test_a_seed_runs_as_sbl_learn_json_runs_it(capsys, tmp_path):
    """The same figures as ``sbl learn --json`` with a ``--settings`` file among the options that sets the
    exploration, the reasons, the budget, the approach and the step check (noting where the robot was when
    the goal was given changes nothing)."""
    text = "learner:\n  reasons: first\nplanner:\n  budget: 300\n"
    text += 'acting:\n  explore_by: action\n  approach: "off"\n  step_check: forecast\n'
    path = settings_file(tmp_path, text)
    argv = ["learn", "--world", "box", "--preset", "A", "--seed", str(SEED), "--goal-scene", "red-blue"]
    assert sbl([*argv, "--goal-after", "60", "--max-actions", "80", "--settings", str(path), "--json"]) == 0
    printed = json.loads(capsys.readouterr().out.splitlines()[-1])
    chosen = load_settings(path)
    acting = {"explore_by": "action", "approach": "off", "step_check": "forecast"}
    assert chosen == Settings.of(reasons="first", budget=300, **acting)
    ours = run_seed((GoalRun(max_actions=80, settings=chosen), SEED))
    same_run(printed, ours)
    assert 0 < ours["distance_at_goal"] < 48 * 2**0.5


@pytest.mark.parametrize("change", FLIPS, ids=lambda change: "-".join(f"{k}={v}" for k, v in change.items()))
def test_every_switch_reaches_the_run(change):
    """Each setting, set against the defaults, changes when the goal is reached or how often the robot is
    surprised."""
    changed = run_seed((GoalRun(max_actions=80, settings=Settings.of(**change)), SEED))
    assert figures(changed) != default_figures(), change


def test_the_robot_s_defaults_are_the_approach_in_view_and_steps_judged_by_their_rules():
    """Without ``--settings`` the goal run runs with the defaults, which are the robot's."""
    acting = GOAL_RUN.settings.acting
    assert GOAL_RUN.settings == GoalRun().settings == Settings()
    assert (acting.approach, acting.step_check, acting.explore_by) == ("in-view", "rules", "effect")
    assert acting.until == "plan"
    assert (GOAL_RUN.settings.planner.magnitudes, GOAL_RUN.settings.planner.combinations) == ("feature", 1)


def test_the_report_records_the_goal_run_and_the_settings_that_differ_from_the_defaults(tmp_path, capsys):
    """``--settings FILE`` reaches the runs and the JSON report; without it the report records no setting."""
    path = settings_file(tmp_path, "beyond:\n  branching: true\nlearner:\n  reasons: first\n")
    assert main(["--seeds", "3", "--max-actions", "0", "--settings", str(path), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["settings"] == {"learner": {"reasons": "first"}, "beyond": {"branching": True}}
    assert data["goal_run"] == {**GOAL_RUN.arguments(), "max_actions": 0} and GOAL_RUN.arguments()["world"] == "box"
    assert [run["seed"] for run in data["runs"]] == [3] and data["runs"][0]["actions"] == 0
    assert main(["--seeds", "3", "--max-actions", "0", "--json", "--save", str(tmp_path / "r.json")]) == 0
    saved = json.loads((tmp_path / "r.json").read_text(encoding="utf-8"))
    assert saved["settings"] == {} and saved["goal_run"]["max_actions"] == 0
    assert json.loads(capsys.readouterr().out) == saved


def test_the_distance_is_from_the_goal_pose_where_the_goal_was_given():
    """Given at once, it is the start pose's distance; given after more actions than the run has, none."""
    from sbl_engine.experiments.presets import preset
    from sbl_engine.experiments.run import environment_for

    start = environment_for("box", preset("A"), 3).pose
    expected = round(((start.x - 37.0) ** 2 + (start.y - 37.0) ** 2) ** 0.5, 1)
    assert run_seed((GoalRun(goal_after=0, max_actions=0), 3))["distance_at_goal"] == expected
    assert run_seed((GoalRun(goal_after=5, max_actions=3), 3))["distance_at_goal"] is None


def test_runs_are_counted_by_their_band_of_distance():
    assert [band(d) for d in (0.0, 14.9, 15.0, 34.9, 35.0, 60.0, None)] == [
        "0-15 in",
        "0-15 in",
        "15-25 in",
        "25-35 in",
        "35+ in",
        "35+ in",
        "n/a",
    ]
    results = [run(0, distance=3.0), run(1, reached=False, distance=40.0), run(2, distance=36.0)]
    assert by_distance(results) == [
        {"band": "0-15 in", "runs": 1, "by_plan": 1},
        {"band": "35+ in", "runs": 2, "by_plan": 1},
    ]
    assert "0-15 in: 1 of 1; 35+ in: 1 of 2." in markdown(results, GoalRun())


def test_seeds_are_one_seed_or_a_range():
    assert seed_range("7") == [7] and seed_range("3-5") == [3, 4, 5]
    for bad in ("x", "5-2", "-1", "1-y"):
        with pytest.raises(argparse.ArgumentTypeError):
            seed_range(bad)


def test_a_cell_is_the_action_by_plan_with_its_chance_sightings():
    assert cell(run(0, at=63)) == "63" and cell(run(1, at=90, seen=2)) == "90 (2)"
    assert cell(run(2, reached=False)) == "—" and cell(run(3, reached=False, seen=1)) == "— (1)"
    chance = {**run(4), "reached_by_plan": False}
    assert cell(chance) == "—", "a goal reached without a plan does not count"


def test_nine_in_every_row_is_not_nine_in_any_ten():
    results = [run(seed, reached=seed not in (7, 12)) for seed in range(20)]
    figures = summarise(results)
    assert [row["by_plan"] for row in figures["rows"]] == [9, 9] and figures["worst_row"] == 9
    assert worst_window(results) == (3, 8), "seeds 3-12 hold both failures"
    assert figures["met"] is False and figures["failures"] == [7, 12] and figures["by_plan"] == 18
    assert summarise([run(seed, reached=seed != 9) for seed in range(20)])["met"] is True


def test_fewer_than_ten_seeds_are_not_judged():
    figures = summarise([run(seed) for seed in range(4)])
    assert figures["met"] is None and figures["worst_row"] is None and figures["worst_window"] is None
    assert "fewer than ten seeds" in markdown([run(seed) for seed in range(4)], GoalRun())


def test_the_table_names_the_command_and_the_settings_that_differ_from_the_defaults():
    assert "--max-actions 400`: the action" in markdown([run(0)], GoalRun())
    assert "--max-actions 400`: the action" in markdown([run(0)], GoalRun(settings=Settings.of(budget=600)))
    one = GoalRun(settings=Settings.of(explore_by="action"))
    told = '--max-actions 400 --settings FILE` (FILE: acting.explore_by "action"): the action'
    assert told in markdown([run(0)], one)
    two = GoalRun(settings=Settings.of(branching=True, budget=1200))
    assert "(FILE: planner.budget 1200; beyond.branching true)" in markdown([run(0)], two)


def test_the_table_puts_each_seed_in_its_column():
    text = markdown([run(10, at=61), run(13, reached=False, seen=1), run(19, at=99)], GoalRun())
    row = next(line for line in text.splitlines() if line.startswith("| 10-19 |"))
    cells = [part.strip() for part in row.strip("|").split("|")]
    assert cells == ["10-19", "61", "", "", "— (1)", "", "", "", "", "", "99", "**2 / 3**"]
    assert "--goal-scene red-blue --goal-after 60 --max-actions 400" in text


def test_bad_arguments_exit_with_one_line(capsys, tmp_path):
    """Bad settings among them: a file that names no setting (named with its line) and a file that is not there."""
    unknown = settings_file(tmp_path, "learner:\n  reason: first\n")
    bad = (["--seeds", "5-2"], ["--workers", "0"], ["--seeds", "0", "--world", "nowhere"], ["--at-least", "-1"])
    bad += (["--seeds", "0", "--settings", str(unknown)], ["--seeds", "0", "--settings", str(tmp_path / "none.yaml")])
    errors = []
    for argv in bad:
        with pytest.raises(SystemExit) as stopped:
            main(argv)
        assert stopped.value.code == 2
        error = capsys.readouterr().err
        assert "Traceback" not in error and error.strip().splitlines()[-1].startswith("goal_runs.py: error:")
        errors.append(error)
    assert "mine.yaml:2:3: unknown field 'reason'" in errors[-2] and "none.yaml" in errors[-1]


def test_the_screen_keeps_the_seeds_whose_robot_is_that_far_when_the_goal_is_given():
    """Given at once, the distance is the start pose's; the screen keeps the seeds at or beyond the threshold."""
    from sbl_engine.experiments.presets import preset
    from sbl_engine.experiments.run import environment_for

    at_once = GoalRun(goal_after=0, max_actions=0)
    distances = {}
    for seed in range(8):
        start = environment_for("box", preset("A"), seed).pose
        distances[seed] = round(((start.x - 37.0) ** 2 + (start.y - 37.0) ** 2) ** 0.5, 1)
    threshold = sorted(distances.values())[4]
    far = [seed for seed in range(8) if distances[seed] >= threshold]
    assert screen(at_once, range(8), threshold) == far and 0 < len(far) < 8
    later = GoalRun(goal_after=5, max_actions=8)
    assert distance_at_assignment((later, 2)) == run_seed((later, 2))["distance_at_goal"]

    data = report(at_once, range(8), 1, at_least=threshold)
    assert [run["seed"] for run in data["runs"]] == far
    assert data["screen"] == {"at_least": threshold, "seeds": 8, "kept": len(far)}
    assert data["summary"]["met"] is None
    text = markdown(data["runs"], at_once, data["screen"])
    assert f"Only the {len(far)} of 8 seeds" in text and "not judged on a screened set" in text
