"""``benchmarks/target.py``: the end-to-end target over seeds, as ``sbl learn`` runs it, and its "9 of any 10"."""

import argparse
import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.target import (
    Target,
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
"""A seed whose first 80 actions every switch below changes."""

FLIPS = (
    {"explore_by": "action"},
    {"reasons": "first"},
    {"size_steps": "learned"},
    {"detour_ends_in_view": True},
    {"approach": "any"},
    {"approach": "off"},
    {"step_check": "forecast"},
)


def figures(run):
    return run["goal_at"], run["actions"], run["surprises"]


def same_run(printed, ours):
    """``sbl learn --json``'s figures are ``run_seed``'s (less the time, and the distance it alone reports)."""
    assert {k: v for k, v in ours.items() if k not in ("seconds", "distance_at_goal")} == {
        k: v for k, v in printed.items() if k != "seconds"
    }


def test_a_seed_runs_as_sbl_learn_json_runs_it(capsys):
    """The same figures as ``sbl learn --json`` with ``--explore-by``, ``--support``, ``--reasons``, ``--budget``,
    ``--approach`` and ``--step-check`` set (noting where the robot was when the goal was given changes nothing)."""
    chosen = {"explore_by": "action", "support": 0.5, "reasons": "first", "budget": 300}
    chosen |= {"approach": "any", "step_check": "forecast"}
    options = ["--explore-by", "action", "--support", "0.5", "--reasons", "first", "--budget", "300"]
    options += ["--approach", "any", "--step-check", "forecast"]
    argv = ["learn", "--world", "box", "--preset", "A", "--seed", str(SEED), "--goal-scene", "red-blue"]
    assert sbl([*argv, "--goal-after", "60", "--max-actions", "80", *options, "--json"]) == 0
    printed = json.loads(capsys.readouterr().out.splitlines()[-1])
    ours = run_seed((Target(max_actions=80, **chosen), SEED))
    same_run(printed, ours)
    assert 0 < ours["distance_at_goal"] < 48 * 2**0.5


@pytest.mark.parametrize("change", FLIPS, ids=lambda change: "-".join(f"{k}={v}" for k, v in change.items()))
def test_every_switch_reaches_the_run(change):
    """Each switch, set against the defaults, changes when the goal is reached or how often the robot is surprised."""
    default = run_seed((Target(max_actions=80), SEED))
    assert figures(run_seed((Target(max_actions=80, **change), SEED))) != figures(default), change


def test_the_robot_s_defaults_are_the_approach_in_view_and_steps_judged_by_their_rules():
    assert (Target().approach, Target().step_check, Target().explore_by) == ("in-view", "rules", "effect")


def test_the_distance_is_from_the_goal_pose_where_the_goal_was_given():
    """Given at once, it is the start pose's distance; given after more actions than the run has, none."""
    from sbl_engine.experiments.presets import preset
    from sbl_engine.experiments.run import environment_for

    start = environment_for("box", preset("A"), 3).pose
    expected = round(((start.x - 37.0) ** 2 + (start.y - 37.0) ** 2) ** 0.5, 1)
    assert run_seed((Target(goal_after=0, max_actions=0), 3))["distance_at_goal"] == expected
    assert run_seed((Target(goal_after=5, max_actions=3), 3))["distance_at_goal"] is None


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
    assert "0-15 in: 1 of 1; 35+ in: 1 of 2." in markdown(results, Target())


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
    assert "fewer than ten seeds" in markdown([run(seed) for seed in range(4)], Target())
    assert "--max-actions 400`" in markdown([run(0)], Target())
    assert "--max-actions 400 --explore-by action`" in markdown([run(0)], Target(explore_by="action"))
    assert "--max-actions 400 --support 0.5`" in markdown([run(0)], Target(support=0.5))
    assert "--max-actions 400 --reasons first`" in markdown([run(0)], Target(reasons="first"))
    assert "--max-actions 400 --budget 1200`" in markdown([run(0)], Target(budget=1200))
    assert "--max-actions 400 --size-steps learned`" in markdown([run(0)], Target(size_steps="learned"))
    assert "--max-actions 400 --branching`" in markdown([run(0)], Target(branching=True))
    assert "--max-actions 400 --detour-ends-in-view`" in markdown([run(0)], Target(detour_ends_in_view=True))
    assert "--max-actions 400 --approach any`" in markdown([run(0)], Target(approach="any"))
    assert "--max-actions 400 --approach off`" in markdown([run(0)], Target(approach="off"))
    assert "--max-actions 400 --step-check forecast`" in markdown([run(0)], Target(step_check="forecast"))


def test_the_table_puts_each_seed_in_its_column():
    text = markdown([run(10, at=61), run(13, reached=False, seen=1), run(19, at=99)], Target())
    row = next(line for line in text.splitlines() if line.startswith("| 10-19 |"))
    cells = [part.strip() for part in row.strip("|").split("|")]
    assert cells == ["10-19", "61", "", "", "— (1)", "", "", "", "", "", "99", "**2 / 3**"]
    assert "--goal-scene red-blue --goal-after 60 --max-actions 400" in text


def test_bad_arguments_exit_with_one_line(capsys):
    bad = (["--seeds", "5-2"], ["--workers", "0"], ["--seeds", "0", "--world", "nowhere"], ["--at-least", "-1"])
    for argv in bad:
        with pytest.raises(SystemExit) as stopped:
            main(argv)
        assert stopped.value.code == 2
        error = capsys.readouterr().err
        assert "Traceback" not in error and error.strip().splitlines()[-1].startswith("target.py: error:")


def test_the_screen_keeps_the_seeds_whose_robot_is_that_far_when_the_goal_is_given():
    """Given at once, the distance is the start pose's; the screen keeps the seeds at or beyond the threshold."""
    from sbl_engine.experiments.presets import preset
    from sbl_engine.experiments.run import environment_for

    at_once = Target(goal_after=0, max_actions=0)
    distances = {}
    for seed in range(8):
        start = environment_for("box", preset("A"), seed).pose
        distances[seed] = round(((start.x - 37.0) ** 2 + (start.y - 37.0) ** 2) ** 0.5, 1)
    threshold = sorted(distances.values())[4]
    far = [seed for seed in range(8) if distances[seed] >= threshold]
    assert screen(at_once, range(8), threshold) == far and 0 < len(far) < 8
    later = Target(goal_after=5, max_actions=8)
    assert distance_at_assignment((later, 2)) == run_seed((later, 2))["distance_at_goal"]

    data = report(at_once, range(8), 1, at_least=threshold)
    assert [run["seed"] for run in data["runs"]] == far
    assert data["screen"] == {"at_least": threshold, "seeds": 8, "kept": len(far)}
    assert data["summary"]["met"] is None
    text = markdown(data["runs"], at_once, data["screen"])
    assert f"Only the {len(far)} of 8 seeds" in text and "not judged on a screened set" in text
