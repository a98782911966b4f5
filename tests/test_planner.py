"""The planner (section VI.G): forecasts, goals, the search, and goals reached in the symbolic world."""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from paper import PAPER_ROBOT
from processes import outputs_under_hash_seeds

from sbl_engine.learner import (
    ActionChosen,
    Agent,
    GoalReached,
    GoalSeen,
    GoalSet,
    PlanAbandoned,
    PlanFound,
    PlanNotFound,
    RuleSplit,
    Surprise,
)
from sbl_engine.learner.memory import RuleMemory
from sbl_engine.planning import (
    GoalCondition,
    GoalScene,
    PlannerSettings,
    ToleranceMatcher,
    alternatives,
    as_goal,
    find_plan,
    forecast,
    forecast_appearing,
    search,
    settled,
)
from sbl_engine.planning.magnitudes import NearestInstances
from sbl_engine.planning.planner import _changeable, _Instances
from sbl_engine.planning.prediction import Forecaster
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import And, Condition, ModelError, Not, Observation, Or, Prediction, Rule, WorldModel
from sbl_rules.strategies import ACTIONS, observations, world_models

FAR = Observation({"RedWall": (3600, 160, 70), "WhiteFloor": (3000, 160, 200)}, {"Range": 30})
NEARER = Observation({"RedWall": (4800, 160, 70), "WhiteFloor": (3000, 160, 200)}, {"Range": 30})
NEAR = Observation({"RedWall": (6000, 160, 70), "WhiteFloor": (3000, 160, 200)}, {"Range": 20})
FULL = Observation({"RedWall": (7200, 160, 70)}, {"Range": 10})
RED, FLOOR = Condition("RedWall", "%"), Condition("WhiteFloor", "%")

PAPER = PAPER_ROBOT
"""The paper's robot: every action drawn alike, no approach, steps judged by their forecasts, a goal reached
when seen, forecasts from each rule's last success."""

BY_PLAN = PAPER.replace(until="plan")
"""The paper's robot, reaching a goal only by plan."""


def grow(rule_id="1", instance=(FAR, NEARER)):
    return Rule(rule_id, RED, "F", Prediction("RedWall", ">"), before_past=instance[0], after_past=instance[1])


def test_a_change_takes_the_magnitude_of_the_last_success():
    assert forecast(NEARER, [grow()]).features == NEAR.features
    shrink = Rule("2", RED, "B", Prediction("RedWall", "<"), before_past=NEARER, after_past=FAR)
    assert forecast(NEARER, [shrink]) == FAR


def test_without_an_instance_the_smallest_step_is_taken():
    bare = Rule("1", RED, "F", Prediction("RedWall", ">"))
    assert forecast(FAR, [bare]).feature("RedWall").size == 3601
    stays = Rule("2", RED, "F", Prediction("RedWall", ">="))
    assert forecast(FAR, [stays]) == FAR


def test_a_valued_prediction_takes_the_value_seen_or_the_bound():
    seen = Rule("1", RED, "F", Prediction("RedWall", ">", 4000), before_past=FAR, after_past=NEARER)
    assert forecast(FAR, [seen]).feature("RedWall").size == 4800
    bare = Rule("2", RED, "F", Prediction("RedWall", "<", 1000))
    assert forecast(FAR, [bare]).feature("RedWall").size == 999


def test_presence_predictions_add_and_remove_features():
    vanish = Rule("1", RED, "F", Prediction("WhiteFloor", "~"))
    assert forecast(NEAR, [vanish]).feature("WhiteFloor") is None
    appear = Rule(
        "2",
        Condition("BlueWall", "~"),
        "R",
        Prediction("BlueWall", "%"),
        before_past=FAR,
        after_past=Observation({"BlueWall": (2400, 160, 70)}),
    )
    expected, uncertain = forecast_appearing(FAR, [appear])
    assert expected.feature("BlueWall") == (2400, 160, 70)
    assert uncertain == {"BlueWall"}


def test_features_no_prediction_names_stay_as_they_are():
    assert forecast(NEARER, [grow()]).feature("WhiteFloor") == NEARER.feature("WhiteFloor")
    assert forecast(NEARER, [grow()]).sensor("Range") == 30


