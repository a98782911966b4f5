"""The loop of Algorithm 1: determinism, save and resume, learning that recedes, events, acting."""

import doctest
import importlib
import itertools
import subprocess
import sys

import pytest
from paper import PAPER_ROBOT

from sbl_engine.learner import (
    ActionChosen,
    Agent,
    LearnerState,
    PredictionSucceeded,
    RuleCreated,
    Surprise,
    console_operator,
)
from sbl_engine.learner import splitting as splitting_module
from sbl_engine.prover.theorems import IdentityViolation
from sbl_engine.semantics import holds, holds_on_pair
from sbl_engine.settings import Settings
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import And, Condition, ModelError, Not, Observation, Prediction, Rule, WorldModel

PAPER = PAPER_ROBOT
"""The paper's robot: every action drawn alike, no approach, steps judged by their forecasts, a goal reached
when seen, forecasts from each rule's last success."""


def fresh(seed, pose=(1, 3, 0), settings=PAPER, **kwargs):
    world = SymbolicWorld(pose=pose)
    return world, Agent(world, seed=seed, settings=settings, **kwargs)


def test_the_same_seed_gives_the_same_life():
    _, first = fresh(7)
    _, second = fresh(7)
    first.run(300)
    second.run(300)
    assert first.to_model() == second.to_model()
    assert first.counters == second.counters
    assert first.state() == second.state()
    _, other = fresh(8)
    other.run(300)
    assert other.to_model() != first.to_model()


@pytest.mark.parametrize(
    ("seed", "before", "after", "settings"),
    [(0, 150, 250, PAPER), (3, 420, 180, PAPER), (4, 37, 300, PAPER), (4, 37, 300, Settings())],
    ids=["0-paper", "3-paper", "4-paper", "4-robot"],
)
def test_a_resumed_learner_goes_on_exactly_as_one_never_stopped(seed, before, after, settings):
    world, whole = fresh(seed, settings=settings)
    whole.set_goal(world.scene_at((0, 4, 4)))
    whole.run(before + after)

    world, first = fresh(seed, settings=settings)
    first.set_goal(world.scene_at((0, 4, 4)))
    first.run(before)
    model, state = first.to_model(), first.state()
    restored = SymbolicWorld(pose=world.pose)
    resumed = Agent.resume(model, state, restored)
    assert resumed.settings == settings
    assert resumed.state() == state and resumed.to_model() == model
    resumed.run(after)
    assert resumed.to_model() == whole.to_model()
    assert resumed.counters == whole.counters
    assert resumed.state() == whole.state()


def _during_a_plan():
    """A life (of the first seed that gives one) caught in the middle of a plan, steps still to go."""
    for seed in range(2, 12):
        world, agent = fresh(seed, pose=(2, 3, 0))
        agent.run(400)
        agent.set_goal(world.scene_at((1, 0, 0)))
        for _ in range(20):
            agent.step()
            if agent.plan is not None and len(agent.plan) >= 1:
                return world, agent
    raise AssertionError("no seed of 2-11 is ever in the middle of a plan")


def test_a_snapshot_taken_during_a_plan_resumes_the_plan():
    world, agent = _during_a_plan()
    state = agent.state()
    assert state.plan and state.goal_scene == world.scene_at((1, 0, 0))
    resumed = Agent.resume(agent.to_model(), state, SymbolicWorld(pose=world.pose))
    assert resumed.plan == agent.plan
    assert [resumed.step() for _ in range(30)] == [agent.step() for _ in range(30)]


def test_the_learner_state_is_plain_data():
    _, agent = fresh(1)
    agent.run(50)
    state = agent.state()
    assert isinstance(state.rng_state, int) and isinstance(state.observation, Observation)
    assert state.actions == 50 and state.next_rule_id > max(int(rule.id) for rule in agent.rules)
    with pytest.raises(ModelError, match="integer"):
        LearnerState(seed="1", rng_state=1, rng_inc=1)
    with pytest.raises(ModelError, match="negative"):
        LearnerState(seed=1, rng_state=1, rng_inc=1, actions=-1)


@pytest.mark.parametrize("seed", [0, 1, 2, 3, 4, 5])
def test_surprises_recede_as_learning_goes_on(seed):
    _, agent = fresh(seed, pose=(1 + seed % 3, 2 + seed % 3, 0))
    surprises = []
    for _ in range(900):
        surprises.append(sum(isinstance(e, Surprise) for e in agent.step()))
    first, last = sum(surprises[:300]), sum(surprises[600:])
    assert last < first


