"""Probabilistic rules of one experiment become one rule of their joint outcomes."""

from __future__ import annotations

from dataclasses import replace

from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_engine.learner import RuleBranched
from sbl_engine.learner.cycle import Learner
from sbl_engine.learner.evidence import Experience
from sbl_engine.learner.joint import joint, partner
from sbl_engine.learner.memory import RuleMemory
from sbl_engine.prover import joint_identity
from sbl_engine.semantics import holds_on_pair
from sbl_rules import DEFAULT_PRIORITY, And, Branch, Condition, Not, Observation, Or, Prediction, Rule
from sbl_rules.strategies import observations, prediction_clauses, rules

PRESENT = Condition("RedWall", "%", 0)
NEAR = Observation({"RedWall": (7200, 160, 70)})
MID = Observation({"RedWall": (4800, 200, 70)})
FAR = Observation({"RedWall": (3600, 160, 70)})
GONE = Observation({})


def probabilistic(rule_id: str, first: Prediction, counts: tuple[int, int] = (1, 1)) -> Rule:
    branches = (Branch(first, counts[0]), Branch(Not(first), counts[1]))
    return Rule(rule_id, PRESENT, "TURN", Or(first, Not(first)), branches=branches, before_past=FAR, after_past=MID)


VANISHES = probabilistic("3", Prediction("RedWall", "~"))
MOVES_RIGHT = probabilistic("7", Prediction("RedWall", "x>"))


def test_two_rules_of_one_experiment_state_their_outcomes_together():
    instances = [(FAR, MID), (FAR, GONE), (NEAR, MID), (MID, FAR)]
    found = joint(MOVES_RIGHT, VANISHES, instances, max_branches=4)
    assert found is not None and found.id == "3" and found.conditions == PRESENT and found.action == "TURN"
    counted = {branch.prediction: branch.count for branch in found.branches}
    moved_on = And(Prediction("RedWall", "x>"), Not(Prediction("RedWall", "~")))
    assert counted[moved_on] == 2 and found.branches[0].prediction == moved_on
    assert joint_identity(MOVES_RIGHT, VANISHES, found).holds


def test_joint_outcomes_the_prover_rules_out_are_left_out():
    left = probabilistic("4", Prediction("RedWall", "x<"))
    found = joint(MOVES_RIGHT, left, [(FAR, MID), (MID, FAR), (FAR, FAR)], max_branches=4)
    assert found is not None and len(found.branches) == 3
    both = And(Prediction("RedWall", "x<"), Prediction("RedWall", "x>"))
    assert all(branch.prediction != both for branch in found.branches)


def test_more_joint_outcomes_than_a_rule_may_carry_are_not_joined():
    assert joint(MOVES_RIGHT, VANISHES, [(FAR, MID)], max_branches=3) is None


def test_the_partner_is_the_oldest_probabilistic_rule_of_the_same_conditions_and_action():
    other_action = replace(VANISHES, id="1", action="FORWARD")
    plain = Rule("2", PRESENT, "TURN", Prediction("RedWall", ">"))
    younger = replace(VANISHES, id="9")
    assert partner(MOVES_RIGHT, [other_action, plain, younger, VANISHES, MOVES_RIGHT]) == VANISHES
    assert partner(MOVES_RIGHT, [other_action, plain, MOVES_RIGHT]) is None


@st.composite
def experiments(draw: st.DrawFn) -> tuple[Rule, Rule, list[tuple[Observation, Observation]]]:
    base = draw(rules(rule_id="1"))
    first, second = draw(st.lists(prediction_clauses(max_leaves=2), min_size=2, max_size=2, unique=True))
    left = replace(base, predictions=Or(first, Not(first)), branches=(Branch(first), Branch(Not(first))))
    right = replace(
        base, id="2", predictions=Or(second, Not(second)), branches=(Branch(second, 2), Branch(Not(second)))
    )
    pairs = draw(st.lists(st.tuples(observations(), observations()), min_size=1, max_size=6))
    return left, right, pairs


@settings(max_examples=40, deadline=None)
@given(experiments())
def test_a_joint_rule_predicts_exactly_what_both_rules_predicted(experiment):
    left, right, instances = experiment
    found = joint(left, right, instances, max_branches=4)
    if found is None:
        return
    assert joint_identity(left, right, found).holds
    assert 2 <= len(found.branches) <= 4 and found.id == "1"
    for before, after in instances:
        both = holds_on_pair(left.predictions, before, after) and holds_on_pair(right.predictions, before, after)
        assert holds_on_pair(found.predictions, before, after) == both


def test_a_region_no_clause_divides_joins_the_probabilistic_rule_of_its_experiment():
    grows = Rule("5", PRESENT, "TURN", Prediction("RedWall", ">"), before_past=FAR, after_past=NEAR)
    memory = RuleMemory([VANISHES, grows])
    experience = Experience([(FAR, "TURN", NEAR), (FAR, "TURN", FAR)])
    learner = Learner(memory, DEFAULT_PRIORITY, next_rule_id=10, experience=experience, verify=True)
    outcome = learner.learn(1, FAR, "TURN", FAR, [grows])
    (branched,) = [event for event in outcome.events if isinstance(event, RuleBranched)]
    assert branched.removed == ("5",) and branched.rule.id == "3"
    (left,) = [rule for rule in memory.rules() if rule.action == "TURN"]
    assert left == branched.rule and len(left.branches) == 4
    grown = Rule("5", PRESENT, "TURN", Or(Prediction("RedWall", ">"), Prediction("RedWall", "<=")))
    assert joint_identity(VANISHES, grown, left).holds