def test_a_change_of_an_absent_feature_changes_nothing_and_is_uncertain():
    odd = Rule("1", Condition("Range", "%"), "B", Prediction("BlueWall", "<"))
    expected, uncertain = forecast_appearing(FAR, [odd])
    assert expected == FAR and uncertain == frozenset()


def test_rules_that_disagree_make_their_features_uncertain():
    closer = Rule("1", Condition("Range", "%"), "F", Prediction("Range", "<"))
    same = Rule("2", Condition("Range", "%"), "F", Prediction("Range", ">="))
    _, uncertain = forecast_appearing(FAR, [closer, same])
    assert uncertain == {"Range"}


def test_a_split_rule_comes_true_by_p1_first():
    split = Rule(
        "1",
        And(RED, FLOOR),
        "F",
        Or(Prediction("RedWall", ">"), Not(Prediction("WhiteFloor", "~"))),
        complement="3",
        before_past=FAR,
        after_past=NEARER,
    )
    ways = alternatives(split, (FAR, NEARER))
    assert ways == [[Prediction("RedWall", ">")], [Prediction("WhiteFloor", "%")]]
    assert alternatives(split, None, limit=1) == [[Prediction("RedWall", ">")]]


def test_the_way_that_held_last_time_comes_first():
    either = Rule("1", RED, "R", Or(Prediction("BlueWall", "%"), Not(Prediction("GreenWall", "~"))))
    instance = (FAR, Observation({"GreenWall": (1, 0, 0)}))
    assert alternatives(either, instance)[0] == [Prediction("GreenWall", "%")]


def test_one_combination_forecasts_an_action_as_its_rules_last_came_true():
    turn = Rule(
        "1", RED, "T", Or(Prediction("BlueWall", "%"), Not(Prediction("RedWall", "~"))), before_past=FAR, after_past=FAR
    )
    blue = GoalCondition(Condition("BlueWall", "%"))
    hoping = search([turn], FAR, blue, ("T",))
    assert hoping.plan is not None and hoping.plan.actions == ("T",)
    assert search([turn], FAR, blue, ("T",), settings=PlannerSettings(combinations=1)).plan is None
    with pytest.raises(ValueError, match="combinations"):
        PlannerSettings(combinations=0)


def test_a_plan_chains_rules_to_a_condition_goal():
    plan = find_plan([grow()], FAR, GoalCondition(Condition("RedWall", ">", 5000)), ("F", "B"))
    assert plan.actions == ("F", "F")
    assert [step.expected.feature("RedWall").size for step in plan.steps] == [4800, 6000]
    assert all(step.rules == ("1",) for step in plan.steps)


def floor_pair():
    """Rules 1 and 3 of the paper, a split pair, and rule 5, its abstract rule (the floor vanishes)."""
    rule_1 = Rule(
        "1",
        And(RED, FLOOR),
        "F",
        Or(Prediction("RedWall", ">"), Not(Prediction("WhiteFloor", "~"))),
        complement="3",
        before_past=NEARER,
        after_past=NEAR,
    )
    rule_3 = Rule(
        "3",
        And(RED, Not(FLOOR)),
        "F",
        And(Prediction("RedWall", "<="), Prediction("WhiteFloor", "~")),
        complement="1",
        before_past=FULL,
        after_past=FULL,
    )
    rule_5 = Rule("5", RED, "F", Prediction("WhiteFloor", "~"), abstract=True, sources=("1", "3"))
    return rule_1, rule_3, rule_5


def test_an_abstract_rule_supplies_a_transition_the_pairs_hide():
    rule_1, rule_3, rule_5 = floor_pair()
    goal = GoalScene(FULL)
    assert find_plan([rule_1, rule_3], NEAR, goal, ("F",)) is None
    plan = find_plan([rule_1, rule_3, rule_5], NEAR, goal, ("F",))
    assert plan.actions == ("F",) and plan.steps[0].rules == ("1", "5")
    assert plan.steps[0].expected.features == FULL.features
    assert find_plan([rule_1, rule_3, rule_5], NEAR, goal, ("F",), settings=PlannerSettings(abstract=False)) is None


def test_a_goal_already_reached_needs_no_step():
    assert find_plan([grow()], FAR, GoalScene(FAR), ("F",)).steps == ()