@pytest.mark.parametrize(("headings", "action_set"), [(4, "4"), (8, "6")])
def test_verify_on_a_long_run_raises_nothing(headings, action_set):
    world = SymbolicWorld(headings=headings, action_set=action_set, pose=(1, 2, 0))
    agent = Agent(world, seed=11, settings=PAPER.replace(verify=True))
    counters = agent.run(600)
    assert counters.splits > 10 and counters.refinements > 3 and counters.abstract_rules > 5


def test_verify_raises_on_a_violated_identity(monkeypatch):
    real_split = splitting_module.split

    def broken(rule, reason, new_predictions, complement_id, instance=None):
        first, second = real_split(rule, reason, new_predictions, complement_id, instance)
        return first, Rule(second.id, second.conditions, second.action, rule.predictions, complement=rule.id)

    monkeypatch.setattr(splitting_module, "split", broken)
    _, agent = fresh(0, settings=PAPER.replace(verify=True))
    with pytest.raises(IdentityViolation, match="complements"):
        agent.run(200)


@pytest.mark.parametrize("seed", [0, 6])
def test_every_rule_holds_on_its_last_success(seed):
    _, agent = fresh(seed)
    agent.run(500)
    for rule in agent.rules:
        if rule.has_instance:
            assert holds(rule.conditions, rule.before_past), rule.id
            assert holds_on_pair(rule.predictions, rule.before_past, rule.after_past), rule.id


def test_the_model_is_valid_and_abstract_rules_name_their_pairs():
    _, agent = fresh(3)
    agent.run(400)
    model = agent.to_model()
    assert isinstance(model, WorldModel) and model.pairs()
    assert model.provenance.seed == 3
    for rule in model.rules:
        if rule.abstract:
            assert all(model.rule(source).complement for source in rule.sources)


def test_no_two_rules_say_the_same():
    _, agent = fresh(4)
    agent.run(600)
    memory = agent.memory
    assert all(memory.duplicate_of(rule) is None for rule in memory)


def test_events_reach_subscribers_until_they_stop():
    _, agent = fresh(5)
    seen = []
    stop = agent.subscribe(seen.append)
    returned = [e for _ in range(200) for e in agent.step()]
    assert seen == returned
    stop()
    agent.step()
    assert len(seen) == len(returned)


def test_counters_match_the_events_of_a_whole_life():
    _, agent = fresh(9)
    events = [e for _ in range(300) for e in agent.step()]
    counters = agent.counters
    assert counters.actions == 300
    assert counters.predictions == sum(isinstance(e, (PredictionSucceeded, Surprise)) for e in events)
    assert counters.surprises == sum(isinstance(e, Surprise) for e in events)
    assert counters.created == sum(isinstance(e, RuleCreated) for e in events)
    assert counters.rules == len(agent.rules)


def runs(actions):
    return [len(list(group)) for _, group in itertools.groupby(actions)]


def test_biased_exploration_repeats_each_action_two_or_three_times():
    _, agent = fresh(2)
    chosen = [e.action for _ in range(300) for e in agent.step() if isinstance(e, ActionChosen)]
    assert min(runs(chosen)) >= 2


def test_random_exploration_does_not():
    _, agent = fresh(2, exploration="random")
    chosen = [e.action for _ in range(300) for e in agent.step() if isinstance(e, ActionChosen)]
    assert min(runs(chosen)) == 1
    assert set(chosen) == set(agent.actions)
    with pytest.raises(ModelError, match="exploration"):
        fresh(2, exploration="greedy")


def test_an_operator_confirms_or_overrides_each_action():
    world = SymbolicWorld(pose=(2, 3, 0))
    shown = []

    def operator(recommended, context):
        shown.append((recommended, context.source, context.observation))
        return world.label("forward") if context.step % 2 else recommended

    agent = Agent(world, seed=1, operator=operator)
    chosen = [e for _ in range(20) for e in agent.step() if isinstance(e, ActionChosen)]
    assert len(shown) == 20 and all(source == "explore" for _, source, _ in shown)
    for event in chosen:
        if event.source == "operator":
            assert event.action == world.label("forward") != event.recommended
        else:
            assert event.action == event.recommended
    bad = Agent(SymbolicWorld(), operator=lambda recommended, context: "jump")
    with pytest.raises(ModelError, match="operator chose"):
        bad.step()


def test_the_console_operator_confirms_with_enter_and_overrides_with_a_label():
    answers = iter(["", "oops", "a3"])
    lines = []
    operator = console_operator(read=lambda prompt: next(answers), write=lines.append)
    world = SymbolicWorld()
    agent = Agent(world, seed=0, operator=operator)
    first, second = (next(e for e in agent.step() if isinstance(e, ActionChosen)) for _ in range(2))
    assert first.action == first.recommended
    assert second.action == "a3"
    assert any("unknown action" in line for line in lines)


