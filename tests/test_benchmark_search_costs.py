"""``benchmarks/search_costs.py``: every search of a goal run timed, the run itself unchanged."""

import argparse
import hashlib
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import sbl_engine.learner.agent as agent_module
from benchmarks.search_costs import measure, parse_runs
from sbl_engine.experiments.run import run_learning
from sbl_engine.planning import planner
from sbl_rules.io.formats import dumps_yaml


def test_runs_are_read_as_seed_and_corner_scene():
    assert parse_runs("3:red-blue,100:yellow-red") == [(3, "red-blue"), (100, "yellow-red")]
    for bad in ("3", "x:red-blue", "3:purple"):
        with pytest.raises(argparse.ArgumentTypeError):
            parse_runs(bad)


def test_timing_the_searches_changes_no_run_and_counts_each_search():
    report = measure([(100, "blue-green")], max_actions=66)
    plain = run_learning(preset="A", seed=100, max_actions=66, goal="blue-green", goal_after=60)
    assert report["runs"][0]["model"] == hashlib.sha256(dumps_yaml(plain.model()).encode()).hexdigest()[:16]
    assert report["searches"] >= 1 and 0 <= report["failed"] <= report["searches"]
    assert report["search_cpu_s"] > 0 and report["nodes"] >= report["searches"] - report["failed"]
    assert agent_module.search is planner.search
