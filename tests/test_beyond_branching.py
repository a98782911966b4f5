"""Probabilistic branching (section VIII): rules with alternative predictions and their counts."""

from __future__ import annotations

import contextlib
import io
import json
import random
from dataclasses import replace

import jsonschema
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from paper import PAPER_LEARNER
from pydantic import ValidationError

from sbl_engine.cli import main
from sbl_engine.experiments.run import run_learning
from sbl_engine.learner import (
    Agent,
    Branching,
    GoalReached,
    PlanAbandoned,
    PredictionSucceeded,
    RuleBranched,
    Surprise,
    SurpriseUnexplained,
)
from sbl_engine.learner.branching import add_branch, count_outcome, held_branch, make_probabilistic, new_branch
from sbl_engine.learner.surprise import DEFAULT_PRIORITY
from sbl_engine.logic import refine, split
from sbl_engine.planning.goals import GoalCondition
from sbl_engine.planning.prediction import alternatives, forecast
from sbl_engine.prover import implies
from sbl_engine.prover.theorems import (
    branch_identity,
    branches_identity,
    check_model,
    pair_identity,
    refinement_identity,
    split_identity,
)
from sbl_engine.reporting.console import format_event
from sbl_engine.reporting.trace import event_record
from sbl_engine.semantics import holds_on_pair
from sbl_engine.settings import Settings
from sbl_rules import (
    And,
    Branch,
    Condition,
    ModelError,
    ModelFileError,
    NotationError,
    Observation,
    Or,
    Prediction,
    Rule,
    WorldModel,
    format_rule,
    parse_rule,
)
from sbl_rules.io.dot import dumps_dot
from sbl_rules.io.formats import dumps, loads
from sbl_rules.io.schema import world_model_schema
from sbl_rules.strategies import (
    complementary_pairs,
    condition_clauses,
    observations,
    probabilistic,
    probabilistic_rules,
    probabilistic_world_models,
    rules,
)

FAST = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
PROVED = settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
PAPER = PAPER_LEARNER
"""The paper's learner and robot, which branching was made for: the first difference as the reason, every
action drawn alike, no step towards the nearest forecast, a plan step judged by its forecast, a goal reached
when first seen, forecasts from each rule's last success in up to four combinations."""
TEXT = "Rule 4 ~ 5: (RedWall, %, 0) → FORWARD → (RedWall, >) [7] | (RedWall, <=) AND (WhiteFloor, ~) [3]"


# The model: a probabilistic rule predicts the disjunction of its branches


def test_a_probabilistic_rule_predicts_the_disjunction_of_its_branches():
    rule = parse_rule(TEXT)
    grow, stop = Prediction("RedWall", ">"), And(Prediction("RedWall", "<="), Prediction("WhiteFloor", "~"))
    assert rule.branches == (Branch(grow, 7), Branch(stop, 3))
    assert rule.predictions == Or(grow, stop)
    assert rule.base_predictions == grow
    assert rule.branch_trials == 10
    assert rule.frequencies() == (0.7, 0.3)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"predictions": Prediction("RedWall", ">")}, "disjunction of the branches"),
        ({"branches": (Branch(Prediction("RedWall", ">"), 7),)}, "at least 2 branches"),
        ({"abstract": True, "complement": None}, "abstract rule has no branches"),
    ],
)
def test_a_rule_whose_branches_disagree_with_it_is_refused(change, message):
    with pytest.raises(ModelError, match=message):
        replace(parse_rule(TEXT), **change)


def test_a_branch_counts_at_least_one_outcome():
    with pytest.raises(ModelError, match="positive integer"):
        Branch(Prediction("RedWall", ">"), 0)
    with pytest.raises(NotationError, match="same"):
        parse_rule("Rule 1: (A, %, 0) → GO → (A, >) [1] | (A, >) [2]")


@FAST
@given(probabilistic_rules())
def test_branch_frequencies_sum_to_one_and_counts_to_the_trials(rule):
    assert rule.branch_trials == sum(branch.count for branch in rule.branches) >= len(rule.branches)
    assert sum(rule.frequencies()) == pytest.approx(1.0)
    assert rule.predictions == Or(*(branch.prediction for branch in rule.branches))


