"""Forecast magnitudes from the remembered instance most like the state (``PlannerSettings(magnitudes="nearest")``),
or most like each feature in it (``magnitudes="feature"``)."""

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_engine.planning import GoalCondition, GoalScene, PlannerSettings, ToleranceMatcher, search
from sbl_engine.planning.magnitudes import (
    FEATURE_MISMATCH,
    NearestInstances,
    carry,
    carry_each,
    distance,
    state_distance,
    within_readings,
)
from sbl_engine.planning.prediction import Forecaster
from sbl_rules import Branch, Condition, Observation, Or, Prediction, Rule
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
    assert plans[0] is not None and plans.count(plans[0]) == len(MAGS)


MAGS = ("last", "nearest", "feature")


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


# A robot that drove at one wall at a time remembers no step towards a corner: the instance most like the
# corner's view has one of its two walls, and the other's change must come from an instance that saw it.
CORNER = Observation({"Floor": (44000, 160, 170), "Blue": (16000, 80, 50), "Red": (16000, 240, 50)})
AT_BLUE = Observation({"Floor": (44000, 160, 170), "Blue": (30000, 160, 50)})
AT_BLUE_AFTER = Observation({"Floor": (43000, 160, 171), "Blue": (32000, 160, 51)})
AT_RED = Observation({"Floor": (20000, 160, 200), "Red": (15000, 230, 50), "Green": (9000, 60, 60)})
AT_RED_AFTER = Observation({"Floor": (16000, 160, 205), "Red": (18000, 232, 54), "Green": (9500, 58, 60)})
WALLS = [(AT_RED, "FORWARD", AT_RED_AFTER), (AT_BLUE, "FORWARD", AT_BLUE_AFTER)]
BLUE_GROWS = Rule(
    "1",
    Condition("Blue", "%"),
    "FORWARD",
    Prediction("Blue", ">"),
    before_past=AT_BLUE,
    after_past=AT_BLUE_AFTER,
)


def _forecast(start, rules, experience, by_feature):
    forecaster = Forecaster(nearest=NearestInstances(experience), combinations=1, by_feature=by_feature)
    return forecaster.outcomes(start, rules, (), "FORWARD")[0][1]


def test_each_feature_is_carried_as_it_moved_where_it_looked_most_alike():
    """The instance most like the corner never saw Red: by the whole state Red stays as it is; by feature
    it grows by the ratio it grew where it looked most like it does in the corner."""
    assert NearestInstances(WALLS).nearest("FORWARD", CORNER)[1] == (AT_BLUE, AT_BLUE_AFTER)
    assert _forecast(CORNER, [BLUE_GROWS], WALLS, by_feature=False).feature("Red") == (16000, 240, 50)
    red = _forecast(CORNER, [BLUE_GROWS], WALLS, by_feature=True).feature("Red")
    assert red == (round(16000 * 18001 / 15001), 242, 54)


def test_a_feature_named_by_a_prediction_takes_its_step_from_its_own_nearest_instance():
    """Blue far to the left of the image, small: its nearest instance is a small blue wall growing
    by 900, not the large centred one growing by 2,000 (the instance most like the whole state)."""
    small = Observation(
        {"Floor": (20000, 160, 200), "Blue": (15000, 90, 50), "Green": (900, 200, 60), "Yellow": (300, 10, 60)}
    )
    small_after = Observation({"Floor": (19000, 160, 200), "Blue": (15900, 88, 50), "Yellow": (400, 10, 60)})
    experience = [(small, "FORWARD", small_after), *WALLS]
    assert NearestInstances(experience).nearest("FORWARD", CORNER)[1] == (AT_BLUE, AT_BLUE_AFTER)
    assert _forecast(CORNER, [BLUE_GROWS], experience, by_feature=False).feature("Blue").size == 18000
    assert _forecast(CORNER, [BLUE_GROWS], experience, by_feature=True).feature("Blue").size == 16900


def test_a_feature_whose_nearest_instance_broke_the_prediction_takes_the_step_of_the_whole_state():
    """Where Blue looked most alike it shrank (the robot was stopped by a wall); the rule says it grows,
    so its step is that of the instance most like the whole state, which grew it by 2,000."""
    stopped = Observation({"Blue": (16100, 80, 50)})
    stopped_after = Observation({"Blue": (15000, 80, 50)})
    experience = [(stopped, "FORWARD", stopped_after), *WALLS]
    assert NearestInstances(experience).nearest_for("FORWARD", "Blue", CORNER)[1] == (stopped, stopped_after)
    assert _forecast(CORNER, [BLUE_GROWS], experience, by_feature=True).feature("Blue").size == 18000


@pytest.mark.parametrize(("magnitudes", "length"), [("nearest", None), ("feature", 2)])
def test_a_corner_is_approached_though_no_step_towards_one_was_remembered(magnitudes, length):
    """The scene is both walls larger: by the whole state only Blue grows and the scene is out of reach;
    by feature Red grows too, and two steps reach it."""
    goal = GoalScene(Observation({"Floor": (42000, 160, 172), "Blue": (20000, 80, 52), "Red": (22800, 244, 58)}))
    result = search(
        [BLUE_GROWS],
        CORNER,
        goal,
        ("FORWARD",),
        matcher=ToleranceMatcher(size=0.05, position=10),
        settings=PlannerSettings(magnitudes=magnitudes, max_length=8),
        experience=WALLS,
    )
    assert (None if result.plan is None else len(result.plan)) == length


