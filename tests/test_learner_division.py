"""The dividing clause: consistent with every remembered instance, as short as the evidence allows."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_engine.learner.division import Inseparable, candidate_atoms, common_outcome, dividing_clause
from sbl_engine.learner.evidence import Experience
from sbl_engine.learner.splitting import SplitResult, split_on_surprise
from sbl_engine.semantics import holds, holds_on_pair
from sbl_rules import DEFAULT_PRIORITY, Condition, Observation, Prediction, Rule

NEAR = Observation({"RedWall": (7200, 160, 70)})
FAR = Observation({"RedWall": (3600, 160, 70), "WhiteFloor": (3000, 160, 200)})
FARTHER = Observation({"RedWall": (2400, 160, 70), "WhiteFloor": (3000, 160, 200)})

scenes = st.builds(
    lambda size, x, floor, reading: Observation(
        {"RedWall": (size, x, 70), **({"WhiteFloor": (3000, 160, 200)} if floor else {})}, {"Range": reading}
    ),
    st.integers(0, 20).map(lambda n: 600 * n),
    st.integers(0, 8).map(lambda n: 40 * n),
    st.booleans(),
    st.integers(0, 5).map(lambda n: 10 * n),
)


def test_the_floor_divides_a_wall_that_stops_growing():
    division = dividing_clause([(FAR, True), (FARTHER, True), (NEAR, False)], DEFAULT_PRIORITY)
    assert division is not None
    assert division.clause == Condition("WhiteFloor", "%")
    assert division.errors == 0


def test_instances_all_labelled_alike_have_no_dividing_clause():
    assert dividing_clause([(FAR, True), (NEAR, True)], DEFAULT_PRIORITY) is None


def test_the_same_scene_labelled_both_ways_cannot_be_divided():
    division = dividing_clause([(FAR, True), (FAR, False), (NEAR, False)], DEFAULT_PRIORITY)
    assert division is not None and division.errors >= 1


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(scenes, st.booleans()), min_size=2, max_size=30, unique_by=lambda pair: pair[0]))
def test_a_consistent_division_is_true_on_every_success_and_false_on_every_failure(labelled):
    division = dividing_clause(labelled, DEFAULT_PRIORITY)
    if division is None:
        assert len({label for _, label in labelled}) == 1 or not candidate_atoms(labelled, DEFAULT_PRIORITY)
        return
    wrong = sum(holds(division.clause, obs) != label for obs, label in labelled)
    assert wrong == division.errors
    assert sum(1 for _ in division.clause.atoms()) <= 6 or division.errors == 0


@settings(max_examples=60, deadline=None)
@given(st.lists(scenes, min_size=2, max_size=30, unique=True), st.integers(0, 20).map(lambda n: 600 * n))
def test_a_threshold_concept_is_found_as_one_atom(scenes_, cut):
    labelled = [(obs, obs.features["RedWall"][0] > cut + 300) for obs in scenes_]
    division = dividing_clause(labelled, DEFAULT_PRIORITY)
    if len({label for _, label in labelled}) == 1:
        assert division is None
        return
    assert division is not None and division.errors == 0
    assert sum(1 for _ in division.clause.atoms()) == 1


def test_p2_holds_on_every_remembered_failure():
    rule = Rule("1", Condition("RedWall", "%"), "FORWARD", Prediction("RedWall", ">"))
    failures = [(NEAR, NEAR), (Observation({"RedWall": (6600, 160, 70)}), NEAR)]
    p2 = common_outcome(Condition("WhiteFloor", "%"), rule, failures, DEFAULT_PRIORITY)
    assert p2 == Prediction("WhiteFloor", "~")
    assert all(holds_on_pair(p2, before, after) for before, after in failures)


def test_a_split_with_experience_divides_the_region_it_remembers():
    grown = Observation({"RedWall": (4800, 160, 70), "WhiteFloor": (3000, 160, 200)})
    grows = Prediction("RedWall", ">")
    rule = Rule("1", Condition("RedWall", "%"), "FORWARD", grows, before_past=FAR, after_past=grown)
    experience = Experience([(FARTHER, "FORWARD", FAR), (FAR, "FORWARD", grown), (NEAR, "FORWARD", NEAR)])
    result = split_on_surprise(rule, NEAR, NEAR, DEFAULT_PRIORITY, "2", experience=experience)
    assert isinstance(result, SplitResult)
    assert result.reason == Condition("WhiteFloor", "%")
    assert result.new_predictions == Prediction("WhiteFloor", "~")


def test_a_split_the_experience_contradicts_is_inseparable():
    rule = Rule("1", Condition("RedWall", "%"), "FORWARD", Prediction("RedWall", ">"), before_past=FAR, after_past=NEAR)
    experience = Experience([(FAR, "FORWARD", FAR)])
    result = split_on_surprise(rule, FAR, FAR, DEFAULT_PRIORITY, "2", experience=experience)
    assert result == Inseparable(held=1, failed=1)


def test_the_experience_keeps_distinct_instances_and_the_newest_last():
    experience = Experience(capacity=2)
    experience.record(FAR, "A", NEAR)
    experience.record(NEAR, "A", NEAR)
    experience.record(FAR, "A", NEAR)
    assert list(experience) == [(NEAR, "A", NEAR), (FAR, "A", NEAR)]
    experience.record(FARTHER, "A", FAR)
    assert len(experience) == 2 and experience.recent(1) == ((FARTHER, "A", FAR),)


def test_the_experience_knows_the_actions_tried_from_an_observation_until_they_are_forgotten():
    experience = Experience(capacity=2)
    experience.record(FAR, "A", NEAR)
    experience.record(FAR, "B", FAR)
    experience.record(FAR, "A", NEAR)
    assert experience.tried(FAR) == {"A", "B"} and experience.tried(NEAR) == frozenset()
    experience.record(NEAR, "A", NEAR)
    assert experience.tried(FAR) == {"A"}
    experience.record(NEAR, "B", NEAR)
    assert experience.tried(FAR) == frozenset() and experience.tried(NEAR) == {"A", "B"}


@settings(max_examples=30, deadline=None)
@given(
    st.lists(
        st.tuples(st.sampled_from([NEAR, FAR, FARTHER]), st.sampled_from("AB"), st.sampled_from([NEAR, FAR])),
        max_size=12,
    ),
    st.integers(1, 4),
)
def test_the_actions_tried_are_those_of_the_remembered_instances(instances, capacity):
    experience = Experience(instances, capacity=capacity)
    for observation in (NEAR, FAR, FARTHER):
        assert experience.tried(observation) == {action for before, action, _ in experience if before == observation}
