"""Rule creation, validation, splitting, refinement and abstraction on instances, checked by the prover."""

from hypothesis import HealthCheck, assume, given, settings

from sbl_engine.learner.abstraction import abstract_pair
from sbl_engine.learner.creation import create, prerequisite
from sbl_engine.learner.refinement import refine_on_surprise
from sbl_engine.learner.splitting import new_predictions, split_on_surprise
from sbl_engine.learner.surprise import Significance
from sbl_engine.learner.validation import noticeably_holds, record_success, validate
from sbl_engine.prover.theorems import abstraction_identity, refinement_identity, split_identity
from sbl_engine.semantics import holds, holds_on_pair
from sbl_rules import DEFAULT_PRIORITY, And, Condition, Not, Observation, Or, Prediction, Rule
from sbl_rules.strategies import SENSORS, observations, predictions

FAR = Observation({"RedWall": (4800, 160, 70), "WhiteFloor": (3000, 160, 200)}, {"Range": 30})
NEAR = Observation({"RedWall": (6000, 160, 70), "WhiteFloor": (3000, 160, 200)}, {"Range": 20})
FULL = Observation({"RedWall": (7200, 160, 70)}, {"Range": 10})
TOUCH = Observation({"RedWall": (7200, 160, 70)}, {"Range": 0})
RED, FLOOR = Condition("RedWall", "%"), Condition("WhiteFloor", "%")


def test_creation_records_the_change_its_prerequisite_and_the_instance():
    rule = create("1", FAR, "FORWARD", NEAR, DEFAULT_PRIORITY)
    assert (rule.conditions, rule.action, rule.predictions) == (RED, "FORWARD", Prediction("RedWall", ">"))
    assert (rule.before_past, rule.after_past) == (FAR, NEAR)
    assert not rule.explore and rule.complement is None


def test_creation_of_an_appearance_requires_the_absence_before():
    facing_red, facing_blue = Observation({"RedWall": (3600, 160, 70)}), Observation({"BlueWall": (3600, 160, 70)})
    rule = create("1", facing_red, "RIGHT", facing_blue, DEFAULT_PRIORITY)
    assert rule.conditions == Condition("BlueWall", "~")
    assert rule.predictions == Prediction("BlueWall", "%")
    assert rule.explore
    assert prerequisite("RedWall", facing_red) == RED


def test_no_change_creates_no_rule():
    assert create("1", FULL, "FORWARD", FULL, DEFAULT_PRIORITY) is None


def test_validation_and_the_last_success():
    rule = create("1", FAR, "FORWARD", NEAR, DEFAULT_PRIORITY)
    assert validate(rule, NEAR, FULL)
    assert not validate(rule, FULL, TOUCH)
    updated = record_success(rule, NEAR, FULL)
    assert (updated.before_past, updated.after_past) == (NEAR, FULL)
    assert updated.conditions is rule.conditions


def test_splitting_rule_1_when_the_floor_disappears():
    rule = record_success(create("1", FAR, "FORWARD", NEAR, DEFAULT_PRIORITY), NEAR, FULL)
    result = split_on_surprise(rule, FULL, TOUCH, DEFAULT_PRIORITY, "3")
    assert result.reason == FLOOR
    assert result.new_predictions == Prediction("WhiteFloor", "~")
    assert result.first.conditions == And(RED, FLOOR)
    assert result.first.predictions == Or(Prediction("RedWall", ">"), Not(Prediction("WhiteFloor", "~")))
    assert result.second.conditions == And(RED, Not(FLOOR))
    assert result.second.predictions == And(Prediction("RedWall", "<="), Prediction("WhiteFloor", "~"))
    assert (result.first.before_past, result.second.before_past) == (NEAR, FULL)
    assert split_identity(rule, result.first, result.second, sensors=["Range"]).holds


def test_no_new_prediction_when_the_reason_names_a_predicted_feature():
    farther = Observation({"RedWall": (3600, 160, 70), "WhiteFloor": (3000, 160, 200)}, {"Range": 30})
    rule = create("2", FAR, "BACKWARD", farther, DEFAULT_PRIORITY)
    assert rule.predictions == Prediction("RedWall", "<")
    assert new_predictions(Condition("RedWall", ">", 5), rule, FAR, FAR, DEFAULT_PRIORITY) is None


def test_splitting_needs_a_last_success_and_a_difference():
    bare = Rule("1", RED, "FORWARD", Prediction("RedWall", ">"))
    assert split_on_surprise(bare, FULL, TOUCH, DEFAULT_PRIORITY, "2") is None
    same = record_success(bare, FULL, FULL)
    assert split_on_surprise(same, FULL, TOUCH, DEFAULT_PRIORITY, "2") is None


