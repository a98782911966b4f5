"""The rule store: indexed selection equals a plain scan, shared atoms, duplicates, lineage."""

from dataclasses import replace

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_engine.learner.memory import RuleMemory
from sbl_engine.learner.selection import naive_select
from sbl_rules import And, Condition, ModelError, Not, Observation, Or, Prediction, Rule
from sbl_rules.strategies import ACTIONS, condition_clauses, observations, prediction_clauses

RED, FLOOR, CLOSE = Condition("RedWall", "%"), Condition("WhiteFloor", "%"), Condition("RedWall", ">", 3000)
GROW = Prediction("RedWall", ">")
SEEN = Observation({"RedWall": (4800, 160, 70), "WhiteFloor": (3000, 160, 200)}, {"Range": 30})


CONDITIONS = condition_clauses(max_leaves=4)
PREDICTIONS = prediction_clauses(max_leaves=2)


@st.composite
def rule_sets(draw):
    count = draw(st.integers(0, 12))
    rules = []
    for index in range(count):
        rules.append(
            Rule(
                str(index),
                draw(CONDITIONS),
                draw(st.sampled_from(ACTIONS)),
                draw(PREDICTIONS),
                abstract=draw(st.booleans()) and draw(st.booleans()),
            )
        )
    return rules


@settings(max_examples=150, deadline=None)
@given(rule_sets(), observations(), st.sampled_from(ACTIONS))
def test_indexed_selection_is_the_plain_scan(rules, observation, action):
    memory = RuleMemory(rules)
    assert memory.select(action, observation) == naive_select(rules, action, observation)
    abstract = [r for r in rules if r.abstract and r.action == action]
    expected = [r for r in abstract if naive_select([replace(r, abstract=False, sources=())], action, observation)]
    assert [r.id for r in memory.select(action, observation, abstract=True)] == [r.id for r in expected]


def test_each_distinct_atom_is_evaluated_once_per_observation():
    rules = [Rule(str(i), And(RED, CLOSE, Condition("Range", ">", i)), "F", GROW) for i in range(10)]
    memory = RuleMemory(rules)
    view = memory.view(SEEN)
    memory.select("F", view)
    memory.select("F", view)
    assert view.evaluations == 12
    assert memory.atoms == 12


def test_rules_whose_guard_fails_are_not_looked_at():
    rules = [Rule(str(i), And(Condition(f"Wall{i}", "%"), Condition(f"Wall{i}", ">", 5)), "F", GROW) for i in range(50)]
    memory = RuleMemory(rules)
    view = memory.view(SEEN)
    assert memory.select("F", view) == []
    assert view.evaluations == 0


def test_selection_keeps_learning_order_and_filters_by_action():
    first = Rule("1", RED, "F", GROW)
    second = Rule("2", Condition("Range", "%"), "F", Prediction("Range", "<"))
    other = Rule("3", RED, "B", Prediction("RedWall", "<"))
    memory = RuleMemory([first, second, other])
    assert memory.select("F", SEEN) == [first, second]
    memory.replace(replace(first, conditions=And(RED, FLOOR)))
    assert [r.id for r in memory.select("F", SEEN)] == ["1", "2"]
    assert memory.select("X", SEEN) == []


def test_abstract_rules_are_never_selected_for_prediction():
    abstract = Rule("5", RED, "F", Prediction("WhiteFloor", "~"), abstract=True, sources=("1", "3"))
    memory = RuleMemory([abstract])
    assert memory.select("F", SEEN) == []
    assert memory.select("F", SEEN, abstract=True) == [abstract]
    assert memory.abstraction_of(("3", "1")) is abstract


def test_replacing_a_rule_reindexes_it():
    memory = RuleMemory([Rule("1", RED, "F", GROW)])
    memory.replace(Rule("1", Condition("BlueWall", "%"), "F", GROW))
    assert memory.select("F", SEEN) == []
    assert memory.select("F", Observation({"BlueWall": (1, 0, 0)}))[0].id == "1"