def test_an_unknown_outcome_leads_nowhere_and_the_budget_bounds_the_search():
    result = search(
        [grow()], FAR, GoalCondition(Condition("RedWall", ">", 10**9)), ("F",), settings=PlannerSettings(budget=25)
    )
    assert result.plan is None and result.expanded == 25
    assert search([grow()], FAR, GoalCondition(Condition("BlueWall", "%")), ("F",)).expanded == 0
    assert search([], FAR, GoalScene(NEAR), ("F",)).expanded == 1


def test_transitions_that_failed_are_avoided():
    goal = GoalCondition(Condition("RedWall", ">", 4000))
    assert find_plan([grow()], FAR, goal, ("F",), avoid={(FAR, ("1",))}) is None
    assert find_plan([grow()], FAR, goal, ("F",), avoid={(NEAR, ("1",))}) is not None


def test_an_uncertain_feature_matches_a_scene_at_a_price():
    blue = Observation({"BlueWall": (4800, 160, 70)})
    appear = Rule(
        "2",
        Condition("BlueWall", "~"),
        "R",
        Prediction("BlueWall", "%"),
        before_past=FAR,
        after_past=Observation({"BlueWall": (1200, 160, 70)}),
    )
    vanish = Rule(
        "3",
        Condition("BlueWall", "~"),
        "R",
        Prediction("RedWall", "~"),
        before_past=FAR,
        after_past=Observation({"BlueWall": (1200, 160, 70)}),
    )
    gone = Rule("4", Condition("BlueWall", "~"), "R", Prediction("WhiteFloor", "~"))
    plan = find_plan([appear, vanish, gone], FAR, GoalScene(blue), ("R",))
    assert plan.actions == ("R",) and plan.steps[0].uncertain == ("BlueWall",)
    assert settled(plan.steps[0].expected, plan.steps[0].uncertain, blue).features == blue.features


def test_a_feature_in_view_that_vanishes_and_comes_back_is_not_guessed():
    """Turning away and back does not make the red wall in view now match any size the scene asks.

    Counted as guessed, it would: seed 4 of the end-to-end goal run would plan turns in place at the far wall,
    hoping the floor in view would come back at the goal's size, and never go near the goal."""
    away = Rule("2", RED, "L", Prediction("RedWall", "~"), before_past=FAR, after_past=Observation({}, {"Range": 30}))
    back = Rule("3", Condition("RedWall", "~"), "R", Prediction("RedWall", "%"), before_past=FAR, after_past=FAR)
    turns = ("L", "R")
    closer = Observation({**FAR.features, "RedWall": (9000, 160, 70)}, FAR.sensors)
    assert search([away, back], FAR, GoalScene(closer), turns).plan is None
    assert find_plan([away, back, grow()], FAR, GoalScene(NEAR), ("F", *turns)).actions == ("F", "F")
    elsewhere = Observation({"WhiteFloor": FAR.features["WhiteFloor"]}, FAR.sensors)
    plan = find_plan([away, back], elsewhere, GoalScene(closer), turns)
    assert plan.actions == ("R",) and plan.steps[0].uncertain == ("RedWall",)


def test_a_feature_the_rules_disagree_about_is_not_hoped_to_match_a_scene():
    """Seen now, the red wall's size after ``F`` is doubted, not guessed: no scene is reached on that hope."""
    rules = [Rule("2", RED, "F", Prediction("RedWall", "<="), before_past=NEARER, after_past=NEARER), grow()]
    expected, uncertain = forecast_appearing(FAR, rules)
    assert uncertain == {"RedWall"} and expected.feature("RedWall").size == 4800
    bigger = Observation({**expected.features, "RedWall": (9000, 160, 70)}, expected.sensors)
    once = PlannerSettings(max_length=1)
    assert settled(expected, uncertain, bigger) == bigger
    assert search(rules, FAR, GoalScene(bigger), ("F",), settings=once).plan is None
    assert search(rules, FAR, GoalScene(expected), ("F",), settings=once).plan.actions == ("F",)


