"""``sbl bench`` and :mod:`sbl_engine.benchmarking`: every figure there, finite, consistent, and JSON.

Nothing here is timed against a limit (speed is the suite's own business);
the suite runs at a tiny size and its figures are checked for their keys,
types, signs and the ratios between them.
"""

import io
import json
import math
import os
import subprocess
import sys
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

import cv2
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import sbl_engine.benchmarking as benchmarking
from sbl_engine.benchmarking import (
    DEMO,
    LIMITS,
    PAPER_MS_PER_ACTION,
    DemoSettings,
    Sizes,
    build_model,
    learned_rooms,
    limits_met,
    machine,
    measure_files,
    model_for,
    model_of,
    one_core,
    percentile,
)
from sbl_engine.benchmarking.suite import unit_of
from sbl_engine.benchmarking.world import STAGES
from sbl_engine.cli import build_parser, main
from sbl_engine.cli.bench import format_figures
from sbl_engine.prover.theorems import check_model
from sbl_rules import WorldModel

ROOT = Path(__file__).resolve().parents[1]

TINY = Sizes(
    name="tiny",
    engine_rules=(10, 60),
    planner_rules=(10, 60),
    file_rules=60,
    prover_rules=24,
    room_steps=80,
    cycles=15,
    queries=30,
    goals=2,
    splits=2,
    repeats=1,
    file_repeats=1,
    frames=3,
    seeds=(0,),
    demo=DemoSettings(goal_after=6, max_actions=12),
    goal_seeds=(100,),
    goal_actions=66,
    goal_rooms=1,
)

BLOCKS = ("machine", "run", "limits")


@pytest.fixture(scope="module")
def run() -> tuple[int, str, str]:
    """``sbl bench --quick --json`` with the quick sizes made tiny: status, stdout, stderr."""
    out, err = io.StringIO(), io.StringIO()
    with pytest.MonkeyPatch.context() as patch, redirect_stdout(out), redirect_stderr(err):
        patch.setattr(benchmarking, "QUICK", TINY)
        status = main(["bench", "--quick", "--json"])
    return status, out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def results(run) -> dict:
    return json.loads(run[1])


@pytest.fixture(scope="module")
def rooms():
    return learned_rooms(120, 80)


def _sized(name: str, size: int) -> str:
    return f"{name}@{size}_rules"


def test_bench_prints_one_json_object_and_progress_on_stderr(run):
    status, out, err = run
    assert status == 0
    assert isinstance(json.loads(out), dict)
    for section in ("large models", "engine cycle", "planner", "model files", "prover", "robot per frame", "learning"):
        assert f"sbl bench: {section}" in err
    assert "sbl bench" not in out


def test_every_figure_is_a_finite_non_negative_number_and_times_are_positive(results):
    figures = {key: value for key, value in results.items() if key not in BLOCKS}
    assert len(figures) > 60
    for key, value in figures.items():
        assert type(value) in (int, float), key
        assert math.isfinite(value) and value >= 0, key
        if unit_of(key) is not None and key != "learning_engine_ms_per_action":
            assert value > 0, key
    assert {unit_of(key) for key in figures} == {None, "ms", "µs", "s", "MiB", "bytes", "x"}


def test_each_size_has_its_figures(results):
    for size in TINY.engine_rules:
        for name in ("engine_cycle_ms_median", "engine_cycle_ms_p90", "engine_rules", "engine_rules_after"):
            assert _sized(name, size) in results
        for name in ("selection_indexed_us", "selection_naive_us", "selection_naive_over_indexed"):
            assert _sized(name, size) in results
        assert results[_sized("engine_rules", size)] >= size
        assert results[_sized("engine_rules_after", size)] >= results[_sized("engine_rules", size)]
        assert results[_sized("selection_queries", size)] == TINY.queries
    for size in TINY.planner_rules:
        assert results[_sized("planner_goals", size)] == TINY.goals
        assert 0 <= results[_sized("planner_found", size)] <= TINY.goals
        assert results[_sized("planner_ms_max", size)] >= results[_sized("planner_ms_median", size)]
    files = TINY.file_rules
    assert results[_sized("files_rules", files)] == results[_sized("memory_rules", files)] >= files
    assert results[_sized("memory_load_peak_mib", files)] >= results[_sized("memory_model_mib", files)]
    assert results[_sized("prover_model_rules", TINY.prover_rules)] == TINY.prover_rules
    assert results["world_frames"] == TINY.frames
    assert (results["world_width"], results["world_height"]) == (320, 240)
    assert results["learning_runs"] == len(TINY.seeds) and results["learning_actions"] > TINY.demo.goal_after


