"""Forecast magnitudes from the remembered instance most like the state (``PlannerSettings(magnitudes="nearest")``)."""

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_engine.planning import GoalScene, PlannerSettings, ToleranceMatcher, search
from sbl_engine.planning.magnitudes import FEATURE_MISMATCH, NearestInstances, carry, distance, within_readings
from sbl_rules import Condition, Observation, Prediction, Rule
from sbl_rules.strategies import observations

FAR = Observation({"Red": (1000, 100, 60), "Floor": (9000, 160, 200)})
FAR_AFTER = Observation({"Red": (1400, 100, 60), "Floor": (8600, 160, 200)})
NEAR = Observation({"Red": (9000, 100, 60), "Floor": (3000, 160, 200)})
NEAR_AFTER = Observation({"Red": (13000, 100, 60), "Floor": (1000, 160, 200)})
EXPERIENCE = [(NEAR, "FORWARD", NEAR_AFTER), (FAR, "FORWARD", FAR_AFTER), (FAR, "LEFT", NEAR)]
GROW = Rule("1", Condition("Red", "%"), "FORWARD", Prediction("Red", ">"), before_past=FAR, after_past=FAR_AFTER)


@given(observations(), observations())
@settings(max_examples=200, deadline=None)
def test_distance_is_zero_only_to_itself_and_symmetric_in_features(first, second):
    assert distance(first, first) == 0
    assert distance(first, second) >= 0
    if set(first.features) != set(second.features):
        assert distance(first, second) >= FEATURE_MISMATCH


def test_the_nearest_instance_is_the_one_of_that_action_most_like_the_state():
    memory = NearestInstances(EXPERIENCE)
    assert len(memory) == 3
    assert memory.nearest("FORWARD", Observation({"Red": (8000, 105, 60), "Floor": (3500, 160, 200)}))[1] == (
        NEAR,
        NEAR_AFTER,
    )
    assert memory.nearest("FORWARD", Observation({"Red": (1200, 100, 60), "Floor": (9000, 160, 200)}))[1] == (
        FAR,
        FAR_AFTER,
    )
    assert memory.nearest("LEFT", NEAR)[1] == (FAR, NEAR)
    assert memory.nearest("BACKWARD", NEAR) is None


def test_ties_go_to_the_most_recent_instance():
    later = Observation({"Red": (1000, 100, 60), "Floor": (9000, 160, 200)})
    memory = NearestInstances([(FAR, "F", FAR_AFTER), (later, "F", NEAR_AFTER)])
    assert memory.nearest("F", FAR) == (1, (later, NEAR_AFTER))


def test_carry_moves_what_no_prediction_names_as_the_instance_moved_it():
    features = {"Red": [2000, 100, 60], "Floor": [9000, 150, 200]}
    carry(FAR, features, {}, (NEAR, NEAR_AFTER), frozenset({("Red", 0)}))
    assert features["Red"] == [2000, 100, 60]
    assert features["Floor"] == [round(9000 * 1001 / 3001), 160, 200]


def test_carry_leaves_features_the_instance_or_the_state_lacks():
    features = {"Blue": [500, 10, 10]}
    carry(Observation({"Blue": (500, 10, 10)}), features, {"Range": 40}, (FAR, FAR_AFTER), frozenset())
    assert features == {"Blue": [500, 10, 10]}


@pytest.mark.parametrize(("magnitudes", "length"), [("last", None), ("nearest", 1)])
def test_near_a_wall_the_step_seen_near_it_is_forecast(magnitudes, length):
    """The last success grew the wall by 400 far from it and no rule speaks of the floor: with the
    last instance's magnitudes the scene is out of reach; near the wall the remembered step is 4,000
    and the floor shrinks with it."""
    start = Observation({"Red": (9000, 100, 60), "Floor": (3000, 160, 200)})
    goal = GoalScene(Observation({"Red": (13000, 100, 60), "Floor": (1000, 160, 200)}))
    result = search(
        [GROW],
        start,
        goal,
        ("FORWARD", "LEFT"),
        matcher=ToleranceMatcher(size=0.1, position=10),
        settings=PlannerSettings(magnitudes=magnitudes),
        experience=EXPERIENCE,
    )
    assert (None if result.plan is None else len(result.plan)) == length


def test_nearest_without_experience_forecasts_as_last():
    start = Observation({"Red": (9000, 100, 60), "Floor": (3000, 160, 200)})
    goal = GoalScene(Observation({"Red": (10200, 100, 60), "Floor": (3000, 160, 200)}))
    plans = [search([GROW], start, goal, ("FORWARD",), settings=PlannerSettings(magnitudes=m)).plan for m in MAGS]
    assert plans[0] == plans[1] and plans[0] is not None


MAGS = ("last", "nearest")


@given(st.text(min_size=1, max_size=8).filter(lambda text: text not in MAGS))
@settings(max_examples=20)
def test_unknown_magnitudes_are_refused(name):
    with pytest.raises(ValueError, match="unknown magnitudes"):
        PlannerSettings(magnitudes=name)


@given(observations(), observations(), st.floats(min_value=0, max_value=20))
@settings(max_examples=200, deadline=None)
def test_a_bounded_distance_is_exact_below_the_bound_and_at_least_it_above(first, second, bound):
    exact = distance(first, second)
    bounded = distance(first, second, bound)
    if exact < bound:
        assert bounded == pytest.approx(exact)
    else:
        assert bounded >= bound or bounded == pytest.approx(exact)


def test_a_forecast_reading_stays_within_the_readings_remembered():
    memory = NearestInstances(
        [(Observation({}, {"Range": 72}), "B", Observation({}, {"Range": 100})), (FAR, "F", FAR_AFTER)]
    )
    assert memory.readings == {"Range": (72, 100)}
    sensors = {"Range": 126, "Other": 5}
    within_readings(sensors, memory.readings)
    assert sensors == {"Range": 100, "Other": 5}


def test_backing_away_from_a_wall_is_forecast_to_read_no_more_than_the_sensor_ever_read():
    """Backing from 72 to 100 (nothing in range) was remembered; from 98 the same step would read 126.
    The scene asks for 100 within 20: only a reading kept within the remembered ones can match it."""
    near = Observation({"Red": (9000, 100, 60)}, {"Range": 72})
    away = Observation({"Red": (6000, 100, 60)}, {"Range": 100})
    back = Rule("1", Condition("Red", "%"), "BACKWARD", Prediction("Red", "<"), before_past=near, after_past=away)
    start = Observation({"Red": (9100, 100, 60)}, {"Range": 98})
    goal = GoalScene(Observation({"Red": (6000, 100, 60)}, {"Range": 100}))
    result = search(
        [back],
        start,
        goal,
        ("BACKWARD",),
        matcher=ToleranceMatcher(size=0.1, position=10, sensor=20),
        settings=PlannerSettings(magnitudes="nearest", max_length=3),
        experience=[(near, "BACKWARD", away)],
    )
    assert result.plan is not None and result.plan.actions == ("BACKWARD",)