def test_the_search_is_deterministic():
    rules = [grow(), Rule("2", RED, "B", Prediction("RedWall", "<"), before_past=NEARER, after_past=FAR)]
    goal = GoalCondition(Condition("RedWall", "<", 3000))
    assert find_plan(rules, NEAR, goal, ("F", "B")) == find_plan(rules, NEAR, goal, ("F", "B"))


def test_the_default_matcher_compares_features_within_tolerances():
    matcher = ToleranceMatcher()
    assert matcher(Observation({"RedWall": (3800, 165, 70)}, {"Range": 0}), Observation({"RedWall": (3600, 160, 70)}))
    assert not matcher(Observation({"RedWall": (4000, 160, 70)}), Observation({"RedWall": (3600, 160, 70)}))
    assert not matcher(FAR, Observation({"RedWall": (3600, 160, 70)}))
    strict = ToleranceMatcher(sensor=0)
    assert not strict(Observation({}, {"Range": 10}), Observation({}, {"Range": 20}))


def test_a_scene_estimate_has_the_same_bits_in_every_process():
    """String hashing is salted per process: a sum in set order would tie-break searches differently."""
    code = (
        "from sbl_rules import Observation; from sbl_engine.planning import GoalScene;"
        "names = [f'OBJ{i}' for i in range(12)];"
        "seen = Observation({n: (1000 + 37 * i, 10 + 3 * i, 7 * i) for i, n in enumerate(names[:10])});"
        "scene = Observation({n: (1234 + 91 * i, 13 * i, 11 + i) for i, n in enumerate(names[2:])});"
        "print(repr(GoalScene(scene).estimate(seen)))"
    )
    runs = outputs_under_hash_seeds(code, ("1", "2", "3", "4", "5", "6"))
    assert len(runs) == 1


def test_goals_from_observations_and_clauses():
    assert as_goal(FAR) == GoalScene(FAR)
    assert as_goal(RED) == GoalCondition(RED)
    assert as_goal(None) is None
    with pytest.raises(ModelError, match="condition clause"):
        as_goal(Prediction("RedWall", ">"))
    with pytest.raises(ModelError, match="a goal is"):
        as_goal("RedWall")
    assert GoalCondition(And(RED, Condition("BlueWall", "%"))).estimate(FAR) == 1
    assert GoalCondition(Or(Condition("BlueWall", "%"), RED)).estimate(FAR) == 0
    assert GoalScene(FAR).estimate(FAR) == 0 < GoalScene(FAR).estimate(NEAR) < GoalScene(FAR).estimate(FULL)


def _wall(size, x=160):
    return Observation({"RedWall": (size, x, 70)})


@given(st.integers(min_value=0, max_value=100_000), st.integers(min_value=0, max_value=100_000))
def test_a_size_is_estimated_in_steps_of_25_percent(size, wanted):
    term = GoalScene(_wall(wanted)).estimate(_wall(size))
    assert math.isclose(term, abs(math.log((size + 1) / (wanted + 1))) / math.log(1.25))


def test_a_wall_farther_from_its_size_in_the_scene_is_estimated_farther_without_bound():
    scene = GoalScene(_wall(30000))
    estimates = [scene.estimate(_wall(size)) for size in (30000, 15000, 6000, 3000, 1000, 300)]
    assert estimates == sorted(estimates) and len(set(estimates)) == len(estimates)
    assert estimates[-1] > 2 * estimates[2]


def test_a_long_approach_is_found_within_a_small_budget():
    """Every step towards a far wall must look like progress, or the turns around it use up the budget.

    With each size term capped at four steps, the wall would stay "four steps away" until
    it was within 2.4 times its size in the scene, and the search would expand 42 nodes to find the plan."""
    approach = [
        Rule("1", RED, "F", Prediction("RedWall", ">"), before_past=_wall(1000), after_past=_wall(2000)),
        Rule("2", RED, "L", Prediction("RedWall", "x>"), before_past=_wall(1000), after_past=_wall(1000, 180)),
        Rule("3", RED, "R", Prediction("RedWall", "x<"), before_past=_wall(1000), after_past=_wall(1000, 140)),
    ]
    found = search(approach, _wall(1000), GoalScene(_wall(12000)), ("L", "R", "F"), settings=PlannerSettings(budget=30))
    assert found.plan is not None and found.plan.actions == ("F",) * 10


