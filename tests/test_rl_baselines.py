"""SBL against PPO and DQN: the success counting, the report, SBL's side and the CLI, without stable-baselines3."""

import json
import subprocess
import sys
from pathlib import Path

import cv2
import pytest
from hypothesis import given
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks import rl_baselines
from benchmarks.rl.envs import ENVS, env_spec
from benchmarks.rl.report import load, markdown, paired, ratio, save, stat, summarise
from benchmarks.rl.sb3 import _succeeded, train
from benchmarks.rl.sbl import sbl_run
from benchmarks.rl.window import SuccessWindow, thinned

ROOT = Path(__file__).resolve().parents[1]

EMPTY_5 = env_spec("MiniGrid-Empty-5x5-v0")
"""A small MiniGrid world whose first episode SBL wins by exploration within 20 steps (seed 0)."""


def test_the_first_success_is_the_steps_at_the_end_of_the_first_won_episode():
    counting = SuccessWindow(window=3, rate=1.0)
    counting.record(False, 10)
    counting.record(True, 25)
    counting.record(True, 31)
    assert (counting.first_success, counting.episodes, counting.successes) == (25, 3, 2)


def test_the_rate_is_judged_only_over_a_full_window():
    counting = SuccessWindow(window=4, rate=0.75)
    for steps in (5, 10, 15):
        assert not counting.record(True, steps)
    assert counting.current is None and counting.best is None
    assert counting.record(False, 20)
    assert (counting.rate_reached, counting.current, counting.best) == (20, 0.75, 0.75)


def test_sixteen_of_the_last_twenty_reach_eighty_percent_and_fifteen_do_not():
    counting = SuccessWindow()
    assert counting.needed == 16
    outcomes = [False] * 5 + [True] * 15
    for steps, success in enumerate(outcomes, start=1):
        counting.record(success, steps)
    assert not counting.reached and counting.best == 0.75
    counting.record(True, 21)
    assert counting.rate_reached == 21


@given(st.lists(st.booleans(), max_size=60), st.integers(1, 8), st.sampled_from([0.5, 0.8, 1.0]))
def test_the_rate_is_reached_at_the_first_full_window_with_enough_successes(outcomes, window, rate):
    counting = SuccessWindow(window=window, rate=rate)
    for steps, success in enumerate(outcomes, start=1):
        counting.record(success, steps * 7)
    expected = next(
        (
            end * 7
            for end in range(window, len(outcomes) + 1)
            if sum(outcomes[end - window : end]) >= rate * window - 1e-9
        ),
        None,
    )
    assert counting.rate_reached == expected
    first = (outcomes.index(True) + 1) * 7 if True in outcomes else None
    assert counting.first_success == first


@pytest.mark.parametrize(("window", "rate"), [(0, 0.8), (20, 0.0), (20, 1.5)])
def test_a_window_or_rate_out_of_range_is_refused(window, rate):
    with pytest.raises(ValueError, match=r"window|rate"):
        SuccessWindow(window=window, rate=rate)


def test_a_long_curve_is_thinned_to_its_most_points_keeping_both_ends():
    points = [(step, step / 1000) for step in range(1000)]
    kept = thinned(points, most=50)
    assert len(kept) == 50 and kept[0] == points[0] and kept[-1] == points[-1]
    assert thinned(points[:10], most=50) == points[:10]


def test_an_episode_succeeds_by_is_success_when_given_else_by_a_positive_return():
    assert _succeeded({"is_success": True, "episode": {"r": 0.0}})
    assert not _succeeded({"is_success": False, "episode": {"r": 1.0}})
    assert _succeeded({"episode": {"r": 0.42}})
    assert not _succeeded({"episode": {"r": 0.0}})


def test_an_unknown_environment_or_algorithm_is_named_in_the_error():
    with pytest.raises(ValueError, match="MiniGrid-Empty-8x8-v0"):
        env_spec("Pong")
    with pytest.raises(ValueError, match="ppo, dqn"):
        train("a2c", ENVS[0], 0, 10)


