"""The prover agrees with brute evaluation on random clauses.

Nothing proved valid, equivalent, implied or disjoint is refuted by any
generated observation; every counterexample and witness evaluates as claimed;
nothing called unsatisfiable is satisfied by a generated observation. The
observations sit at the clauses' thresholds (``observations_near``), names are
drawn as absent, visual features or sensors (with negative readings), and
some names are declared sensors.
"""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st
from test_prover_support import observations_near, pairs_near

from sbl_engine.prover import disjoint, equivalent, implies, partitions, satisfiable, valid
from sbl_engine.semantics import holds, holds_on_pair
from sbl_rules import Observation
from sbl_rules.strategies import condition_clauses, prediction_clauses

SAMPLES = 6
SENSOR_CHOICES = st.sampled_from(((), ("Range",), ("Range", "RedWall")))


def _truths(clauses, example):
    if isinstance(example, Observation):
        return [holds(c, example) for c in clauses]
    return [holds_on_pair(c, *example) for c in clauses]


def _samples(data, clauses, sensors, pair):
    strategy = pairs_near(clauses, sensors) if pair else observations_near(clauses, sensors=sensors)
    return [data.draw(strategy) for _ in range(SAMPLES)]


def _check_valid(data, clause, sensors, pair):
    result = valid(clause, sensors=sensors)
    if result.holds:
        assert result.proof is not None
        for example in _samples(data, [clause], sensors, pair):
            assert _truths([clause], example) == [True]
    else:
        assert _truths([clause], result.counterexample) == [False]


def _check_satisfiable(data, clause, sensors, pair):
    result = satisfiable(clause, sensors=sensors)
    if result.holds:
        assert _truths([clause], result.witness) == [True]
    else:
        for example in _samples(data, [clause], sensors, pair):
            assert _truths([clause], example) == [False]


def _check_pairwise(data, a, b, sensors, pair):
    same, implied, apart = (q(a, b, sensors=sensors) for q in (equivalent, implies, disjoint))
    examples = _samples(data, [a, b], sensors, pair)
    for example in examples:
        ta, tb = _truths([a, b], example)
        assert not same.holds or ta == tb
        assert not implied.holds or not ta or tb
        assert not apart.holds or not (ta and tb)
    if not same.holds:
        ta, tb = _truths([a, b], same.counterexample)
        assert ta != tb
    if not implied.holds:
        assert _truths([a, b], implied.counterexample) == [True, False]
    if not apart.holds:
        assert _truths([a, b], apart.counterexample) == [True, True]


@settings(max_examples=60, deadline=None)
@given(condition_clauses(), SENSOR_CHOICES, st.data())
def test_valid_and_satisfiable_agree_with_evaluation_on_conditions(clause, sensors, data):
    _check_valid(data, clause, sensors, pair=False)
    _check_satisfiable(data, clause, sensors, pair=False)


@settings(max_examples=60, deadline=None)
@given(prediction_clauses(), SENSOR_CHOICES, st.data())
def test_valid_and_satisfiable_agree_with_evaluation_on_predictions(clause, sensors, data):
    _check_valid(data, clause, sensors, pair=True)
    _check_satisfiable(data, clause, sensors, pair=True)


@settings(max_examples=60, deadline=None)
@given(condition_clauses(max_leaves=4), condition_clauses(max_leaves=4), SENSOR_CHOICES, st.data())
def test_pairwise_queries_agree_with_evaluation_on_conditions(a, b, sensors, data):
    _check_pairwise(data, a, b, sensors, pair=False)


@settings(max_examples=50, deadline=None)
@given(prediction_clauses(max_leaves=3), prediction_clauses(max_leaves=3), SENSOR_CHOICES, st.data())
def test_pairwise_queries_agree_with_evaluation_on_predictions(a, b, sensors, data):
    _check_pairwise(data, a, b, sensors, pair=True)


@settings(max_examples=40, deadline=None)
@given(condition_clauses(max_leaves=3), condition_clauses(max_leaves=3), st.data())
def test_partitions_agree_with_evaluation(parent, reason, data):
    parts = [reason, parent]
    result = partitions(parent, parts)
    if result.holds:
        for obs in _samples(data, [parent, *parts], (), pair=False):
            truths = _truths(parts, obs)
            assert sum(truths) <= 1 and any(truths) == holds(parent, obs)
    else:
        truths = _truths(parts, result.counterexample)
        assert sum(truths) > 1 or any(truths) != holds(parent, result.counterexample)


@settings(max_examples=40, deadline=None)
@given(condition_clauses(max_leaves=4), prediction_clauses(max_leaves=3), st.data())
def test_mixed_implications_give_confirmed_pairs(condition, prediction, data):
    result = implies(condition, prediction)
    if result.holds:
        for before, after in _samples(data, [condition, prediction], (), pair=True):
            assert not holds(condition, before) or holds_on_pair(prediction, before, after)
    else:
        before, after = result.counterexample
        assert holds(condition, before) and not holds_on_pair(prediction, before, after)