def test_duplicates_are_found_by_the_normalised_clauses():
    stored = Rule("1", And(RED, Not(Or(FLOOR, CLOSE))), "F", Not(Prediction("RedWall", "<=")))
    memory = RuleMemory([stored])
    same = Rule("9", And(RED, Not(FLOOR), Not(CLOSE)), "F", GROW)
    assert memory.duplicate_of(same) is stored
    assert memory.duplicate_of(replace(same, action="B")) is None
    assert memory.duplicate_of(stored) is None


def test_duplicates_can_be_found_by_a_semantic_test():
    memory = RuleMemory([Rule("1", And(RED, Condition("RedWall", ">", 5)), "F", GROW)])
    looser = Rule("9", Condition("RedWall", ">", 5), "F", GROW)
    assert memory.duplicate_of(looser) is None
    assert memory.duplicate_of(looser, lambda a, b: True).id == "1"


def test_a_split_rule_still_descends_from_the_rule_it_was():
    split_first = Rule("1", And(RED, FLOOR), "F", Or(GROW, Not(Prediction("WhiteFloor", "~"))), complement="3")
    split_second = Rule(
        "3", And(RED, Not(FLOOR)), "F", And(Prediction("RedWall", "<="), Prediction("WhiteFloor", "~")), complement="1"
    )
    memory = RuleMemory([split_first, split_second])
    assert memory.descendant_of(Rule("9", RED, "F", GROW)) is split_first
    assert memory.descendant_of(Rule("9", FLOOR, "F", GROW)) is split_first
    assert memory.descendant_of(Rule("9", Condition("BlueWall", "%"), "F", GROW)) is None
    assert memory.descendant_of(Rule("9", RED, "B", GROW)) is None


def test_the_fingerprint_follows_the_clauses_not_the_instances():
    memory = RuleMemory([Rule("1", RED, "F", GROW)])
    before = memory.fingerprint
    memory.replace(replace(memory.get("1"), before_past=SEEN, after_past=SEEN))
    assert memory.fingerprint == before
    memory.replace(replace(memory.get("1"), conditions=And(RED, FLOOR)))
    changed = memory.fingerprint
    assert changed != before
    assert RuleMemory(memory.rules()).fingerprint == changed


def test_ids_are_unique():
    memory = RuleMemory([Rule("1", RED, "F", GROW)])
    with pytest.raises(ModelError, match="stored already"):
        memory.add(Rule("1", FLOOR, "F", GROW))
    with pytest.raises(ModelError, match="not stored"):
        memory.replace(Rule("2", FLOOR, "F", GROW))
    assert "1" in memory and len(memory) == 1 and next(iter(memory)).id == "1"


POOL_CONDITIONS = (RED, FLOOR, CLOSE)
POOL_PREDICTIONS = (GROW, Prediction("WhiteFloor", "<"))


@given(
    st.lists(
        st.tuples(st.integers(0, 3), st.integers(0, 2), st.integers(0, 1)),
        min_size=1,
        max_size=25,
    )
)
@settings(max_examples=150, deadline=None)
def test_the_duplicate_key_passes_to_the_oldest_remaining_holder(changes):
    """The owner of a clause key is the first stored rule (in storage order) that has it, as a scan finds it."""
    rules = {str(i): Rule(str(i), RED, "F", GROW) for i in range(4)}
    memory = RuleMemory(rules.values())
    order = list(rules)
    for index, condition, prediction in changes:
        rule_id = str(index)
        new = replace(rules[rule_id], conditions=POOL_CONDITIONS[condition], predictions=POOL_PREDICTIONS[prediction])
        old = rules[rule_id]
        if (old.conditions, old.predictions) != (new.conditions, new.predictions):
            order.remove(rule_id)
            order.append(rule_id)
        memory.replace(new)
        rules[rule_id] = new
        for probe in rules.values():
            owner = next(
                i for i in order if (rules[i].conditions, rules[i].predictions) == (probe.conditions, probe.predictions)
            )
            expected = None if owner == probe.id else rules[owner]
            assert memory.duplicate_of(probe) == expected