# Notation and files


@FAST
@given(probabilistic_rules(with_instance=False))
def test_probabilistic_rules_round_trip_through_the_notation(rule):
    text = format_rule(rule)
    assert " | " in text
    assert parse_rule(text) == rule
    assert format_rule(parse_rule(text)) == text


@pytest.mark.parametrize(
    ("text", "column"),
    [
        ("Rule 1: (A, %, 0) → GO → (A, >) [0] | (A, <) [2]", 34),
        ("Rule 1: (A, %, 0) → GO → (A, >) [1] | (A, <) [two]", 47),
        ("Rule 1: (A, %, 0) → GO → (A, >) [1.5] | (A, <) [2]", 34),
    ],
)
def test_a_bad_branch_count_is_located(text, column):
    with pytest.raises(NotationError) as caught:
        parse_rule(text, source="m.sbl")
    problem = caught.value.problems[0]
    assert (problem.source, problem.line, problem.column) == ("m.sbl", 1, column)
    assert "positive integer" in problem.message


@FAST
@given(probabilistic_world_models(max_rules=4), st.sampled_from(("yaml", "json", "sbl")))
def test_models_with_probabilistic_rules_round_trip_through_every_format(model, format):
    text = dumps(model, format)
    assert loads(text, format) == model
    assert dumps(loads(text, format), format) == text


def test_the_branches_field_is_written_only_for_a_probabilistic_rule_and_is_in_the_schema():
    plain = Rule("1", Condition("A", "%"), "GO", Prediction("A", ">"))
    assert "branches" not in dumps(WorldModel(actions=("GO",), rules=(plain,)), "json")
    model = WorldModel(actions=("FORWARD",), rules=(parse_rule(TEXT.replace(" ~ 5", "")),))
    data = json.loads(dumps(model, "json"))
    assert data["rules"][0]["branches"] == [
        {"then": "(RedWall, >)", "count": 7},
        {"then": "(RedWall, <=) AND (WhiteFloor, ~)", "count": 3},
    ]
    jsonschema.validate(data, world_model_schema())
    data["rules"][0]["branches"][0]["count"] = 0
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(data, world_model_schema())


def test_a_file_whose_then_is_not_the_disjunction_of_its_branches_is_located():
    model = WorldModel(actions=("FORWARD",), rules=(parse_rule(TEXT.replace(" ~ 5", "")),))
    text = dumps(model, "yaml").replace("then: (RedWall, <=) AND (WhiteFloor, ~) OR (RedWall, >)", "then: (A, >)")
    with pytest.raises(ModelFileError, match=r"m.yaml:12:7: .*disjunction of the branches"):
        loads(text, "yaml", source="m.yaml")


# The learner's laws


@FAST
@given(probabilistic_rules(), observations(), observations())
def test_an_outcome_is_counted_once_on_the_first_branch_that_held(rule, before, after):
    counted = count_outcome(rule, before, after)
    index = held_branch(rule, before, after)
    assert counted.branch_trials == rule.branch_trials + (index is not None)
    assert (index is not None) == holds_on_pair(rule.predictions, before, after)
    if index is not None:
        assert holds_on_pair(rule.branches[index].prediction, before, after)
        assert counted.branches[index].count == rule.branches[index].count + 1
        assert all(not holds_on_pair(b.prediction, before, after) for b in rule.branches[:index])


@PROVED
@given(rules(with_instance=True), observations(), observations())
def test_becoming_probabilistic_keeps_the_old_prediction_and_describes_the_outcome(rule, before, after):
    branched = make_probabilistic(rule, before, after, DEFAULT_PRIORITY)
    if branched is None:
        return
    assert branched.base_predictions == rule.predictions
    assert branched.branch_trials == 2
    assert holds_on_pair(branched.branches[-1].prediction, before, after)
    assert holds_on_pair(branched.predictions, branched.before_past, branched.after_past)
    assert implies(rule.predictions, branched.predictions).holds
    assert branch_identity(rule, branched).holds


