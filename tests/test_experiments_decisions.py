"""The learner decisions taken while making SBL learn on the simulated robot (docs/algorithm.md)."""

from sbl_engine.learner import Learner, RuleCreated, RuleMemory, Surprise
from sbl_engine.learner.agent import _relied_on_surprised
from sbl_rules import Condition, Observation, Prediction, Rule
from sbl_rules.learning import PlanStep
from sbl_rules.ops import parse_op

PRIORITY = tuple(parse_op(symbol) for symbol in "% ~ > < =".split())
BEFORE = Observation({"RedWall": (3000, 160, 70), "WhiteFloor": (3000, 160, 200)})
AFTER = Observation({"RedWall": (2000, 160, 70), "WhiteFloor": (3000, 160, 200)})
GROWS = Rule("1", Condition("RedWall", "%"), "F", Prediction("RedWall", ">"))
FLAGGED = Rule("2", Condition("WhiteFloor", "%"), "F", Prediction("WhiteFloor", "%"), explore=True)


def cycle(*rules: Rule) -> list[object]:
    learner = Learner(RuleMemory(rules), PRIORITY, next_rule_id=10)
    selected = learner.select("F", BEFORE)
    assert [rule.id for rule in selected] == [rule.id for rule in rules]
    return list(learner.learn(0, BEFORE, "F", AFTER, selected).events)


def test_a_flagged_rule_does_not_create_a_rule_about_a_feature_a_selected_rule_predicts():
    events = cycle(GROWS, FLAGGED)
    assert any(isinstance(e, Surprise) and e.rule_id == "1" for e in events)
    assert not any(isinstance(e, RuleCreated) for e in events)


def test_a_flagged_rule_alone_still_forces_creation_of_the_change_it_does_not_predict():
    (created,) = [e.rule for e in cycle(FLAGGED) if isinstance(e, RuleCreated)]
    assert (created.conditions, created.predictions) == (Condition("RedWall", "%"), Prediction("RedWall", "<"))


def test_a_flagged_rule_about_the_same_feature_does_not_block_creation():
    weak = Rule("3", Condition("RedWall", "%"), "F", Prediction("RedWall", "%"), explore=True)
    (created,) = [e.rule for e in cycle(weak) if isinstance(e, RuleCreated)]
    assert created.predictions == Prediction("RedWall", "<")


def test_only_a_surprise_of_a_rule_the_plan_step_relied_on_drops_the_plan():
    step = PlanStep("F", ("4", "7"), BEFORE)
    assert _relied_on_surprised(step, (Surprise(0, "7", BEFORE, AFTER),))
    assert not _relied_on_surprised(step, (Surprise(0, "5", BEFORE, AFTER),))
    assert not _relied_on_surprised(step, ())
