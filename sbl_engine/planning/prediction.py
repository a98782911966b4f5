"""How the planner predicts the observation after an action from the rules that match.

Rules predict qualitative changes — ``(RedWall, >)``: the red wall grows — so
the planner must choose a magnitude. It takes it from the rule's last
successful instance: the change a rule predicts is the change it saw last time.

* ``(F, >)``, ``(F, <)``, ... with no value: the attribute moves by
  ``after_past - before_past`` when that change satisfies the operator, else
  by the smallest step that does (``1`` or ``-1``; ``0`` for ``=``, ``<=``,
  ``>=``);
* ``(F, op, v)``: the attribute becomes its value in "after past" when that
  satisfies ``op v``, else ``v`` itself or ``v ± 1``;
* ``(F, %)``: ``F`` stays if present, else appears with its state in "after
  past" (or "before past"; with zero attributes when neither saw it);
  ``(F, ~)``: ``F`` disappears; a relation on an absent feature changes nothing;
* every feature no prediction names stays as it is (the frame assumption).

Given the learner's remembered instances (:class:`~.magnitudes.NearestInstances`,
``PlannerSettings(magnitudes="nearest")``), the magnitudes come instead from
the remembered instance of the action most like the state, when the rule's
way of coming true held on it, and every attribute no applied prediction
names moves as it moved there (:func:`~.magnitudes.carry`).

The attributes of a feature that appears are only a guess (the last instance
saw it from elsewhere, perhaps), and so are those of a feature the matching
rules disagree about: :func:`forecast_appearing` also names them, and the
planner treats them as uncertain (:mod:`.planner`).

Predictions are read in negation normal form. A rule may come true in more
than one way: a split rule predicts ``P1 ∨ ¬P2``, and after its complement was
refined either disjunct may be the one that happens. :func:`alternatives` lists
the ways (the disjunctive normal form), preferred first: the way that held on
the last successful instance, then plain disjuncts (``P1``) before negated ones
(``¬P2``). The :class:`Forecaster` combines the ways of all matching rules,
cheapest first, each applied in rule order, and puts each matching abstract
rule on top of the preferred combination; the planner may pick any of these
outcomes, and replans when the world picks another. A probabilistic rule's ways
are its branches, most frequent first; with remembered instances, those that held
on the instance most like the state come first (:meth:`Forecaster.outcomes`). An abstract rule has no
instance of its own; it uses that of the source rule whose instance satisfies
the abstract predictions.

>>> from sbl_rules import Condition, Observation, Prediction, Rule
>>> seen = Observation({"RedWall": (3600, 160, 70)}), Observation({"RedWall": (4800, 160, 70)})
>>> rule = Rule("1", Condition("RedWall", "%"), "FORWARD", Prediction("RedWall", ">"),
...             before_past=seen[0], after_past=seen[1])
>>> forecast(Observation({"RedWall": (1200, 160, 70)}), [rule])
Observation({'RedWall': (2400, 160, 70)}, {})
"""

from __future__ import annotations

import functools
import heapq
import operator
from collections.abc import Callable, Iterable, Sequence

from sbl_engine.semantics import attribute, holds_on_pair, is_present
from sbl_rules import And, Clause, Constant, Not, Observation, Or, Prediction, Rule
from sbl_rules.ast import Value
from sbl_rules.ops import Op
from sbl_rules.walkers import nnf

from .magnitudes import NearestInstances, carry, carry_each, within_readings

__all__ = [
    "MAX_ALTERNATIVES",
    "MAX_COMBINATIONS",
    "MAX_OUTCOMES",
    "Forecaster",
    "Instance",
    "InstanceOf",
    "Outcome",
    "alternatives",
    "chosen_predictions",
    "forecast",
    "forecast_appearing",
    "own_instance",
]

Instance = tuple[Observation, Observation]
InstanceOf = Callable[[Rule], "Instance | None"]
"""Finds the instance whose magnitudes a rule's predictions take."""

_INDEX = {"size": 0, "x": 1, "y": 2}
_RELATIONS = {
    "<": operator.lt,
    "<=": operator.le,
    "=": operator.eq,
    "!=": operator.ne,
    ">=": operator.ge,
    ">": operator.gt,
}
MAX_ALTERNATIVES = 3
"""The most ways of coming true considered for one rule's predictions."""
MAX_COMBINATIONS = 4
"""The most ways the matching prediction rules of one action are taken to come true together, by default
(:attr:`~.planner.PlannerSettings.combinations`)."""
MAX_OUTCOMES = 8
"""The most forecasts of one action from one observation."""

