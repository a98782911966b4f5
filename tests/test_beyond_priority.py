"""The learned surprise-analysis priority and feature abstraction (section VIII)."""

import contextlib
import doctest
import importlib
import io
import itertools
import json
from dataclasses import replace

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import ValidationError

from sbl_engine.cli import main
from sbl_engine.experiments.run import run_learning
from sbl_engine.learner import Agent, Learner, RuleCreated, RuleMemory
from sbl_engine.learner.priority import OperatorRecord, adapted_priority, records_changes, smoothed_rates
from sbl_engine.learner.transfer import transfers
from sbl_engine.settings import Settings
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import And, Condition, LearnerState, ModelError, ModelFileError, Not, Observation, Prediction, Rule
from sbl_rules.io.formats import dumps, loads
from sbl_rules.ops import Op, parse_op
from sbl_rules.roles import VARIABLE, feature_schemas, format_schema, instantiate, rename, rules_saved
from sbl_rules.strategies import FEATURES, actions, condition_clauses, prediction_clauses, rule_ids

SET_B = tuple(parse_op(s) for s in "% ~ x> x< > < =".split())
SET_C = tuple(parse_op(s) for s in "% ~ > < = x> x<".split())


def rules_over(pool):
    """Plain rules whose clauses name only features of ``pool``."""
    made = st.builds(
        Rule, rule_ids(), condition_clauses(pool, max_leaves=3), actions(), prediction_clauses(pool, max_leaves=2)
    )
    return made.filter(lambda rule: rule.conditions.features() | rule.predictions.features())


priorities = st.permutations(list(Op)).flatmap(lambda ops: st.integers(1, len(ops)).map(lambda n: tuple(ops[:n])))


@st.composite
def counted(draw, ops):
    """Counts (predictions, surprises) for some of ``ops``."""
    chosen = draw(st.lists(st.sampled_from(ops), unique=True))
    result = {}
    for op in chosen:
        total = draw(st.integers(0, 50))
        result[op] = (total, draw(st.integers(0, total)))
    return result


@st.composite
def priorities_and_counts(draw):
    given_order = draw(priorities)
    return given_order, draw(counted(given_order))


# The adapted order: laws


@settings(max_examples=150)
@given(priorities_and_counts())
def test_the_adapted_order_is_the_given_one_rearranged_with_only_the_strict_relations_moved(case):
    given_order, counts = case
    adapted = adapted_priority(given_order, counts)
    assert sorted(adapted) == sorted(given_order)
    for place, op in enumerate(given_order):
        if not records_changes(op):
            assert adapted[place] == op
    assert [records_changes(op) for op in adapted] == [records_changes(op) for op in given_order]


@settings(max_examples=150)
@given(priorities_and_counts())
def test_strict_relations_come_in_order_of_their_rate_and_ties_in_the_given_order(case):
    given_order, counts = case
    adapted = [op for op in adapted_priority(given_order, counts) if records_changes(op)]
    rates = smoothed_rates(adapted, counts)
    for first, second in itertools.pairwise(adapted):
        assert rates[first] <= rates[second]
        if rates[first] == rates[second]:
            assert given_order.index(first) < given_order.index(second)


@settings(max_examples=100)
@given(priorities)
def test_without_counts_the_order_is_the_given_one(given_order):
    assert adapted_priority(given_order, {}) == given_order
    assert OperatorRecord().order(given_order) == given_order


@settings(max_examples=150)
@given(priorities_and_counts(), st.data())
def test_another_surprise_never_moves_an_operator_earlier(case, data):
    given_order, counts = case
    movable = [op for op in given_order if records_changes(op)]
    if not movable:
        return
    op = data.draw(st.sampled_from(movable))
    predictions, surprises = counts.get(op, (0, 0))
    worse = {**counts, op: (predictions + 1, surprises + 1)}
    assert adapted_priority(given_order, worse).index(op) >= adapted_priority(given_order, counts).index(op)


def test_an_operator_not_tried_overtakes_one_whose_rules_were_surprised():
    counts = {parse_op(">"): (10, 1), parse_op("<"): (10, 0)}
    assert " ".join(op.symbol for op in adapted_priority(SET_C, counts)) == "% ~ < x> = x< >"
    counts = {parse_op(">"): (10, 1), parse_op("<"): (10, 1), parse_op("x>"): (30, 1), parse_op("x<"): (3, 2)}
    assert " ".join(op.symbol for op in adapted_priority(SET_C, counts)) == "% ~ x> > = < x<"


# The record


