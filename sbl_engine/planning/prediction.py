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
are its branches, most frequent first. An abstract rule has no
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

import heapq
import operator
from collections.abc import Callable, Iterable, Sequence

from sbl_engine.semantics import attribute, holds_on_pair, is_present, prediction_holds
from sbl_rules import And, Clause, Constant, Not, Observation, Or, Prediction, Rule
from sbl_rules.ast import Value
from sbl_rules.ops import Op
from sbl_rules.walkers import nnf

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
"""The most ways the matching prediction rules of one action are taken to come true together."""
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

    The rules must not change while a forecaster is in use.
    """

    def __init__(self, instance_of: InstanceOf = own_instance) -> None:
        self._instance_of = instance_of
        self._plans: dict[str, tuple[Instance | None, list[list[Prediction]], frozenset[str]]] = {}
        self._observations: dict[tuple, Observation] = {}
        self._verdicts: dict[tuple[str, Observation, Observation], frozenset[str]] = {}

    def _observation(self, features: dict, sensors: dict) -> Observation:
        """The observation of this state, made once per search (making one checks every name)."""
        key = _state_key(features, sensors)
        made = self._observations.get(key)
        if made is None:
            made = self._observations[key] = _observation(features, sensors)
        return made

    def _plan(self, rule: Rule) -> tuple[Instance | None, list[list[Prediction]], frozenset[str]]:
        plan = self._plans.get(rule.id)
        if plan is None:
            instance = self._instance_of(rule)
            plan = (instance, alternatives(rule, instance), rule.predictions.features())
            self._plans[rule.id] = plan
        return plan

    def _doubts(
        self, rule: Rule, before: Observation, after: Observation, atoms: Sequence[Prediction] | None = None
    ) -> frozenset[str]:
        """Nothing when the applied ``atoms`` (a way the rule comes true) still hold on the forecast,
        else every name the rule predicts; without ``atoms``, the rule's whole predictions are judged."""
        if atoms is not None:
            if all(prediction_holds(atom, before, after) for atom in atoms):
                return frozenset()
            return self._plan(rule)[2]
        key = (rule.id, before, after)
        found = self._verdicts.get(key)
        if found is None:
            found = frozenset() if holds_on_pair(rule.predictions, before, after) else self._plan(rule)[2]
            self._verdicts[key] = found
        return found

    def outcomes(
        self, observation: Observation, concrete: Sequence[Rule], transitions: Sequence[Rule]
    ) -> list[Outcome]:
        """The forecasts of an action from ``observation``, the preferred first, at most :data:`MAX_OUTCOMES`.

        One for each way the prediction rules ``concrete`` can come true together
        (when there are any), then one per abstract rule of ``transitions``
        applied on top of the preferred way (unless it changes nothing).
        """
        results: list[Outcome] = []
        seen: set[tuple[Observation, frozenset[str]]] = set()
        bases = self._combinations(observation, concrete) if concrete else [({}, {}, set(), {})]
        for features, sensors, appeared, doubts in bases:
            if concrete:
                predicted = self._observation(features, sensors)
                self._add(results, seen, (tuple(concrete), predicted, _uncertain(predicted, appeared, doubts.values())))
        features, sensors, appeared, doubts = bases[0]
        for extra in transitions:
            outcome = self._on_top(observation, concrete, extra, features, sensors, appeared, doubts)
            if outcome is not None:
                self._add(results, seen, outcome)
        return results

    @staticmethod
    def _add(results: list[Outcome], seen: set, outcome: Outcome) -> None:
        key = (outcome[1], outcome[2])
        if key not in seen and len(results) < MAX_OUTCOMES:
            seen.add(key)
            results.append(outcome)

    def _combinations(self, observation: Observation, rules: Sequence[Rule]) -> list[tuple[dict, dict, set, dict]]:
        ways = [self._plan(rule)[1] or [[]] for rule in rules]
        bases = []
        made: set[tuple] = set()
        for pick in _cheapest_picks([len(w) for w in ways], MAX_COMBINATIONS * 2):
            features = {name: list(state) for name, state in observation.features.items()}
            sensors, appeared = dict(observation.sensors), set[str]()
            for rule, choices, index in zip(rules, ways, pick, strict=True):
                for atom in choices[index]:
                    _apply(atom, observation, features, sensors, self._plan(rule)[0], appeared)
            key = (_state_key(features, sensors), frozenset(appeared))
            if key in made:
                continue
            made.add(key)
            if len(made) > MAX_COMBINATIONS:
                break
            predicted = self._observation(features, sensors)
            doubts = {
                rule.id: self._doubts(rule, observation, predicted, choices[index])
                for rule, choices, index in zip(rules, ways, pick, strict=True)
            }
            bases.append((features, sensors, appeared, doubts))
        return bases

    def _on_top(
        self,
        observation: Observation,
        concrete: Sequence[Rule],
        extra: Rule,
        features: dict,
        sensors: dict,
        appeared: set,
        doubts: dict,
    ) -> Outcome | None:
        more_features = (
            {name: state[:] for name, state in features.items()}
            if concrete
            else {name: list(state) for name, state in observation.features.items()}
        )
        more_sensors = dict(sensors) if concrete else dict(observation.sensors)
        more_appeared = set(appeared)
        instance, ways, touched = self._plan(extra)
        for atom in ways[0] if ways else []:
            _apply(atom, observation, more_features, more_sensors, instance, more_appeared)
        if concrete and more_features == features and more_sensors == sensors:
            return None
        predicted = self._observation(more_features, more_sensors)
        found = [self._doubts(extra, observation, predicted)]
        for rule in concrete:
            same = not (self._plan(rule)[2] & touched)
            found.append(doubts[rule.id] if same else self._doubts(rule, observation, predicted))
        return ((*concrete, extra), predicted, _uncertain(predicted, more_appeared, found))


def _cheapest_picks(sizes: list[int], count: int) -> list[tuple[int, ...]]:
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
    return picks


def _state_key(features: dict, sensors: dict) -> tuple:
    return (tuple(sorted((name, tuple(state)) for name, state in features.items())), tuple(sorted(sensors.items())))


def _observation(features: dict, sensors: dict) -> Observation:
    return Observation({name: tuple(state) for name, state in features.items()}, sensors)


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


def _apply(
    atom: Prediction, current: Observation, features: dict, sensors: dict, instance: Instance | None, appeared: set[str]
) -> None:
    name, op = atom.feature, atom.op
    if op is Op.ABSENT:
        features.pop(name, None)
        sensors.pop(name, None)
        return
    if op is Op.PRESENT:
        if name not in features and name not in sensors:
            _appear(name, features, sensors, instance)
            appeared.add(name)
        return
    if (name not in features and name not in sensors) or (name in sensors and op.family != "size"):
        return
    relation = op.relation
    if atom.value is None:
        base = (
            attribute(name, op.family, current)
            if is_present(name, current)
            else _get(name, op.family, features, sensors)
        )
        value: Value = base + _step(relation, _delta(name, op.family, instance))  # type: ignore[arg-type]
    else:
        value = _target(relation, atom.value, _seen_after(name, op.family, instance))  # type: ignore[arg-type]
    if op.family == "size":
        value = max(0, value)
    if name in sensors:
        sensors[name] = value
    else:
        features[name][_INDEX[op.family]] = value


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