_DEFAULT_STEP = {">": 1, "<": -1, ">=": 0, "<=": 0, "=": 0, "!=": 1}


def own_instance(rule: Rule) -> Instance | None:
    """The rule's own last successful instance."""
    if rule.before_past is None or rule.after_past is None:
        return None
    return (rule.before_past, rule.after_past)


def alternatives(rule: Rule, instance: Instance | None, limit: int = MAX_ALTERNATIVES) -> list[list[Prediction]]:
    """The ways ``rule``'s predictions can come true: the prediction atoms of each, preferred first.

    Each is a conjunction of atoms from the predictions in disjunctive normal
    form; at an ``OR`` the disjunct that held on ``instance`` comes first, then
    plain disjuncts before negated ones (a split rule's ``P1`` before ``¬P2``).
    A probabilistic rule's ways are its branches', the most frequent branch
    first (ties in branch order): the planner counts on the most likely
    outcome and replans when another happens. At most ``limit`` are returned.
    """
    if rule.branches:
        likely = sorted(range(len(rule.branches)), key=lambda index: -rule.branches[index].count)
        return [way for index in likely for way in _ways(rule.branches[index].prediction, instance, limit)][:limit]
    return _ways(rule.predictions, instance, limit)


def _ways(clause: Clause, instance: Instance | None, limit: int) -> list[list[Prediction]]:
    if isinstance(clause, Prediction):
        return [[clause]]
    if isinstance(clause, Constant):
        return [[]] if clause.truth else []
    if isinstance(clause, Not):
        return _ways(nnf(clause), instance, limit)
    if isinstance(clause, And):
        ways: list[list[Prediction]] = [[]]
        for arg in clause.args:
            ways = [[*done, *more] for done in ways for more in _ways(arg, instance, limit)][:limit]
        return ways
    ordered = _preferred(clause, instance)  # type: ignore[arg-type]
    return [way for arg in ordered for way in _ways(arg, instance, limit)][:limit]


def _preferred(node: Or, instance: Instance | None) -> list[Clause]:
    plain = [arg for arg in node.args if not isinstance(arg, Not)]
    ordered = plain + [arg for arg in node.args if isinstance(arg, Not)]
    if instance is not None:
        held = [arg for arg in ordered if holds_on_pair(arg, *instance)]
        ordered = held + [arg for arg in ordered if arg not in held]
    return ordered


def chosen_predictions(rule: Rule, instance: Instance | None) -> list[Prediction]:
    """The preferred way ``rule``'s predictions come true (the first of :func:`alternatives`)."""
    ways = alternatives(rule, instance, 1)
    return ways[0] if ways else []


def forecast(observation: Observation, rules: Sequence[Rule], instance_of: InstanceOf = own_instance) -> Observation:
    """The observation expected after an action that ``rules`` (all matching ``observation``) predict."""
    return forecast_appearing(observation, rules, instance_of)[0]


def forecast_appearing(
    observation: Observation, rules: Sequence[Rule], instance_of: InstanceOf = own_instance
) -> tuple[Observation, frozenset[str]]:
    """:func:`forecast` and the names in it whose attributes are only a guess.

    A name is a guess when it appears in the forecast, or when a rule's
    predictions about it do not hold on the forecast because the rules disagree
    (or a rule predicts a change of a feature that is absent).
    """
    rules = tuple(rules)
    if not rules:
        return observation, frozenset()
    outcome = Forecaster(instance_of).outcomes(observation, rules[:-1], rules[-1:])[-1]
    return outcome[1], outcome[2]


Outcome = tuple[tuple[Rule, ...], Observation, frozenset[str]]
"""The rules applied, the observation forecast, and its uncertain names."""