def _rule(rule_id, feature, op, action="FORWARD"):
    return Rule(rule_id, Condition(feature, "%"), action, Prediction(feature, op))


def test_the_record_counts_each_rule_for_the_operator_of_its_p1_and_a_complement_for_its_rule():
    record = OperatorRecord()
    grows, moves = _rule("1", "RedWall", ">"), _rule("2", "RedWall", "x<", "LEFT")
    record.created(grows)
    record.created(moves)
    record.split("1", "3")
    record.validated(grows, surprised=True)
    record.validated(replace(grows, id="3"), surprised=False)
    record.validated(moves, surprised=False)
    record.validated(_rule("9", "RedWall", "<"), surprised=True)
    assert record.counts == {(None, Op.GT): (2, 1), (None, Op.X_LT): (1, 0)}
    assert record.saved_origins() == (("1", Op.GT), ("2", Op.X_LT), ("3", Op.GT))
    by_action = OperatorRecord(per_action=True)
    by_action.created(moves)
    by_action.validated(moves, surprised=True)
    assert by_action.saved_counts() == (("LEFT", Op.X_LT, 1, 1),)
    assert by_action.order(SET_B, "LEFT") == tuple(parse_op(s) for s in "% ~ x> > < x< =".split())
    assert by_action.order(SET_B, "FORWARD") == SET_B


def test_creation_takes_the_change_the_adapted_order_puts_first():
    before = Observation({"RedWall": (3000, 100, 70)})
    after = Observation({"RedWall": (3200, 140, 70)})
    plain = Learner(RuleMemory(), SET_C)
    plain.learn(0, before, "LEFT", after, [])
    assert plain.memory.rules()[0].predictions == Prediction("RedWall", ">")
    record = OperatorRecord([(None, Op.GT, 10, 4)])
    learning = Learner(RuleMemory(), SET_C, operators=record)
    assert learning.creation_priority("LEFT") == tuple(parse_op(s) for s in "% ~ < x> = x< >".split())
    learning.learn(0, before, "LEFT", after, [])
    (created,) = learning.memory.rules()
    assert created.predictions == Prediction("RedWall", "x>")
    assert record.origins == {created.id: Op.X_GT}


# Saved with the learner state


def test_an_agent_without_the_switch_saves_no_operator_counts():
    agent = Agent(SymbolicWorld(), seed=1)
    agent.run(40)
    state = agent.state()
    assert state.operator_counts == () and state.rule_operators == ()
    assert "operator_counts" not in dumps(agent.to_model(), "yaml")


def test_the_counts_round_trip_through_every_format():
    agent = Agent(SymbolicWorld(), seed=2, settings=Settings.of(priority_learning="action"))
    agent.run(60)
    model = agent.to_model()
    assert model.learner.operator_counts and model.learner.rule_operators
    for form in ("yaml", "json", "sbl"):
        assert loads(dumps(model, form), form) == model


def test_bad_counts_are_refused_with_their_place():
    with pytest.raises(ModelError, match="surprises <= predictions"):
        LearnerState(seed=0, rng_state=1, rng_inc=1, operator_counts=((None, Op.GT, 1, 2),))
    with pytest.raises(ModelError, match="counted twice"):
        LearnerState(seed=0, rng_state=1, rng_inc=1, operator_counts=((None, Op.GT, 1, 0), (None, Op.GT, 2, 0)))
    text = dumps(Agent(SymbolicWorld(), seed=2, settings=Settings.of(priority_learning="operator")).to_model(), "yaml")
    assert text.count("\nlearner:\n") == 1
    text = text.replace(
        "\nlearner:\n", "\nlearner:\n  operator_counts:\n  - {operator: '>', predictions: 1, surprises: 3}\n"
    )
    with pytest.raises(ModelFileError) as caught:
        loads(text, "yaml", source="m.yaml")
    assert "m.yaml:" in str(caught.value) and "must not exceed predictions" in str(caught.value)


@pytest.mark.parametrize("mode", ["operator", "action"])
def test_a_learner_that_learns_its_priority_resumes_exactly(mode):
    learning = Settings.of(priority_learning=mode)
    whole = Agent(SymbolicWorld(pose=(1, 3, 0)), seed=5, settings=learning)
    whole.run(160)
    first = Agent(SymbolicWorld(pose=(1, 3, 0)), seed=5, settings=learning)
    world = first._env
    first.run(70)
    model = loads(dumps(first.to_model(), "yaml"), "yaml")
    with pytest.raises(ModelError, match=r"beyond\.priority_learning"):
        Agent.resume(model, environment=SymbolicWorld(pose=world.pose), settings=Settings())
    resumed = Agent.resume(model, environment=SymbolicWorld(pose=world.pose))
    assert resumed.settings == learning
    resumed.run(90)
    assert dumps(resumed.to_model(), "yaml") == dumps(whole.to_model(), "yaml")
    assert whole.state().operator_counts


