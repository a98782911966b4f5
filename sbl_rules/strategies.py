"""Hypothesis strategies for the rule language: public API for property tests.

Users test their own invariants over SBL models with these; the project's own
property tests use nothing else. Every strategy draws from a small pool of
feature names by default, so that generated clauses share features and the
interesting interactions (a feature both tested and negated) are common.

>>> from hypothesis import given
>>> @given(condition_clauses())
... def test_not_not(clause):
...     assert Not(Not(clause)) == clause

See ``docs/testing.md`` for the full list with examples.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from hypothesis import strategies as st

from .ast import And, Clause, Condition, Not, Or, Prediction, Value
from .learning import (
    COUNTED,
    RNG_LIMITS,
    EnvironmentState,
    GeneratorState,
    LearnerState,
    OperatorState,
    PlanStep,
    RememberedFeature,
)
from .model import FORMAT_VERSION, Branch, Provenance, Rule, WorldModel
from .observation import FeatureState, Observation
from .ops import Op
from .pairs import abstract

__all__ = [
    "ACTIONS",
    "FEATURES",
    "SENSORS",
    "abstract_rule",
    "abstract_rules",
    "actions",
    "complementary_pairs",
    "condition_clauses",
    "conditions",
    "environment_states",
    "feature_names",
    "feature_states",
    "generator_states",
    "learner_states",
    "observations",
    "operator_records",
    "operators",
    "plan_steps",
    "prediction_clauses",
    "predictions",
    "probabilistic",
    "probabilistic_rules",
    "probabilistic_world_models",
    "records",
    "rule_ids",
    "rules",
    "values",
    "world_models",
]

FEATURES: tuple[str, ...] = ("RedWall", "BlueWall", "GreenWall", "YellowWall", "WhiteFloor")
"""The default pool of visual feature names, the paper's box."""

SENSORS: tuple[str, ...] = ("Range",)
"""The default pool of scalar sensor names."""

ACTIONS: tuple[str, ...] = ("FORWARD", "BACKWARD", "LEFT", "RIGHT")
"""The default pool of action labels."""


def operators(families: Sequence[str] | None = None) -> st.SearchStrategy[Op]:
    """Any operator, or only those of the given families (``presence``, ``size``, ``x``, ``y``)."""
    ops = [op for op in Op if families is None or op.family in families]
    return st.sampled_from(ops)


def feature_names(pool: Sequence[str] = FEATURES + SENSORS) -> st.SearchStrategy[str]:
    """A feature or sensor name from ``pool``."""
    return st.sampled_from(tuple(pool))


def values(low: int = -50, high: int = 400) -> st.SearchStrategy[Value]:
    """A comparison value: an integer, or a float with one or two decimals."""
    ints = st.integers(low, high)
    floats = st.integers(low * 100, high * 100).map(lambda n: n / 100)
    return st.one_of(ints, floats)


def conditions(pool: Sequence[str] = FEATURES + SENSORS) -> st.SearchStrategy[Condition]:
    """A condition atom ``(feature, op, value)``."""
    return st.builds(Condition, feature_names(pool), operators(), values())


def predictions(pool: Sequence[str] = FEATURES + SENSORS, with_values: bool = True) -> st.SearchStrategy[Prediction]:
    """A prediction atom ``(feature, op)``, sometimes with a value (Rules 8, 9)."""
    bare = st.builds(Prediction, feature_names(pool), operators())
    if not with_values:
        return bare
    valued = st.builds(Prediction, feature_names(pool), operators(), values())
    return st.one_of(bare, bare, valued)


def _clauses(atoms: st.SearchStrategy[Clause], max_leaves: int) -> st.SearchStrategy[Clause]:
    def extend(children: st.SearchStrategy[Clause]) -> st.SearchStrategy[Clause]:
        many = st.lists(children, min_size=2, max_size=3)
        return st.one_of(
            children.map(Not),
            many.map(lambda xs: And(*xs)),
            many.map(lambda xs: Or(*xs)),
        )

    return st.recursive(atoms, extend, max_leaves=max_leaves)


def condition_clauses(pool: Sequence[str] = FEATURES + SENSORS, max_leaves: int = 6) -> st.SearchStrategy[Clause]:
    """A condition clause of AND, OR and NOT over :func:`conditions`."""
    return _clauses(conditions(pool), max_leaves)


def prediction_clauses(pool: Sequence[str] = FEATURES + SENSORS, max_leaves: int = 4) -> st.SearchStrategy[Clause]:
    """A prediction clause of AND, OR and NOT over :func:`predictions`."""
    return _clauses(predictions(pool), max_leaves)