class Forecaster:
    """Forecasts for one search: each rule's instance and ways of coming true are worked out once.

    With remembered instances (``nearest``), a forecast's magnitudes come from the instance of the
    action most like the state, or with ``by_feature`` each feature's from the instance in which it
    looked most like it does in the state (:meth:`~.magnitudes.NearestInstances.nearest_for`). The
    rules must not change while a forecaster is in use.
    """

    def __init__(
        self,
        instance_of: InstanceOf = own_instance,
        nearest: NearestInstances | None = None,
        combinations: int = MAX_COMBINATIONS,
        *,
        by_feature: bool = False,
    ) -> None:
        self._instance_of = instance_of
        self._nearest = nearest
        self._most = combinations
        self._by_feature = by_feature
        self._near_effects: dict[tuple[str, int, int], list[_Effect]] = {}
        self._atom_effects: dict[tuple[str, int, int, int], _Effect | None] = {}
        """An atom's effect from a remembered instance, or ``None`` where the atom did not hold on it."""
        self._named: dict[tuple[str, int], frozenset[tuple[str, int]]] = {}
        self._plans: dict[str, tuple[Instance | None, list[list[Prediction]], frozenset[str]]] = {}
        self._effects: dict[str, list[list[_Effect]]] = {}
        self._checks: dict[str, list[list[_Check]]] = {}
        self._observations: dict[Observation, Observation] = {}
        self._verdicts: dict[tuple[str, Observation, Observation], frozenset[str]] = {}
        self._orders: dict[tuple[str, int], tuple[int, ...]] = {}
        """A probabilistic rule's ways in the order they are taken, by the remembered instance they held on."""

    def _observation(self, features: dict, sensors: dict) -> Observation:
        """The observation of this state; equal forecasts share one object for the search."""
        made = _observation(features, sensors)
        return self._observations.setdefault(made, made)

    def _plan(self, rule: Rule) -> tuple[Instance | None, list[list[Prediction]], frozenset[str]]:
        plan = self._plans.get(rule.id)
        if plan is None:
            instance = self._instance_of(rule)
            ways = alternatives(rule, instance)
            plan = (instance, ways, rule.predictions.features())
            self._plans[rule.id] = plan
            self._effects[rule.id] = [[_effect(atom, instance) for atom in way] for way in ways]
            self._checks[rule.id] = [[_check(atom) for atom in way] for way in ways]
        return plan

    def _way_effects(self, rule: Rule) -> list[list[_Effect]]:
        """The effects of each of ``rule``'s ways of coming true (:func:`_effect`)."""
        self._plan(rule)
        return self._effects[rule.id]

    def _doubts(self, rule: Rule, before: Observation, after: Observation, way: int | None = None) -> frozenset[str]:
        """Nothing when the applied way ``way`` of the rule's coming true still holds on the forecast,
        else every name the rule predicts; without ``way``, the rule's whole predictions are judged."""
        if way is not None:
            checks = self._checks[rule.id]
            if not checks or all(check(before, after) for check in checks[way]):
                return frozenset()
            return self._plan(rule)[2]
        key = (rule.id, before, after)
        found = self._verdicts.get(key)
        if found is None:
            found = frozenset() if holds_on_pair(rule.predictions, before, after) else self._plan(rule)[2]
            self._verdicts[key] = found
        return found

    def outcomes(
        self, observation: Observation, concrete: Sequence[Rule], transitions: Sequence[Rule], action: str = ""
    ) -> list[Outcome]:
        """The forecasts of ``action`` from ``observation``, the preferred first, at most :data:`MAX_OUTCOMES`.

        One for each way the prediction rules ``concrete`` can come true together
        (when there are any), then one per abstract rule of ``transitions``
        applied on top of the preferred way (unless it changes nothing). With
        remembered instances (``nearest``), the magnitudes come from the
        instance of ``action`` most like ``observation`` (:mod:`.magnitudes`).
        """
        results: list[Outcome] = []
        seen: set[tuple[Observation, frozenset[str]]] = set()
        near = self._nearest.nearest(action, observation) if self._nearest is not None and action else None
        bases = self._combinations(observation, concrete, near, action) if concrete else [({}, {}, set(), {})]
        for features, sensors, appeared, doubts in bases:
            if concrete:
                predicted = self._observation(features, sensors)
                self._add(results, seen, (tuple(concrete), predicted, _uncertain(predicted, appeared, doubts.values())))
        features, sensors, appeared, doubts = bases[0]
        for extra in transitions:
            outcome = self._on_top(observation, concrete, extra, features, sensors, appeared, doubts, near)
            if outcome is not None:
                self._add(results, seen, outcome)
        return results

    @staticmethod
    def _add(results: list[Outcome], seen: set, outcome: Outcome) -> None:
        key = (outcome[1], outcome[2])
        if key not in seen and len(results) < MAX_OUTCOMES:
            seen.add(key)
            results.append(outcome)

    def _effects_for(self, rule: Rule, way: int, near: tuple[int, Instance] | None) -> list[_Effect]:
        """The effects of ``rule``'s way ``way``, its magnitudes from the instance ``near`` when the way
        held on it, else from the rule's own instance."""
        effects = self._way_effects(rule)
        if not effects:
            return []
        if near is None:
            return effects[way]
        key = (rule.id, way, near[0])
        found = self._near_effects.get(key)
        if found is None:
            before, after = near[1]
            if all(check(before, after) for check in self._checks[rule.id][way]):
                found = [_effect(atom, near[1]) for atom in self._plan(rule)[1][way]]
            else:
                found = effects[way]
            self._near_effects[key] = found
        return found

    def _named_by(self, rule: Rule, way: int) -> frozenset[tuple[str, int]]:
        """The attributes that ``rule``'s way ``way`` sets: (name, attribute index)."""
        key = (rule.id, way)
        found = self._named.get(key)
        if found is None:
            ways = self._plan(rule)[1]
            atoms = ways[way] if ways else []
            found = frozenset((atom.feature, _INDEX[atom.op.family]) for atom in atoms if not atom.op.is_presence)
            self._named[key] = found
        return found

    def _feature_effects(
        self, rule: Rule, way: int, observation: Observation, action: str, near: tuple[int, Instance] | None
    ) -> list[_Effect]:
        """The effects of ``rule``'s way ``way``; by feature (``by_feature``), each atom's magnitudes from the
        remembered instance in which its feature looked most like it does in ``observation``, when the atom
        held on it, else as :meth:`_effects_for` takes them."""
        effects = self._effects_for(rule, way, near)
        nearest = self._nearest
        if not self._by_feature or nearest is None or not effects:
            return effects
        atoms, checks = self._plan(rule)[1][way], self._checks[rule.id][way]
        chosen = []
        for position, (atom, check, fallback) in enumerate(zip(atoms, checks, effects, strict=True)):
            found = nearest.nearest_for(action, atom.feature, observation)
            if found is None:
                chosen.append(fallback)
                continue
            key = (rule.id, way, position, found[0])
            if key not in self._atom_effects:
                self._atom_effects[key] = _effect(atom, found[1]) if check(*found[1]) else None
            effect = self._atom_effects[key]
            chosen.append(fallback if effect is None else effect)
        return chosen

    def _carry(
        self, observation: Observation, features: dict, sensors: dict, action: str, near: Instance, named: frozenset
    ) -> None:
        """Move what no applied prediction names (:func:`~.magnitudes.carry`): as it moved in ``near``, or by
        feature (``by_feature``) as it moved in its own nearest instance."""
        nearest = self._nearest
        if not self._by_feature or nearest is None:
            carry(observation, features, sensors, near, named)
            return

        def instance_for(name: str) -> Instance | None:
            found = nearest.nearest_for(action, name, observation)
            return None if found is None else found[1]

        carry_each(observation, features, sensors, instance_for, named)

    def _combinations(
        self,
        observation: Observation,
        rules: Sequence[Rule],
        near: tuple[int, Instance] | None = None,
        action: str = "",
    ) -> list[tuple[dict, dict, set, dict]]:
        sizes = [len(self._way_effects(rule)) or 1 for rule in rules]
        orders = [self._order(rule, observation, action, near) for rule in rules]
        bases: list[tuple[dict, dict, set, dict]] = []
        made: set[tuple] = set()
        for cheapest in _cheapest_picks(sizes, self._most * 2):
            if len(bases) == self._most:
                break
            pick = tuple(order[index] for order, index in zip(orders, cheapest, strict=True))
            features = {name: list(state) for name, state in observation.features.items()}
            sensors, appeared = dict(observation.sensors), set[str]()
            for rule, index in zip(rules, pick, strict=True):
                for effect in self._feature_effects(rule, index, observation, action, near):
                    effect(observation, features, sensors, appeared)
            if near is not None:
                named = frozenset().union(
                    *(self._named_by(rule, index) for rule, index in zip(rules, pick, strict=True))
                )
                self._carry(observation, features, sensors, action, near[1], named)
            if self._nearest is not None:
                within_readings(sensors, self._nearest.readings)
            predicted = self._observation(features, sensors)
            key = (predicted, frozenset(appeared))
            if key in made:
                continue
            made.add(key)
            doubts = {
                rule.id: self._doubts(rule, observation, predicted, index)
                for rule, index in zip(rules, pick, strict=True)
            }
            bases.append((features, sensors, appeared, doubts))
        return bases

    def _order(
        self, rule: Rule, observation: Observation, action: str, near: tuple[int, Instance] | None
    ) -> tuple[int, ...]:
        """The order in which ``rule``'s ways are taken from ``observation``: as :func:`alternatives` lists
        them, except that with remembered instances a probabilistic rule's ways that held on the instance
        most like the state come first. That instance is, by feature, the one in which the feature the rule
        predicts looked most like it does in the state, else the whole state's nearest (``near``)."""
        count = len(self._way_effects(rule)) or 1
        if not rule.branches or self._nearest is None:
            return tuple(range(count))
        names = self._plan(rule)[2]
        found = near
        if self._by_feature and len(names) == 1:
            found = self._nearest.nearest_for(action, next(iter(names)), observation)
        if found is None:
            return tuple(range(count))
        key = (rule.id, found[0])
        order = self._orders.get(key)
        if order is None:
            checks = self._checks[rule.id]
            held = [way for way, way_checks in enumerate(checks) if all(check(*found[1]) for check in way_checks)]
            order = self._orders[key] = (*held, *(way for way in range(count) if way not in held))
        return order

    def _on_top(
        self,
        observation: Observation,
        concrete: Sequence[Rule],
        extra: Rule,
        features: dict,
        sensors: dict,
        appeared: set,
        doubts: dict,
        near: tuple[int, Instance] | None = None,
    ) -> Outcome | None:
        more_features = (
            {name: state[:] for name, state in features.items()}
            if concrete
            else {name: list(state) for name, state in observation.features.items()}
        )
        more_sensors = dict(sensors) if concrete else dict(observation.sensors)
        more_appeared = set(appeared)
        touched = self._plan(extra)[2]
        for effect in self._effects_for(extra, 0, near):
            effect(observation, more_features, more_sensors, more_appeared)
        if self._nearest is not None:
            within_readings(more_sensors, self._nearest.readings)
        if concrete and more_features == features and more_sensors == sensors:
            return None
        predicted = self._observation(more_features, more_sensors)
        found = [self._doubts(extra, observation, predicted)]
        for rule in concrete:
            same = not (self._plan(rule)[2] & touched)
            found.append(doubts[rule.id] if same else self._doubts(rule, observation, predicted))
        return ((*concrete, extra), predicted, _uncertain(predicted, more_appeared, found))