def test_an_unknown_mode_is_refused():
    with pytest.raises(ValidationError, match="priority_learning"):
        Settings.of(priority_learning="sometimes")
    with pytest.raises(ModelError, match=r"beyond\.priority_learning"):
        Settings.from_data({"beyond": {"priority_learning": "sometimes"}})


def test_sbl_learn_learns_the_priority_and_resumes_byte_identically(tmp_path):
    whole, part = tmp_path / "whole.yaml", tmp_path / "part.yaml"
    learning = tmp_path / "priority.yaml"
    learning.write_text("beyond:\n  priority_learning: action\n", encoding="utf-8")
    command = ("learn", "--preset", "C", "--seed", "1", "--settings", str(learning), "--json")
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main([*command, "--max-actions", "40", "--out", str(whole)]) == 0
        assert main([*command, "--max-actions", "15", "--out", str(part)]) == 0
        assert main(["learn", "--resume", str(part), "--json", "--max-actions", "40", "--out", str(part)]) == 0
    summaries = [json.loads(line) for line in out.getvalue().splitlines()]
    for summary in summaries:
        assert set(summary["creation_priority"]) == {"FORWARD", "BACKWARD", "LEFT", "RIGHT"}
    assert part.read_bytes() == whole.read_bytes()
    assert b"operator_counts" in whole.read_bytes()


def test_run_learning_on_set_c_moves_a_surprised_size_operator_behind_the_untried_ones():
    result = run_learning(preset="C", seed=0, max_actions=80, settings=Settings.of(priority_learning="action"))
    agent = result.agent
    record = agent._learner.operators
    assert record.counts
    for action in agent.actions:
        order = agent.creation_priority(action)
        counts = {op: c for (a, op), c in record.counts.items() if a == action}
        surprised = [op for op, (_, s) in counts.items() if s and records_changes(op)]
        untried = [op for op in SET_C if records_changes(op) and op not in counts]
        for worse in surprised:
            for fresh in untried:
                assert order.index(fresh) < order.index(worse), (action, order)
    assert agent.to_model().priority == SET_C


# Feature schemas


@settings(max_examples=100)
@given(rules_over(FEATURES[:3]), st.sampled_from(FEATURES[3:]))
def test_renaming_to_an_unused_feature_and_back_is_the_identity(rule, fresh):
    for name in rule.conditions.features() | rule.predictions.features():
        there = rename(rule.conditions, name, fresh)
        assert name not in there.features()
        assert (fresh in there.features()) == (name in rule.conditions.features())
        assert rename(there, fresh, name) == rule.conditions
        assert rename(rename(rule.predictions, name, fresh), fresh, name) == rule.predictions


@settings(max_examples=100)
@given(st.lists(rules_over(FEATURES[:2]), min_size=1, max_size=4), st.sampled_from(FEATURES[2:]))
def test_every_schema_instantiates_to_the_rules_it_stands_for(originals, other):
    copies = []
    for index, rule in enumerate(originals):
        source = sorted(rule.conditions.features() | rule.predictions.features())[0]
        copies.append(
            replace(
                rule,
                id=f"c{index}",
                conditions=rename(rule.conditions, source, other),
                predictions=rename(rule.predictions, source, other),
            )
        )
    everything = [replace(rule, id=f"o{index}") for index, rule in enumerate(originals)] + copies
    schemas = feature_schemas(everything)
    by_id = {rule.id: rule for rule in everything}
    seen = [rule_id for schema in schemas for rule_id in schema.rules]
    assert len(seen) == len(set(seen))
    for schema in schemas:
        assert len(schema.features) == len(schema.rules) >= 2 and list(schema.features) == sorted(schema.features)
        for name, rule_id in zip(schema.features, schema.rules, strict=True):
            made = instantiate(schema, name)
            assert (made.conditions, made.predictions) == (by_id[rule_id].conditions, by_id[rule_id].predictions)
    assert rules_saved(schemas) == len(seen) - len(schemas)
    if any(len(rule.conditions.features() | rule.predictions.features()) == 1 for rule in originals):
        assert schemas


def _walls(*names, start=1):
    return [_rule(str(i), name, ">") for i, name in enumerate(names, start)]


