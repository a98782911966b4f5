"""``benchmarks/gym_goals.py``: goal rates in a Gymnasium world, saved after every seed and resumed from the file."""

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.gym_goals import main, summary, table

WORLD = "minigrid:MiniGrid-Empty-5x5-v0"


def life(seed, by_plan, at=40):
    """A life's summary as far as the report reads it."""
    return {
        "seed": seed,
        "reached_by_plan": by_plan,
        "goal_at": at if by_plan else None,
        "plan_length": 2 if by_plan else None,
        "seen_by_chance": 1,
        "rules": 20,
        "seconds": 3.0,
        "environment_seconds": 0.1,
    }


def test_the_summary_counts_lives_by_plan_and_the_median_action_of_those():
    runs = [life(0, True, 40), life(1, False), life(2, True, 90), life(3, True, 60)]
    found = summary(runs)
    assert found["lives"] == 4 and found["reached_by_plan"] == 3 and found["median_goal_at"] == 60
    assert summary([life(0, False)])["median_goal_at"] is None


def test_the_table_has_a_row_a_seed_and_the_count():
    runs = [life(0, True, 40), life(1, False)]
    text = table({"world": WORLD, "max_actions": 300, "runs": runs, "summary": summary(runs)})
    assert "| 0 | 40 | 2 |" in text and "| 1 | — | — |" in text
    assert "reached by plan in 1 of 2 lives" in text


def test_a_measurement_is_saved_after_every_seed_and_resumed_without_running_again(tmp_path, capsys, monkeypatch):
    saved = tmp_path / "goals.json"
    assert main(["--world", WORLD, "--seeds", "0-1", "--max-actions", "12", "--save", str(saved), "--json"]) == 0
    report = json.loads(saved.read_text())
    assert [run["seed"] for run in report["runs"]] == [0, 1] and report["summary"]["lives"] == 2
    assert json.loads(capsys.readouterr().out) == report

    import benchmarks.gym_goals as script

    monkeypatch.setattr(script, "measure", lambda *args: pytest.fail("a saved seed was run again"))
    assert main(["--world", WORLD, "--seeds", "0-1", "--max-actions", "12", "--save", str(saved), "--resume"]) == 0
    assert json.loads(saved.read_text())["runs"] == report["runs"]


def test_resuming_another_measurement_is_refused(tmp_path):
    saved = tmp_path / "goals.json"
    saved.write_text(json.dumps({"world": WORLD, "max_actions": 99, "runs": []}))
    with pytest.raises(SystemExit) as stopped:
        main(["--world", WORLD, "--seeds", "0", "--max-actions", "12", "--save", str(saved), "--resume"])
    assert stopped.value.code == 2
