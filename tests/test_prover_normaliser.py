"""The normaliser (NNF, complement push-down, simplify) is proved equivalent by the prover."""

from __future__ import annotations

from hypothesis import given, settings

from sbl_engine.prover import equivalent, implies, satisfiable
from sbl_rules import FALSE, TRUE, And, Condition, Not, Or, Prediction
from sbl_rules.strategies import condition_clauses, prediction_clauses
from sbl_rules.walkers import negate, nnf, normalise, simplify


@settings(max_examples=80, deadline=None)
@given(condition_clauses())
def test_normal_forms_of_conditions_are_proved_equivalent(clause):
    for form in (nnf(clause), simplify(clause), normalise(clause)):
        result = equivalent(form, clause)
        assert result.holds, result.describe()
    assert equivalent(negate(clause), Not(clause)).holds


@settings(max_examples=60, deadline=None)
@given(prediction_clauses())
def test_normal_forms_of_predictions_are_proved_equivalent(clause):
    for form in (nnf(clause), simplify(clause), normalise(clause)):
        result = equivalent(form, clause)
        assert result.holds, result.describe()
    assert equivalent(negate(clause), Not(clause)).holds


@settings(max_examples=60, deadline=None)
@given(prediction_clauses(max_leaves=2), prediction_clauses(max_leaves=2))
def test_split_predictions_are_complements_in_the_printed_form(p1, p2):
    kept, opposite = Or(p1, Not(p2)), normalise(And(negate(p1), p2))
    assert equivalent(opposite, Not(kept)).holds
    assert equivalent(normalise(Not(kept)), opposite).holds


@settings(max_examples=60, deadline=None)
@given(condition_clauses())
def test_simplify_finds_constants_only_when_they_are_true(clause):
    simple = simplify(clause)
    if simple is FALSE:
        assert not satisfiable(clause).holds
    if simple is TRUE:
        assert implies(TRUE, clause).holds


def test_the_theory_facts_simplify_and_prove_alike():
    red = Condition("Red", ">", 100)
    assert simplify(And(red, Condition("Red", ">", 50))) == red
    assert equivalent(And(red, Condition("Red", ">", 50)), red).holds
    for contradiction in (And(red, Condition("Red", "<", 50)), And(Condition("Red", "%"), Condition("Red", "~"))):
        assert simplify(contradiction) is FALSE
        assert not satisfiable(contradiction).holds


def test_the_paper_prints_rule_3_from_the_normaliser():
    p1, p2 = Prediction("RedWall", ">"), Prediction("WhiteFloor", "~")
    printed = normalise(Not(Or(p1, Not(p2))))
    assert str(printed) == "(RedWall, <=) AND (WhiteFloor, ~)"
    assert equivalent(printed, Not(Or(p1, Not(p2)))).holds