def test_the_four_walls_make_one_schema_that_saves_three_rules():
    models = [*_walls("RedWall", "BlueWall", "GreenWall", "YellowWall"), _rule("9", "RedWall", "x<", "LEFT")]
    (schema,) = feature_schemas(models)
    assert schema.features == ("BlueWall", "GreenWall", "RedWall", "YellowWall")
    assert rules_saved([schema]) == 3
    assert format_schema(schema) == (
        f"for {VARIABLE} in {{BlueWall, GreenWall, RedWall, YellowWall}}: "
        f"RULE ({VARIABLE}, %, 0) -> FORWARD -> ({VARIABLE}, >)  [rules 2, 3, 1, 4]"
    )


def test_rules_that_differ_in_more_than_the_feature_are_no_schema():
    conditions = And(Condition("BlueWall", "%"), Not(Condition("BlueWall", ">", 3000)))
    split = Rule("2", conditions, "FORWARD", Prediction("BlueWall", ">"))
    assert feature_schemas([_rule("1", "RedWall", ">"), split, _rule("3", "GreenWall", "<")]) == ()


def test_sbl_export_lists_the_schemas(tmp_path):
    agent = Agent(SymbolicWorld(), seed=3)
    agent.run(200)
    path = tmp_path / "m.yaml"
    path.write_text(dumps(agent.to_model(), "yaml"), encoding="utf-8")
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["export", str(path), "--to", "schemas"]) == 0
    lines = out.getvalue().splitlines()
    schemas = feature_schemas(agent.rules)
    assert lines[:-1] == [format_schema(schema) for schema in schemas]
    assert lines[-1].endswith(f"({rules_saved(schemas)} fewer)")


# Feature abstraction in the learner


def test_a_wall_not_yet_experienced_gets_the_rule_its_role_has():
    memory = RuleMemory(_walls("RedWall", "BlueWall"))
    learner = Learner(memory, SET_B, next_rule_id=3, feature_abstraction=True)
    before = Observation({"GreenWall": (2000, 160, 70), "RedWall": (500, 20, 70)})
    grew = Observation({"GreenWall": (2600, 160, 70), "RedWall": (500, 20, 70)})
    outcome = learner.learn(0, before, "FORWARD", grew, memory.select("FORWARD", before))
    created = [event.rule for event in outcome.events if isinstance(event, RuleCreated)]
    assert (created[0].conditions, created[0].predictions) == (
        Condition("GreenWall", "%"),
        Prediction("GreenWall", ">"),
    )
    assert created[0].before_past == before and learner.transferred == 1
    shrank = Observation({"GreenWall": (1500, 160, 70)})
    assert list(transfers(tuple(_walls("RedWall", "BlueWall")), before, "FORWARD", shrank)) == []


def test_no_transfer_without_the_switch_or_a_schema_of_two_features():
    before = Observation({"GreenWall": (2000, 160, 70)})
    after = Observation({"GreenWall": (2600, 160, 70), "WhiteFloor": (3000, 160, 200)})
    assert list(transfers(tuple(_walls("RedWall")), before, "FORWARD", after)) == []
    floor = (Condition("WhiteFloor", "~"), Prediction("WhiteFloor", "%"))
    green = (Condition("GreenWall", "%"), Prediction("GreenWall", ">"))
    for switch, made in ((False, [floor]), (True, [green, floor])):
        learner = Learner(RuleMemory(_walls("RedWall", "BlueWall")), SET_B, next_rule_id=3, feature_abstraction=switch)
        learner.learn(0, before, "FORWARD", after, [])
        assert [(rule.conditions, rule.predictions) for rule in learner.memory.rules()[2:]] == made
        assert learner.transferred == int(switch)


def test_feature_abstraction_on_the_box_is_deterministic_and_resumes_exactly():
    abstraction = Settings.of(feature_abstraction=True)
    whole = Agent(SymbolicWorld(pose=(1, 3, 0)), seed=4, settings=abstraction)
    whole.run(200)
    again = Agent(SymbolicWorld(pose=(1, 3, 0)), seed=4, settings=abstraction)
    world = again._env
    again.run(100)
    resumed = Agent.resume(again.to_model(), environment=SymbolicWorld(pose=world.pose), settings=abstraction)
    resumed.run(100)
    assert resumed.to_model() == whole.to_model()
    assert whole._learner.transferred > 0


@pytest.mark.parametrize("name", ["sbl_engine.learner.priority", "sbl_rules.roles"])
def test_the_examples_in_the_docstrings_hold(name):
    result = doctest.testmod(importlib.import_module(name))
    assert result.attempted > 0 and result.failed == 0