def feature_states(low: int = 0, high: int = 400) -> st.SearchStrategy[FeatureState]:
    """The attributes of a present feature, integers in ``[low, high]``."""
    coord = st.integers(low, high)
    return st.builds(FeatureState, coord, coord, coord)


def observations(
    features: Sequence[str] = FEATURES, sensors: Sequence[str] = SENSORS, high: int = 400
) -> st.SearchStrategy[Observation]:
    """An observation over the pools: each feature present or absent, each sensor read."""
    feats = st.dictionaries(st.sampled_from(tuple(features)), feature_states(0, high)) if features else st.just({})
    sens = st.dictionaries(st.sampled_from(tuple(sensors)), st.integers(0, high)) if sensors else st.just({})
    return st.builds(Observation, feats, sens)


def actions(pool: Sequence[str] = ACTIONS) -> st.SearchStrategy[str]:
    """An action label from ``pool``."""
    return st.sampled_from(tuple(pool))


def rule_ids() -> st.SearchStrategy[str]:
    """A rule id: a number, a dotted number (``1.2``) or a name (``R7``)."""
    number = st.integers(0, 999).map(str)
    dotted = st.tuples(st.integers(0, 99), st.integers(0, 9)).map(lambda t: f"{t[0]}.{t[1]}")
    named = st.integers(0, 999).map(lambda n: f"R{n}")
    return st.one_of(number, dotted, named)


@st.composite
def rules(
    draw: st.DrawFn, rule_id: str | None = None, with_instance: bool | None = None, with_record: bool = False
) -> Rule:
    """A plain (not complementary, not abstract) rule, with or without an instance; with ``with_record``,
    often with a success record (:func:`records`)."""
    keep = draw(st.booleans()) if with_instance is None else with_instance
    rule = Rule(
        id=rule_id if rule_id is not None else draw(rule_ids()),
        conditions=draw(condition_clauses()),
        action=draw(actions()),
        predictions=draw(prediction_clauses()),
        explore=draw(st.booleans()),
        before_past=draw(observations()) if keep else None,
        after_past=draw(observations()) if keep else None,
    )
    trials, successes = draw(records()) if with_record else (0, 0)
    return replace(rule, trials=trials, successes=successes) if trials else rule


@st.composite
def records(draw: st.DrawFn, max_trials: int = 40) -> tuple[int, int]:
    """A success record ``(trials, successes)``: often none (``(0, 0)``), else successes at most trials."""
    trials = draw(st.one_of(st.just(0), st.integers(1, max_trials)))
    return trials, draw(st.integers(0, trials))


@st.composite
def complementary_pairs(draw: st.DrawFn, ids: tuple[str, str] = ("1.1", "1.2")) -> tuple[Rule, Rule]:
    """A split pair as in eqs. 5 and 6: ``C1 ∧ C2 → P1 ∨ ¬P2`` and ``C1 ∧ ¬C2 → ¬P1 ∧ P2``."""
    c1, c2 = draw(condition_clauses(max_leaves=3)), draw(condition_clauses(max_leaves=3))
    p1, p2 = draw(prediction_clauses(max_leaves=2)), draw(prediction_clauses(max_leaves=2))
    action = draw(actions())
    first = Rule(ids[0], And(c1, c2), action, Or(p1, Not(p2)), complement=ids[1])
    second = Rule(ids[1], And(c1, Not(c2)), action, And(Not(p1), p2), complement=ids[0])
    return first, second


@st.composite
def probabilistic(draw: st.DrawFn, rule: Rule, max_extra: int = 3) -> Rule:
    """``rule`` made probabilistic: its predictions as the first branch and 1 to ``max_extra`` more, with counts.

    Its predictions become the disjunction of the branches (section VIII); its
    id, conditions, complement and instance stay.
    """
    extra = draw(
        st.lists(
            prediction_clauses(max_leaves=2).filter(lambda clause: clause != rule.predictions),
            min_size=1,
            max_size=max_extra,
            unique=True,
        )
    )
    clauses = (rule.predictions, *extra)
    counts = draw(st.lists(st.integers(1, 50), min_size=len(clauses), max_size=len(clauses)))
    branches = tuple(Branch(clause, count) for clause, count in zip(clauses, counts, strict=True))
    return replace(rule, predictions=Or(*clauses), branches=branches)


