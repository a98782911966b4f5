"""Shared helpers of the prover and semantics suites: observations at a clause's thresholds.

Brute evaluation only finds a difference between two clauses where it looks:
random attributes almost never equal a clause's value, so ``<`` and ``<=``
would look the same. :func:`observations_near` draws every attribute from the
clauses' thresholds, their neighbours and 0, and draws every name absent, as
a visual feature or as a sensor (a sensor reading may be negative), so the
interesting boundaries come up often. The tests at the end check the helpers.
"""

from __future__ import annotations

from collections.abc import Iterable
from fractions import Fraction

from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_rules import Clause, Condition, Observation, Prediction
from sbl_rules.strategies import FEATURES, SENSORS

__all__ = ["NAMES", "nearby_values", "observations_near", "pairs_near"]

NAMES = FEATURES + SENSORS


def nearby_values(clauses: Iterable[Clause]) -> list[int | float]:
    """Every value of the clauses, its neighbours (±1, ±0.5) and 0, 1, -1, sorted."""
    found: set[Fraction] = {Fraction(0), Fraction(1), Fraction(-1)}
    for clause in clauses:
        for atom in clause.atoms():
            if atom.value is not None:
                v = Fraction(atom.value)
                found.update((v, v - 1, v + 1, v - Fraction(1, 2), v + Fraction(1, 2)))
    return [int(v) if v.denominator == 1 else float(v) for v in sorted(found)]


@st.composite
def observations_near(
    draw: st.DrawFn, clauses: Iterable[Clause], names: Iterable[str] = NAMES, sensors: Iterable[str] = ()
) -> Observation:
    """An observation whose attributes sit at the clauses' thresholds (see the module docstring).

    Names in ``sensors`` are only ever sensors or absent, as the prover models declared sensors.
    """
    points = nearby_values(list(clauses))
    number = st.sampled_from(points)
    size = st.sampled_from([p for p in points if p >= 0])
    features: dict[str, tuple[int | float, int | float, int | float]] = {}
    declared = set(sensors)
    readings: dict[str, int | float] = {}
    for name in names:
        kind = draw(st.sampled_from(("absent", "sensor") if name in declared else ("absent", "feature", "sensor")))
        if kind == "feature":
            features[name] = (draw(size), draw(number), draw(number))
        elif kind == "sensor":
            readings[name] = draw(number)
    return Observation(features, readings)


def pairs_near(
    clauses: Iterable[Clause], sensors: Iterable[str] = ()
) -> st.SearchStrategy[tuple[Observation, Observation]]:
    """A (before, after) pair of :func:`observations_near`."""
    clauses, sensors = list(clauses), tuple(sensors)
    return st.tuples(observations_near(clauses, sensors=sensors), observations_near(clauses, sensors=sensors))


def test_nearby_values_surround_every_threshold():
    clause = Condition("RedWall", ">", 2.5)
    assert nearby_values([clause]) == [-1, 0, 1, 1.5, 2, 2.5, 3, 3.5]


def test_nearby_values_ignore_predictions_without_a_value():
    assert nearby_values([Prediction("RedWall", ">")]) == [-1, 0, 1]


@settings(max_examples=50, deadline=None)
@given(st.data())
def test_observations_near_use_only_the_nearby_values(data):
    clause = Condition("Range", "<=", 7)
    obs = data.draw(observations_near([clause]))
    allowed = set(nearby_values([clause]))
    for state in obs.features.values():
        assert set(state) <= allowed and state.size >= 0
    assert set(obs.sensors.values()) <= allowed


@settings(max_examples=30, deadline=None)
@given(st.data())
def test_declared_sensors_are_never_visual_features(data):
    before, after = data.draw(pairs_near([Condition("Range", ">", 1)], sensors=("Range",)))
    assert before.feature("Range") is None and after.feature("Range") is None
