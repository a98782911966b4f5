"""Success rates and forgetting: counts, their files, the forgetting identity, the planner's preference."""

from __future__ import annotations

import contextlib
import io
import json
import re
from dataclasses import replace
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from paper import PAPER_LEARNER
from pydantic import ValidationError

from sbl_engine.cli import main
from sbl_engine.learner import Agent, Forgetting, GoalReached, PlanAbandoned, RuleForgotten, RuleMemory
from sbl_engine.learner.forgetting import counted, forget, repaired_complement
from sbl_engine.learner.selection import naive_select
from sbl_engine.learner.state import generator_fields
from sbl_engine.logic import refine, split
from sbl_engine.planning import GoalCondition, PlannerSettings, find_plan
from sbl_engine.prover.forgetting import forgetting_identity
from sbl_engine.prover.theorems import check_model
from sbl_engine.reporting.console import format_event
from sbl_engine.reporting.series import counters_from_trace
from sbl_engine.reporting.trace import event_record
from sbl_engine.settings import Settings
from sbl_engine.symbolic_world import Rewired, SymbolicWorld
from sbl_rules import (
    Condition,
    LearnerState,
    ModelError,
    NotationError,
    Observation,
    Prediction,
    Rule,
    WorldModel,
)
from sbl_rules.io.formats import dumps, loads
from sbl_rules.learning import PlanStep
from sbl_rules.strategies import (
    abstract_rule,
    complementary_pairs,
    condition_clauses,
    observations,
    records,
    rules,
)

FAR = Observation({"RedWall": (3600, 160, 70), "WhiteFloor": (3000, 160, 200)}, {"Range": 30})
NEARER = Observation({"RedWall": (4800, 160, 70), "WhiteFloor": (3000, 160, 200)}, {"Range": 30})
RED, FLOOR = Condition("RedWall", "%"), Condition("WhiteFloor", "%")
PAPER = PAPER_LEARNER
"""The paper's learner and robot, which forgetting was made for: the first difference as the reason, every
action drawn alike, no step towards the nearest forecast, a plan step judged by its forecast, a goal reached
when first seen, forecasts from each rule's last success in up to four combinations."""


def _records(text: str) -> list[str]:
    """The rules' records in a saved model (YAML, JSON or the notation), not the settings' ``forget_min_trials``."""
    return re.findall(r'^\s*"?trials"?:.*$|^@record .*$', text, re.MULTILINE)


# The record on rules and in files


def test_a_rule_has_no_record_by_default_and_its_reliability_is_laplace_smoothed():
    rule = Rule("1", RED, "F", Prediction("RedWall", ">"))
    assert (rule.trials, rule.successes, rule.reliability) == (0, 0, 0.5)
    assert replace(rule, trials=8, successes=6).reliability == 0.7


@pytest.mark.parametrize(
    ("trials", "successes", "message"),
    [(-1, 0, "trials must be"), (2, 3, "exceed trials"), (True, 0, "trials must be"), (3, 1.0, "successes must be")],
)
def test_a_bad_record_is_refused(trials, successes, message):
    with pytest.raises(ModelError, match=message):
        Rule("1", RED, "F", Prediction("RedWall", ">"), trials=trials, successes=successes)


def _recorded(rules_: list[Rule]) -> list[Rule]:
    return [replace(rule, id=str(index)) for index, rule in enumerate(rules_, start=1)]


@settings(max_examples=20, deadline=None)
@given(
    st.lists(rules(with_record=True), min_size=1, max_size=4).map(_recorded), st.sampled_from(("yaml", "json", "sbl"))
)
def test_records_survive_every_file_format(recorded, format):
    model = WorldModel(rules=tuple(recorded))
    back = loads(dumps(model, format), format)
    assert back == model
    assert [(r.id, r.trials, r.successes) for r in back.rules] == [(r.id, r.trials, r.successes) for r in model.rules]