@st.composite
def probabilistic_rules(draw: st.DrawFn, rule_id: str | None = None, with_instance: bool | None = None) -> Rule:
    """A plain rule made :func:`probabilistic`."""
    return draw(probabilistic(draw(rules(rule_id=rule_id, with_instance=with_instance))))


@st.composite
def probabilistic_world_models(draw: st.DrawFn, max_rules: int = 6) -> WorldModel:
    """A :func:`world_models` model in which some prediction rules are :func:`probabilistic`."""
    model = draw(world_models(max_rules=max_rules))
    changed = tuple(
        draw(probabilistic(rule)) if not rule.abstract and draw(st.booleans()) else rule for rule in model.rules
    )
    return replace(model, rules=changed)


def abstract_rule(pair: tuple[Rule, Rule], rule_id: str = "A1") -> Rule | None:
    """The abstract rule of ``pair`` (section VI.G), or None when it predicts no transition.

    Its conditions are the pair's intersection and its predictions their
    difference, read as :mod:`sbl_rules.pairs` reads them.
    """
    return abstract(*pair, rule_id)


def abstract_rules(pair: tuple[Rule, Rule], rule_id: str = "A1") -> st.SearchStrategy[Rule]:
    """The abstract rule over ``pair``; nothing is drawn when the pair has none."""
    rule = abstract_rule(pair, rule_id)
    return st.just(rule) if rule is not None else st.nothing()


@st.composite
def plan_steps(draw: st.DrawFn, rule_ids: Sequence[str] = ("1",), action_pool: Sequence[str] = ACTIONS) -> PlanStep:
    """A plan step: an action, some of ``rule_ids``, an expected observation and some of its features uncertain."""
    expected = draw(observations())
    chosen = draw(st.lists(st.sampled_from(tuple(rule_ids)), max_size=3, unique=True)) if rule_ids else []
    uncertain = draw(st.lists(st.sampled_from(tuple(expected.features)), unique=True)) if expected.features else []
    return PlanStep(draw(actions(action_pool)), tuple(chosen), expected, tuple(sorted(uncertain)))


def generator_states() -> st.SearchStrategy[GeneratorState]:
    """A PCG64 stream's state, each field over its whole range (128-bit integers included)."""
    fields = {name.removeprefix("rng_"): st.integers(0, limit - 1) for name, limit in RNG_LIMITS.items()}
    return st.builds(GeneratorState, **fields)


def _exact_floats() -> st.SearchStrategy[float]:
    return st.floats(allow_nan=False, allow_infinity=False)


@st.composite
def environment_states(draw: st.DrawFn, action_pool: Sequence[str] = ACTIONS) -> EnvironmentState:
    """The robot's world as a run saves it: any finite pose (floats of every magnitude), streams, memory, goal.

    Remembered features are named ``OBJ1``, ``OBJ2``, ... in order, as the
    perceptor names them; goal scenes and the goal are absent or present.
    """
    count = draw(st.integers(0, 3))
    features = tuple(
        RememberedFeature(
            f"OBJ{index + 1}",
            draw(st.tuples(_exact_floats(), _exact_floats(), _exact_floats())),
            draw(st.tuples(*(st.integers(0, 255),) * 3)),
        )
        for index in range(count)
    )
    scenes = draw(st.lists(st.sampled_from(("red-blue", "green", "goal 1")), unique=True, max_size=2))
    operator = draw(
        st.one_of(
            st.none(),
            st.builds(OperatorState, generator_states(), st.lists(actions(action_pool), max_size=3).map(tuple)),
        )
    )
    goal = draw(st.one_of(st.none(), st.sampled_from(scenes or ("red-blue",)), st.just("(OBJ1, >, 20000)")))
    return EnvironmentState(
        x=draw(_exact_floats()),
        y=draw(_exact_floats()),
        angle=draw(_exact_floats()),
        actuation=draw(generator_states()),
        sensing=draw(generator_states()),
        placing=draw(generator_states()),
        reseeding=draw(generator_states()),
        observation=draw(observations()),
        features=features,
        goal_scenes=tuple((name, draw(observations())) for name in scenes),
        goal=goal,
        operator=operator,
    )


def _saved_settings(verify: bool, budget: int) -> dict[str, dict[str, bool | int | float | str | None]]:
    return {"learner": {"reasons": "evidence", "verify": verify}, "planner": {"budget": budget}}


