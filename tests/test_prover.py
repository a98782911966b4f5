"""The prover's queries on hand-picked clauses: theory facts, proofs, confirmed examples."""

from __future__ import annotations

import pytest

from sbl_engine.prover import (
    AllOf,
    Holds,
    Neg,
    ProverError,
    decide,
    disjoint,
    equivalent,
    evaluate,
    implies,
    partitions,
    satisfiable,
    valid,
)
from sbl_engine.prover.encoding import encode
from sbl_engine.semantics import holds, holds_on_pair
from sbl_rules import FALSE, TRUE, And, Condition, Not, Observation, Or, Prediction, SblError

C, P = Condition, Prediction


def R(op, value=0):
    return C("Red", op, value)


def _numbers(obs):
    values = [v for state in obs.features.values() for v in state]
    return values + list(obs.sensors.values())


# facts of the theory


def test_a_tighter_bound_absorbs_a_looser_one():
    result = equivalent(And(R(">", 100), R(">", 50)), R(">", 100))
    assert result.holds and result.proof is not None and result.counterexample is None
    assert result.proof.solver.startswith("z3 ")


def test_contradictory_bounds_are_unsatisfiable():
    result = satisfiable(And(R(">", 100), R("<", 50)))
    assert not result.holds and result.witness is None and result.proof is not None


def test_present_and_absent_are_unsatisfiable():
    assert not satisfiable(And(R("%"), R("~"))).holds


# satisfiable and its witnesses


def test_witnesses_are_confirmed_and_integral_when_possible():
    clause = And(R(">", 100), C("WhiteFloor", "~"), C("Blue", "x<", -3.5))
    result = satisfiable(clause)
    assert result.holds and holds(clause, result.witness)
    assert all(isinstance(v, int) for v in _numbers(result.witness))
    assert result.witness.feature("WhiteFloor") is None


def test_an_integral_witness_is_found_even_when_the_first_model_is_not():
    clause = Or(And(R(">", 0.3), R("<", 0.4)), R(">", 10))
    result = satisfiable(clause)
    assert holds(clause, result.witness)
    assert all(isinstance(v, int) for v in _numbers(result.witness))


def test_a_fractional_witness_when_no_integer_fits():
    clause = And(R(">", 0.3), R("<", 0.4))
    result = satisfiable(clause)
    assert result.holds and holds(clause, result.witness)
    assert 0.3 < result.witness.feature("Red").size < 0.4


def test_prediction_witnesses_are_pairs():
    clause = And(P("RedWall", ">"), P("WhiteFloor", "~"), P("GreenWall", "x<", 0))
    result = satisfiable(clause)
    before, after = result.witness
    assert holds_on_pair(clause, before, after)
    assert after.feature("GreenWall").x < 0


def test_constants():
    assert satisfiable(TRUE).holds and satisfiable(TRUE).witness == Observation()
    assert not satisfiable(FALSE).holds
    assert valid(TRUE).holds and not valid(FALSE).holds


# valid, equivalent, implies, disjoint, partitions


def test_valid_with_a_confirmed_counterexample():
    assert valid(Or(R("%"), R("~"))).holds
    assert valid(Or(R("~"), R("%"), R(">", 3))).holds
    result = valid(Or(R(">", 5), R("~")))
    assert not result.holds and result.proof is None
    assert not holds(Or(R(">", 5), R("~")), result.counterexample)


def test_exact_complements_are_equivalent_to_not():
    for op in ("<", "<=", "=", "!=", ">=", ">", "x<", "y>=", "%", "~"):
        assert equivalent(Not(R(op, 7)), R(op, 7).negated).holds
        assert equivalent(Not(P("Red", op)), P("Red", op).negated).holds
        assert equivalent(Not(P("Red", op, 7)), P("Red", op, 7).negated).holds


def test_the_paper_complement_of_a_split_prediction():
    p1, p2 = P("RedWall", ">"), P("WhiteFloor", "~")
    assert equivalent(Not(Or(p1, Not(p2))), And(P("RedWall", "<="), p2)).holds


def test_equivalent_refuted_with_a_pair_for_predictions():
    result = equivalent(P("RedWall", ">"), P("RedWall", ">="))
    before, after = result.counterexample
    assert holds_on_pair(P("RedWall", ">"), before, after) != holds_on_pair(P("RedWall", ">="), before, after)


def test_implies():
    assert implies(R(">", 100), R(">", 50)).holds
    assert implies(R(">", 0), R("%")).holds
    assert implies(R("x<", 0), R("%")).holds
    result = implies(R(">", 50), R(">", 100))
    assert not result.holds
    assert holds(R(">", 50), result.counterexample) and not holds(R(">", 100), result.counterexample)


