"""The planner's learned size steps (``PlannerSettings(size_steps="learned")``, :mod:`sbl_engine.planning.progress`)."""

from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from sbl_engine.planning import GoalScene, PlannerSettings, SizeSteps, search
from sbl_engine.planning.progress import LEAST_STEP, SIZE_STEP, size_band
from sbl_rules import Condition, Observation, Prediction, Rule


def wall(size: float, x: float = 160) -> Observation:
    return Observation({"RedWall": (size, x, 70)})


def instance(before: float, action: str, after: float, x: float = 160, moved: float = 0) -> tuple:
    return wall(before, x), action, wall(after, x + moved)


def fixed_term(size: float, wanted: float) -> float:
    return abs(math.log((size + 1) / (wanted + 1))) / SIZE_STEP


sizes = st.integers(min_value=0, max_value=100_000)


@given(sizes, sizes)
def test_without_remembered_instances_the_learned_term_is_the_fixed_one(size, wanted):
    assert math.isclose(SizeSteps([]).term("RedWall", size, wanted), fixed_term(size, wanted))


@given(sizes, sizes, st.lists(st.tuples(sizes, st.sampled_from(["FORWARD", "BACKWARD"]), sizes), max_size=12))
def test_a_term_is_zero_only_for_the_size_wanted_and_never_more_than_at_the_least_step(size, wanted, seen):
    steps = SizeSteps([instance(*each) for each in seen])
    term = steps.term("RedWall", size, wanted)
    assert (term == 0) == (size == wanted)
    assert term <= abs(math.log((wanted + 1) / (size + 1))) / LEAST_STEP + 1e-9


def test_a_far_wall_that_grows_three_percent_a_step_is_counted_in_steps_of_three_percent():
    steps = SizeSteps([instance(1000, "FORWARD", 1030), instance(1010, "FORWARD", 1040)])
    assert math.isclose(steps.step("RedWall", 1000, 2000), math.log(1031 / 1001), rel_tol=0.02)
    assert steps.term("RedWall", 1000, 2000) > 7 * fixed_term(1000, 2000)
    assert steps.term("RedWall", 1000, 500) == fixed_term(1000, 500), "no action was seen shrinking it"
    assert steps.term("RedWall", 20_000, 40_000) == fixed_term(20_000, 40_000), "nor growing at that size"
    assert steps.term("OtherWall", 1000, 2000) == fixed_term(1000, 2000), "steps are each feature's own"


def test_the_step_is_the_largest_typical_change_the_wanted_way_of_any_action():
    seen = [
        instance(1000, "FORWARD", 1030),
        instance(1000, "FORWARD", 1050),
        instance(1000, "FORWARD", 1040),
        instance(1000, "LEFT", 1500),
        instance(1000, "LEFT", 700),
        instance(1000, "LEFT", 990),
        instance(1000, "BACKWARD", 1001),
    ]
    steps = SizeSteps(seen)
    assert math.isclose(steps.step("RedWall", 1000, 5000), math.log(1041 / 1001)), "the median, not the outlier"
    assert steps.step("RedWall", 1000, 100) == LEAST_STEP, "LEFT's median shrinks it by 1 %, counted as 2 %"
    assert SizeSteps(seen[:3]).step("RedWall", 1000, 100) == SIZE_STEP, "no action's median shrinks it"


def test_a_size_is_banded_in_steps_of_25_percent():
    assert size_band(1000) == size_band(1100) != size_band(1300)


def approach_rules() -> list[Rule]:
    """A wall that grows 3 % a step forward, and turns that move it aside."""
    far = wall(1000)

    def rule(rule_id: str, action: str, prediction: Prediction, after: Observation) -> Rule:
        return Rule(rule_id, Condition("RedWall", "%"), action, prediction, before_past=far, after_past=after)

    return [
        rule("1", "FORWARD", Prediction("RedWall", ">"), wall(1030)),
        rule("2", "LEFT", Prediction("RedWall", "x>"), wall(1000, 190)),
        rule("3", "RIGHT", Prediction("RedWall", "x<"), wall(1000, 130)),
    ]


def test_a_long_approach_is_found_within_a_budget_the_fixed_steps_spend_on_turns():
    """Fourteen steps forward, the wall growing by 3 % a step: in steps of 25 % the approach looks two steps
    long, and A* expands every short sequence of turns and steps before it; in the steps the robot saw,
    the approach is the way (24 nodes; with the fixed steps, 138)."""
    experience = [instance(1000 + 30 * k, "FORWARD", 1030 + 30 * k) for k in range(6)]
    experience += [instance(1000, "LEFT", 1000, moved=30), instance(1000, "RIGHT", 1000, moved=-30)]
    goal = GoalScene(wall(1000 * 1.03**15))
    start = wall(1000)
    actions = ("FORWARD", "LEFT", "RIGHT")
    fixed = search(approach_rules(), start, goal, actions, settings=PlannerSettings(budget=100), experience=experience)
    learned = search(
        approach_rules(),
        start,
        goal,
        actions,
        settings=PlannerSettings(budget=100, size_steps="learned"),
        experience=experience,
    )
    assert fixed.plan is None and fixed.expanded == 100
    assert learned.plan is not None and learned.plan.actions == ("FORWARD",) * 14
    assert learned.expanded == 24


def test_the_learned_steps_need_remembered_instances():
    """Without experience the search counts in steps of 25 %, with either setting: the same plan and nodes."""
    goal = GoalScene(wall(1000 * 1.03**3))
    plans = [
        search(approach_rules(), wall(1000), goal, ("FORWARD", "LEFT", "RIGHT"), settings=PlannerSettings(size_steps=s))
        for s in ("fixed", "learned")
    ]
    assert plans[0] == plans[1] and plans[0].plan is not None


def test_unknown_size_steps_are_refused():
    with pytest.raises(ValueError, match="unknown size steps 'relative'"):
        PlannerSettings(size_steps="relative")