@PROVED
@given(probabilistic_rules(with_instance=True), observations(), observations())
def test_a_surprise_adds_a_branch_that_the_outcome_satisfies(rule, before, after):
    if holds_on_pair(rule.predictions, before, after):
        return
    grown = add_branch(rule, before, after, DEFAULT_PRIORITY, max_branches=8)
    if grown is None:
        assert new_branch(rule, before, after, DEFAULT_PRIORITY) is None
        return
    assert grown.branches[:-1] == rule.branches
    assert grown.branch_trials == rule.branch_trials + 1
    assert holds_on_pair(grown.predictions, before, after)
    assert branch_identity(rule, grown).holds
    assert add_branch(rule, before, after, DEFAULT_PRIORITY, max_branches=len(rule.branches)) is None


# The prover's identities, restated on the first branch


@PROVED
@given(complementary_pairs(), st.data())
def test_a_pair_whose_rule_became_probabilistic_still_proves(pair, data):
    first, second = pair
    branched = data.draw(probabilistic(first))
    assert pair_identity(branched, second).holds
    assert pair_identity(branched, data.draw(probabilistic(second))).holds
    assert branches_identity(branched).holds


@PROVED
@given(complementary_pairs(), condition_clauses(max_leaves=2), st.data())
def test_refining_a_pair_with_a_probabilistic_rule_keeps_its_branches_and_proves(pair, reason, data):
    first, second = pair
    branched = data.draw(probabilistic(second))
    specialised, generalised = refine(first, branched, reason)
    assert generalised.branches == branched.branches
    assert refinement_identity((first, branched), (specialised, generalised)).holds
    failed, other = refine(branched, first, reason)
    assert failed.branches == branched.branches
    assert refinement_identity((branched, first), (failed, other)).holds


@PROVED
@given(probabilistic_rules(), condition_clauses(max_leaves=2))
def test_splitting_on_the_disjunction_of_the_branches_proves(rule, reason):
    as_disjunction = replace(rule, branches=(), complement=None)
    first, second = split(as_disjunction, reason, None, f"{rule.id}0")
    assert split_identity(as_disjunction, first, second).holds


def test_the_prover_refutes_a_rule_that_predicts_more_than_its_branches():
    rule = parse_rule(TEXT.replace(" ~ 5", ""))
    tampered = Rule.__new__(Rule)
    for name in Rule.__slots__:
        object.__setattr__(tampered, name, getattr(rule, name))
    object.__setattr__(tampered, "predictions", Or(rule.predictions, Prediction("BlueWall", "%")))
    verdict = branches_identity(tampered)
    assert not verdict.holds and "not the disjunction of its branches" in verdict.message
    assert verdict.counterexample is not None
    assert [v.theorem for v in check_model(WorldModel(rules=(tampered,)))] == ["branches_identity"]


def test_branch_identity_refutes_a_branch_that_drops_the_old_prediction():
    old = Rule("1", Condition("A", "%"), "GO", Prediction("A", ">"))
    wrong = Rule(
        "1",
        Condition("A", "%"),
        "GO",
        Or(Prediction("A", "<"), Prediction("A", "=")),
        branches=(Branch(Prediction("A", "<"), 1), Branch(Prediction("A", "="), 1)),
    )
    verdict = branch_identity(old, wrong)
    assert not verdict.holds and "lost its first branch" in verdict.message


# The planner: the most likely branch first


def test_the_planner_counts_on_the_most_likely_branch():
    seen = Observation({"RedWall": (3600, 160, 70)}), Observation({"RedWall": (4800, 160, 70)})
    rule = replace(parse_rule(TEXT.replace(" ~ 5", "")), before_past=seen[0], after_past=seen[1])
    assert alternatives(rule, seen)[0] == [Prediction("RedWall", ">")]
    assert forecast(seen[0], [rule]).feature("RedWall") == (4800, 160, 70)
    flipped = replace(rule, branches=(Branch(rule.branches[0].prediction, 1), rule.branches[1]))
    first = alternatives(flipped, seen)[0]
    assert set(first) == {Prediction("RedWall", "<="), Prediction("WhiteFloor", "~")}