def test_a_wall_turned_out_of_view_is_estimated_as_far_as_it_was_seen():
    """Out of view, a wall the plan's start saw costs a turn back plus its size's term as it was then.

    Costing only 1, a far wall out of view looked nearer than in view (1 against 10 steps here)."""
    scene = GoalScene(Observation({"RedWall": (30000, 160, 70), "WhiteFloor": (20000, 160, 200)}))
    start = Observation({"RedWall": (3000, 160, 70), "WhiteFloor": (40000, 160, 200)})
    turned = Observation({"WhiteFloor": (40000, 160, 200)})
    assert scene.estimate(turned) < scene.estimate(start)
    assert scene.estimate(turned, start) == scene.estimate(start) + 1.0
    assert scene.estimate(turned, last_seen=turned) == scene.estimate(turned)
    assert GoalCondition(RED).estimate(turned, start) == GoalCondition(RED).estimate(turned) == 1


@settings(max_examples=200, deadline=None)
@given(observations(), observations(), observations())
def test_what_the_start_saw_only_adds_to_the_estimate_of_what_is_out_of_view(node, start, scene):
    """The start's view changes only the terms of scene features out of view, and never lowers them below 1."""
    goal = GoalScene(scene)
    assert goal.estimate(node, start) >= goal.estimate(node)
    if not (scene.features.keys() - node.features.keys()) & start.features.keys():
        assert goal.estimate(node, start) == goal.estimate(node)


def _view(red, floor=40000):
    walls = {"RedWall": (red, 160, 70)} if red else {}
    return Observation({**walls, "WhiteFloor": (floor, 160, 200)})


def test_turning_a_far_wall_out_of_view_does_not_take_the_budget_of_the_approach():
    """From far, a turn that takes the goal's wall out of view must not look like progress, or A* expands
    the turns at every step of the approach (18 expansions here, against the plan's 10)."""
    approach = [
        Rule(
            "1",
            RED,
            "F",
            And(Prediction("RedWall", ">"), Prediction("WhiteFloor", "<")),
            before_past=_view(1000),
            after_past=_view(2000, 38000),
        ),
        Rule("2", RED, "L", Prediction("RedWall", "~"), before_past=_view(1000), after_past=_view(0)),
        Rule("3", RED, "R", Prediction("RedWall", "~"), before_past=_view(1000), after_past=_view(0)),
    ]
    scene = GoalScene(_view(12000, 20000))
    found = search(approach, _view(1000), scene, ("L", "R", "F"), settings=PlannerSettings(budget=12))
    assert found.plan is not None and found.plan.actions == ("F",) * 10
    assert found.expanded == len(found.plan)


GOALS = [(2, 2, 2), (0, 4, 4), (1, 0, 0), (1, 3, 4), (3, 1, 6)]
STARTS = [(2, 3, 0), (0, 0, 2), (4, 5, 4)]


@pytest.fixture(scope="module", params=[0, 1])
def learned(request):
    world = SymbolicWorld(pose=(2, 3, 0))
    agent = Agent(world, seed=request.param, settings=PAPER)
    agent.run(400)
    return world, agent


def test_the_agent_reaches_every_goal_from_several_start_states(learned):
    world, agent = learned
    by_plan = reached = 0
    for start in STARTS:
        for goal in GOALS:
            world.pose = start
            agent.observe()
            agent.set_goal(world.scene_at(goal))
            if agent.goal is None:
                reached += 1
                continue
            events = [e for _ in range(150) if agent.goal is not None for e in agent.step()]
            final = [e for e in events if isinstance(e, GoalReached)]
            assert final, f"goal {goal} from {start} not reached"
            assert ToleranceMatcher()(world.observe(), world.scene_at(goal))
            reached += 1
            by_plan += final[0].by_plan
    assert reached == len(STARTS) * len(GOALS)
    assert by_plan >= 0.6 * reached


def test_a_goal_changed_mid_run_is_reached(learned):
    world, agent = learned
    world.pose = (2, 3, 0)
    agent.observe()
    agent.set_goal(world.scene_at((0, 4, 4)))
    first = agent.step() + agent.step()
    assert any(isinstance(e, PlanFound) for e in first)
    new_goal = world.scene_at((1, 0, 0))
    agent.set_goal(new_goal)
    assert agent.plan is None
    events = [e for _ in range(150) if agent.goal is not None for e in agent.step()]
    (reached,) = [e for e in events if isinstance(e, GoalReached)]
    assert reached.goal == GoalScene(new_goal)
    assert ToleranceMatcher()(world.observe(), new_goal)