def _cheapest_picks(sizes: list[int], count: int) -> tuple[tuple[int, ...], ...]:
    """:func:`_choices`, made once for each list of sizes and count."""
    return _choices(tuple(sizes), count)


@functools.lru_cache(maxsize=4096)
def _choices(sizes: tuple[int, ...], count: int) -> tuple[tuple[int, ...], ...]:
    """The ``count`` choices of one index per slot (slot ``i`` has ``sizes[i]``) with the
    smallest sums, in order of sum then lexicographically, without listing them all."""
    first = tuple(0 for _ in sizes)
    frontier = [(0, first)]
    seen = {first}
    picks: list[tuple[int, ...]] = []
    while frontier and len(picks) < count:
        total, pick = heapq.heappop(frontier)
        picks.append(pick)
        for slot, size in enumerate(sizes):
            if pick[slot] + 1 < size:
                nearby = (*pick[:slot], pick[slot] + 1, *pick[slot + 1 :])
                if nearby not in seen:
                    seen.add(nearby)
                    heapq.heappush(frontier, (total + 1, nearby))
    return tuple(picks)


def _observation(features: dict, sensors: dict) -> Observation:
    return Observation.from_checked(features, sensors)


def _uncertain(predicted: Observation, appeared: set[str], doubts: Iterable[frozenset[str]]) -> frozenset[str]:
    names = predicted.features.keys() | predicted.sensors.keys()
    return frozenset(appeared.union(*doubts) & names)