# End to end: a world the sensors cannot disambiguate


class Coin:
    """One action, TOSS; the coin shows (``Coin`` present) or not, at random: nothing tells which."""

    actions = ("TOSS", "WAIT")

    def __init__(self, seed: int) -> None:
        self._random = random.Random(seed)
        self._heads = False

    def observe(self) -> Observation:
        return Observation({"Coin": (100, 160, 70)} if self._heads else {}, {})

    def perform(self, action: str) -> None:
        if action == "TOSS":
            self._heads = self._random.random() < 0.7


def live(branching: bool, actions: int = 150, **fields: object) -> tuple[Agent, list]:
    """The paper's learner (:data:`PAPER`) on the coin, with the branching switch on or off; ``fields`` change
    other settings."""
    agent = Agent(Coin(5), seed=1, exploration="random", settings=PAPER.replace(branching=branching, **fields))
    events: list = []
    agent.subscribe(events.append)
    agent.run(actions)
    return agent, events


def test_without_branching_the_coin_gives_unexplained_surprises_and_with_it_frequencies():
    _, off = live(False)
    assert any(isinstance(event, SurpriseUnexplained) for event in off)
    assert not any(isinstance(event, RuleBranched) for event in off)
    agent, on = live(True, verify=True)
    probabilistic_rules_ = [rule for rule in agent.rules if rule.branches]
    assert probabilistic_rules_
    assert check_model(agent.to_model()) == []
    for rule in probabilistic_rules_:
        assert sum(rule.frequencies()) == pytest.approx(1.0)
        assert rule.branch_trials == _outcomes_since_branching(on, rule.id)
    surprises = sum(isinstance(event, Surprise) for event in on)
    assert surprises < sum(isinstance(event, Surprise) for event in off)


def _outcomes_since_branching(events: list, rule_id: str) -> int:
    """Two at branching (its last success and that outcome), then one a validation."""
    trials = 0
    for event in events:
        if isinstance(event, RuleBranched) and event.rule.id == rule_id:
            trials = 2 if event.new else trials + 1
        elif trials and isinstance(event, PredictionSucceeded) and event.rule_id == rule_id:
            trials += 1
    return trials


def test_a_plan_through_a_probabilistic_step_is_replanned_not_avoided():
    agent, _ = live(True, actions=80)
    by_plan = diverged = 0
    for _ in range(8):
        while agent.observation.feature("Coin") is not None:
            agent.step()
        agent.set_goal(GoalCondition(Condition("Coin", "%")))
        for _ in range(12):
            events = agent.step()
            by_plan += sum(isinstance(event, GoalReached) and event.by_plan for event in events)
            diverged += sum(isinstance(event, PlanAbandoned) and event.reason == "diverged" for event in events)
            assert agent.state().failed_transitions == ()
            if agent.goal is None:
                break
    assert by_plan == 8
    assert diverged > 0


def test_a_checkpointed_branching_run_resumes_byte_identical():
    agent, _ = live(True, actions=120)
    whole = dumps(agent.to_model(), "yaml")
    coin = Coin(5)
    switched = PAPER.replace(branching=True)
    first = Agent(coin, seed=1, exploration="random", settings=switched)
    first.run(60)
    saved = loads(dumps(first.to_model(), "sbl"), "sbl")
    assert any(rule.branches for rule in saved.rules)
    with pytest.raises(ModelError, match=r"beyond\.branching"):
        Agent.resume(saved, environment=coin, exploration="random", settings=PAPER)
    resumed = Agent.resume(saved, environment=coin, exploration="random")
    assert resumed.settings == switched
    resumed.run(60)
    assert dumps(resumed.to_model(), "yaml") == whole
    given = Agent.resume(loads(dumps(first.to_model(), "sbl"), "sbl"), environment=Coin(5), settings=switched)
    assert given.settings == switched


