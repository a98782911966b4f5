"""Surprise analysis (section VI.A): the most significant change, the reason, the outcome."""

from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_engine.learner.surprise import (
    Significance,
    _amount,
    change,
    changed,
    changes,
    extended_priority,
    feature_order,
    outcome,
    reason,
    threshold,
)
from sbl_engine.semantics import condition_holds, prediction_holds
from sbl_rules import DEFAULT_PRIORITY, Condition, Observation, Op, Prediction
from sbl_rules.strategies import FEATURES, observations

RED_FAR = Observation({"RedWall": (3600, 160, 70), "WhiteFloor": (3000, 160, 200)}, {"Range": 30})
RED_NEAR = Observation({"RedWall": (4800, 160, 70), "WhiteFloor": (3000, 160, 200)}, {"Range": 30})
RED_FULL = Observation({"RedWall": (7200, 160, 70)}, {"Range": 10})


def test_features_are_visited_visual_first_then_sensors_each_in_name_order():
    one = Observation({"WhiteFloor": (1, 0, 0), "BlueWall": (1, 0, 0)}, {"Range": 3})
    two = Observation({"RedWall": (1, 0, 0)}, {"Bump": 0})
    assert feature_order(one, two) == ("BlueWall", "RedWall", "WhiteFloor", "Bump", "Range")


def test_the_extended_priority_appends_missing_complements_in_priority_order():
    assert extended_priority((Op.PRESENT, Op.GT)) == (Op.PRESENT, Op.GT, Op.ABSENT, Op.LE)
    assert extended_priority(DEFAULT_PRIORITY)[: len(DEFAULT_PRIORITY)] == DEFAULT_PRIORITY


def test_forward_grows_the_red_wall_rule_1():
    assert change(RED_FAR, RED_NEAR, DEFAULT_PRIORITY) == Prediction("RedWall", ">")


def test_backward_shrinks_the_red_wall_rule_2():
    assert change(RED_NEAR, RED_FAR, DEFAULT_PRIORITY) == Prediction("RedWall", "<")


def test_presence_outranks_size_and_a_disappearance_is_found():
    assert change(RED_NEAR, RED_FULL, DEFAULT_PRIORITY) == Prediction("WhiteFloor", "~")


def test_an_appearance_outranks_a_disappearance():
    facing_red = Observation({"RedWall": (3600, 160, 70)})
    facing_blue = Observation({"BlueWall": (3600, 160, 70)})
    assert change(facing_red, facing_blue, DEFAULT_PRIORITY) == Prediction("BlueWall", "%")


def test_ties_between_features_go_to_the_first_in_name_order():
    before = Observation({"BlueWall": (100, 80, 70), "RedWall": (100, 240, 70)})
    after = Observation({"BlueWall": (200, 80, 70), "RedWall": (200, 240, 70)})
    assert change(before, after, DEFAULT_PRIORITY) == Prediction("BlueWall", ">")


def test_among_features_one_operator_finds_changed_the_larger_change_comes_first():
    """On a turn the floor's centroid shifts a little and a wall's a lot: the wall's shift is the change,
    whatever the labels (``OBJ1`` would otherwise win by name)."""
    before = Observation({"OBJ1": (40000, 160, 190), "OBJ2": (9000, 100, 70)}, {"Range": 60})
    after = Observation({"OBJ1": (40400, 172, 190), "OBJ2": (9000, 160, 70)}, {"Range": 90})
    assert change(before, after, DEFAULT_PRIORITY) == Prediction("OBJ2", "x>")
    assert [p.feature for p in changes(before, after, (Op.X_GT, Op.GT))] == ["OBJ2", "OBJ1", "OBJ1", "Range"]
    grows = Observation({"OBJ1": (44000, 172, 190), "OBJ2": (9000, 160, 70)}, {"Range": 90})
    assert [p.feature for p in changes(before, grows, (Op.GT,))] == ["OBJ1", "Range"]


def test_the_priority_decides_which_change_is_recorded():
    before = Observation({"RedWall": (100, 100, 70)})
    after = Observation({"RedWall": (200, 160, 70)})
    assert change(before, after, DEFAULT_PRIORITY) == Prediction("RedWall", "x>")
    size_first = (Op.PRESENT, Op.ABSENT, Op.GT, Op.LT, Op.EQ, Op.X_GT, Op.X_LT)
    assert change(before, after, size_first) == Prediction("RedWall", ">")


def test_nothing_that_the_operators_can_see_is_no_change():
    assert change(RED_FULL, RED_FULL, DEFAULT_PRIORITY) is None
    assert change(RED_FAR, RED_NEAR, (Op.PRESENT, Op.ABSENT, Op.EQ)) is None


def test_equal_and_non_strict_relations_never_count_as_a_change():
    for op in (Op.EQ, Op.GE, Op.LE, Op.X_EQ):
        assert not changed(op, "RedWall", RED_FULL, RED_FULL)
    assert changed(Op.NE, "RedWall", RED_FAR, RED_NEAR)


def test_sensors_compare_their_readings_only():
    before, after = Observation({}, {"Range": 30}), Observation({}, {"Range": 20})
    assert change(before, after, DEFAULT_PRIORITY) == Prediction("Range", "<")
    assert not changed(Op.X_LT, "Range", before, after)


def test_the_reason_of_the_split_of_rule_1_is_the_floor():
    assert reason(RED_NEAR, RED_FULL, DEFAULT_PRIORITY) == Condition("WhiteFloor", "%")