def _run(method, seed, first, rate, steps, **extra):
    return {
        "env": "E",
        "method": method,
        "seed": seed,
        "first_success": first,
        "rate_reached": rate,
        "steps": steps,
        "episodes": 30,
        "successes": 20,
        "seconds": 2.0,
        "curve": [[100, 0.5], [steps, 0.8]],
        **extra,
    }


REPORT = {
    "settings": {
        "seeds": [0, 1],
        "budget": 1000,
        "sbl_budget": 100,
        "window": 20,
        "rate": 0.8,
        "envs": ["E"],
        "algos": ["sbl", "ppo"],
    },
    "runs": [
        _run("sbl", 0, 10, None, 100, first_by_plan=40),
        _run("sbl", 1, 20, None, 100, first_by_plan=None),
        _run("ppo", 0, 300, 800, 800),
        _run("ppo", 1, 500, 600, 600),
    ],
}


def test_a_count_not_reached_is_taken_at_the_steps_performed_and_marks_a_lower_bound():
    by_plan = stat(REPORT["runs"][:2], "first_by_plan")
    assert (by_plan.reached, by_plan.seeds, by_plan.median, by_plan.mean) == (1, 2, 40, 70)
    assert by_plan.censored and by_plan.cell() == "1/2: median 40, mean ≥70"
    assert stat(REPORT["runs"][2:], "first_success").cell() == "2/2: median 400, mean 400"


def test_a_ratio_is_marked_by_which_side_has_runs_not_reached():
    ppo_first = stat(REPORT["runs"][2:], "first_success")
    sbl_first = stat(REPORT["runs"][:2], "first_by_plan")
    assert ratio(ppo_first, sbl_first) == "≤5.71"
    assert ratio(sbl_first, ppo_first) == "≥0.175"
    assert ratio(sbl_first, sbl_first) == "? 1"
    assert ratio(ppo_first, ppo_first) == "1"


def test_the_summary_and_the_markdown_compare_each_rl_learner_with_sbl():
    rows = summarise(REPORT)
    assert [row["method"] for row in rows] == ["sbl", "ppo"]
    assert rows[1]["first_ratio"] == "26.7" and rows[1]["rate_ratio"] == "≤7"
    assert rows[1]["paired_ratio"] == "—" and rows[0]["paired_ratio"] == "—"
    text = markdown(REPORT)
    assert (
        "| E | PPO | 2/2: median 400, mean 400 | — | 2/2: median 700, mean 700 | 40/60 | 2.0 | 26.7 | ≤7 | — |" in text
    )
    assert text.startswith("Seeds 0-1; RL budget 1,000 environment steps, SBL budget 100 actions")
    assert "| Seed | SBL first | SBL by plan | SBL 80 % | PPO first | PPO 80 % |" in text
    assert "| 1 | 20 | 100! | 100! | 500 | 600 |" in text


def test_when_the_methods_ran_different_seeds_the_ratios_are_over_the_seeds_both_ran():
    report = {**REPORT, "runs": [*REPORT["runs"], _run("ppo", 2, 9000, 9000, 9000)]}
    rows = summarise(report)
    assert rows[1]["seeds"] == [0, 1, 2] and rows[1]["first_ratio"] == "26.7" and rows[1]["rate_ratio"] == "≤7"
    assert rows[1]["first_success"].seeds == 3
    assert markdown(report).startswith("Seeds SBL 0-1, PPO 0-2 (each ratio over the seeds both ran); RL budget")


def test_with_several_environments_the_seeds_are_listed_for_each():
    other = [{**_run(method, seed, 10, 100, 100), "env": "F"} for method in ("sbl", "ppo") for seed in (0, 1, 2, 5)]
    report = {**REPORT, "runs": [*REPORT["runs"], _run("ppo", 2, 9000, 9000, 9000), *other]}
    assert markdown(report).startswith(
        "Seeds E: SBL 0-1, PPO 0-2; F: 0-2, 5 (each ratio over the seeds both ran); RL budget"
    )
    same = {**REPORT, "runs": [*REPORT["runs"], *(run for run in other if run["seed"] < 2)]}
    assert markdown(same).startswith("Seeds 0-1; RL budget")


