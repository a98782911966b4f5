"""``benchmarks/rate.py``: the failure rate of the end-to-end goal run at one code, its bound and "9 of any 10"."""

import json
import sys
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from reports import run

from benchmarks.compare import ReportError, Side
from benchmarks.goal_runs import GoalRun, report, windows
from benchmarks.rate import binomial_cdf, main, pooled, rate, short_of, upper_bound
from sbl_engine.experiments.journal import code_version

ARGUMENTS = {"preset": "A", "goal_after": 60}


def write(path, runs, code="0.1.0+abc", goal_run=ARGUMENTS, settings=None, **extra):
    data = {"goal_run": goal_run, "settings": settings or {}, "code_version": code, "runs": runs, "summary": {}}
    data.update(extra)
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


def test_the_binomial_chances_are_those_counted_by_hand():
    assert binomial_cdf(0, 10, 0.1) == pytest.approx(0.9**10)
    assert binomial_cdf(1, 10, 0.1) == pytest.approx(0.9**10 + 10 * 0.1 * 0.9**9)
    assert binomial_cdf(10, 10, 0.3) == pytest.approx(1.0)
    assert binomial_cdf(3, 10, 0.0) == 1.0 and binomial_cdf(9, 10, 1.0) == 0.0 and binomial_cdf(10, 10, 1.0) == 1.0


def test_with_no_failure_the_bound_is_one_minus_the_root_of_the_chance_left():
    """0 of 80 still allows 3.7 % at 95 %."""
    assert upper_bound(0, 80) == pytest.approx(1 - 0.05 ** (1 / 80))
    assert round(upper_bound(0, 80), 4) == 0.0368
    assert upper_bound(0, 160, 0.99) == pytest.approx(1 - 0.01 ** (1 / 160))
    assert upper_bound(5, 5) == 1.0


@given(st.integers(1, 400).flatmap(lambda seeds: st.tuples(st.just(seeds), st.integers(0, min(seeds - 1, 40)))))
def test_the_bound_leaves_the_chance_asked_to_as_few_failures_and_grows_with_them(case):
    seeds, failures = case
    bound = upper_bound(failures, seeds)
    assert failures / seeds < bound < 1.0
    assert binomial_cdf(failures, seeds, bound) == pytest.approx(0.05, abs=1e-9)
    assert upper_bound(failures + 1, seeds) > bound
    assert upper_bound(failures, seeds + 1) < bound
    assert upper_bound(failures, seeds, 0.99) > bound


@pytest.mark.parametrize(
    ("failures", "seeds", "confidence"), [(-1, 10, 0.95), (11, 10, 0.95), (0, 0, 0.95), (0, 10, 1.0)]
)
def test_a_bound_of_impossible_counts_is_refused(failures, seeds, confidence):
    with pytest.raises(ValueError, match="expected"):
        upper_bound(failures, seeds, confidence)


def test_ten_seeds_fall_short_when_two_or_more_fail():
    assert short_of(0.0) == 0.0 and short_of(1.0) == 1.0
    assert short_of(0.01) == pytest.approx(1 - 0.99**10 - 10 * 0.01 * 0.99**9)
    assert round(short_of(0.01), 5) == 0.00427


@given(st.floats(0.0, 1.0), st.floats(0.0, 1.0))
def test_a_higher_rate_falls_short_more_often(low, high):
    low, high = sorted((low, high))
    assert short_of(low) <= short_of(high) + 1e-12


def test_every_ten_consecutive_seeds_held_is_a_window_and_a_gap_breaks_them():
    """Failures at 3 and 8 put both in the windows from 0 to 3; seeds 20-24 after a gap make none."""
    runs = {seed: run(seed, None if seed in (3, 8) else 70) for seed in (*range(20), *range(21, 25))}
    found = windows(list(runs.values()))
    assert [first for first, _ in found] == list(range(11))
    assert [first for first, count in found if count < 9] == [0, 1, 2, 3]
    figures = rate(Side(runs, ({},)))
    assert (figures["seeds"], figures["by_plan"], figures["failures"]) == (24, 22, [3, 8])
    assert figures["rate"] == pytest.approx(2 / 24) and figures["upper_bound"] == pytest.approx(upper_bound(2, 24))
    assert (figures["windows"], figures["windows_short"]) == (11, 4)
    assert figures["worst_window"] == {"first": 0, "by_plan": 8}
    assert figures["ten_short_at_bound"] > figures["ten_short_at_rate"] > 0


