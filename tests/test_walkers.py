"""The walkers (sbl_rules.walkers): NNF, negation, substitution, simplification, all iterative."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st
from test_prover_support import observations_near, pairs_near

from sbl_engine.semantics import holds, holds_on_pair
from sbl_rules import FALSE, TRUE, And, Atom, Condition, Constant, Not, Observation, Or, Prediction, iter_nodes
from sbl_rules.strategies import condition_clauses, prediction_clauses
from sbl_rules.walkers import conjuncts, disjuncts, negate, nnf, normalise, simplify, substitute, transform

C, P = Condition, Prediction
RED, FLOOR, BLUE = C("RedWall", "%"), C("WhiteFloor", "%"), C("BlueWall", "%")
P1, P2 = P("RedWall", ">"), P("WhiteFloor", "~")


def R(op, value=0):
    return C("Red", op, value)


def _deep(depth):
    clause = RED
    for i in range(depth):
        clause = Not(clause) if i % 3 == 0 else (And if i % 2 else Or)(clause, C("Range", ">", i))
    return clause


def _has_not(clause):
    return any(isinstance(node, Not) for node in iter_nodes(clause))


# nnf, negate, transform


def test_nnf_prints_the_complement_as_the_paper_does():
    complement = nnf(Not(Or(P1, Not(P2))))
    assert complement == And(P("RedWall", "<="), P2)
    assert str(complement) == "(RedWall, <=) AND (WhiteFloor, ~)"


def test_nnf_pushes_negation_into_the_operators():
    assert nnf(Not(And(RED, Not(FLOOR)))) == Or(C("RedWall", "~"), FLOOR)
    assert nnf(Not(R(">", 5))) == R("<=", 5)
    assert nnf(Not(TRUE)) is FALSE


def test_negate_is_nnf_of_not():
    clause = And(RED, Or(FLOOR, Not(BLUE)))
    assert negate(clause) == nnf(Not(clause)) == Or(C("RedWall", "~"), And(C("WhiteFloor", "~"), BLUE))


def test_transform_gives_each_leaf_its_parity():
    seen = []

    def leaf(node, negated):
        seen.append((node, negated))
        return node

    transform(And(RED, Not(Or(FLOOR, Not(BLUE)))), leaf)
    assert sorted(seen, key=lambda pair: pair[0].feature) == [(BLUE, False), (RED, False), (FLOOR, True)]


@settings(max_examples=150, deadline=None)
@given(condition_clauses(), st.data())
def test_nnf_and_negate_keep_the_meaning_of_conditions(clause, data):
    obs = data.draw(observations_near([clause]))
    assert not _has_not(nnf(clause)) and not _has_not(negate(clause))
    assert holds(nnf(clause), obs) is holds(clause, obs)
    assert holds(negate(clause), obs) is (not holds(clause, obs))


@settings(max_examples=150, deadline=None)
@given(prediction_clauses(), st.data())
def test_nnf_and_negate_keep_the_meaning_of_predictions(clause, data):
    before, after = data.draw(pairs_near([clause]))
    assert holds_on_pair(nnf(clause), before, after) is holds_on_pair(clause, before, after)
    assert holds_on_pair(negate(clause), before, after) is (not holds_on_pair(clause, before, after))


# substitute, conjuncts, disjuncts


def test_substitute_replaces_atoms_and_subclauses_top_down():
    clause = And(RED, Not(Or(FLOOR, BLUE)))
    assert substitute(clause, {FLOOR: C("GreenWall", "%")}) == And(RED, Not(Or(C("GreenWall", "%"), BLUE)))
    assert substitute(clause, {Or(FLOOR, BLUE): FALSE}) == RED
    assert substitute(clause, {Not(Or(FLOOR, BLUE)): BLUE, BLUE: RED}) == And(RED, BLUE)
    assert substitute(clause, {}) == clause


def test_conjuncts_and_disjuncts():
    assert conjuncts(And(RED, FLOOR)) == And(RED, FLOOR).args
    assert conjuncts(TRUE) == () and conjuncts(RED) == (RED,) and conjuncts(FALSE) == (FALSE,)
    assert disjuncts(Or(RED, FLOOR)) == Or(RED, FLOOR).args
    assert disjuncts(FALSE) == () and disjuncts(And(RED, FLOOR)) == (And(RED, FLOOR),)


# simplify and normalise


def test_simplify_drops_implied_bounds():
    assert simplify(And(R(">", 100), R(">", 50))) == R(">", 100)
    assert simplify(Or(R(">", 100), R(">", 50))) == R(">", 50)
    assert simplify(And(R(">=", 5), R(">", 5))) == R(">", 5)
    assert simplify(And(P("Red", ">"), P("Red", ">="))) == P("Red", ">")


def test_simplify_finds_contradictions_and_tautologies():
    assert simplify(And(R(">", 100), R("<", 50))) is FALSE
    assert simplify(And(R("%"), R("~"))) is FALSE
    assert simplify(And(R("=", 3), R("!=", 3))) is FALSE
    assert simplify(Or(R(">", 100), R("<=", 100))) is TRUE
    assert simplify(Or(P("Red", ">"), P("Red", "<="))) is TRUE
    assert simplify(And(P("Red", ">", 5), P("Red", "~"))) is FALSE


def test_simplify_knows_an_absent_feature_is_zero():
    assert simplify(And(R("~"), R(">", 5))) is FALSE
    assert simplify(And(R("~"), R("<", 5))) == R("~")
    assert simplify(And(R("%"), R(">", 5))) == R(">", 5)
    assert simplify(And(R("%"), R("x<", 0))) == R("x<", 0)
    assert simplify(And(R("%"), R("<", 5))) == And(R("%"), R("<", 5))


def test_simplify_removes_x_and_not_x_for_compound_x():
    x = And(R("<", 1), BLUE)
    assert simplify(And(Not(x), x)) is FALSE
    assert simplify(Or(Not(x), x)) is TRUE
    assert simplify(And(R("<", 1), Not(Or(R("<", 1), BLUE)))) is FALSE
    assert simplify(And(Not(R("<=", 100)), R(">", 100))) == R(">", 100)


def test_simplify_absorbs():
    assert simplify(And(BLUE, Or(BLUE, R("<", 3)))) == BLUE
    assert simplify(Or(BLUE, And(BLUE, R("<", 3)))) == BLUE
    assert simplify(And(R(">", 1), Or(R(">", 0), BLUE))) == R(">", 1)
    wide, narrow = Or(R("<", 1), R(">", 9), BLUE), Or(R("<", 1), R(">", 9))
    assert simplify(And(wide, narrow)) == narrow


def test_simplify_keeps_negations_and_leaves_simple_clauses_alone():
    rule_4 = And(RED, Not(And(R(">", 120), FLOOR)))
    assert simplify(rule_4) == rule_4
    assert simplify(Not(And(R(">", 100), R(">", 50)))) == Not(R(">", 100))
    for constant in (TRUE, FALSE):
        assert simplify(constant) is constant


def test_normalise_prints_complements_as_the_paper():
    assert str(normalise(Not(Or(P1, Not(P2))))) == "(RedWall, <=) AND (WhiteFloor, ~)"
    assert normalise(Not(Or(R("<=", 100), R("<", 50)))) == R(">", 100)
    assert normalise(And(RED, Not(RED))) is FALSE


def _size(clause):
    return sum(1 for _ in iter_nodes(clause))


@settings(max_examples=200, deadline=None)
@given(condition_clauses(), st.data())
def test_simplify_and_normalise_keep_the_meaning_of_conditions(clause, data):
    simple, normal = simplify(clause), normalise(clause)
    assert _size(simple) <= _size(clause)
    assert not _has_not(normal)
    for _ in range(4):
        obs = data.draw(observations_near([clause]))
        assert holds(simple, obs) is holds(clause, obs)
        assert holds(normal, obs) is holds(clause, obs)


@settings(max_examples=200, deadline=None)
@given(prediction_clauses(), st.data())
def test_simplify_and_normalise_keep_the_meaning_of_predictions(clause, data):
    simple, normal = simplify(clause), normalise(clause)
    for _ in range(4):
        before, after = data.draw(pairs_near([clause]))
        assert holds_on_pair(simple, before, after) is holds_on_pair(clause, before, after)
        assert holds_on_pair(normal, before, after) is holds_on_pair(clause, before, after)


# depth


def test_walkers_handle_ten_thousand_deep_clauses():
    clause = _deep(10_000)
    assert clause.depth > 9_000
    assert not _has_not(nnf(clause))
    assert negate(negate(clause)) == nnf(clause)
    assert substitute(clause, {RED: FLOOR}).features() == (clause.features() - {"RedWall"}) | {"WhiteFloor"}
    simple = simplify(clause)
    assert isinstance(simple, (Atom, Constant)) or simple.depth <= clause.depth
    for obs in (Observation(), Observation({"RedWall": (1, 2, 3)}, {"Range": 5000}), Observation(sensors={"Range": 7})):
        assert holds(simple, obs) is holds(clause, obs)


def test_wide_clauses_are_simplified_within_groups_of_48():
    narrow = And(*(R(">", i) for i in range(40)))
    assert simplify(narrow) == R(">", 39)
    wide = And(*(R("!=", i) for i in range(1000)))
    assert simplify(wide) == wide
    assert simplify(And(wide, Not(wide))) is FALSE