@st.composite
def learner_states(draw: st.DrawFn, rule_ids: Sequence[str] = (), action_pool: Sequence[str] = ACTIONS) -> LearnerState:
    """A valid learner state whose plan and failed transitions name only ``rule_ids``.

    The generator's fields range over all their values (128-bit integers
    included); the goal is absent, a scene or a condition; the environment
    (:func:`environment_states`) is absent or present.
    """
    ids = st.lists(st.sampled_from(tuple(rule_ids)), max_size=3).map(tuple) if rule_ids else st.just(())
    goal = draw(st.sampled_from(("none", "scene", "condition")))
    failed = draw(st.one_of(st.none(), observations()))
    counts = st.integers(0, 10**6)
    records = draw(operator_records(rule_ids, action_pool))
    return LearnerState(
        seed=draw(st.integers(0, 2**64)),
        **{name: draw(st.integers(0, limit - 1)) for name, limit in RNG_LIMITS.items()},
        next_rule_id=draw(st.integers(1, 10**4)),
        **{name: draw(counts) for name in COUNTED},
        observation=draw(st.one_of(st.none(), observations())),
        goal_scene=draw(observations()) if goal == "scene" else None,
        goal_condition=draw(condition_clauses(max_leaves=3)) if goal == "condition" else None,
        plan=tuple(draw(st.lists(plan_steps(rule_ids, action_pool), max_size=2))),
        explore_action=draw(st.one_of(st.none(), actions(action_pool))),
        explore_remaining=draw(st.integers(0, 5)),
        plan_failed_at=failed,
        plan_failed_model=draw(st.integers(0, 2**63 - 1)) if failed is not None else None,
        failed_transitions=tuple(draw(st.lists(st.tuples(observations(), ids), max_size=2))),
        setbacks=draw(st.integers(0, 5)),
        exploring=draw(st.integers(0, 5)),
        settings=draw(st.none() | st.builds(_saved_settings, st.booleans(), st.integers(1, 900))),
        experience=tuple(draw(st.lists(st.tuples(observations(), actions(action_pool), observations()), max_size=2))),
        operator_counts=records[0],
        rule_operators=records[1],
        environment=draw(st.one_of(st.none(), environment_states(action_pool))),
    )


@st.composite
def operator_records(
    draw: st.DrawFn, ids: Sequence[str] = (), action_pool: Sequence[str] = ACTIONS
) -> tuple[tuple[tuple[str | None, Op, int, int], ...], tuple[tuple[str, Op], ...]]:
    """The ``operator_counts`` and ``rule_operators`` fields of a learner state that learns its priority
    (both empty about half the time, as a learner that does not).

    Counts are keyed by (action or ``None``, operator), each with surprises at most predictions.
    """
    if not draw(st.booleans()):
        return (), ()
    keys = st.tuples(st.one_of(st.none(), actions(action_pool)), st.sampled_from(tuple(Op)))
    counted = draw(st.dictionaries(keys, st.integers(0, 10**4), max_size=4))
    counts = tuple((action, op, total, draw(st.integers(0, total))) for (action, op), total in counted.items())
    names = st.sampled_from(tuple(ids)) if ids else rule_ids()
    origins = draw(st.dictionaries(names, st.sampled_from(tuple(Op)), max_size=3))
    return counts, tuple(origins.items())


@st.composite
def world_models(draw: st.DrawFn, max_rules: int = 6) -> WorldModel:
    """A valid world model with plain rules, complementary pairs and abstract rules, sometimes a learner state."""
    rule_list: list[Rule] = []
    for index in range(draw(st.integers(0, max_rules))):
        choice = draw(st.integers(0, 2))
        if choice == 0:
            rule_list.append(draw(rules(rule_id=f"R{index}")))
        else:
            pair = draw(complementary_pairs(ids=(f"P{index}a", f"P{index}b")))
            rule_list.extend(pair)
            abstract = abstract_rule(pair, rule_id=f"A{index}") if choice == 2 else None
            if abstract is not None:
                rule_list.append(abstract)
    priority = draw(st.permutations(list(Op)).map(lambda ops: tuple(ops[: len(ops) // 2])))
    provenance = draw(
        st.builds(
            Provenance,
            st.one_of(st.none(), st.sampled_from(("box", "corridor"))),
            st.one_of(st.none(), st.integers(0, 2**31 - 1)),
            st.just("0.1.0"),
        )
    )
    learner = draw(st.one_of(st.none(), learner_states(tuple(rule.id for rule in rule_list))))
    return WorldModel(
        actions=ACTIONS,
        priority=priority,
        rules=tuple(rule_list),
        provenance=provenance,
        format_version=FORMAT_VERSION,
        learner=learner,
    )