def test_a_goal_clause_is_reached(learned):
    world, agent = learned
    world.pose = (2, 3, 0)
    agent.observe()
    agent.set_goal(And(Condition("BlueWall", ">", 5000), Condition("WhiteFloor", "%")))
    agent.run(150, until_goal=True)
    assert agent.goal is None
    assert world.observe().feature("BlueWall").size == 6000


def test_a_goal_given_before_learning_is_reached_in_the_end():
    world = SymbolicWorld(pose=(2, 3, 0))
    agent = Agent(world, seed=5, goal=world.scene_at((3, 2, 2)), settings=PAPER)
    agent.run(1500, until_goal=True)
    assert agent.goal is None and agent.counters.goals_reached == 1


def test_a_custom_matcher_decides_when_a_scene_is_seen():
    world = SymbolicWorld(pose=(2, 4, 0))
    calls = []

    def exact(observation, scene):
        calls.append(observation)
        return observation == scene

    agent = Agent(world, seed=1, matcher=exact, goal=world.scene_at((2, 2, 0)), settings=PAPER)
    agent.run(400, until_goal=True)
    assert agent.goal is None and calls
    assert world.observe() == world.scene_at((2, 2, 0))


def test_plans_are_dropped_when_the_goal_changes(learned):
    world, agent = learned
    world.pose = (2, 3, 0)
    agent.observe()
    agent.set_goal(world.scene_at((4, 2, 6)))
    events = list(agent.step())
    if agent.plan is not None:
        dropped = []
        agent.subscribe(dropped.append)
        agent.set_goal(None)
        assert [e.reason for e in dropped if isinstance(e, PlanAbandoned)] == ["goal"]
    assert any(isinstance(e, (PlanFound, GoalReached)) for e in events) or agent.goal is not None
    agent.set_goal(None)
    assert agent.goal is None and agent.plan is None


class Corridor:
    """A red wall that grows by 1200 pixels a forward step, as long as ``growth`` lasts; its centroid never moves."""

    actions = ("F", "B")

    def __init__(self, growth: list[int]) -> None:
        self.size, self.growth = 3600, list(growth)

    def observe(self) -> Observation:
        return Observation({"RedWall": (self.size, 160, 70)})

    def perform(self, action: str) -> None:
        if action == "F" and self.growth:
            self.size += self.growth.pop(0)


def corridor_agent(growth: list[int]) -> tuple[Agent, list[object]]:
    """An agent that knows the wall grows, and wrongly believes it also moves right (a rule no surprise can split:
    it has no last success), given the goal of a wall twice as large."""
    moves_right = Rule("2", RED, "F", Prediction("RedWall", "x>"))
    model = WorldModel(actions=("F", "B"), rules=(grow("1", (FAR, NEARER)), moves_right))
    agent = Agent(Corridor(growth), model=model, seed=0, settings=PAPER)
    events: list[object] = []
    agent.subscribe(events.append)
    agent.set_goal(Observation({"RedWall": (7200, 160, 70)}))
    return agent, events


def test_a_surprise_whose_outcome_was_expected_leaves_the_plan_standing():
    agent, events = corridor_agent([1200, 1200, 1200])
    agent.run(5, until_goal=True)
    found = [e for e in events if isinstance(e, PlanFound)]
    assert len(found) == 1 and found[0].plan.actions == ("F", "F", "F")
    assert all("2" in step.rules for step in found[0].plan.steps)
    assert [e.rule_id for e in events if isinstance(e, Surprise)] == ["2", "2", "2"]
    assert not any(isinstance(e, PlanAbandoned) for e in events)
    assert [e.by_plan for e in events if isinstance(e, GoalReached)] == [True]


def test_a_surprise_whose_outcome_was_not_expected_drops_the_plan():
    agent, events = corridor_agent([1200, 0])
    agent.run(2)
    assert [e.reason for e in events if isinstance(e, PlanAbandoned)] == ["surprise"]
    assert any(isinstance(e, Surprise) and e.rule_id == "1" for e in events)


