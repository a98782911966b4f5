"""The clause AST: smart constructors, equality, hashing, deep input."""

import copy
import pickle

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from processes import outputs_under_hash_seeds

from sbl_rules import (
    FALSE,
    MAX_DEPTH,
    TRUE,
    And,
    ClauseDepthError,
    ClauseKindError,
    Condition,
    ModelError,
    Not,
    Op,
    Or,
    Prediction,
)
from sbl_rules.strategies import condition_clauses, conditions, prediction_clauses

RED = Condition("RedWall", "%")
FLOOR = Condition("WhiteFloor", "%")
BIG = Condition("RedWall", ">", 100)


def test_and_of_nothing_is_true_and_of_one_is_itself():
    assert And() is TRUE
    assert Or() is FALSE
    assert And(RED) is RED
    assert Or(RED) is RED


def test_and_flattens_drops_identities_and_orders():
    nested = And(FLOOR, And(BIG, TRUE), RED)
    assert nested.args == (RED, BIG, FLOOR)
    assert And(RED, FALSE) is FALSE
    assert Or(RED, TRUE) is TRUE
    assert Or(FLOOR, Or(RED, FALSE)).args == (RED, FLOOR)


def test_duplicates_are_removed():
    assert And(RED, RED, Condition("RedWall", "%", 0)) is RED


def test_double_negation_and_constants():
    assert Not(Not(RED)) is RED
    assert Not(TRUE) is FALSE
    assert Not(FALSE) is TRUE


def test_not_sorts_right_after_its_argument():
    clause = And(Not(FLOOR), RED)
    assert clause.args == (RED, Not(FLOOR))
    paper_rule_4 = And(RED, Not(And(BIG, FLOOR)))
    assert paper_rule_4.args[0] is RED


def test_presence_values_are_normalised():
    assert Condition("RedWall", "%", 7) == RED
    assert Condition("RedWall", "%", 7).value == 0
    assert Prediction("RedWall", "~", 3).value is None


def test_operators_given_as_symbols_or_aliases():
    assert Condition("RedWall", "≥", 5) == Condition("RedWall", Op.GE, 5)
    with pytest.raises(ModelError, match="unknown operator"):
        Condition("RedWall", "=>", 5)


@pytest.mark.parametrize("name", ["", "1Wall", "Red Wall", "AND", "not", None, 3])
def test_bad_feature_names_are_refused(name):
    with pytest.raises(ModelError):
        Condition(name, "%")


@pytest.mark.parametrize("value", [float("nan"), float("inf"), True, "3", None])
def test_bad_values_are_refused(value):
    with pytest.raises(ModelError):
        Condition("RedWall", ">", value)


def test_mixing_conditions_and_predictions_is_refused():
    with pytest.raises(ClauseKindError):
        And(RED, Prediction("RedWall", ">"))
    assert And(RED, TRUE).kind == "condition"
    assert Or(Prediction("A", ">"), FALSE).kind == "prediction"
    assert TRUE.kind is None


def test_nodes_are_immutable():
    with pytest.raises(AttributeError):
        RED.feature = "Blue"  # type: ignore[misc]
    with pytest.raises(AttributeError):
        And(RED, FLOOR).args = ()  # type: ignore[misc]


def test_rebuild_from_func_and_args():
    for clause in (And(RED, FLOOR), Or(RED, Not(FLOOR)), Not(BIG)):
        assert clause.func(*clause.args) == clause


def test_copy_and_pickle_keep_equality():
    clause = Or(And(RED, Not(FLOOR)), BIG)
    assert copy.deepcopy(clause) is clause
    assert pickle.loads(pickle.dumps(clause)) == clause
    assert pickle.loads(pickle.dumps(TRUE)) is TRUE


def test_hash_is_the_same_in_every_process():
    code = (
        "from sbl_rules import And, Condition, Not;"
        "print(hash(And(Condition('RedWall', '%'), Not(Condition('WhiteFloor', '>', 3)))))"
    )
    runs = outputs_under_hash_seeds(code, ("1", "2"))
    assert len(runs) == 1


@settings(max_examples=200)
@given(condition_clauses())
def test_not_not_is_identity(clause):
    assert Not(Not(clause)) == clause


@settings(max_examples=200)
@given(st.lists(conditions(), min_size=1, max_size=5), st.randoms())
def test_and_is_order_independent(atoms, rnd):
    shuffled = list(atoms)
    rnd.shuffle(shuffled)
    assert And(*atoms) == And(*shuffled)
    assert hash(Or(*atoms)) == hash(Or(*shuffled))


@settings(max_examples=200)
@given(prediction_clauses(), prediction_clauses())
def test_equal_clauses_hash_equal(a, b):
    if a == b:
        assert hash(a) == hash(b)
    assert (a == b) == (a.sort_key == b.sort_key and a == b)


def _deep(depth_pairs: int, leaf=RED):
    clause = leaf
    for i in range(depth_pairs):
        clause = Not(And(clause, Condition(f"B{i % 3}", ">", i)))
    return clause


def test_a_clause_10000_deep_builds_compares_and_walks():
    first, second = _deep(5000), _deep(5000)
    assert first.depth == 10001
    assert first is not second and first == second
    assert first != _deep(5000, leaf=FLOOR)
    assert sum(1 for _ in first.atoms()) == 5001
    assert "depth" in repr(first)


def test_deeper_than_the_limit_is_refused_naming_it():
    with pytest.raises(ClauseDepthError, match=str(MAX_DEPTH)):
        _deep(MAX_DEPTH // 2 + 1)


def test_complement_of_every_operator_is_an_involution():
    for op in Op:
        assert op.complement.complement is op
        assert op.complement is not op
        assert op.complement.family == op.family
