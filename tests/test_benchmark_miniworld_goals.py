"""``benchmarks/miniworld_goals.py``: its arguments, its summary and table, and its error without MiniWorld.

The runs themselves need MiniWorld, which the test extra does not install; the summary is checked on
runs written here.
"""

import argparse
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.miniworld_goals import _env_id, main, markdown, seed_range, summarise


def _run(world, seed, *, by_plan=False, chance=0, goal_at=None, rules=10, seconds=2.0):
    return {
        "world": world,
        "seed": seed,
        "goal_reached": by_plan,
        "reached_by_plan": by_plan,
        "goal_at": goal_at,
        "plan_length": 1 if by_plan else None,
        "seen_by_chance": chance,
        "actions": goal_at or 100,
        "episodes": 1,
        "surprises": 5,
        "rules": rules,
        "seconds": seconds,
        "environment_seconds": 0.5,
    }


def test_the_summary_counts_plans_and_chance_apart():
    runs = [
        _run("W", 0, by_plan=True, chance=2, goal_at=40, rules=8),
        _run("W", 1, chance=1, rules=12),
        _run("W", 2, by_plan=True, goal_at=60, rules=10, seconds=4.0),
    ]
    figures = summarise(runs)
    assert figures == {
        "seeds": 3,
        "by_plan": 2,
        "lives_with_a_reward_by_chance": 2,
        "rewards_by_chance": 3,
        "mean_actions_to_goal": 50.0,
        "mean_rules": 10.0,
        "mean_seconds": 2.7,
    }
    assert summarise([_run("W", 0)])["mean_actions_to_goal"] is None


def test_the_table_has_a_row_a_world_and_names_the_changed_settings():
    data = {
        "goal": "(Reward, >, 0)",
        "max_actions": 100,
        "settings": {"planner": {"budget": 100}},
        "summary": {"A": summarise([_run("A", 0)]), "B": summarise([_run("B", 0, by_plan=True, goal_at=7)])},
    }
    text = markdown(data)
    assert text.startswith("goal (Reward, >, 0), at most 100 actions, default learner and planner, budget 100\n")
    assert "| A | 1 | 0 | — |" in text and "| B | 1 | 1 | 7 |" in text


@pytest.mark.parametrize(
    ("name", "env_id"),
    [
        ("OneRoom", "MiniWorld-OneRoom-v0"),
        ("MiniWorld-Hallway-v0", "MiniWorld-Hallway-v0"),
        ("OneRoomS6", "MiniWorld-OneRoomS6-v0"),
    ],
)
def test_world_names_are_completed(name, env_id):
    assert _env_id(name) == env_id


def test_seed_ranges_are_read_and_bad_ones_refused():
    assert seed_range("3") == [3] and seed_range("0-4") == [0, 1, 2, 3, 4]
    for bad in ("x", "5-2", "-1"):
        with pytest.raises(argparse.ArgumentTypeError, match="N or LO-HI"):
            seed_range(bad)


def test_without_miniworld_the_benchmark_exits_naming_the_extra(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "miniworld", None)
    with pytest.raises(SystemExit) as stopped:
        main(["--worlds", "OneRoom", "--seeds", "0", "--max-actions", "5"])
    assert stopped.value.code == 2
    assert "needs MiniWorld: pip install 'sbl[miniworld]'" in capsys.readouterr().err


def test_a_budget_of_no_actions_is_a_usage_error(capsys):
    with pytest.raises(SystemExit) as stopped:
        main(["--max-actions", "0"])
    assert stopped.value.code == 2 and "--max-actions must be at least 1" in capsys.readouterr().err