def _appear(name: str, features: dict, sensors: dict, instance: Instance | None) -> None:
    for seen in reversed(instance or ()):
        state = seen.feature(name)
        if state is not None:
            features[name] = list(state)
            return
        reading = seen.sensor(name)
        if reading is not None:
            sensors[name] = reading
            return
    features[name] = [0, 0, 0]


_Effect = Callable[[Observation, dict, dict, set], None]
"""One prediction atom's change, applied to a forecast being built: ``(current, features, sensors, appeared)``."""

_Check = Callable[[Observation, Observation], bool]
"""Whether one prediction atom holds on a (before, after) pair."""


def _check(atom: Prediction) -> _Check:
    """:func:`~sbl_engine.semantics.prediction_holds` for ``atom``, its operator looked up once."""
    name, op = atom.feature, atom.op
    if op is Op.PRESENT:
        return lambda before, after: is_present(name, after)
    if op is Op.ABSENT:
        return lambda before, after: not is_present(name, after)
    assert op.relation is not None
    relation, value = _RELATIONS[op.relation], atom.value
    read = _reader(name, op.family)
    if value is None:
        return lambda before, after: relation(read(after), read(before))
    return lambda before, after: relation(read(after), value)


def _reader(name: str, family: str) -> Callable[[Observation], Value]:
    """:func:`~sbl_engine.semantics.attribute` of ``name``'s ``family``, its index looked up once."""
    index, is_size = _INDEX[family], family == "size"

    def read(observation: Observation) -> Value:
        state = observation.features.get(name)
        if state is not None:
            return state[index]  # type: ignore[no-any-return]
        reading = observation.sensors.get(name) if is_size else None
        return reading if reading is not None else 0

    return read