def test_reports_of_one_code_are_pooled_and_printed(tmp_path, capsys):
    first = write(tmp_path / "a.json", [run(seed, None if seed == 4 else 70) for seed in range(10)])
    second = write(tmp_path / "b.json", [run(seed) for seed in range(10, 30)])
    assert main([str(first), str(second)]) == 0
    text = capsys.readouterr().out
    assert text.startswith("Code 0.1.0+abc: 29 of 30 seeds by plan; failed: 4.")
    assert f"| failure rate | 3.33% | {upper_bound(1, 30):.2%} (95%, exact) |" in text
    assert "Windows of ten consecutive seeds measured: 21; short of 9: 0; worst: 9 (from seed 0)." in text
    assert main([str(first), str(second), "--json", "--confidence", "0.99"]) == 0
    figures = json.loads(capsys.readouterr().out)
    assert figures["upper_bound"] == pytest.approx(upper_bound(1, 30, 0.99)) and figures["confidence"] == 0.99


@pytest.mark.parametrize(
    ("second", "message"),
    [
        ({"code": "0.1.0+def"}, "another code than"),
        ({"code": None}, "another code than"),
        ({"screen": {"at_least": 30.0, "seeds": 20, "kept": 10}}, "a screened report"),
    ],
)
def test_reports_of_another_code_or_screened_are_refused_naming_the_file(tmp_path, capsys, second, message):
    first = write(tmp_path / "a.json", [run(0)])
    other = write(tmp_path / "b.json", [run(1)], **second)
    with pytest.raises(SystemExit) as stopped:
        main([str(first), str(other)])
    error = capsys.readouterr().err
    assert stopped.value.code == 2
    assert error.startswith(f"rate.py: error: {other}: {message}") and error.count("\n") == 1


def test_a_report_that_records_no_code_is_taken_as_the_code_given_and_one_of_another_code_still_refused(tmp_path):
    now = write(tmp_path / "now.json", [run(0), run(1, None)])
    then = write(tmp_path / "then.json", [run(2)], code=None)
    with pytest.raises(ReportError, match="another code"):
        pooled([now, then])
    side = pooled([now, then], code="0.1.0+abc")
    assert side.codes == ("0.1.0+abc", "0.1.0+abc") and sorted(side.runs) == [0, 1, 2]
    with pytest.raises(ReportError, match=r"b\.json: another code"):
        pooled([now, then, write(tmp_path / "b.json", [run(3)], code="0.1.0+def")], code="0.1.0+abc")
    assert rate(pooled([then], code="0.1.0+abc"))["code_version"] == "0.1.0+abc"


def test_reports_of_another_goal_run_are_refused_naming_the_argument_or_the_setting(tmp_path):
    first = write(tmp_path / "a.json", [run(0)])
    other = write(tmp_path / "b.json", [run(1)], goal_run={"preset": "A", "goal_after": 200})
    with pytest.raises(ReportError, match=r"another goal run than .*a\.json's \(goal_after 200 against 60\)"):
        pooled([first, other])
    branching = write(tmp_path / "c.json", [run(2)], settings={"beyond": {"branching": True}})
    with pytest.raises(ReportError, match=r"c\.json: another goal run .*\(beyond\.branching True against default\)"):
        pooled([first, branching])


def test_a_bad_confidence_exits_2(tmp_path, capsys):
    with pytest.raises(SystemExit) as stop:
        main([str(write(tmp_path / "a.json", [run(0)])), "--confidence", "1.5"])
    assert stop.value.code == 2 and "--confidence must be between 0 and 1" in capsys.readouterr().err


def test_the_report_records_the_code_that_ran_it_so_that_reports_of_two_codes_do_not_pool(tmp_path):
    data = report(GoalRun(goal_after=0, max_actions=2), [0], 1)
    assert data["code_version"] == code_version()
    (tmp_path / "now.json").write_text(json.dumps(data))
    write(tmp_path / "then.json", [run(1)], code=None, goal_run=data["goal_run"], settings=data["settings"])
    with pytest.raises(ReportError, match="another code"):
        pooled([tmp_path / "now.json", tmp_path / "then.json"])
    assert rate(pooled([tmp_path / "now.json"]))["code_version"] == code_version()