def test_the_seed_by_seed_ratio_takes_the_median_over_the_seeds_both_reached():
    sbl = [_run("sbl", 0, 10, 100, 100), _run("sbl", 1, 10, None, 100), _run("sbl", 2, 10, 50, 100)]
    ppo = [_run("ppo", 0, 10, 1000, 1000), _run("ppo", 1, 10, 500, 500), _run("ppo", 2, 10, 400, 400)]
    assert paired(ppo, sbl, "rate_reached") == "9 (median of 2)"
    assert paired(ppo[1:2], sbl, "rate_reached") == "—"


def test_a_report_is_saved_atomically_and_loads_back(tmp_path):
    path = tmp_path / "deep" / "report.json"
    save(REPORT, path)
    assert load(path) == REPORT
    assert [p.name for p in path.parent.iterdir()] == ["report.json"]
    (tmp_path / "other.json").write_text("[1, 2]")
    with pytest.raises(ValueError, match="not a report"):
        load(tmp_path / "other.json")


def test_sbl_counts_its_episodes_as_the_rl_learners_do_and_stops_at_the_rate():
    figures = sbl_run(EMPTY_5, 0, 40, window=1, rate=1.0)
    assert figures["episodes"] == figures["successes"] == 1
    assert figures["first_success"] == figures["rate_reached"] == figures["steps"] == 20
    assert figures["actions"] == 20 and figures["curve"] == [[20, 1.0]]
    assert figures["first_by_plan"] is None and figures["reached_by_plan"] == 0


def test_sbl_on_the_same_seed_lives_the_same_life():
    first, second = (sbl_run(EMPTY_5, 1, 12) for _ in range(2))
    for figures in (first, second):
        figures.pop("seconds")
        figures.pop("environment_seconds")
    assert first == second and first["actions"] == 12 and first["rate_reached"] is None


def _cli(*args, block_sb3=False):
    blocker = "sys.modules['stable_baselines3'] = None; " if block_sb3 else ""
    code = (
        f"import runpy, sys; {blocker}sys.argv = ['rl_baselines.py', *{list(args)!r}]; "
        "runpy.run_path('benchmarks/rl_baselines.py', run_name='__main__')"
    )
    return subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=60)


def test_without_the_rl_extra_the_cli_says_how_to_install_it_in_one_line():
    done = _cli("--quick", block_sb3=True)
    assert done.returncode == 2
    assert done.stderr.strip().splitlines() == [
        "rl_baselines: error: PPO and DQN need the rl extra (stable-baselines3 is not installed): pip install '.[rl]'"
    ]
    assert done.stdout == ""


def test_an_unknown_environment_on_the_command_line_exits_2_with_a_message():
    done = _cli("--envs", "Pong", "--algos", "sbl")
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert "unknown environment Pong" in done.stderr


def test_the_cli_renders_and_plots_a_saved_report(tmp_path, capsys):
    save(REPORT, tmp_path / "r.json")
    assert rl_baselines.main(["--render", str(tmp_path / "r.json"), "--plot", str(tmp_path / "r.png")]) == 0
    assert capsys.readouterr().out == markdown(REPORT)
    image = cv2.imread(str(tmp_path / "r.png"))
    assert image is not None and image.shape[0] > 100 and image.shape[1] > 100


def test_the_cli_saves_after_every_run_and_resumes_without_rerunning(tmp_path, capsys):
    path = tmp_path / "sbl.json"
    arguments = [
        "--algos",
        "sbl",
        "--seeds",
        "1",
        "--sbl-budget",
        "4",
        "--envs",
        "MiniGrid-Empty-8x8-v0",
        "--save",
        str(path),
        "--json",
    ]
    assert rl_baselines.main(arguments) == 0
    saved = json.loads(path.read_text())
    assert json.loads(capsys.readouterr().out) == saved
    assert [(run["method"], run["seed"], run["actions"]) for run in saved["runs"]] == [("sbl", 0, 4)]
    assert rl_baselines.main(arguments) == 0
    assert json.loads(path.read_text())["runs"] == saved["runs"]
