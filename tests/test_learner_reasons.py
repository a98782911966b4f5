"""How reasons are chosen: the paper's candidates and its first, the switch, and creation of the next change."""

import subprocess
import sys
from typing import get_args

import pytest
from hypothesis import given, settings
from pydantic import ValidationError

from sbl_engine.learner import Agent
from sbl_engine.learner.creation import candidates
from sbl_engine.learner.cycle import Learner
from sbl_engine.learner.memory import RuleMemory
from sbl_engine.learner.splitting import SplitResult, split_on_surprise
from sbl_engine.learner.surprise import candidate_reasons, changes, reason
from sbl_engine.semantics import condition_holds
from sbl_engine.settings import LearnerSettings, Settings, parse_settings
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import DEFAULT_PRIORITY, Condition, Observation, Prediction, Rule
from sbl_rules.strategies import observations

REASONS = get_args(LearnerSettings.model_fields["reasons"].annotation)


def _wall(x: int, floor: bool) -> Observation:
    features = {"RedWall": (4000, x, 70)}
    if floor:
        features["WhiteFloor"] = (3000, 160, 200)
    return Observation(features)


@settings(max_examples=150, deadline=None)
@given(observations(), observations())
def test_every_candidate_holds_on_past_fails_on_current_and_the_papers_reason_comes_first(past, current):
    found = list(candidate_reasons(past, current, DEFAULT_PRIORITY, seen=(past, current)))
    for condition in found:
        assert condition_holds(condition, past) and not condition_holds(condition, current)
    assert (found[0] if found else None) == reason(past, current, DEFAULT_PRIORITY)


def test_without_experience_the_split_is_the_papers():
    past, current = _wall(200, floor=True), _wall(40, floor=False)
    rule = Rule("1", Condition("RedWall", "%"), "RIGHT", Prediction("RedWall", "x<"), before_past=past, after_past=past)
    result = split_on_surprise(rule, current, current, DEFAULT_PRIORITY, "2")
    assert isinstance(result, SplitResult)
    assert result.reason == reason(past, current, DEFAULT_PRIORITY) == Condition("WhiteFloor", "%")


def test_creation_offers_every_change_most_significant_first():
    before = Observation({"RedWall": (3600, 160, 70), "WhiteFloor": (3000, 160, 200)})
    after = Observation({"RedWall": (4800, 150, 70)})
    made = list(candidates("9", before, "FORWARD", after, DEFAULT_PRIORITY))
    assert [rule.predictions for rule in made] == list(changes(before, after, DEFAULT_PRIORITY))
    assert made[0].predictions == Prediction("WhiteFloor", "~")
    assert {str(rule.predictions) for rule in made} >= {"(RedWall, x<)", "(RedWall, >)"}


def test_a_flagged_rule_forces_the_creation_of_the_next_change_not_a_duplicate_of_itself():
    before = Observation({"RedWall": (3600, 160, 70), "WhiteFloor": (3000, 160, 200)})
    after = Observation({"RedWall": (4800, 160, 70)})
    flagged = Rule("1", Condition("WhiteFloor", "%"), "FORWARD", Prediction("WhiteFloor", "~"), explore=True)
    memory = RuleMemory([flagged])
    learner = Learner(memory, DEFAULT_PRIORITY, next_rule_id=2)
    learner.learn(0, before, "FORWARD", after, memory.select("FORWARD", before))
    created = [rule for rule in memory if rule.id != "1"]
    assert [str(rule.predictions) for rule in created] == ["(RedWall, >)"]


def test_the_switch_chooses_the_papers_reasons_or_the_consistent_ones_each_deterministic():
    models = {}
    for reasons in REASONS:
        lives = []
        for _ in range(2):
            agent = Agent(SymbolicWorld(pose=(1, 3, 0)), seed=3, settings=Settings.of(reasons=reasons))
            agent.run(150)
            lives.append(agent.to_model())
        assert lives[0] == lives[1]
        models[reasons] = lives[0]
    assert models["evidence"].rules != models["first"].rules


def test_the_choices_are_the_settings_and_a_bad_one_exits_2(tmp_path):
    assert set(REASONS) == {"evidence", "first"} and Settings().learner.reasons == "evidence"
    assert Agent(SymbolicWorld(pose=(1, 3, 0)), seed=3).settings.learner.reasons == "evidence"
    assert parse_settings("learner:\n  reasons: first\n").learner.reasons == "first"
    assert parse_settings("planner:\n  budget: 9\n").learner.reasons == "evidence"
    with pytest.raises(ValidationError, match="reasons"):
        Settings.of(reasons="last")
    for bad in ("last", "separating"):
        path = tmp_path / f"{bad}.yaml"
        path.write_text(f"learner:\n  reasons: {bad}\n")
        result = subprocess.run(
            [sys.executable, "-m", "sbl_engine.cli", "learn", "--settings", str(path), "--max-actions", "1"],
            capture_output=True,
            text=True,
        )
        assert result.returncode == 2
        assert "learner.reasons" in result.stderr and "Traceback" not in result.stderr
