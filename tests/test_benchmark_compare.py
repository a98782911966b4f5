"""``benchmarks/compare.py``: two codes' runs of the end-to-end goal run, seed by seed."""

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from reports import run

from benchmarks.compare import ReportError, Side, compare, load, main, markdown


def write(path, runs, settings=None, **goal_run):
    data = {"goal_run": goal_run, "settings": settings or {}, "runs": runs, "summary": {}}
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


def test_the_seeds_gained_and_lost_the_same_runs_and_the_sooner_and_later_ones_are_counted():
    base = Side({s: r for s, r in ((1, run(1, 90)), (2, run(2, None)), (3, run(3, 80)), (4, run(4, 70)))}, ({},))
    other = {1: run(1, 60), 2: run(2, 200), 3: run(3, None), 4: run(4, 70), 5: run(5, 61)}
    figures = compare(base, Side(other, ({},)))
    assert figures["seeds"] == 4 and (figures["first_seed"], figures["last_seed"]) == (1, 4)
    assert figures["gained"] == [2] and figures["lost"] == [3]
    assert (figures["same"], figures["sooner"], figures["later"]) == (1, 1, 0)
    assert figures["base"]["failures"] == [2] and figures["other"]["failures"] == [3]
    assert (
        figures["base"]["median_actions_both_reached"] == 80 and figures["other"]["median_actions_both_reached"] == 65
    )
    assert figures["base"]["worst_window"] is None, "four seeds hold no ten consecutive ones"


def test_a_run_is_the_same_only_when_every_figure_but_the_seconds_is():
    base = Side({0: run(0, 70, surprises=40)}, ({},))
    assert compare(base, Side({0: {**run(0, 70, surprises=40), "seconds": 99.0}}, ({},)))["same"] == 1
    assert compare(base, Side({0: run(0, 70, surprises=41)}, ({},)))["same"] == 0


def test_the_worst_ten_consecutive_seeds_of_each_side():
    base = Side({seed: run(seed, None if seed in (3, 8) else 70) for seed in range(12)}, ({},))
    other = Side({seed: run(seed, None if seed == 11 else 70) for seed in range(12)}, ({},))
    figures = compare(base, other)
    assert figures["base"]["worst_window"] == {"first": 0, "by_plan": 8}
    assert figures["other"]["worst_window"] == {"first": 2, "by_plan": 9}
    assert "| worst ten consecutive seeds | 8 (from 0) | 9 (from 2) |" in markdown(figures)


def test_reports_of_one_side_are_joined_and_the_arguments_and_settings_that_differ_are_named(tmp_path, capsys):
    """An argument a report does not record is told apart (—) from a setting left at its default."""
    first = write(tmp_path / "a.json", [run(0, 70), run(1, None)], max_actions=400, goal_after=60)
    second = write(tmp_path / "b.json", [run(2, 80)], goal_after=60)
    larger = {"planner": {"budget": 900}}
    other = write(tmp_path / "c.json", [run(0, 70), run(1, 90), run(2, 75)], larger, max_actions=400)
    assert main(["--base", str(first), str(second), "--other", str(other)]) == 0
    text = capsys.readouterr().out
    assert text.startswith("3 seeds in both (0-2).")
    assert (
        "gained 1; lost none; 1 the same run; of the seeds both reached by plan otherwise, 1 sooner and 0 later."
        in text
    )
    assert "goal_after 60 against —" in text and "max_actions 400, — against 400" in text
    assert "planner.budget default against 900" in text
    assert main(["--base", str(first), "--other", str(other), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["gained"] == [1]


def test_no_seed_in_both_says_so():
    assert markdown(compare(Side({0: run(0)}, ({},)), Side({1: run(1)}, ({},)))) == "No seed is in both reports.\n"


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (None, "x.json: cannot read the file"),
        ("{\n  oops", "x.json:2:3: not a JSON report of benchmarks/goal_runs.py"),
        ('{"runs": [{"seed": 1}]}', "x.json: not a report of benchmarks/goal_runs.py"),
        ("[1, 2]", "x.json: not a report of benchmarks/goal_runs.py"),
    ],
)
def test_a_file_that_is_not_a_report_exits_2_naming_it(tmp_path, capsys, content, message):
    bad = tmp_path / "x.json"
    if content is not None:
        bad.write_text(content, encoding="utf-8")
    good = write(tmp_path / "good.json", [run(0)])
    with pytest.raises(SystemExit) as stopped:
        main(["--base", str(good), "--other", str(bad)])
    assert stopped.value.code == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_a_seed_twice_on_one_side_is_an_error(tmp_path):
    first = write(tmp_path / "a.json", [run(0)])
    second = write(tmp_path / "b.json", [run(0, 80)])
    with pytest.raises(ReportError, match=r"b\.json: seed 0 is in another report of the same side"):
        load([first, second])