def _effect(atom: Prediction, instance: Instance | None) -> _Effect:
    """What ``atom`` does to a forecast, the magnitudes taken from ``instance`` once.

    The effect is called with the observation the action starts from and the
    forecast being built (``features``, ``sensors``: changed in place), and adds
    to ``appeared`` the names that appear (the module docstring gives the rules).
    """
    name, op = atom.feature, atom.op
    if op is Op.ABSENT:

        def vanish(current: Observation, features: dict, sensors: dict, appeared: set) -> None:
            features.pop(name, None)
            sensors.pop(name, None)

        return vanish
    if op is Op.PRESENT:

        def appear(current: Observation, features: dict, sensors: dict, appeared: set) -> None:
            if name not in features and name not in sensors:
                _appear(name, features, sensors, instance)
                appeared.add(name)

        return appear
    family, relation = op.family, op.relation
    assert relation is not None
    index, is_size = _INDEX[family], family == "size"
    if atom.value is None:
        step: Value | None = _step(relation, _delta(name, family, instance))
        target: Value = 0
    else:
        step, target = None, _target(relation, atom.value, _seen_after(name, family, instance))

    def change(current: Observation, features: dict, sensors: dict, appeared: set) -> None:
        in_features = name in features
        if not in_features and (name not in sensors or not is_size):
            return
        if step is None:
            value = target
        elif is_present(name, current):
            value = attribute(name, family, current) + step
        else:
            value = _get(name, family, features, sensors) + step
        if is_size:
            value = max(0, value)
        if in_features:
            features[name][index] = value
        else:
            sensors[name] = value

    return change


def _get(name: str, family: str, features: dict, sensors: dict) -> Value:
    if name in sensors:
        return sensors[name]  # type: ignore[no-any-return]
    return features[name][_INDEX[family]]  # type: ignore[no-any-return]


def _delta(name: str, family: str, instance: Instance | None) -> Value | None:
    if instance is None:
        return None
    before, after = instance
    if not (is_present(name, before) and is_present(name, after)):
        return None
    return attribute(name, family, after) - attribute(name, family, before)


def _step(relation: str, delta: Value | None) -> Value:
    if delta is not None and _satisfies(relation, delta, 0):
        return delta
    return _DEFAULT_STEP[relation]


def _seen_after(name: str, family: str, instance: Instance | None) -> Value | None:
    if instance is None or not is_present(name, instance[1]):
        return None
    return attribute(name, family, instance[1])


def _target(relation: str, value: Value, seen: Value | None) -> Value:
    if seen is not None and _satisfies(relation, seen, value):
        return seen
    return {">": value + 1, "<": value - 1, "!=": value + 1}.get(relation, value)


def _satisfies(relation: str, left: Value, right: Value) -> bool:
    return _RELATIONS[relation](left, right)