class Wedged:
    """A red wall that grows by 1200 pixels a forward step; backing up does nothing (the robot is against the wall
    behind it), and the range sensor always reads 50."""

    actions = ("F", "B")

    def __init__(self) -> None:
        self.size = 3600

    def observe(self) -> Observation:
        return Observation({"RedWall": (self.size, 160, 70)}, {"Range": 50})

    def perform(self, action: str) -> None:
        if action == "F":
            self.size += 1200


def test_a_step_after_which_the_next_cannot_be_taken_is_not_planned_again_from_there():
    """The plan backs up to bring the range under 30, where it knows how forward steps grow the wall. Backing up
    changes nothing the scene matcher looks at, so the step's outcome counts as expected, but the next step's rule
    no longer matches. Replanned from the same observation with the same rules, the same plan would come back at
    every action: seed 228 of the end-to-end goal run would back into a wall for 100 actions. So the step is avoided
    from there, and the search from the same observation finds no plan, so the agent explores."""
    near_only = And(RED, Condition("Range", "<", 30))
    forward = Rule("1", near_only, "F", Prediction("RedWall", ">"), before_past=FAR, after_past=NEARER)
    back = Rule("2", RED, "B", Prediction("Range", "<", 30))
    agent = Agent(Wedged(), model=WorldModel(actions=("F", "B"), rules=(forward, back)), seed=0, settings=PAPER)
    events: list[object] = []
    agent.subscribe(events.append)
    agent.set_goal(Observation({"RedWall": (7200, 160, 70)}))
    agent.run(2)
    found = [e for e in events if isinstance(e, PlanFound)]
    assert [(e.step, e.plan.actions) for e in found] == [(0, ("B", "F", "F", "F"))]
    assert [(e.step, e.reason) for e in events if isinstance(e, PlanAbandoned)] == [(0, "conditions")]
    assert [e.step for e in events if isinstance(e, PlanNotFound)] == [1]
    assert [e.source for e in events if isinstance(e, ActionChosen)] == ["plan", "explore"]


def test_a_plan_whose_next_rules_learning_changed_is_dropped_but_its_step_not_avoided():
    """The range never drops as rule 3 says: its surprise splits it at the first step, and the split rule no longer
    matches even the next step's forecast. The step is not to blame; the plan is replanned on the complement."""
    near = Observation({"RedWall": (4800, 160, 70)}, {"Range": 20})
    rules = (
        Rule("1", RED, "F", Prediction("RedWall", ">"), before_past=FAR, after_past=near),
        Rule("3", RED, "F", Prediction("Range", "<"), before_past=FAR, after_past=near),
    )
    agent = Agent(Wedged(), model=WorldModel(actions=("F", "B"), rules=rules), seed=0, settings=BY_PLAN)
    events: list[object] = []
    agent.subscribe(events.append)
    agent.set_goal(Observation({"RedWall": (7200, 160, 70)}))
    agent.step()
    assert [e.reason for e in events if isinstance(e, PlanAbandoned)] == ["conditions"]
    assert any(isinstance(e, RuleSplit) and e.rule.id == "3" for e in events)
    assert agent.state().failed_transitions == ()
    agent.run(3, until_goal=True)
    found = [e.plan.steps[0].rules for e in events if isinstance(e, PlanFound)]
    assert found[0] == ("1", "3") and "3" not in found[1]
    assert [e.by_plan for e in events if isinstance(e, GoalReached)] == [True]


def test_a_goal_seen_without_a_plan_stays_the_goal_until_a_plan_reaches_it():
    world = SymbolicWorld(pose=(2, 3, 0))
    agent = Agent(world, seed=0, settings=BY_PLAN)
    agent.run(400)
    events: list[object] = []
    agent.subscribe(events.append)
    agent.set_goal(world.scene_at(world.pose))
    assert [type(e) for e in events] == [GoalSet, GoalSeen] and agent.goal is not None
    first = agent.step()
    assert not any(isinstance(e, (PlanFound, PlanNotFound)) for e in first), "no plan is sought while in view"
    agent.run(600, until_goal=True)
    reached = [e for e in events if isinstance(e, GoalReached)]
    assert [e.by_plan for e in reached] == [True] and agent.goal is None
    seen = [e.step for e in events if isinstance(e, GoalSeen)]
    assert seen[0] == 400 and all(step < reached[0].step for step in seen)
    assert agent.counters.goals_reached == 1


