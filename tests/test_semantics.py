"""The meaning of clauses (sbl_engine.semantics): the operator table, absent features, sensors, predictions."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_prover_support import observations_near, pairs_near

from sbl_engine.semantics import (
    ABSENT_STATE,
    atom_holds,
    attribute,
    condition_holds,
    evaluate,
    holds,
    holds_on_pair,
    is_present,
    prediction_holds,
)
from sbl_rules import FALSE, TRUE, And, Condition, Not, Observation, Or, Prediction
from sbl_rules.ops import Op
from sbl_rules.strategies import condition_clauses, conditions, observations, prediction_clauses, predictions

C, P = Condition, Prediction
SEEN = Observation({"RedWall": (4200, 160, 70)}, {"Range": 190})

# (operator, value, expected on SEEN's RedWall: size 4200, x 160, y 70)
OPERATOR_TABLE = [
    ("%", 0, True),
    ("~", 0, False),
    ("<", 4200, False),
    ("<=", 4200, True),
    ("=", 4200, True),
    ("!=", 4200, False),
    (">=", 4201, False),
    (">", 4199, True),
    ("x<", 161, True),
    ("x<=", 159, False),
    ("x=", 160, True),
    ("x!=", 160, False),
    ("x>=", 160, True),
    ("x>", 160, False),
    ("y<", 70, False),
    ("y<=", 70, True),
    ("y=", 71, False),
    ("y!=", 71, True),
    ("y>=", 69.5, True),
    ("y>", 69.99, True),
]


def test_the_table_covers_every_operator():
    assert {Op(op) for op, _, _ in OPERATOR_TABLE} == set(Op)


@pytest.mark.parametrize(("op", "value", "expected"), OPERATOR_TABLE)
def test_operator_table_on_a_present_feature(op, value, expected):
    assert holds(C("RedWall", op, value), SEEN) is expected
    assert holds(C("RedWall", Op(op).complement, value), SEEN) is (not expected)


def test_absent_feature_has_every_attribute_zero():
    assert ABSENT_STATE == (0, 0, 0)
    for family in ("size", "x", "y"):
        assert attribute("WhiteFloor", family, SEEN) == 0
    assert holds(C("WhiteFloor", "="), SEEN)
    assert holds(C("WhiteFloor", "<", 5), SEEN)
    assert not holds(C("WhiteFloor", ">", 0), SEEN)
    assert holds(C("WhiteFloor", "x=", 0), SEEN) and holds(C("WhiteFloor", "y<=", 0), SEEN)
    assert holds(C("WhiteFloor", "~"), SEEN) and not holds(C("WhiteFloor", "%"), SEEN)


def test_absent_and_present_at_zero_differ_only_in_presence():
    zero = Observation({"RedWall": (0, 0, 0)})
    for op in Op:
        if not op.is_presence:
            assert holds(C("RedWall", op, 0), zero) == holds(C("RedWall", op, 0), Observation())
    assert holds(C("RedWall", "%"), zero) and not holds(C("RedWall", "%"), Observation())


def test_a_sensor_reading_is_its_size_and_its_centroid_is_zero():
    assert is_present("Range", SEEN)
    assert attribute("Range", "size", SEEN) == 190
    assert attribute("Range", "x", SEEN) == 0 and attribute("Range", "y", SEEN) == 0
    assert holds(C("Range", ">", 150), SEEN) and holds(C("Range", "x=", 0), SEEN)
    negative = Observation(sensors={"Range": -3})
    assert holds(C("Range", "<", 0), negative) and holds(C("Range", "%"), negative)
    assert not is_present("Range", Observation())


def test_prediction_without_a_value_compares_after_with_before():
    before = Observation({"RedWall": (100, 160, 70)})
    after = Observation({"RedWall": (180, 150, 70)})
    assert holds_on_pair(P("RedWall", ">"), before, after)
    assert holds_on_pair(P("RedWall", "x<"), before, after)
    assert holds_on_pair(P("RedWall", "y="), before, after)
    assert not holds_on_pair(P("RedWall", "<="), before, after)


def test_prediction_with_a_value_compares_after_with_the_value():
    before = Observation({"GreenWall": (100, 20, 70)})
    after = Observation({"GreenWall": (100, -5, 70)})
    assert holds_on_pair(P("GreenWall", "x<", 0), before, after)
    assert not holds_on_pair(P("GreenWall", "x<"), after, before)
    assert holds_on_pair(P("GreenWall", ">", 99), Observation(), after)


def test_presence_predictions_read_the_observation_after():
    floor = Observation({"WhiteFloor": (9000, 160, 200)})
    assert holds_on_pair(P("WhiteFloor", "~"), floor, Observation())
    assert holds_on_pair(P("WhiteFloor", "%"), Observation(), floor)
    assert not holds_on_pair(P("WhiteFloor", "%", 5), floor, Observation())


def test_a_feature_that_disappears_shrinks_to_zero():
    before = Observation({"WhiteFloor": (9000, 160, 200)})
    assert holds_on_pair(P("WhiteFloor", "<"), before, Observation())
    assert holds_on_pair(P("WhiteFloor", "x<"), before, Observation())


def test_clauses_combine_atoms_with_and_or_not():
    red, floor = C("RedWall", "%"), C("WhiteFloor", "%")
    assert holds(And(red, Not(floor)), SEEN)
    assert not holds(And(red, floor), SEEN)
    assert holds(Or(floor, red), SEEN)
    assert holds(TRUE, SEEN) and not holds(FALSE, SEEN)
    assert holds_on_pair(TRUE, SEEN, SEEN)


def test_kinds_are_checked():
    with pytest.raises(TypeError, match="holds_on_pair"):
        holds(P("RedWall", ">"), SEEN)
    with pytest.raises(TypeError, match="holds"):
        holds_on_pair(C("RedWall", "%"), SEEN, SEEN)
    with pytest.raises(TypeError, match="after"):
        atom_holds(P("RedWall", ">"), SEEN)
    assert atom_holds(C("RedWall", "%"), SEEN)
    assert atom_holds(P("RedWall", "="), SEEN, SEEN)


def test_deep_clauses_evaluate_without_recursion():
    clause = C("RedWall", "%")
    for i in range(10_000):
        clause = Not(clause) if i % 3 == 0 else (And if i % 2 else Or)(clause, C("Range", ">", i))
    assert clause.depth > 9_000
    expected = evaluate(clause, lambda atom: condition_holds(atom, SEEN))
    assert holds(clause, SEEN) is expected
    assert holds(clause, Observation()) is not None


@settings(max_examples=300, deadline=None)
@given(conditions(), st.data())
def test_condition_complements_are_exact(atom, data):
    obs = data.draw(st.one_of(observations(), observations_near([atom])))
    value = condition_holds(atom, obs)
    assert holds(Not(atom), obs) is (not value)
    assert condition_holds(atom.negated, obs) is (not value)
    assert atom.negated.negated == atom


@settings(max_examples=300, deadline=None)
@given(predictions(), st.data())
def test_prediction_complements_are_exact(atom, data):
    before, after = data.draw(st.one_of(st.tuples(observations(), observations()), pairs_near([atom])))
    value = prediction_holds(atom, before, after)
    assert holds_on_pair(Not(atom), before, after) is (not value)
    assert prediction_holds(atom.negated, before, after) is (not value)


@settings(max_examples=100, deadline=None)
@given(condition_clauses(), st.data())
def test_not_negates_every_condition_clause(clause, data):
    obs = data.draw(observations_near([clause]))
    assert holds(Not(clause), obs) is (not holds(clause, obs))


@settings(max_examples=100, deadline=None)
@given(prediction_clauses(), st.data())
def test_not_negates_every_prediction_clause(clause, data):
    before, after = data.draw(pairs_near([clause]))
    assert holds_on_pair(Not(clause), before, after) is (not holds_on_pair(clause, before, after))