def test_ratios_are_the_quotients_of_the_figures_beside_them(results):
    def ratio(top: str, bottom: str, key: str) -> None:
        assert results[key] == pytest.approx(results[top] / results[bottom], rel=1e-9), key

    for size in TINY.engine_rules:
        ratio(
            _sized("selection_naive_us", size),
            _sized("selection_indexed_us", size),
            _sized("selection_naive_over_indexed", size),
        )
    files = TINY.file_rules
    ratio(
        _sized("files_load_cpu_s", files),
        _sized("files_cloader_cpu_s", files),
        _sized("files_load_over_cloader", files),
    )
    ratio(
        _sized("files_dump_cpu_s", files),
        _sized("files_cdumper_cpu_s", files),
        _sized("files_dump_over_cdumper", files),
    )
    ratio(
        _sized("files_dump_cpu_s", files),
        _sized("files_pydumper_cpu_s", files),
        _sized("files_dump_over_pydumper", files),
    )
    prover = TINY.prover_rules
    ratio(
        _sized("prover_check_s", prover),
        _sized("prover_formulas_s", prover),
        _sized("prover_check_over_formulas", prover),
    )
    ratio("prover_split_ms_median", "prover_split_formula_ms_median", "prover_split_over_formula")
    ratio("learning_paper_ms_per_action", "learning_ms_per_action", "learning_paper_over_ours")
    assert results["learning_paper_ms_per_action"] == pytest.approx(13_000 / 46)
    assert results["learning_ms_per_action"] == pytest.approx(
        results["learning_total_s"] * 1e3 / results["learning_actions"]
    )


def test_the_frame_is_the_sum_of_its_stages(results):
    assert 0 < results["world_render_plus_perception_cpu_ms"] <= results["world_frame_cpu_ms"]
    stages = [results[f"world_{stage}_ms"] for stage in STAGES]
    assert results["world_frame_ms"] == pytest.approx(sum(stages))
    assert results["world_render_plus_perception_ms"] == pytest.approx(
        results["world_render_ms"] + results["world_perception_ms"]
    )


def test_limits_compare_each_figure_with_its_limit(results):
    limits = results["limits"]
    assert set(limits) == {key for key in LIMITS if key in results}
    assert {"prover_split_ms_median", "world_render_plus_perception_ms", "learning_ms_per_action"} <= set(limits)
    for key, limit in limits.items():
        assert limit["figure"] == results[key] and limit["limit"] == LIMITS[key]
        assert limit["met"] is (results[key] < LIMITS[key])
    assert limits_met({"prover_split_ms_median": 6.0})["prover_split_ms_median"]["met"] is False
    assert limits_met({"prover_split_ms_median": 4.0})["prover_split_ms_median"]["met"] is True


def test_the_machine_and_run_blocks(results):
    block = results["machine"]
    for key in ("cores", "python", "numpy", "opencv", "pymunk", "z3", "platform"):
        assert key in block
    assert isinstance(block["cores"], int) and block["cores"] >= 1
    assert block["opencv"] == cv2.__version__ and block["python"] == sys.version.split()[0]
    assert results["run"]["sizes"] == "tiny"
    assert results["run"]["seconds"] > 0 and results["run"]["cpu_seconds"] > 0
    sections = results["run"]["sections"]
    assert len(sections) == 9 and "planner" in sections
    assert sum(s["cpu_seconds"] for s in sections.values()) <= results["run"]["cpu_seconds"]
    assert machine()["cores"] == block["cores"]


def test_the_text_report_names_every_figure_and_limit(results):
    text = format_figures(results)
    for key in results:
        if key not in BLOCKS:
            assert key in text
    for key in results["limits"]:
        assert f"{key}" in text
    assert "limits (each figure must stay below its limit):" in text
    assert "µs" in text and "MiB" in text
    line = next(line for line in text.splitlines() if "engine_cycle_ms_median@10_rules" in line)
    assert line.split()[-1] == "ms"


def test_bench_is_a_registered_command():
    args = build_parser().parse_args(["bench", "--quick", "--json"])
    assert args.quick and args.json and callable(args.handler)


def test_demo_settings_are_the_demos():
    from sbl_engine.cli import demo

    assert (DEMO.preset, DEMO.goal, DEMO.goal_after, DEMO.max_actions) == (
        demo.PRESET,
        demo.GOAL,
        demo.GOAL_AFTER,
        demo.MAX_ACTIONS,
    )
    assert PAPER_MS_PER_ACTION == pytest.approx(282.6, abs=0.1)