def test_a_flagged_rule_forces_rule_creation_after_validation():
    world = SymbolicWorld(pose=(2, 3, 0))
    backward = world.label("backward")
    flagged = Rule("1", Condition("WhiteFloor", "%"), backward, Prediction("WhiteFloor", "%"), explore=True)
    agent = Agent(world, model=WorldModel(actions=world.actions, rules=(flagged,)), operator=lambda r, c: backward)
    events = agent.step()
    assert any(isinstance(e, PredictionSucceeded) for e in events)
    (created,) = [e.rule for e in events if isinstance(e, RuleCreated)]
    assert created.predictions == Prediction("RedWall", "<")
    unflagged = Rule("1", Condition("WhiteFloor", "%"), backward, Prediction("WhiteFloor", "%"))
    world.pose = (2, 3, 0)
    quiet = Agent(world, model=WorldModel(actions=world.actions, rules=(unflagged,)), operator=lambda r, c: backward)
    assert not any(isinstance(e, RuleCreated) for e in quiet.step())


class Replay:
    """An environment that shows the given observations in turn, whatever the action."""

    actions = ("F",)

    def __init__(self, *observations):
        self.observations = list(observations)

    def observe(self):
        return self.observations[0]

    def perform(self, action):
        self.observations.pop(0)


def test_a_rule_is_not_created_again_once_it_was_split():
    red, floor = Condition("RedWall", "%"), Condition("WhiteFloor", "%")
    grow = Prediction("RedWall", ">")
    split_first = Rule("1", And(red, floor), "F", grow, complement="2")
    split_second = Rule("2", And(red, Not(floor)), "F", Prediction("RedWall", "<="), complement="1", explore=True)
    seen = (Observation({"RedWall": (100, 160, 70)}), Observation({"RedWall": (200, 160, 70)}))
    agent = Agent(Replay(*seen), model=WorldModel(actions=("F",), rules=(split_first, split_second)))
    events = agent.step()
    assert [e.rule_id for e in events if isinstance(e, Surprise)] == ["2"]
    assert not any(isinstance(e, RuleCreated) for e in events)
    alone = Rule("2", And(red, Not(floor)), "F", Prediction("RedWall", "<="), explore=True)
    control = Agent(Replay(*seen), model=WorldModel(actions=("F",), rules=(alone,)))
    created = [e.rule for e in control.step() if isinstance(e, RuleCreated)]
    assert [(r.conditions, r.predictions) for r in created] == [(red, grow)]


def test_a_model_with_unknown_actions_is_refused():
    rule = Rule("1", Condition("RedWall", "%"), "FORWARD", Prediction("RedWall", ">"))
    with pytest.raises(ModelError, match="not offered"):
        Agent(SymbolicWorld(), model=WorldModel(actions=("FORWARD",), rules=(rule,)))


def test_a_model_given_at_the_start_is_learned_on():
    world, teacher = fresh(1)
    teacher.run(300)
    model = teacher.to_model()
    student = Agent(SymbolicWorld(pose=world.pose), seed=2, model=model)
    student.run(50)
    assert {r.id for r in model.rules} <= {r.id for r in student.rules}
    assert student.counters.actions == 50


def test_moving_the_robot_by_hand_is_observed_without_learning():
    world, agent = fresh(1)
    agent.run(10)
    rules = agent.rules
    world.pose = (0, 0, 2)
    assert agent.observe() == world.observe()
    assert agent.rules == rules and agent.counters.actions == 10


def test_the_learner_and_planner_are_engine_core():
    code = (
        "import sys, sbl_engine.learner, sbl_engine.planning, sbl_engine.symbolic_world, sbl_engine.environment; "
        "print('\\n'.join(sys.modules))"
    )
    loaded = set(
        subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    )
    assert "sbl_engine.learner.agent" in loaded
    assert not {m for m in loaded if m.startswith("sbl_engine.robot") or m.split(".")[0] in ("cv2", "pymunk", "z3")}


@pytest.mark.parametrize(
    "name",
    [
        "sbl_engine.environment",
        "sbl_engine.symbolic_world",
        "sbl_engine.learner.surprise",
        "sbl_engine.learner.creation",
        "sbl_engine.planning.goals",
        "sbl_engine.planning.prediction",
        "sbl_engine.planning.planner",
    ],
)
def test_the_docstring_examples_run(name):
    result = doctest.testmod(importlib.import_module(name))
    assert result.attempted > 0 and result.failed == 0