def test_without_experience_of_a_name_carry_each_leaves_it():
    features = {"Red": [2000, 100, 60], "Blue": [500, 10, 10]}
    sensors = {"Range": 40}
    carry_each(FAR, features, sensors, lambda name: (NEAR, NEAR_AFTER) if name == "Floor" else None, frozenset())
    assert features == {"Red": [2000, 100, 60], "Blue": [500, 10, 10]} and sensors == {"Range": 40}
    features = {"Red": [2000, 100, 60], "Floor": [9000, 150, 200]}
    carry_each(FAR, features, {}, lambda name: (NEAR, NEAR_AFTER) if name == "Floor" else None, frozenset())
    assert features == {"Red": [2000, 100, 60], "Floor": [round(9000 * 1001 / 3001), 160, 200]}


_NAMES = st.sampled_from(["Red", "Blue", "Range"])
_EXPERIENCE = st.lists(st.tuples(observations(), st.sampled_from(["F", "B"]), observations()), min_size=0, max_size=8)


@given(_EXPERIENCE, observations(), _NAMES)
@settings(max_examples=200, deadline=None)
def test_a_feature_s_nearest_instance_is_the_latest_of_those_that_saw_it_most_alike_in_the_nearest_state(
    experience, state, name
):
    """``nearest_for`` against a brute force: among the action's instances that saw the name before and
    after, the least unlike its state before, then of those the one whose whole "before" is least unlike
    the state, the latest of equals; none when the state lacks the name."""
    memory = NearestInstances(experience)
    instances = [(before, after) for before, action, after in experience if action == "F"]
    found = memory.nearest_for("F", name, state)
    seen = state.feature(name)
    reading = state.sensor(name)
    candidates = []
    for index, (before, after) in enumerate(instances):
        if seen is not None and before.feature(name) is not None and after.feature(name) is not None:
            candidates.append((state_distance(seen, before.feature(name)), distance(state, before), -index))
        elif seen is None and reading is not None and None not in (before.sensor(name), after.sensor(name)):
            candidates.append((abs(reading - before.sensor(name)) / 50.0, distance(state, before), -index))
    if (seen is None and reading is None) or not candidates:
        assert found is None
        return
    index = -min(candidates)[2]
    assert found is not None and found[0] == index and found[1] == instances[index]


def test_a_reading_alike_in_every_instance_comes_from_the_one_in_the_nearest_state():
    """A reward reads 0 before every step: its change is carried from the step taken where the whole
    state looked like this one (in front of the goal), not from the latest step."""
    front, aside = Observation({"Goal": (1, 3, 5)}, {"Reward": 0}), Observation({"Goal": (1, 1, 2)}, {"Reward": 0})
    won = (front, "FORWARD", Observation({}, {"Reward": 1}))
    walked = (aside, "FORWARD", Observation({"Goal": (1, 1, 3)}, {"Reward": 0}))
    memory = NearestInstances([won, walked])
    assert memory.nearest_for("FORWARD", "Reward", front)[1] == (won[0], won[2])
    assert memory.nearest_for("FORWARD", "Reward", aside)[1] == (walked[0], walked[2])


def _reward_rule() -> Rule:
    """The reward rule no short clause divided: rarely a reward after FORWARD, mostly none."""
    rise, stay = Prediction("Reward", ">"), Prediction("Reward", "<=")
    return Rule("1", Condition("Reward", "%"), "FORWARD", Or(rise, stay), branches=(Branch(rise, 2), Branch(stay, 40)))


def _won_and_walked() -> tuple[Observation, Observation, list]:
    front, aside = Observation({"Goal": (1, 3, 5)}, {"Reward": 0}), Observation({"Goal": (1, 1, 2)}, {"Reward": 0})
    experience = [
        (front, "FORWARD", Observation({}, {"Reward": 1})),
        (aside, "FORWARD", Observation({"Goal": (1, 1, 1)}, {"Reward": 0})),
    ]
    return front, aside, experience


@pytest.mark.parametrize("magnitudes", ["nearest", "feature"])
def test_a_probabilistic_rule_comes_true_as_it_did_in_the_state_most_alike(magnitudes):
    """In front of the goal the rare branch came true, so the forecast of each action as its rules come
    true counts on it there, and on the frequent one elsewhere: the reward is planned for where it was won."""
    front, aside, experience = _won_and_walked()
    goal = GoalCondition(Condition("Reward", ">", 0))
    chosen = PlannerSettings(magnitudes=magnitudes, combinations=1)
    plan = search([_reward_rule()], front, goal, ("FORWARD",), settings=chosen, experience=experience).plan
    assert plan is not None and plan.actions == ("FORWARD",) and plan.steps[0].expected.sensor("Reward") == 1
    assert search([_reward_rule()], aside, goal, ("FORWARD",), settings=chosen, experience=experience).plan is None


def test_without_remembered_instances_a_probabilistic_rule_counts_on_its_most_frequent_branch():
    front, _, experience = _won_and_walked()
    goal = GoalCondition(Condition("Reward", ">", 0))
    last = PlannerSettings(magnitudes="last", combinations=1)
    assert search([_reward_rule()], front, goal, ("FORWARD",), settings=last, experience=experience).plan is None