def test_large_models_are_valid_and_other_rooms_need_their_features(rooms):
    assert len(rooms) >= 2
    for size in (10, 50, 120):
        rules = model_of(rooms, size)
        assert len(rules) >= min(size, 1)
        model = WorldModel(actions=model_for(rules).actions, rules=tuple(rules))
        ids = {rule.id for rule in model.rules}
        assert all(rule.complement is None or rule.complement in ids for rule in model.rules)
        for rule in rules:
            if "." in rule.id:
                room = rule.id.split(".")[0]
                assert any(feature.endswith(room) for feature in rule.conditions.features())
    first = {rule.id for rule in rooms[0]}
    assert {rule.id for rule in model_of(rooms, 10)} <= first
    assert len(model_of(rooms, 10)) < len(first)
    assert model_of(rooms, 50) == model_of(rooms, 50)


def test_the_prover_model_is_the_size_asked_and_proves():
    model = build_model(30)
    assert len(model.rules) == 30
    assert check_model(model) == []


def test_files_round_trip_and_ratios(rooms):
    figures = measure_files(model_for(model_of(rooms, 20)), repeats=1)
    assert figures["bytes"] > 0
    assert figures["load_over_cloader"] == pytest.approx(figures["load_cpu_s"] / figures["cloader_cpu_s"])


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(0, 1e6, allow_nan=False), min_size=1, max_size=30), st.floats(0.0, 1.0))
def test_percentile_is_a_member_between_min_and_max(values, fraction):
    value = percentile(values, fraction)
    assert value in values
    assert min(values) <= value <= max(values)
    assert percentile(values, 1.0) == max(values)
    assert percentile(values, fraction) <= percentile(values, min(1.0, fraction + 0.25))


def test_one_core_pins_and_restores():
    threads = cv2.getNumThreads()
    before = os.sched_getaffinity(0) if hasattr(os, "sched_getaffinity") else None
    with one_core() as cpu:
        assert cv2.getNumThreads() == 1
        if before is not None:
            assert os.sched_getaffinity(0) == {cpu}
    assert cv2.getNumThreads() == threads
    if before is not None:
        assert os.sched_getaffinity(0) == before


def test_the_world_benchmark_script_prints_json():
    script = ROOT / "benchmarks" / "bench_world.py"
    done = subprocess.run(
        [sys.executable, str(script), "--frames", "2", "--json"], capture_output=True, text=True, check=True
    )
    figures = json.loads(done.stdout)
    assert figures["frames"] == 2 and figures["total_ms"] > 0 and set(figures["stages"]) == set(STAGES)


def test_units_are_read_from_the_words_of_a_key():
    assert unit_of("engine_cycle_ms_p90@10_rules") == "ms"
    assert unit_of("selection_indexed_us@10_rules") == "µs"
    assert unit_of("models_learning_s") == "s"
    assert unit_of("memory_model_mib@10_rules") == "MiB"
    assert unit_of("memory_per_rule_bytes@10_rules") == "bytes"
    assert unit_of("selection_naive_over_indexed@10_rules") == "x"
    assert unit_of("engine_rules@10_rules") is None and unit_of("world_frames") is None


def test_goal_seeking_runs_set_the_learners_cost_beside_the_worlds(results):
    """Four runs, one a corner scene; the learner's cost is a positive multiple of the world's, and every
    search that found no plan is counted with its step's time and nodes."""
    assert results["goals_runs"] == 4 and 0 <= results["goals_reached_by_plan"] <= 4
    assert results["goals_world_ms_per_action_median"] > 0 and results["goals_learner_ms_per_action_median"] > 0
    assert results["goals_learner_over_world_p90"] >= results["goals_learner_over_world_median"] > 0
    assert 0 <= results["goals_searches_failed"] <= results["goals_searches"]
    if results["goals_searches_failed"]:
        assert results["goals_failed_search_step_ms_p90"] >= results["goals_failed_search_step_ms_median"] > 0
    assert {"goals_learner_over_world_median", "goals_failed_search_step_ms_median"} <= set(results["limits"])


def test_the_same_runs_from_a_grown_model_hold_its_other_rooms_rules(results):
    """The runs start from rules learned in another box, whose features never appear in this one."""
    assert results["goals_grown_rules"] > 0 and results["goals_grown_runs"] == results["goals_runs"]
    assert results["goals_grown_learner_ms_per_action_median"] > 0
