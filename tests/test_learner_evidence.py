"""Evidence for a reason, and creation of the next change (docs/algorithm.md)."""

import subprocess
import sys

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_engine.learner import Agent
from sbl_engine.learner.agent import REASONS
from sbl_engine.learner.branching import inseparable
from sbl_engine.learner.creation import candidates
from sbl_engine.learner.cycle import Learner
from sbl_engine.learner.evidence import Experience, supported_reason
from sbl_engine.learner.memory import RuleMemory
from sbl_engine.learner.surprise import EXACT, candidate_reasons, changes, reason
from sbl_engine.semantics import condition_holds
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import DEFAULT_PRIORITY, Condition, ModelError, Observation, Prediction, Rule
from sbl_rules.strategies import observations


def _wall(x: int, floor: bool) -> Observation:
    features = {"RedWall": (4000, x, 70)}
    if floor:
        features["WhiteFloor"] = (3000, 160, 200)
    return Observation(features)


def _turn_right(before: Observation) -> Observation:
    """The red wall moves left by 40 px, unless it is left of x = 100, where it stays (the view's edge)."""
    x = before.features["RedWall"].x
    return Observation({**before.features, "RedWall": (4000, x - 40 if x >= 100 else x, 70)})


MOVES_LEFT = Rule(
    "1",
    Condition("RedWall", "%"),
    "RIGHT",
    Prediction("RedWall", "x<"),
    before_past=_wall(200, floor=True),
    after_past=_turn_right(_wall(200, floor=True)),
)


@settings(max_examples=150, deadline=None)
@given(observations(), observations())
def test_every_candidate_holds_on_past_fails_on_current_and_the_papers_reason_comes_first(past, current):
    found = list(candidate_reasons(past, current, DEFAULT_PRIORITY, seen=(past, current)))
    for condition in found:
        assert condition_holds(condition, past) and not condition_holds(condition, current)
    assert (found[0] if found else None) == reason(past, current, DEFAULT_PRIORITY)


def test_without_experience_the_reason_is_the_papers():
    past, current = _wall(200, floor=True), _wall(40, floor=False)
    chosen = supported_reason(MOVES_LEFT, past, current, DEFAULT_PRIORITY, EXACT, None)
    assert chosen == reason(past, current, DEFAULT_PRIORITY) == Condition("WhiteFloor", "%")


def test_experience_chooses_the_reason_that_separates_successes_from_failures():
    """The floor comes and goes by chance; what decides is where the wall is."""
    experience = Experience()
    for x, floor in [(220, False), (180, True), (45, True), (260, True), (50, False), (150, False), (30, True)]:
        before = _wall(x, floor)
        experience.record(before, "RIGHT", _turn_right(before))
    past, current = _wall(200, floor=True), _wall(60, floor=False)
    chosen = supported_reason(MOVES_LEFT, past, current, DEFAULT_PRIORITY, EXACT, experience)
    assert chosen is not None and chosen.feature == "RedWall" and chosen.op.symbol == "x>"
    for x, floor in [(220, False), (180, True), (260, True), (150, False)]:
        assert condition_holds(chosen, _wall(x, floor))
    for x, floor in [(45, True), (50, False), (30, True)]:
        assert not condition_holds(chosen, _wall(x, floor))


def test_experience_remembers_only_its_capacity_oldest_first_forgotten():
    experience = Experience(capacity=3)
    for x in range(5):
        experience.record(_wall(x, True), "RIGHT", _wall(x, False))
    assert [before.features["RedWall"].x for before, _, _ in experience] == [2, 3, 4]
    assert len(experience.region(MOVES_LEFT)) == 3
    assert experience.region(Rule("2", Condition("RedWall", "%"), "LEFT", Prediction("RedWall", "x>"))) == []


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


def test_the_switch_chooses_the_papers_reasons_or_the_supported_ones_each_deterministic():
    models = {}
    for reasons in REASONS:
        lives = []
        for _ in range(2):
            agent = Agent(SymbolicWorld(pose=(1, 3, 0)), seed=3, reasons=reasons)
            agent.run(150)
            lives.append(agent.to_model())
        assert lives[0] == lives[1]
        models[reasons] = lives[0]
    assert models["evidence"].rules != models["first"].rules
    assert models["separating"].rules != models["evidence"].rules


