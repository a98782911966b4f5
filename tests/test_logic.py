"""The SBL logic of eqs. 4-10 on the paper's own worked examples (section VI)."""

import pytest

from sbl_engine.logic import abstract, create_rule, needs_exploration, pair_parts, refine, split
from sbl_rules import And, Condition, ModelError, Not, Observation, Or, Prediction

SEEN = Observation({"RedWall": (100, 160, 70)})
RED = Condition("RedWall", "%")
FLOOR = Condition("WhiteFloor", "%")
CLOSE = Condition("RedWall", ">", 120)
INSTANCE = (SEEN, SEEN)


def rule_1():
    return create_rule("1", RED, "FORWARD", Prediction("RedWall", ">"), INSTANCE)


def rule_2():
    return create_rule("2", RED, "BACKWARD", Prediction("RedWall", "<"), INSTANCE)


def test_rule_1_splits_into_rules_1_and_3_when_the_floor_disappears():
    first, third = split(rule_1(), FLOOR, Prediction("WhiteFloor", "~"), "3", INSTANCE)
    assert first.conditions == And(RED, FLOOR)
    assert first.predictions == Or(Prediction("RedWall", ">"), Not(Prediction("WhiteFloor", "~")))
    assert third.conditions == And(RED, Not(FLOOR))
    assert third.predictions == And(Prediction("RedWall", "<="), Prediction("WhiteFloor", "~"))
    assert (first.complement, third.complement) == ("3", "1")
    assert first.before_past is SEEN and third.before_past is SEEN
    assert third.explore and not first.explore


def test_abstraction_of_rules_1_and_3_is_rule_5():
    first, third = split(rule_1(), FLOOR, Prediction("WhiteFloor", "~"), "3")
    for pair in ((first, third), (third, first)):
        rule_5 = abstract(*pair, "5")
        assert rule_5 is not None
        assert (rule_5.conditions, rule_5.action, rule_5.predictions) == (RED, "FORWARD", Prediction("WhiteFloor", "~"))
        assert rule_5.abstract and set(rule_5.sources) == {"1", "3"}


def test_rule_2_splits_into_rules_2_and_4_without_a_new_prediction():
    second, fourth = split(rule_2(), CLOSE, None, "4")
    assert second.conditions == And(RED, CLOSE)
    assert second.predictions == Prediction("RedWall", "<")
    assert fourth.conditions == And(RED, Not(CLOSE))
    assert fourth.predictions == Prediction("RedWall", ">=")
    assert abstract(second, fourth, "x") is None
    assert fourth.before_past is None


def test_refinement_of_rules_2_and_4_matches_the_paper():
    second, fourth = split(rule_2(), CLOSE, None, "4")
    refined_2, refined_4 = refine(second, fourth, FLOOR, INSTANCE)
    assert refined_2.conditions == And(RED, CLOSE, FLOOR)
    assert refined_4.conditions == And(RED, Not(And(CLOSE, FLOOR)))
    assert (refined_2.predictions, refined_4.predictions) == (second.predictions, fourth.predictions)
    assert refined_2.before_past is second.before_past and refined_4.before_past is SEEN


def test_refining_the_complement_side_keeps_predictions_with_their_rules():
    second, fourth = split(rule_2(), CLOSE, None, "4")
    range_low = Condition("Range", "<", 5)
    refined_4, refined_2 = refine(fourth, second, range_low)
    assert refined_4.conditions == And(RED, Not(CLOSE), range_low)
    assert refined_2.conditions == And(RED, Not(And(Not(CLOSE), range_low)))
    assert refined_4.predictions == fourth.predictions
    assert pair_parts(refined_4, refined_2) == (RED, And(Not(CLOSE), range_low))


def test_split_and_refine_refuse_the_wrong_rules():
    first, _third = split(rule_1(), FLOOR, None, "3")
    with pytest.raises(ModelError, match="never split"):
        split(first, CLOSE, None, "9")
    with pytest.raises(ModelError, match="not complementary"):
        refine(first, rule_2(), CLOSE)


def test_exploration_flag_reads_predictions_in_negation_normal_form():
    assert needs_exploration(And(Prediction("RedWall", "<="), Prediction("WhiteFloor", "~")))
    assert needs_exploration(Prediction("RedWall", "x!="))
    assert not needs_exploration(Not(Prediction("RedWall", "<=")))
    assert not needs_exploration(Prediction("RedWall", "y<"))