def test_with_no_plan_the_next_action_is_exploration():
    world = SymbolicWorld(pose=(2, 3, 0))
    agent = Agent(world, seed=0, settings=PAPER)
    goal = world.scene_at((0, 0, 2))
    assert goal != world.observe()
    agent.set_goal(goal)
    events = agent.step()
    assert any(isinstance(e, PlanNotFound) for e in events), "an agent without rules finds no plan"
    chosen = [e for e in events if isinstance(e, ActionChosen)]
    assert [e.source for e in chosen] == ["explore"] and agent.plan is None


def test_until_seen_a_goal_in_view_is_reached_at_once():
    world = SymbolicWorld(pose=(2, 3, 0))
    agent = Agent(world, seed=0, settings=PAPER)
    agent.run(40)
    events: list[object] = []
    agent.subscribe(events.append)
    agent.set_goal(world.scene_at(world.pose))
    assert [(type(e), getattr(e, "by_plan", None)) for e in events] == [(GoalSet, None), (GoalReached, False)]
    assert agent.goal is None


_MAGNITUDES = st.sampled_from(("last", "nearest", "feature"))


@given(
    world_models(),
    st.lists(st.tuples(observations(), st.sampled_from(ACTIONS), observations()), max_size=6),
    observations(),
    _MAGNITUDES,
)
@settings(max_examples=150, deadline=None)
def test_a_forecast_changes_only_the_names_the_planner_counts_as_changeable(model, experience, start, magnitudes):
    """The ground of skipping a search for a goal no forecast can change: every forecast of every action,
    with each source of magnitudes, keeps the start's value of each name outside ``_changeable``."""
    index = RuleMemory(model.rules)
    nearest = NearestInstances(experience) if magnitudes != "last" else None
    fixed = set(start.names()) - _changeable(index, nearest, start)
    forecaster = Forecaster(_Instances(index), nearest, by_feature=magnitudes == "feature")
    view = index.view(start)
    for action in ACTIONS:
        concrete = index.select(action, view)
        transitions = index.select(action, view, abstract=True)
        for _, predicted, _ in forecaster.outcomes(start, concrete, transitions, action):
            for name in fixed:
                assert predicted.feature(name) == start.feature(name)
                assert predicted.sensor(name) == start.sensor(name)


def test_a_condition_goal_no_forecast_can_change_is_not_searched():
    """A reward no rule predicts and no remembered step changed: no plan, and no node spent on it;
    once a step changed it, the search looks, and a forecast carrying that change reaches it."""
    turn = Rule(
        "1",
        Condition("Wall", "%"),
        "LEFT",
        Prediction("Wall", "x>"),
        before_past=Observation({"Wall": (40, 2, 3)}, {"Reward": 0}),
        after_past=Observation({"Wall": (40, 4, 3)}, {"Reward": 0}),
    )
    step = Rule(
        "2",
        Condition("Wall", "%"),
        "FORWARD",
        Prediction("Wall", ">"),
        before_past=Observation({"Wall": (40, 2, 3)}, {"Reward": 0}),
        after_past=Observation({"Wall": (50, 2, 3)}, {"Reward": 0}),
    )
    start = Observation({"Wall": (40, 2, 3)}, {"Reward": 0})
    goal = GoalCondition(Condition("Reward", ">", 0))
    quiet = [(start, "FORWARD", Observation({"Wall": (50, 2, 3)}, {"Reward": 0}))]

    def searched(experience):
        chosen = PlannerSettings(magnitudes="feature")
        return search([turn, step], start, goal, ("LEFT", "FORWARD"), settings=chosen, experience=experience)

    found = searched(quiet)
    assert found.plan is None and found.expanded == 0
    found = searched([*quiet, (start, "FORWARD", Observation({"Wall": (50, 2, 3)}, {"Reward": 1}))])
    assert found.plan is not None and found.plan.actions == ("FORWARD",)