# Separation: a surprise that no remembered reason separates is left unexplained


def _instance(x: int, moved: bool) -> tuple[Observation, Observation]:
    before = _wall(x, floor=True)
    return before, _turn_right(before) if moved else before


def _experience(instances: list[tuple[int, bool]]) -> Experience:
    experience = Experience()
    for x, moved in instances:
        before, after = _instance(x, moved)
        experience.record(before, "RIGHT", after)
    return experience


SURPRISED_AT = _instance(170, moved=False)
"""At x = 170 the red wall does not move: MOVES_LEFT is surprised."""


def _surprised(instances: list[tuple[int, bool]], separation: int | None) -> tuple[Learner, list[str]]:
    """A learner that remembers ``instances`` of RIGHT, then meets :data:`SURPRISED_AT`."""
    memory = RuleMemory([MOVES_LEFT])
    learner = Learner(
        memory, DEFAULT_PRIORITY, next_rule_id=2, experience=_experience(instances), separation=separation
    )
    before, after = SURPRISED_AT
    outcome = learner.learn(0, before, "RIGHT", after, memory.select("RIGHT", before))
    return learner, [type(event).__name__ for event in outcome.events]


MIXED = [(150, True), (180, True), (200, True), (220, True), (260, True)]
"""Successes on both sides of x = 170: nothing tells the surprise apart but ``(RedWall, x!=, 170)``."""


def test_a_surprise_no_reason_separates_is_left_unexplained_only_with_separation():
    learner, events = _surprised(MIXED, separation=5)
    assert events == ["Surprise", "SurpriseUnexplained"]
    assert list(learner.memory) == [MOVES_LEFT]
    assert learner.counts["unexplained"] == 1 and learner.counts["splits"] == 0
    learner, events = _surprised(MIXED, separation=None)
    assert events[:2] == ["Surprise", "RuleSplit"]
    assert learner.memory.get("1").conditions != MOVES_LEFT.conditions


def test_a_reason_that_separates_still_splits_and_too_little_evidence_splits_as_the_paper_does():
    separable = [(40, False), (60, False), (80, False), (230, True), (260, True), (290, True), (300, True)]
    for instances in (separable, MIXED[:3]):
        learner, events = _surprised(instances, separation=5)
        assert events[:2] == ["Surprise", "RuleSplit"]
        assert learner.counts["splits"] == 1


def test_separation_needs_at_least_one_instance():
    with pytest.raises(ModelError, match="separation"):
        Learner(RuleMemory(), DEFAULT_PRIORITY, separation=0)


@settings(max_examples=80, deadline=None)
@given(st.lists(st.tuples(st.integers(20, 320), st.booleans()), max_size=12), st.integers(1, 8))
def test_with_separation_a_surprise_splits_as_without_or_is_inseparable_and_changes_nothing(instances, least):
    learner, events = _surprised(instances, separation=least)
    plain, plain_events = _surprised(instances, separation=None)
    if events == plain_events:
        assert list(learner.memory) == list(plain.memory)
        return
    assert events == ["Surprise", "SurpriseUnexplained"] and plain_events[1] == "RuleSplit"
    assert list(learner.memory) == [MOVES_LEFT]
    assert inseparable(MOVES_LEFT, SURPRISED_AT[0], DEFAULT_PRIORITY, EXACT, _experience(instances), least)


def test_the_choices_of_the_cli_are_the_agents_and_a_bad_one_exits_2():
    import argparse

    from sbl_engine.cli.arguments import REASONS as CLI_REASONS
    from sbl_engine.cli.learn import register

    assert set(CLI_REASONS) == set(REASONS) and CLI_REASONS[0] == "evidence"
    with pytest.raises(ModelError, match="reasons"):
        Agent(SymbolicWorld(pose=(1, 3, 0)), seed=3, reasons="last")
    parser = argparse.ArgumentParser()
    register(parser.add_subparsers())
    assert parser.parse_args(["learn"]).reasons == "evidence"
    assert parser.parse_args(["learn", "--reasons", "separating"]).reasons == "separating"
    result = subprocess.run(
        [sys.executable, "-m", "sbl_engine.cli", "plan", "--model", "m.yaml", "--reasons", "last"],
        capture_output=True,
        text=True,
    )
    assert result.returncode == 2
    assert "--reasons" in result.stderr and "Traceback" not in result.stderr