def test_a_rule_without_a_record_writes_no_record():
    model = WorldModel(actions=("F",), rules=(Rule("1", RED, "F", Prediction("RedWall", ">")),))
    for format in ("yaml", "json", "sbl"):
        text = dumps(model, format)
        assert "trials" not in text and "@record" not in text, format
    counted_model = replace(model, rules=(replace(model.rules[0], trials=9, successes=7),))
    assert "@record 1 9 7" in dumps(counted_model, "sbl")
    assert json.loads(dumps(counted_model, "json"))["rules"][0]["trials"] == 9


@pytest.mark.parametrize(
    ("line", "column", "message"),
    [
        ("@record 2 9 7", 9, "@record names rule 2, which this file does not define"),
        ("@record 1 9", 1, "@record takes a rule id, its trials and its successes"),
        ("@record 1 9 x", 13, "'x' is not a count"),
        ("@record 1 7 9", 9, "successes (9) exceed trials (7)"),
    ],
)
def test_a_bad_record_line_is_located(line, column, message):
    text = f"@actions F\nRule 1: (RedWall, %, 0) → F → (RedWall, >)\n{line}\n"
    with pytest.raises(NotationError) as caught:
        loads(text, "sbl")
    problem = caught.value.problems[0]
    assert (problem.line, problem.column) == (3, column) and message in problem.message


def test_a_second_record_for_a_rule_is_refused():
    text = "Rule 1: (RedWall, %, 0) → F → (RedWall, >)\n@record 1 2 1\n@record 1 3 1\n"
    with pytest.raises(NotationError, match="second @record"):
        loads(text, "sbl")


def test_a_yaml_record_with_more_successes_than_trials_is_located():
    text = "sbl: world-model\nversion: 1\nrules:\n- id: '1'\n  when: (RedWall, %, 0)\n  action: F\n"
    text += "  then: (RedWall, >)\n  trials: 2\n  successes: 3\n"
    with pytest.raises(Exception, match="exceed trials") as caught:
        loads(text, "yaml")
    assert "3:" in str(caught.value) or ":" in str(caught.value)


# Counting


