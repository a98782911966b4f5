"""The paper's worked examples (section VI.C-G) arise when the robot faces the red wall.

The robot starts four cells from the red wall, facing it. An operator (section
VII.E) makes it go forward once, backward until it is stopped by the rear wall,
forward until it touches the red wall, then backward once. Rule ids are in the
order the rules are learned; the paper numbers them differently.
"""

import pytest
from paper import PAPER_ROBOT

from sbl_engine.learner import Agent, RuleAbstracted, RuleCreated, RuleRefined, RuleSplit
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import And, Condition, Not, Or, Prediction

RED = Condition("RedWall", "%")
FLOOR = Condition("WhiteFloor", "%")
CLOSE = Condition("RedWall", ">", 3000)

PAPER = PAPER_ROBOT.replace(verify=True)
"""The paper's robot: every action drawn alike, no approach, steps judged by their forecasts, a goal reached
when seen, forecasts from each rule's last success; the prover checks every step of learning."""


class Script:
    """An operator who presses the given actions in turn."""

    def __init__(self, actions):
        self.actions = list(actions)
        self.recommended = []

    def __call__(self, recommended, context):
        self.recommended.append(recommended)
        return self.actions.pop(0)


@pytest.fixture(scope="module")
def run():
    world = SymbolicWorld(pose=(2, 4, 0))
    forward, backward = world.label("forward"), world.label("backward")
    script = [forward, backward, backward, backward, forward, forward, forward, forward, forward, backward]
    agent = Agent(world, operator=Script(script), settings=PAPER)
    events = [agent.step() for _ in script]
    return agent, events, forward, backward


def rule(agent, rule_id):
    return agent.memory.get(rule_id)


def test_forward_creates_rule_1(run):
    _, events, forward, _ = run
    created = [e.rule for e in events[0] if isinstance(e, RuleCreated)]
    assert [(r.id, r.conditions, r.action, r.predictions) for r in created] == [
        ("1", RED, forward, Prediction("RedWall", ">"))
    ]


def test_backward_creates_rule_2(run):
    _, events, _, backward = run
    created = [e.rule for e in events[1] if isinstance(e, RuleCreated)]
    assert [(r.id, r.conditions, r.action, r.predictions) for r in created] == [
        ("2", RED, backward, Prediction("RedWall", "<"))
    ]


def test_backing_into_the_rear_wall_splits_rule_2_into_rules_2_and_4(run):
    _, events, _, _ = run
    (split,) = [e for e in events[3] if isinstance(e, RuleSplit)]
    assert split.reason == CLOSE
    assert split.new_predictions is None
    assert (split.rule.conditions, split.rule.predictions) == (And(RED, CLOSE), Prediction("RedWall", "<"))
    assert (split.complement.conditions, split.complement.predictions) == (
        And(RED, Not(CLOSE)),
        Prediction("RedWall", ">="),
    )
    assert split.complement.explore
    assert not any(isinstance(e, RuleAbstracted) for e in events[3])


def test_the_floor_disappearing_splits_rule_1_into_rules_1_and_3(run):
    agent, events, _, _ = run
    (split,) = [e for e in events[8] if isinstance(e, RuleSplit)]
    assert split.reason == FLOOR
    assert split.new_predictions == Prediction("WhiteFloor", "~")
    rule_1, rule_3 = rule(agent, "1"), rule(agent, split.complement.id)
    assert rule_1.conditions == And(RED, FLOOR)
    assert rule_1.predictions == Or(Prediction("RedWall", ">"), Not(Prediction("WhiteFloor", "~")))
    assert rule_3.conditions == And(RED, Not(FLOOR))
    assert rule_3.predictions == And(Prediction("RedWall", "<="), Prediction("WhiteFloor", "~"))
    assert (rule_1.complement, rule_3.complement) == (rule_3.id, "1")


def test_abstraction_infers_rule_5(run):
    _, events, forward, _ = run
    (abstracted,) = [e.rule for e in events[8] if isinstance(e, RuleAbstracted)]
    assert abstracted.id == "5"
    assert (abstracted.conditions, abstracted.action, abstracted.predictions) == (
        RED,
        forward,
        Prediction("WhiteFloor", "~"),
    )
    assert abstracted.abstract and set(abstracted.sources) == {"1", "4"}


def test_backward_from_the_red_wall_refines_rules_2_and_4(run):
    agent, events, _, _ = run
    (refined,) = [e for e in events[9] if isinstance(e, RuleRefined)]
    assert refined.reason == FLOOR
    assert rule(agent, "2").conditions == And(RED, CLOSE, FLOOR)
    assert rule(agent, "2").predictions == Prediction("RedWall", "<")
    assert rule(agent, "3").conditions == And(RED, Not(And(CLOSE, FLOOR)))
    assert rule(agent, "3").predictions == Prediction("RedWall", ">=")


def test_the_counters_of_the_run(run):
    agent, _, _, _ = run
    counters = agent.counters
    assert (counters.actions, counters.surprises, counters.rules, counters.abstract_rules) == (10, 3, 5, 1)
    assert (counters.created, counters.splits, counters.refinements) == (2, 2, 1)


def test_the_operator_was_shown_the_exploration_recommendations(run):
    _, events, _, _ = run
    sources = [e.source for step in events for e in step if type(e).__name__ == "ActionChosen"]
    assert len(sources) == 10 and set(sources) <= {"explore", "operator"}