def test_the_default_learner_makes_the_coin_probabilistic_without_the_switch():
    agent, events = live(False, reasons="evidence", verify=True)
    assert [rule for rule in agent.rules if rule.branches]
    assert not any(isinstance(event, SurpriseUnexplained) for event in events)
    assert check_model(agent.to_model()) == []


def test_switched_off_the_learner_is_the_papers():
    agent, events = live(False, actions=120)
    default = Agent(Coin(5), seed=1, exploration="random", settings=PAPER)
    default.run(120)
    assert dumps(default.to_model(), "yaml") == dumps(agent.to_model(), "yaml")
    assert not any(rule.branches for rule in agent.rules)
    assert not any(isinstance(event, RuleBranched) for event in events)


def test_a_short_robot_run_in_set_g_with_branching_proves_and_learns_probabilistic_rules():
    result = run_learning("box", "G", 0, 160, settings=Settings.of(branching=True))
    model = result.model()
    assert any(rule.branches for rule in model.rules)
    assert check_model(model) == []
    assert loads(dumps(model, "sbl"), "sbl") == model


def _branching_file(tmp_path) -> str:
    path = tmp_path / "branching.yaml"
    path.write_text("beyond:\n  branching: true\n", encoding="utf-8")
    return str(path)


def test_sbl_learn_takes_branching_and_keeps_its_json_contract(tmp_path):
    out = tmp_path / "g.yaml"
    lines = []
    for flags in ((), ("--settings", _branching_file(tmp_path))):
        buffer = io.StringIO()
        with contextlib.redirect_stdout(buffer):
            status = main(["learn", "--preset", "G", "--max-actions", "30", "--json", "--out", str(out), *flags])
        assert status == 0
        lines.append(json.loads(buffer.getvalue().splitlines()[-1]))
    assert lines[0].keys() == lines[1].keys()


def test_the_console_and_the_trace_tell_a_branching():
    rule = parse_rule(TEXT.replace(" ~ 5", ""))
    event = RuleBranched(7, rule, rule.branches[-1].prediction, True)
    line = format_event(event)
    assert line.startswith("Rule 4 became probabilistic") and "[7] | " in line
    record = event_record(event)
    assert record["event"] == "RuleBranched" and record["branch"] == "(RedWall, <=) AND (WhiteFloor, ~)"
    dot = dumps_dot(WorldModel(actions=("FORWARD",), rules=(rule,)))
    assert "(RedWall, >) [7] | (RedWall, <=) AND (WhiteFloor, ~) [3]" in dot


def test_branching_settings_are_checked():
    with pytest.raises(ModelError):
        Branching(max_branches=1)
    with pytest.raises(ValidationError, match="max_branches"):
        Settings.of(branching=True, max_branches=1)


def test_sbl_learn_with_branching_resumed_from_a_checkpoint_ends_byte_identical(tmp_path):
    whole, part = tmp_path / "whole.yaml", tmp_path / "part.yaml"
    switched = _branching_file(tmp_path)
    command = ["learn", "--preset", "G", "--seed", "2", "--settings", switched, "--json"]
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()) as errors:
        assert main([*command, "--max-actions", "120", "--out", str(whole)]) == 0
        assert main([*command, "--max-actions", "70", "--out", str(part)]) == 0
        assert any(rule.branches for rule in loads(part.read_text(encoding="utf-8"), "yaml").rules)
        other = tmp_path / "other.yaml"
        other.write_text("beyond:\n  branching: false\n", encoding="utf-8")
        resumed = ["learn", "--resume", str(part), "--json", "--out", str(part)]
        assert main([*resumed, "--max-actions", "120", "--settings", str(other)]) == 2
        assert "beyond.branching" in errors.getvalue()
        assert main([*resumed, "--max-actions", "95"]) == 0
        assert main([*command, "--max-actions", "120", "--resume", str(part), "--out", str(part)]) == 0
    assert part.read_bytes() == whole.read_bytes()