def test_the_reason_of_the_split_of_rule_2_is_the_wall_size_with_the_midpoint():
    shrinking = Observation({"RedWall": (3600, 160, 70), "WhiteFloor": (3000, 160, 200)})
    stuck = Observation({"RedWall": (2400, 160, 70), "WhiteFloor": (3000, 160, 200)})
    assert reason(shrinking, stuck, DEFAULT_PRIORITY) == Condition("RedWall", ">", 3000)


def test_a_feature_that_appeared_is_a_reason_of_absence():
    assert reason(RED_FULL, RED_NEAR, DEFAULT_PRIORITY) == Condition("WhiteFloor", "~")


def test_identical_observations_have_no_reason():
    assert reason(RED_FULL, RED_FULL, DEFAULT_PRIORITY) is None


def test_complementary_operators_find_reasons_the_priority_lacks():
    lower, higher = Observation({"RedWall": (100, 0, 0)}), Observation({"RedWall": (300, 0, 0)})
    assert reason(lower, higher, (Op.PRESENT, Op.GT)) == Condition("RedWall", "<=", 200)


def test_thresholds():
    assert threshold(">", 3600, 2400) == 3000
    assert threshold(">", 3, 2) == 2.5
    assert threshold(">", 2, 3) is None
    assert threshold("<", 2, 3) == 2.5
    assert threshold("<=", 1, 3) == 2
    assert threshold("=", 5, 7) == 5
    assert threshold("!=", 5, 7) == 7
    assert threshold("<", 4, 4) is None


def test_the_outcome_of_a_vanished_floor_is_its_absence():
    assert outcome("WhiteFloor", RED_FULL, RED_FULL, DEFAULT_PRIORITY) == Prediction("WhiteFloor", "~")


def test_the_outcome_prefers_a_change_then_a_state():
    moved = Observation({"GreenWall": (3000, 100, 70)})
    assert outcome("GreenWall", Observation({"GreenWall": (3000, 160, 70)}), moved, DEFAULT_PRIORITY) == Prediction(
        "GreenWall", "x<"
    )
    assert outcome("RedWall", RED_FULL, RED_FULL, DEFAULT_PRIORITY) == Prediction("RedWall", "=")
    assert outcome("RedWall", RED_FULL, RED_FULL, (Op.PRESENT, Op.ABSENT)) == Prediction("RedWall", "%")


@settings(max_examples=150, deadline=None)
@given(observations(), observations())
def test_the_changes_are_every_change_operator_by_operator_the_largest_visual_first(before, after):
    found = list(changes(before, after, DEFAULT_PRIORITY))
    names = feature_order(before, after)
    expected = [(op, name) for op in DEFAULT_PRIORITY for name in names if changed(op, name, before, after)]
    assert sorted((p.op.symbol, p.feature) for p in found) == sorted((op.symbol, name) for op, name in expected)
    assert [p.op for p in found] == [op for op, _ in expected]
    for op in DEFAULT_PRIORITY:
        if op.is_presence:
            continue
        visual = [p for p in found if p.op is op and before.feature(p.feature) is not None]
        amounts = [_amount(op, p.feature, before, after) for p in visual]
        assert amounts == sorted(amounts, reverse=True)


@settings(max_examples=150, deadline=None)
@given(observations(), observations())
def test_a_change_holds_on_the_pair_it_was_found_in(before, after):
    found = change(before, after, DEFAULT_PRIORITY)
    if found is not None:
        assert prediction_holds(found, before, after)


@settings(max_examples=150, deadline=None)
@given(observations(), observations(), st.permutations(list(Op)).map(lambda ops: tuple(ops[:7])))
def test_a_reason_holds_on_the_past_and_fails_on_the_current(past, current, priority):
    found = reason(past, current, priority)
    if found is not None:
        assert condition_holds(found, past)
        assert not condition_holds(found, current)


@settings(max_examples=150, deadline=None)
@given(observations(), observations(), st.sampled_from(FEATURES))
def test_an_outcome_always_holds_on_its_pair(before, after, name):
    assert prediction_holds(outcome(name, before, after, DEFAULT_PRIORITY), before, after)


@settings(max_examples=100, deadline=None)
@given(observations(), observations())
def test_observations_that_differ_in_presence_always_have_a_reason(past, current):
    if set(past.names()) != set(current.names()):
        assert reason(past, current, DEFAULT_PRIORITY) is not None


JITTER = Significance(size=0.05, position=4, sensor=2)


def test_differences_too_small_to_notice_are_no_change():
    before = Observation({"RedWall": (1000, 160, 70)}, {"Range": 30})
    jittered = Observation({"RedWall": (1030, 163, 71)}, {"Range": 31})
    assert change(before, jittered, DEFAULT_PRIORITY) == Prediction("RedWall", "x>")
    assert change(before, jittered, DEFAULT_PRIORITY, JITTER) is None
    grown = Observation({"RedWall": (1100, 163, 70)}, {"Range": 30})
    assert change(before, grown, DEFAULT_PRIORITY, JITTER) == Prediction("RedWall", ">")
    closer = Observation({"RedWall": (1000, 160, 70)}, {"Range": 20})
    assert change(before, closer, DEFAULT_PRIORITY, JITTER) == Prediction("Range", "<")


def test_a_reason_needs_a_noticeable_difference():
    past = Observation({"RedWall": (1000, 152, 70)})
    current = Observation({"RedWall": (1000, 154, 70)})
    assert reason(past, current, DEFAULT_PRIORITY) == Condition("RedWall", "x<", 153)
    assert reason(past, current, DEFAULT_PRIORITY, JITTER) is None
    assert reason(past, Observation({"RedWall": (1000, 170, 70)}), DEFAULT_PRIORITY, JITTER) == Condition(
        "RedWall", "x<", 161
    )
    assert outcome("RedWall", past, current, DEFAULT_PRIORITY, JITTER) == Prediction("RedWall", "%")