def test_disjoint():
    assert disjoint(R("%"), R("~")).holds
    assert disjoint(And(R("%"), R(">", 3)), R("<=", 3)).holds
    result = disjoint(R("%"), R("x>", 3))
    assert not result.holds and holds(And(R("%"), R("x>", 3)), result.counterexample)


def test_partitions():
    c1, c2 = C("RedWall", "%"), C("WhiteFloor", "%")
    assert partitions(c1, [And(c1, c2), And(c1, Not(c2))]).holds
    assert partitions(TRUE, [R("<", 5), R("=", 5), R(">", 5)]).holds
    overlap = partitions(c1, [And(c1, c2), c1])
    assert not overlap.holds and holds(And(c1, c2), overlap.counterexample)
    short = partitions(c1, [And(c1, c2)])
    assert not short.holds
    assert holds(c1, short.counterexample) and not holds(c2, short.counterexample)


def test_mixed_conditions_and_predictions_give_pairs():
    result = implies(C("RedWall", "%"), P("RedWall", ">"))
    before, after = result.counterexample
    assert holds(C("RedWall", "%"), before) and not holds_on_pair(P("RedWall", ">"), before, after)


# what a name may be


def test_undeclared_names_may_be_sensors_with_negative_readings():
    clause = Or(R(">=", 0), R("~"))
    result = valid(clause)
    assert not result.holds
    assert result.counterexample.sensor("Red") < 0 and not holds(clause, result.counterexample)
    assert satisfiable(And(R("<", 0), R("x>", 1))).holds is False


def test_witnesses_are_visual_features_unless_only_a_sensor_will_do():
    assert satisfiable(And(R("%"), R("<", 5))).witness.feature("Red") is not None
    assert satisfiable(R("<", -5)).witness.sensor("Red") < -5


def test_declared_sensors_have_no_centroid():
    clause = Or(C("Range", "x=", 0))
    assert valid(clause, sensors={"Range"}).holds
    result = valid(clause)
    assert not result.holds and result.counterexample.feature("Range").x != 0
    witness = satisfiable(C("Range", ">", 4), sensors={"Range"}).witness
    assert witness.sensor("Range") > 4 and witness.feature("Range") is None


# results, the primitive, depth


def test_results_describe_themselves():
    assert equivalent(R(">", 1), R(">", 1)).describe() == "proved"
    assert satisfiable(FALSE).describe() == "unsatisfiable"
    text = satisfiable(And(R("=", 120), C("WhiteFloor", "~"))).describe()
    assert text == "witness:\n  Red: present, size=120, x=0, y=0\n  WhiteFloor: absent"
    pair = valid(P("Red", ">")).describe().splitlines()
    assert pair[0] == "counterexample:" and pair[1] == "  before:" and "  after:" in pair
    data = implies(R(">", 50), R(">", 100)).as_dict()
    assert data["property"] == "implies" and data["holds"] is False
    assert data["clauses"] == ["(Red, >, 50)", "(Red, >, 100)"]
    assert set(data["counterexample"]["observation"]) == {"Red"}


def test_statement_in_the_notation():
    assert equivalent(R(">", 1), R(">=", 2)).statement() == "(Red, >, 1) ≡ (Red, >=, 2)"


def test_decide_is_the_primitive_and_confirms_its_example():
    formula = AllOf((Holds(R(">", 3)), Neg(Holds(C("Blue", "%")))))
    decision = decide(formula)
    assert decision.satisfiable and evaluate(formula, decision.example)
    assert decision.names == {"Red", "Blue"} and not decision.pair
    assert not decide(AllOf((Holds(R(">", 3)), Holds(R("<", 3))))).satisfiable


def test_encoding_builds_each_atom_once():
    atom = R(">", 3)
    encoding = encode(Holds(And(Or(atom, C("Blue", "%")), Or(atom, C("Green", "%")))))
    assert encoding.numbers.keys() == {("Red", "before", "size")}
    assert encoding.names == {"Red", "Blue", "Green"}


def test_prover_errors_are_sbl_errors():
    assert issubclass(ProverError, SblError)


def _deep(depth):
    clause = C("RedWall", "%")
    for i in range(depth):
        clause = Not(clause) if i % 3 == 0 else (And if i % 2 else Or)(clause, C("Range", ">", i % 50))
    return clause


def test_ten_thousand_deep_clauses_are_decided():
    clause = _deep(10_000)
    assert clause.depth > 9_000
    assert valid(Or(clause, Not(clause))).holds
    assert equivalent(clause, clause).holds
    result = satisfiable(clause)
    assert result.holds and holds(clause, result.witness)


def test_evaluating_a_prediction_needs_the_observation_after():
    with pytest.raises(TypeError, match="pair"):
        evaluate(Holds(P("Red", ">")), Observation())
    assert evaluate(Holds(P("Red", "=")), Observation(), Observation())