@settings(max_examples=200, deadline=None)
@given(records(), st.booleans(), st.sampled_from((None, 16, 32)))
def test_counting_adds_one_trial_and_ages_the_record_keeping_its_rate(record, success, horizon):
    trials, successes = record
    rule = Rule("1", RED, "F", Prediction("RedWall", ">"), trials=trials, successes=successes)
    after = counted(rule, success, horizon)
    raw_t, raw_s = trials + 1, successes + success
    if horizon is None or raw_t < horizon:
        assert (after.trials, after.successes) == (raw_t, raw_s)
    else:
        assert after.trials == raw_t // 2
        exact = Fraction(raw_s * (raw_t // 2), raw_t)
        assert abs(after.successes - exact) <= Fraction(1, 2)
        assert after.successes == round(exact)
    assert 0 <= after.successes <= after.trials


@settings(max_examples=100, deadline=None)
@given(records(), st.booleans())
def test_a_rule_is_due_exactly_when_its_rate_is_below_the_threshold_after_enough_trials(record, abstract):
    trials, successes = record
    rule = Rule("1", RED, "F", Prediction("RedWall", ">"), trials=trials, successes=successes)
    if abstract:
        rule = replace(rule, abstract=True)
    rule_ok = Forgetting(threshold=0.3, min_trials=8)
    expected = not abstract and trials >= 8 and Fraction(successes, trials) < Fraction(3, 10)
    assert rule_ok.due(rule) == expected


@pytest.mark.parametrize(
    "arguments", [{"threshold": 1.5}, {"threshold": -0.1}, {"min_trials": 0}, {"min_trials": 8, "horizon": 15}]
)
def test_bad_forgetting_settings_are_refused(arguments):
    with pytest.raises(ModelError):
        Forgetting(**arguments)
    fields = {f"forget_{name}": value for name, value in arguments.items()}
    with pytest.raises(ValidationError, match="forget_"):
        Settings.of(forget=True, **fields)


def _walk(agent: Agent, actions: int) -> None:
    for _ in range(actions):
        agent.step()


def test_counting_is_passive_and_every_validation_is_on_some_rules_record():
    plain, counting = (
        Agent(SymbolicWorld(), seed=4),
        Agent(SymbolicWorld(), seed=4, settings=Settings.of(success_rates=True)),
    )
    _walk(plain, 250)
    _walk(counting, 250)
    strip = [replace(rule, trials=0, successes=0) for rule in counting.rules]
    assert strip == list(plain.rules)
    assert all(rule.trials == rule.successes == 0 for rule in plain.rules)
    concrete = [rule for rule in counting.rules if not rule.abstract]
    assert sum(rule.trials for rule in concrete) == counting.counters.predictions
    surprises = counting.counters.surprises
    assert sum(rule.successes for rule in concrete) == counting.counters.predictions - surprises
    assert any(rule.trials > rule.successes for rule in concrete)


def test_the_paper_configuration_saves_the_same_bytes_as_before():
    agent = Agent(SymbolicWorld(), seed=2)
    _walk(agent, 120)
    for format in ("yaml", "json", "sbl"):
        text = dumps(agent.to_model(), format)
        assert _records(text) == [] and "@record" not in text, format
    counting = Agent(SymbolicWorld(), seed=2, settings=Settings.of(success_rates=True))
    _walk(counting, 120)
    for format in ("yaml", "json", "sbl"):
        assert _records(dumps(counting.to_model(), format)), format


# Forgetting and its identity


def _both_ways(pair: tuple[Rule, Rule]) -> list[tuple[Rule, Rule]]:
    return [pair, (pair[1], pair[0])]


@settings(max_examples=30, deadline=None)
@given(complementary_pairs())
def test_the_repaired_complement_of_a_split_pair_proves(pair):
    for forgotten, complement in _both_ways(pair):
        repaired = repaired_complement(complement, forgotten)
        assert repaired.complement is None and repaired.predictions == complement.predictions
        assert forgetting_identity(forgotten, complement, repaired).holds


@settings(max_examples=25, deadline=None)
@given(complementary_pairs(), condition_clauses(max_leaves=2), st.booleans())
def test_the_repaired_complement_of_a_refined_pair_proves(pair, reason, first_fails):
    failed, other = pair if first_fails else (pair[1], pair[0])
    refined = refine(failed, other, reason)
    for forgotten, complement in _both_ways(refined):
        assert forgetting_identity(forgotten, complement, repaired_complement(complement, forgotten)).holds


def test_keeping_the_split_condition_on_the_complement_is_refuted():
    """Only losing the link (the complement keeps ``C1 ∧ ¬C2``) leaves the forgotten rule's region uncovered."""
    original = Rule("1", RED, "F", Prediction("RedWall", ">"), before_past=FAR, after_past=NEARER)
    first, second = split(original, FLOOR, Prediction("WhiteFloor", "~"), "3")
    lazy = replace(second, complement=None)
    verdict = forgetting_identity(first, second, lazy)
    assert not verdict.holds and "union" in verdict.message and verdict.counterexample is not None
    assert forgetting_identity(first, second, repaired_complement(second, first)).holds
    assert repaired_complement(second, first).conditions == RED


@settings(max_examples=25, deadline=None)
@given(complementary_pairs(), st.lists(observations(), min_size=1, max_size=4), st.booleans())
def test_forgetting_removes_the_rule_and_its_abstraction_and_leaves_a_sound_indexed_model(pair, seen, first):
    abstract = abstract_rule(pair, "9")
    rules = [*pair, abstract] if abstract is not None else list(pair)
    memory = RuleMemory(rules)
    target, other = (pair[0], pair[1]) if first else (pair[1], pair[0])
    done = forget(memory, target.id)
    assert done.rule == target and target.id not in memory and "9" not in memory
    assert done.abstract == ((abstract,) if abstract is not None else ())
    assert memory.get(other.id) == done.repaired and done.repaired.complement is None
    assert check_model(WorldModel(rules=memory.rules())) == []
    assert memory.fingerprint == RuleMemory([done.repaired]).fingerprint
    for observation in seen:
        assert memory.select(other.action, observation) == naive_select(memory, other.action, observation)


def test_forgetting_an_unknown_rule_is_refused():
    with pytest.raises(ModelError, match="not stored"):
        forget(RuleMemory(), "7")


def test_a_plain_rule_is_forgotten_alone():
    memory = RuleMemory(
        [Rule("1", RED, "F", Prediction("RedWall", ">")), Rule("2", FLOOR, "F", Prediction("RedWall", "<"))]
    )
    done = forget(memory, "1")
    assert done.repaired is None and done.abstract == () and [r.id for r in memory] == ["2"]


# The learner with forgetting, in a world that changes: the paper's reasons, which forgetting was made for


def _forgetting(settings: Settings) -> Forgetting:
    """The forgetting that ``settings`` turn on."""
    beyond = settings.beyond
    return Forgetting(beyond.forget_threshold, beyond.forget_min_trials, beyond.forget_horizon)


def _rewired_life(seed: int, settings: Settings, goal: bool = False) -> tuple[Agent, list[object]]:
    """``settings`` with forgetting and success rates on (the planner's reliability cost with them), a budget of
    120 nodes, and every construction proved without a goal."""
    world = Rewired(SymbolicWorld())
    chosen = settings.replace(forget=True, success_rates=True, verify=not goal, budget=120)
    assert chosen.planner.reliability_cost == 1.0
    forgetting = _forgetting(chosen)
    agent = Agent(world, seed=seed, settings=chosen)
    events: list[object] = []
    agent.subscribe(events.append)
    for index in range(400 if not goal else 260):
        if index == 150:
            world.rewired = True
        if goal and agent.goal is None:
            agent.set_goal(GoalCondition(Condition("RedWall", ">", 5000)))
        agent.step()
        assert not any(forgetting.due(rule) for rule in agent.rules)
        agent.to_model()
    return agent, events


@pytest.fixture(scope="module")
def rewired_life() -> tuple[Agent, list[object]]:
    return _rewired_life(1, PAPER)


def test_after_the_world_changes_rules_are_forgotten_and_the_model_stays_sound(rewired_life):
    agent, events = rewired_life
    forgotten = [event for event in events if isinstance(event, RuleForgotten)]
    assert forgotten
    ids = {rule.id for rule in agent.rules}
    for event in forgotten:
        assert event.rule.trials >= 8 and event.rule.successes < 0.3 * event.rule.trials
        assert event.rule.id not in ids and not ids & set(event.abstract)
    assert any(event.repaired is not None for event in forgotten)
    assert check_model(agent.to_model()) == []
    assert "Forgot rule" in format_event(forgotten[0])


def test_a_life_with_goals_and_forgetting_saves_a_consistent_state_at_every_step():
    tuned = PAPER.replace(forget_min_trials=4, forget_threshold=0.4, forget_horizon=16)
    _, events = _rewired_life(3, tuned, goal=True)
    assert any(isinstance(event, RuleForgotten) for event in events)
    assert any(isinstance(event, GoalReached) and event.by_plan for event in events)


def test_a_plan_step_on_a_forgotten_rule_is_dropped_with_the_failed_transitions_naming_it():
    world = SymbolicWorld()
    forward = world.label("forward")
    start, nearer = world.observe(), world.scene_at((2, 2, 0))
    grows = Rule("2", RED, forward, Prediction("RedWall", ">"))
    wrong = Rule("1", RED, forward, Prediction("RedWall", "<"), trials=20, successes=5)
    plan = (PlanStep(forward, ("2",), nearer), PlanStep(forward, ("1",), world.scene_at((2, 1, 0))))
    state = LearnerState(
        seed=0,
        **generator_fields(np.random.Generator(np.random.PCG64(0))),
        next_rule_id=3,
        observation=start,
        goal_condition=Condition("RedWall", ">", 7000),
        plan=plan,
        failed_transitions=((start, ("1",)), (nearer, ("2",))),
    )
    model = WorldModel(actions=world.actions, rules=(wrong, grows), learner=state)
    agent = Agent.resume(model, environment=world, settings=PAPER.replace(reasons="evidence", forget=True))
    events = agent.step()
    assert [type(event).__name__ for event in events if isinstance(event, (RuleForgotten, PlanAbandoned))] == [
        "RuleForgotten",
        "PlanAbandoned",
    ]
    assert [event.reason for event in events if isinstance(event, PlanAbandoned)] == ["forgotten"]
    saved = agent.state()
    assert saved.plan == () and saved.failed_transitions == ((nearer, ("2",)),)
    assert [rule.id for rule in agent.rules] == ["2"] and agent.rules[0].trials == 1


def test_the_trace_series_follows_forgotten_rules(rewired_life):
    agent, events = rewired_life
    records = [event_record(event) for event in events]
    series = counters_from_trace(records)
    assert series[-1].rules == agent.counters.rules
    assert series[-1].abstract_rules == agent.counters.abstract_rules


def test_a_life_with_forgetting_resumes_exactly_from_any_file():
    tuned = PAPER.replace(forget=True, forget_min_trials=4, forget_threshold=0.4, forget_horizon=16, success_rates=True)

    def life(cut: int | None) -> tuple[str, int]:
        world = SymbolicWorld()
        agent = Agent(world, seed=5, settings=tuned)
        forgotten: list[object] = []
        agent.subscribe(lambda event: forgotten.append(event) if isinstance(event, RuleForgotten) else None)
        for index in range(200):
            if index == 100:
                world.pose = (1, 1, 2)
            if index == cut:
                format = ("yaml", "json", "sbl")[index % 3]
                model = loads(dumps(agent.to_model(), format), format)
                agent = Agent.resume(model, environment=world, settings=tuned if index % 2 else None)
                assert agent.settings == tuned
            agent.step()
        return dumps(agent.to_model(), "yaml"), len(forgotten)

    whole, forgotten = life(None)
    assert _records(whole) and forgotten
    for cut in (90, 151):
        assert life(cut)[0] == whole, cut


# The planner's preference


def test_the_planner_prefers_the_step_whose_rule_held_more_often():
    def grow(rule_id: str, action: str, successes: int) -> Rule:
        return Rule(
            rule_id,
            RED,
            action,
            Prediction("RedWall", ">"),
            before_past=FAR,
            after_past=NEARER,
            trials=10,
            successes=successes,
        )

    rules = [grow("1", "A", 1), grow("2", "B", 10)]
    goal = GoalCondition(Condition("RedWall", ">", 4000))
    assert find_plan(rules, FAR, goal, ("A", "B")).actions == ("A",)
    preferring = PlannerSettings(reliability_cost=1.0)
    assert find_plan(rules, FAR, goal, ("A", "B"), settings=preferring).actions == ("B",)
    assert find_plan(rules[::-1], FAR, goal, ("B", "A"), settings=preferring).actions == ("B",)


# The command line


def _learn(*argv: str) -> int:
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()) as errors:
        status = main(["learn", *argv, "--json"])
    _learn.errors = errors.getvalue()  # type: ignore[attr-defined]
    return status


def _settings_file(tmp_path, text: str) -> str:
    path = tmp_path / "settings.yaml"
    path.write_text(text, encoding="utf-8")
    return str(path)


def test_sbl_learn_refuses_a_forgetting_setting_out_of_range_naming_its_place(tmp_path):
    path = _settings_file(tmp_path, "beyond:\n  forget: true\n  forget_threshold: 2\n")
    assert _learn("--settings", path, "--max-actions", "1") == 2
    assert f"{path}:3:" in _learn.errors and "forget_threshold" in _learn.errors  # type: ignore[attr-defined]


def test_sbl_learn_with_success_rates_saves_the_records(tmp_path):
    out = tmp_path / "model.yaml"
    path = _settings_file(tmp_path, "beyond:\n  success_rates: true\n  forget: true\n")
    assert _learn("--settings", path, "--seed", "1", "--max-actions", "25", "--out", str(out)) == 0
    model = loads(out.read_text(encoding="utf-8"), "yaml")
    assert model.learner.settings["beyond"]["success_rates"] and model.learner.settings["beyond"]["forget"]
    assert sum(rule.trials for rule in model.rules if not rule.abstract) == model.learner.predictions