def test_refinement_keeps_predictions_and_updates_only_the_complement():
    rule = record_success(create("1", FAR, "FORWARD", NEAR, DEFAULT_PRIORITY), NEAR, FULL)
    split = split_on_surprise(rule, FULL, TOUCH, DEFAULT_PRIORITY, "3")
    blocked = Observation({"RedWall": (7200, 160, 70)}, {"Range": 20})
    result = refine_on_surprise(split.second, split.first, TOUCH, blocked, DEFAULT_PRIORITY)
    assert result.reason == Condition("Range", ">", 5)
    assert result.failed.predictions == split.second.predictions
    assert result.complement.predictions == split.first.predictions
    assert result.failed.before_past == split.second.before_past
    assert (result.complement.before_past, result.complement.after_past) == (TOUCH, blocked)
    assert refinement_identity((split.second, split.first), (result.failed, result.complement), sensors=["Range"]).holds


def test_refinement_of_a_pair_not_of_the_split_shape_is_unexplained():
    first = Rule("1", RED, "F", Prediction("RedWall", ">"), complement="2", before_past=FAR, after_past=NEAR)
    second = Rule("2", FLOOR, "F", Prediction("RedWall", "<="), complement="1")
    assert refine_on_surprise(first, second, FULL, TOUCH, DEFAULT_PRIORITY) is None


def test_abstraction_of_the_split_of_rule_1_is_rule_5():
    rule = record_success(create("1", FAR, "FORWARD", NEAR, DEFAULT_PRIORITY), NEAR, FULL)
    split = split_on_surprise(rule, FULL, TOUCH, DEFAULT_PRIORITY, "3")
    rule_5 = abstract_pair(split.first, split.second, "5")
    assert (rule_5.conditions, rule_5.predictions, rule_5.abstract) == (RED, Prediction("WhiteFloor", "~"), True)
    assert abstraction_identity((split.first, split.second), rule_5, sensors=["Range"]).holds


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
@given(observations(), observations(), observations(), observations())
def test_every_split_of_a_surprised_rule_is_sound(before, after, current, outcome):
    rule = create("1", before, "A", after, DEFAULT_PRIORITY)
    assume(rule is not None and holds(rule.conditions, current) and not validate(rule, current, outcome))
    result = split_on_surprise(rule, current, outcome, DEFAULT_PRIORITY, "2")
    assume(result is not None)
    assert split_identity(rule, result.first, result.second, sensors=SENSORS).holds
    assert holds(result.first.conditions, before) and not holds(result.first.conditions, current)
    assert holds(result.second.conditions, current)
    assert holds_on_pair(result.second.predictions, current, outcome)
    abstracted = abstract_pair(result.first, result.second, "3")
    if abstracted is not None:
        assert abstraction_identity((result.first, result.second), abstracted, sensors=SENSORS).holds


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
@given(observations(), observations(), observations(), observations(), observations(), observations())
def test_every_refinement_of_a_surprised_pair_is_sound(before, after, current, outcome, later, last):
    rule = create("1", before, "A", after, DEFAULT_PRIORITY)
    assume(rule is not None and holds(rule.conditions, current) and not validate(rule, current, outcome))
    split = split_on_surprise(rule, current, outcome, DEFAULT_PRIORITY, "2")
    assume(split is not None)
    for failed, other in ((split.first, split.second), (split.second, split.first)):
        if not holds(failed.conditions, later) or validate(failed, later, last):
            continue
        result = refine_on_surprise(failed, other, later, last, DEFAULT_PRIORITY)
        if result is None:
            continue
        assert refinement_identity((failed, other), (result.failed, result.complement), sensors=SENSORS).holds
        assert not holds(result.failed.conditions, later)
        assert holds(result.complement.conditions, later)
        assert holds(result.failed.conditions, failed.before_past)


JITTER = Significance(size=0.05, position=4, sensor=2)


def test_validation_under_a_significance_ignores_jitter():
    rule = Rule("1", RED, "F", Prediction("RedWall", ">"))
    jittered = Observation({"RedWall": (4830, 162, 70), "WhiteFloor": (3000, 160, 200)}, {"Range": 30})
    assert validate(rule, FAR, jittered)
    assert not validate(rule, FAR, jittered, JITTER)
    assert validate(rule, FAR, NEAR, JITTER)
    steady = Rule("2", RED, "F", And(Prediction("RedWall", "="), Prediction("RedWall", "x<=")))
    assert validate(steady, FAR, jittered, JITTER) and not validate(steady, FAR, jittered)


@settings(max_examples=200, deadline=None)
@given(predictions(), observations(), observations())
def test_a_noticeable_reading_keeps_every_complement_exact(atom, before, after):
    assert noticeably_holds(atom, before, after, JITTER) != noticeably_holds(atom.negated, before, after, JITTER)
