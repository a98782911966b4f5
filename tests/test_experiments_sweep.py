"""The experiment sweep: schedule, reruns, Table 2 in Markdown and JSON, the CLI, and the same numbers on Dask."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from sbl_engine.cli.main import main
from sbl_engine.experiments import journal as journal_module
from sbl_engine.experiments.journal import JOURNAL_NAME, Journal, code_version
from sbl_engine.experiments.sweep import (
    GOAL_AFTER,
    GOAL_SCENES,
    MAX_RERUNS,
    Trial,
    attempt_seed,
    process_executor,
    run_trial,
    schedule,
    sweep,
    trials_of,
)
from sbl_engine.experiments.table import COLUMNS, PAPER_TABLE_2, markdown, table, table_json, write_report
from sbl_engine.settings import Settings
from sbl_rules import ModelError, __version__


def _without_seconds(results: list[dict[str, Any]]) -> list[dict[str, Any]]:
    return [
        {key: value for key, value in result.items() if key not in ("seconds", "environment_seconds")}
        for result in results
    ]


def test_schedule_is_a_function_of_set_and_seed() -> None:
    first = [schedule(name, seed) for name in "ABH" for seed in range(12)]
    assert first == [schedule(name, seed) for name in "ABH" for seed in range(12)]
    assert {trial.goal_after for trial in first if trial.preset == "A"} == set(GOAL_AFTER.values())
    assert {trial.goal_after for trial in first if trial.preset != "A"} == {
        GOAL_AFTER["short"],
        GOAL_AFTER["traversed"],
    }
    assert {trial.goal for trial in first} <= set(GOAL_SCENES)
    assert len({trial.goal for trial in first}) > 1
    assert all(schedule("A", seed).goal == schedule("G", seed).goal for seed in range(12))


def test_trials_reject_unknown_sets_and_bad_counts() -> None:
    assert [(t.preset, t.seed) for t in trials_of(["b", "D"], 2)] == [("B", 0), ("B", 1), ("D", 0), ("D", 1)]
    for sets, seeds, budget in ((["Z"], 1, 10), ([], 1, 10), (["A"], 0, 10), (["A"], 1, 0)):
        with pytest.raises(ValueError):
            trials_of(sets, seeds, max_actions=budget)


class _ByChanceUntil:
    """A run function whose goal is reached without a plan while the seed is below ``threshold``."""

    def __init__(self, threshold: int) -> None:
        self.threshold = threshold
        self.seeds: list[int] = []

    def __call__(
        self, *, world: str, preset: str, seed: int, max_actions: int, goal: str, goal_after: int, settings: Settings
    ) -> dict:
        assert settings.acting.until == "seen", "a trial is the paper's: it ends at the goal's first sighting"
        self.seeds.append(seed)
        chance = seed < self.threshold
        planned = not chance and seed % 2 == 1
        return {"preset": preset, "seed": seed, "actions": 50 + seed % 7, "predictions": 10, "surprises": 3,
                "rules": 5, "goal_reached": chance or planned, "reached_by_plan": planned}  # fmt: skip


def test_runs_reaching_the_goal_by_chance_are_rerun_and_counted() -> None:
    trial = Trial("B", 3, "box", "red-blue", 60, 100)
    run = _ByChanceUntil(attempt_seed(3, 2))
    result = run_trial(trial, run=run)
    assert run.seeds == [attempt_seed(3, k) for k in range(3)]
    assert (result["reruns"], result["given_up"], result["seed"], result["trial_seed"]) == (2, False, run.seeds[-1], 3)
    endless = _ByChanceUntil(10**9)
    gave_up = run_trial(trial, run=endless, max_reruns=MAX_RERUNS)
    assert (len(endless.seeds), gave_up["reruns"], gave_up["given_up"]) == (MAX_RERUNS + 1, MAX_RERUNS, True)


def test_table_counts_reruns_and_keeps_given_up_trials_out() -> None:
    results = sweep(["C"], seeds=4, run=_ByChanceUntil(2))
    results.append(run_trial(Trial("C", 9, "box", "red-blue", 60, 100), run=_ByChanceUntil(10**9), max_reruns=1))
    row = table(results, "box", 4, 100)["sets"]["C"]["ours"]
    assert (row["experiments"], row["reruns"], row["given_up"]) == (4, 2 + 1, 1)
    kept = results[:4]
    assert row["goal_percent"] == 100 * sum(r["reached_by_plan"] for r in kept) / 4
    assert row["actions"] == [min(r["actions"] for r in kept), sum(r["actions"] for r in kept) / 4,
                              max(r["actions"] for r in kept)]  # fmt: skip


def _markdown_rows(text: str) -> dict[str, dict[str, str]]:
    lines = [line for line in text.splitlines() if line.startswith("|")]
    header = [cell.strip() for cell in lines[0].strip("|").split("|")]
    rows = [[cell.strip() for cell in line.strip("|").split("|")] for line in lines[2:]]
    return {row[0]: dict(zip(header, row, strict=True)) for row in rows}


def _numbers(cell: str) -> list[float]:
    return [float(part) for part in cell.split(" / ")]


def test_cli_writes_markdown_and_json_that_agree(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "results"
    argv = ["experiments", "--sets", "H,a", "--seeds", "2", "--max-actions", "12", "--workers", "1"]
    assert main([*argv, "--world", "box-inverted", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    report = json.loads((out / "table.json").read_text())
    text = (out / "table.md").read_text()
    assert printed == text == markdown(report)
    assert report["world"] == "box-inverted" and "`box-inverted`" in text
    assert list(report["sets"]) == ["A", "H"]
    rows = _markdown_rows(text)
    assert list(rows) == ["A", "H"] and list(rows["H"]) == list(COLUMNS)
    for name, row in rows.items():
        ours, paper = report["sets"][name]["ours"], report["sets"][name]["paper"]
        assert paper == PAPER_TABLE_2[name]
        assert int(row["Runs"]) + int(row["Given up"]) == 2
        assert _numbers(row["Actions min/avg/max"]) == ours["actions"]
        assert _numbers(row["Surprises min/avg/max"]) == ours["surprises"]
        assert _numbers(row["Rules min/avg/max"]) == ours["rules"]
        assert float(row["Preds avg"]) == ours["predictions"] and float(row["Goal %"]) == ours["goal_percent"]
        assert _numbers(row["Paper actions"]) == paper["actions"] and int(row["Paper goal %"]) == paper["goal_percent"]
    runs = json.loads((out / "runs.json").read_text())
    assert [(r["preset"], r["trial_seed"], r["world"]) for r in runs] == [
        ("H", 0, "box-inverted"), ("H", 1, "box-inverted"), ("A", 0, "box-inverted"), ("A", 1, "box-inverted")
    ]  # fmt: skip
    assert (out / "table.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert main([*argv, "--world", "box-inverted", "--json"]) == 0
    assert capsys.readouterr().out == table_json(report)


@pytest.mark.parametrize(
    "argv",
    [
        ["--sets", "A,Q"],
        ["--sets", "A,A"],
        ["--sets", ""],
        ["--seeds", "0"],
        ["--seeds", "two"],
        ["--max-actions", "0"],
        ["--workers", "-1"],
    ],
)
def test_cli_rejects_bad_arguments_with_status_2(argv: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as stop:
        main(["experiments", *argv])
    assert stop.value.code == 2
    error = capsys.readouterr().err
    assert "Traceback" not in error and "error:" in error


def test_cli_names_an_unknown_world_without_a_traceback(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["experiments", "--world", "no-such-world", "--seeds", "1", "--workers", "1"]) == 2
    error = capsys.readouterr().err
    assert "no-such-world" in error and "Traceback" not in error


def test_a_dask_cluster_and_a_process_pool_give_the_serial_numbers() -> None:
    import distributed

    options: dict[str, Any] = {"sets": ["B", "F"], "seeds": 2, "max_actions": 30}
    serial = sweep(**options)
    with process_executor(2) as pool:
        pooled = sweep(**options, executor=pool)
    cluster = distributed.LocalCluster(n_workers=2, processes=True, host="127.0.0.1", dashboard_address=None)
    with cluster, distributed.Client(cluster) as client:
        clustered = sweep(**options, executor=client.get_executor())
    assert [(r["preset"], r["trial_seed"]) for r in serial] == [("B", 0), ("B", 1), ("F", 0), ("F", 1)]
    assert _without_seconds(serial) == _without_seconds(pooled) == _without_seconds(clustered)
    assert len({(r["surprises"], r["rules"], r["predictions"]) for r in serial}) > 1


def test_the_same_results_give_the_same_files(tmp_path: Path) -> None:
    results = sweep(["A", "E"], seeds=3, run=_ByChanceUntil(1))
    report = table(results, "box", 3, 100)
    for name in ("one", "two"):
        write_report(tmp_path / name, report, results)
    for file in ("table.md", "table.json", "runs.json", "table.png"):
        assert (tmp_path / "one" / file).read_bytes() == (tmp_path / "two" / file).read_bytes()
    assert json.loads((tmp_path / "one" / "table.json").read_text()) == report


class _StopAfter(_ByChanceUntil):
    """A run function that is interrupted (Ctrl-C) on its ``calls``-th call."""

    def __init__(self, calls: int) -> None:
        super().__init__(0)
        self.calls = calls

    def __call__(self, **arguments: Any) -> dict:
        if len(self.seeds) + 1 == self.calls:
            raise KeyboardInterrupt
        return super().__call__(**arguments)


def test_an_interrupted_sweep_resumes_from_its_journal_and_gives_the_same_results(tmp_path: Path) -> None:
    path = tmp_path / JOURNAL_NAME
    whole = sweep(["C", "D"], seeds=3, run=_ByChanceUntil(0))
    journal = Journal(path)
    with pytest.raises(KeyboardInterrupt):
        sweep(["C", "D"], seeds=3, run=_StopAfter(4), on_trial=journal.record)
    resumed = Journal(path, resume=True)
    assert [(t.preset, t.seed) for t in resumed.finished()] == [("C", 0), ("D", 0), ("C", 1)]
    first = sweep(["C", "D"], seeds=1, run=_StopAfter(1), finished=resumed.finished())
    assert first == [result for result in whole if result["trial_seed"] == 0]
    rest = _ByChanceUntil(0)
    again = sweep(["C", "D"], seeds=3, run=rest, finished=resumed.finished(), on_trial=resumed.record)
    assert rest.seeds == [1, 2, 2]
    assert again == whole
    assert len(Journal(path, resume=True).finished()) == 6
    assert Journal(path).finished() == {}


def test_a_journal_names_a_bad_line_and_runs_other_versions_again(tmp_path: Path) -> None:
    path = tmp_path / JOURNAL_NAME
    journal = Journal(path)
    trial = Trial("B", 0, "box", "red-blue", 60, 100)
    journal.record(trial, {"actions": 7})
    line = json.loads(path.read_text())
    line["version"] = "0.0.0-other"
    path.write_text(path.read_text() + json.dumps(line) + "\n")
    reread = Journal(path, resume=True)
    assert reread.finished() == {trial: {"actions": 7}} and reread.other_versions == 1
    path.write_text(path.read_text() + '{"trial": {"preset": "B"}}\n')
    with pytest.raises(ModelError, match=rf"{JOURNAL_NAME}:3:1: not a trial"):
        Journal(path, resume=True)


def test_the_code_version_digests_the_sources_and_worlds_not_the_data_folders() -> None:
    names = [name for name, _ in journal_module._sources()]
    assert "sbl_engine/learner/surprise.py" in names and "sbl_rules/notation/grammar.lark" in names
    assert "worlds/box.yaml" in names and len(names) == len(set(names))
    assert not [name for name in names if name.startswith(("sbl_rules/schemas/", "sbl_engine/worlds/"))]


def test_a_journal_keeps_the_trials_of_this_very_code_only(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    version, digest = code_version().split("+")
    assert version == __version__ and len(digest) == 16 and int(digest, 16) >= 0
    source = tmp_path / "learner.py"
    source.write_text("THRESHOLD = 1\n")
    monkeypatch.setattr(journal_module, "_sources", lambda: iter([("sbl_engine/learner.py", source)]))
    code_version.cache_clear()
    trial = Trial("B", 0, "box", "red-blue", 60, 100)
    Journal(tmp_path / JOURNAL_NAME).record(trial, {"actions": 7})
    assert Journal(tmp_path / JOURNAL_NAME, resume=True).finished() == {trial: {"actions": 7}}
    source.write_text("THRESHOLD = 2\n")
    code_version.cache_clear()
    changed = Journal(tmp_path / JOURNAL_NAME, resume=True)
    assert changed.finished() == {} and changed.other_versions == 1
    monkeypatch.undo()
    code_version.cache_clear()
    assert code_version() == f"{version}+{digest}"


def test_cli_resume_runs_what_the_journal_lacks_and_writes_the_same_table(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "results"
    argv = ["experiments", "--sets", "H", "--seeds", "2", "--max-actions", "12", "--workers", "1", "--out", str(out)]
    assert main(argv) == 0
    table_md = (out / "table.md").read_bytes()
    lines = (out / JOURNAL_NAME).read_text().splitlines()
    assert len(lines) == 2
    (out / JOURNAL_NAME).write_text(lines[0] + "\n")
    (out / "table.md").unlink()
    capsys.readouterr()
    assert main([*argv, "--resume"]) == 0
    error = capsys.readouterr().err
    assert "1 trials finished before" in error and "H seed 0:" not in error and "H seed 1:" in error
    assert (out / "table.md").read_bytes() == table_md
    assert len((out / JOURNAL_NAME).read_text().splitlines()) == 2
    first_seed = [("1" if word == "2" else word) for word in argv]
    assert main([*first_seed, "--resume"]) == 0
    error = capsys.readouterr().err
    assert "2 trials finished before" in error and "H seed" not in error
    assert len((out / JOURNAL_NAME).read_text().splitlines()) == 2


def test_cli_resume_without_a_folder_is_refused(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["experiments", "--sets", "H", "--seeds", "1", "--resume"]) == 2
    error = capsys.readouterr().err
    assert "--resume needs --out" in error and "Traceback" not in error


def test_a_journal_keeps_the_settings_and_runs_trials_of_other_settings_again(tmp_path: Path) -> None:
    path = tmp_path / JOURNAL_NAME
    trial = Trial("B", 0, "box", "red-blue", 60, 100)
    mine = Settings.of(budget=50).changes()
    Journal(path, settings=mine).record(trial, {"actions": 7})
    assert json.loads(path.read_text())["settings"] == {"planner": {"budget": 50}}
    assert Journal(path, resume=True, settings=mine).finished() == {trial: {"actions": 7}}
    other = Journal(path, resume=True)
    assert other.finished() == {} and other.other_versions == 1


def test_sbl_experiments_runs_every_trial_with_the_settings_file(tmp_path: Path, monkeypatch, capsys) -> None:
    import sbl_engine.experiments.run as run

    given: list[Settings] = []
    real = run.run_learning

    def recording(**arguments: Any) -> Any:
        given.append(arguments["settings"])
        return real(**arguments)

    monkeypatch.setattr(run, "run_learning", recording)
    mine = tmp_path / "mine.yaml"
    mine.write_text("planner:\n  budget: 40\n", encoding="utf-8")
    argv = ["experiments", "--sets", "B", "--seeds", "1", "--max-actions", "12", "--workers", "1"]
    assert main([*argv, "--settings", str(mine), "--out", str(tmp_path / "out")]) == 0
    capsys.readouterr()
    assert given and all(chosen == Settings.of(budget=40, until="seen") for chosen in given)
    record = json.loads((tmp_path / "out" / JOURNAL_NAME).read_text().splitlines()[0])
    assert record["settings"] == {"planner": {"budget": 40}}
