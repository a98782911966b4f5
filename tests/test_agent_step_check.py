"""``step_check="rules"``: a plan step whose outcome is not its forecast came out as expected all the same when it
relied on prediction rules only and none of them was surprised."""

from dataclasses import replace

import pytest
from paper import PAPER_ROBOT
from pydantic import ValidationError

from sbl_engine.learner import Agent, PlanAbandoned, Surprise
from sbl_engine.settings import Settings
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import Observation
from sbl_rules.learning import PlanStep

PAPER = PAPER_ROBOT
"""The paper's robot: every action drawn alike, no approach, steps judged by their forecasts, a goal reached
when seen, forecasts from each rule's last success."""


@pytest.fixture(scope="module")
def learned():
    world = SymbolicWorld(pose=(2, 3, 0))
    agent = Agent(world, seed=0, settings=PAPER)
    agent.run(400)
    return world, agent


def with_a_wrong_forecast(learned, hoped, check):
    """A resumable (model, state) whose plan is one step: the first action's first matching rule (an abstract one
    when ``hoped``) with a forecast nothing matches, the state's settings judging steps by ``check``; ``None``
    when no action has such a rule."""
    world, agent = learned
    world.pose = (2, 3, 0)
    agent.observe()
    agent.set_goal(world.scene_at((4, 5, 4)))
    now = agent.observation
    checking = PAPER.replace(step_check=check).to_data()
    for action in agent.actions:
        rules = agent.memory.select(action, now, abstract=hoped)
        if rules:
            bogus = Observation({"Nowhere": (1, 1, 1)})
            step = PlanStep(action, tuple(rule.id for rule in rules[:1]), bogus)
            state = replace(agent.state(), plan=(step,), setbacks=0, exploring=0, settings=checking)
            return agent.to_model(), state
    return None


@pytest.mark.parametrize(("check", "dropped"), [("forecast", True), ("rules", False)])
def test_a_step_whose_rules_held_goes_on_by_rules_not_by_forecast(learned, check, dropped):
    world, _ = learned
    model, state = with_a_wrong_forecast(learned, hoped=False, check=check)
    agent = Agent.resume(model, state, world)
    assert agent.settings.acting.step_check == check
    events = agent.step()
    relied = state.plan[0].rules
    if any(isinstance(e, Surprise) and e.rule_id in relied for e in events):
        pytest.fail("the rule the step relied on was surprised: choose another")
    drops = [e.reason for e in events if isinstance(e, PlanAbandoned)]
    assert drops == (["diverged"] if dropped else ["finished"])
    avoided = len(agent.state().failed_transitions) - len(state.failed_transitions)
    assert avoided == (1 if dropped else 0)


def test_a_hoped_step_is_judged_by_its_forecast_either_way(learned):
    world, _ = learned
    found = with_a_wrong_forecast(learned, hoped=True, check="rules")
    assert found is not None
    model, state = found
    agent = Agent.resume(model, state, world)
    assert agent.settings.acting.step_check == "rules"
    assert [e.reason for e in agent.step() if isinstance(e, PlanAbandoned)] == ["diverged"]


def test_an_unknown_step_check_is_refused():
    with pytest.raises(ValidationError, match="step_check"):
        Settings.of(step_check="luck")
