"""The planner (section VI.G): a sequence of rules from the current observation to a goal.

"The planner must simply return a sequence of rules that are to be executed to
reach a goal scene comprised of features, from the current state. This can be
achieved as the predictions of one rule could satisfy the conditions of the
next rule." The search is A* over *predicted observations*: from a node, each
action leads to the observations the prediction rules whose conditions match it
allow (:class:`~.prediction.Forecaster`: one per way they can come true
together), and to one more for each matching abstract rule (its feature
transition applied on top), since abstract rules exist for the planner.
An action no rule matches leads nowhere: its outcome is unknown. A plan costs one per action; the estimate of the rest
(:meth:`GoalScene.estimate <.goals.GoalScene.estimate>`) need not be a lower
bound, so plans are short rather than shortest.

A feature that appears in a forecast, or that the matching rules disagree
about, has uncertain attributes, so a node is a predicted observation with the
names that are *uncertain*, and among them the *guessed* ones: the features
that appeared along the plan and were not in view when it started. A feature in
view at the start that a forecast makes vanish and come back is judged as
forecast, not guessed: the robot saw where it was. A goal scene counts as reached when the
observation, with its guessed features given the scene's attributes, matches
it: optimistic, because turning towards a wall tells where it is only once it
is seen. A feature in view that the rules disagree about is judged as
forecast: its truth lies near what they say, not anywhere. Each guessed
feature counted on costs ``uncertainty_cost``, so a plan that knows is
preferred to one that hopes; the agent replans when it sees the outcome.

With success rates on, a step also pays ``reliability_cost`` times
the doubt of the rules it relies on (``1 - reliability``), so that of two
plans of one length the one on rules that held more often comes first.

The search is bounded by a node budget and a plan length, and deterministic:
actions are tried in the environment's order, rules in learning order, and
ties broken by insertion order. The caller may list transitions that failed
before (:data:`Transition`) to be avoided: abstract rules are never
validated, so an optimistic transition that did not happen would otherwise
be planned again and again.

>>> from sbl_rules import Condition, Observation, Prediction, Rule
>>> seen = Observation({"RedWall": (3600, 160, 70)}), Observation({"RedWall": (4800, 160, 70)})
>>> grow = Rule("1", Condition("RedWall", "%"), "FORWARD", Prediction("RedWall", ">"),
...             before_past=seen[0], after_past=seen[1])
>>> from sbl_engine.planning.goals import GoalCondition
>>> plan = find_plan([grow], seen[0], GoalCondition(Condition("RedWall", ">", 7000)), ("FORWARD",))
>>> plan.actions
('FORWARD', 'FORWARD', 'FORWARD')
"""

from __future__ import annotations

import heapq
from collections.abc import Collection, Iterable, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

from sbl_engine.semantics import holds_on_pair
from sbl_rules import Observation, Rule
from sbl_rules.learning import PlanStep

from .goals import Goal, GoalCondition, GoalScene, SceneMatcher, ToleranceMatcher
from .magnitudes import NearestInstances
from .prediction import MAX_COMBINATIONS, Forecaster, Instance, own_instance

__all__ = [
    "DEFAULT_SETTINGS",
    "Plan",
    "PlanStep",
    "PlannerSettings",
    "RuleIndex",
    "SearchResult",
    "Transition",
    "find_plan",
    "search",
    "settled",
]


@dataclass(frozen=True, slots=True)
class Plan:
    """A sequence of steps that is expected to reach the goal."""

    steps: tuple[PlanStep, ...]

    @property
    def actions(self) -> tuple[str, ...]:
        """The actions of the plan, in order."""
        return tuple(step.action for step in self.steps)

    def __len__(self) -> int:
        return len(self.steps)


@dataclass(frozen=True, slots=True)
class PlannerSettings:
    """Bounds of the search.

    Attributes:
        budget: the most nodes expanded before giving up.
        max_length: the longest plan considered.
        abstract: use abstract rules (section VI.G) as well as prediction rules.
        uncertainty_cost: what a plan pays for each guessed feature (one that appeared) it counts on
            to match a goal scene.
        magnitudes: where a forecast's magnitudes come from: ``"last"``, each rule's last
            successful instance (the paper's record; every attribute no prediction names
            stays as it was); ``"nearest"``, the remembered instance of the action most
            like the state, when the search is given the learner's experience
            (:mod:`.magnitudes`); or ``"feature"``, for each feature the remembered instance
            of the action in which it looked most like it does in the state (the nearest
            instance where none saw it, or where a prediction about it did not hold).
        reliability_cost: what a step pays for each rule it relies on, times the rule's doubt
            ``1 - reliability`` (its Laplace-smoothed failure rate, from the rule's success rate); 0
            (default) plans as the paper does, every rule trusted alike.
        combinations: the most ways the matching prediction rules of one action are taken to come
            true together (the preferred first: each rule's way that held on its last success);
            1 forecasts each action as its rules last came true, and the search does not choose
            among their disjunctions (the robot's planner, ``docs/algorithm.md``, *Disjunctions*).
    """

    budget: int = 600
    max_length: int = 30
    abstract: bool = True
    uncertainty_cost: float = 1.0
    magnitudes: str = "last"
    reliability_cost: float = 0.0
    combinations: int = MAX_COMBINATIONS

    def __post_init__(self) -> None:
        if self.combinations < 1:
            raise ValueError(f"combinations must be at least 1, not {self.combinations}")
        if self.magnitudes not in MAGNITUDES:
            raise ValueError(f"unknown magnitudes {self.magnitudes!r}: expected one of {list(MAGNITUDES)}")


MAGNITUDES = ("last", "nearest", "feature")
"""Where the planner's forecasts take their magnitudes from (:attr:`PlannerSettings.magnitudes`)."""

DEFAULT_SETTINGS = PlannerSettings()
"""The default bounds of the search."""


@dataclass(frozen=True, slots=True)
class SearchResult:
    """The plan found (or ``None``), how many nodes were expanded, and, when no plan was found, the way
    to the forecast the search estimated nearest the goal.

    ``closest`` is the way to the node of least estimate among those that count on no feature out of
    view at the start (nothing appeared along the way), when that estimate is below the start's; else
    ``None``. It is not a plan: it ends where the goal is not. ``closest_in_view`` is the same among the
    nodes that also keep every
    feature of the goal scene in view (so the start saw them all; a condition goal has no scene, and its
    ways are ``closest``'s). Without the scene in view the estimate knows nothing of how far its features
    are (each costs 1), and what a forecast can lower is the count of features in view that the scene has
    not: a turn to face fewer of them looks nearer, and is no step towards the goal. An agent explores
    along ``closest_in_view`` (the setting ``acting.approach: in-view``, the default).
    """

    plan: Plan | None
    expanded: int
    closest: Plan | None = None
    closest_in_view: Plan | None = None


class RuleIndex(Protocol):
    """What the planner needs of a rule store (:class:`~sbl_engine.learner.memory.RuleMemory`)."""

    def view(self, observation: Observation) -> Any: ...

    def select(self, action: str, observation: Any, *, abstract: bool = False) -> list[Rule]: ...

    def get(self, rule_id: str) -> Rule | None: ...

    def rules(self) -> tuple[Rule, ...]: ...


def _index(rules: RuleIndex | Iterable[Rule]) -> RuleIndex:
    if hasattr(rules, "select") and hasattr(rules, "view"):
        return rules  # type: ignore[return-value]
    from sbl_engine.learner.memory import RuleMemory

    return RuleMemory(getattr(rules, "rules", rules))  # type: ignore[arg-type]


class _Instances:
    """The instance each rule's magnitudes come from; abstract rules borrow a source's."""

    def __init__(self, index: RuleIndex) -> None:
        self._index = index
        self._cache: dict[str, Instance | None] = {}

    def __call__(self, rule: Rule) -> Instance | None:
        if rule.id not in self._cache:
            self._cache[rule.id] = self._find(rule)
        return self._cache[rule.id]

    def _find(self, rule: Rule) -> Instance | None:
        own = own_instance(rule)
        if own is not None or not rule.abstract:
            return own
        for source_id in rule.sources:
            source = self._index.get(source_id)
            instance = own_instance(source) if source is not None else None
            if instance is not None and holds_on_pair(rule.predictions, *instance):
                return instance
        return None


def settled(observation: Observation, uncertain: Iterable[str], reference: Observation) -> Observation:
    """``observation`` with each uncertain feature given its attributes in ``reference`` (when it has it)."""
    replaced = {
        name: reference.features[name]
        for name in uncertain
        if name in reference.features and name in observation.features
    }
    if not replaced:
        return observation
    return Observation.from_checked({**observation.features, **replaced}, observation.sensors)


_Key = tuple[Observation, frozenset[str], frozenset[str]]
"""A search node: the predicted observation, its uncertain names, and those of them whose
attributes are guessed because the feature appeared along the path (a subset)."""

Transition = tuple[Observation, tuple[str, ...]]
"""An observation and the ids of the rules of a plan step taken from it."""


def _successors(
    index: RuleIndex,
    key: _Key,
    actions: Sequence[str],
    forecaster: Forecaster,
    abstract: bool,
    avoid: Collection[Transition],
    seen: frozenset[str],
) -> list[tuple[PlanStep, _Key]]:
    """The steps from ``key``; ``seen`` names the features in view at the start, never guessed."""
    node, uncertain, guessed = key
    before = node.features.keys() | node.sensors.keys()
    view = index.view(node)
    steps: list[tuple[PlanStep, _Key]] = []
    for action in actions:
        concrete = index.select(action, view)
        transitions = index.select(action, view, abstract=True) if abstract else []
        found: set[_Key] = {key}
        for rules, expected, doubtful in forecaster.outcomes(node, concrete, transitions, action):
            ids = tuple(rule.id for rule in rules)
            after = expected.features.keys() | expected.sensors.keys()
            appeared = (guessed & after) | (after - before - seen)
            reached = (expected, (uncertain & after) | doubtful | appeared, appeared)
            if reached in found or (node, ids) in avoid:
                continue
            found.add(reached)
            steps.append((PlanStep(action, ids, expected, tuple(sorted(reached[1]))), reached))
    return steps


class _Target:
    """The goal as the search sees it: reached optimistically, at a price, when uncertain features count;
    estimated with the features out of view as they were at ``start``."""

    def __init__(self, goal: Goal, matcher: SceneMatcher, cost: float, start: Observation) -> None:
        self.goal, self.matcher, self.cost, self.start = goal, matcher, cost, start
        self.scene = goal.scene if isinstance(goal, GoalScene) else None
        self._judged: dict[tuple[Observation, frozenset[str]], tuple[bool, float]] = {}

    def in_view(self, node: Observation) -> bool:
        """Whether every feature of the goal scene is in view in ``node`` (always, for a condition goal)."""
        return self.scene is None or self.scene.features.keys() <= node.features.keys()

    def judge(self, key: _Key) -> tuple[bool, float]:
        """Whether ``key`` reaches the goal, and its price (if it does) or its estimate (if not)."""
        node, _, guessed = key
        counted = frozenset(guessed & self.scene.features.keys()) if self.scene is not None else frozenset()
        judged = self._judged.get((node, counted))
        if judged is None:
            seen = settled(node, counted, self.scene) if self.scene is not None and counted else node
            if self.goal.reached(seen, self.matcher):
                judged = (True, self.cost * len(counted))
            else:
                judged = (False, self.goal.estimate(seen, self.start))
            self._judged[(node, counted)] = judged
        return judged


def search(
    rules: RuleIndex | Iterable[Rule],
    start: Observation,
    goal: Goal,
    actions: Sequence[str],
    *,
    matcher: SceneMatcher | None = None,
    settings: PlannerSettings = DEFAULT_SETTINGS,
    avoid: Collection[Transition] = (),
    experience: Iterable[tuple[Observation, str, Observation]] = (),
) -> SearchResult:
    """Search for a plan from ``start`` to ``goal`` with ``rules`` (a rule store, a model or rules).

    ``avoid`` lists transitions known to fail: a step whose rules are those ids
    is not taken from that observation. ``experience`` (before, action, after)
    gives the magnitudes when ``settings.magnitudes`` is ``"nearest"`` or ``"feature"``.
    """
    index = _index(rules)
    experience = tuple(experience)
    target = _Target(goal, matcher if matcher is not None else ToleranceMatcher(), settings.uncertainty_cost, start)
    if goal.reached(start, target.matcher):
        return SearchResult(Plan(()), 0)
    nearest = NearestInstances(experience) if settings.magnitudes != "last" else None
    if isinstance(goal, GoalCondition) and not goal.clause.features() & _changeable(index, nearest, start):
        return SearchResult(None, 0)
    forecaster = Forecaster(
        _Instances(index),
        nearest if nearest else None,
        settings.combinations,
        by_feature=settings.magnitudes == "feature",
    )
    root: _Key = (start, frozenset(), frozenset())
    best: dict[_Key, int] = {root: 0}
    parent: dict[_Key, tuple[_Key, PlanStep]] = {}
    frontier: list[tuple[float, int, int, _Key, bool]] = [(0.0, 0, 0, root, False)]
    counter = 1
    expanded = 0
    doubt: dict[_Key, float] = {root: 0.0}
    in_view = frozenset(start.features)
    closest_key, closest_estimate = None, target.judge(root)[1]
    in_view_key, in_view_estimate = None, closest_estimate
    while frontier and expanded < settings.budget:
        _, cost, _, key, is_goal = heapq.heappop(frontier)
        if cost > best[key]:
            continue
        if is_goal:
            return SearchResult(_unwind(parent, key), expanded)
        if cost >= settings.max_length:
            continue
        expanded += 1
        for step, reached in _successors(index, key, actions, forecaster, settings.abstract, avoid, in_view):
            known = best.get(reached, settings.max_length + 1)
            extra = doubt[key] + settings.reliability_cost * _doubt(index, step) if settings.reliability_cost else 0.0
            if known < cost + 1 or (known == cost + 1 and (not settings.reliability_cost or doubt[reached] <= extra)):
                continue
            best[reached] = cost + 1
            parent[reached] = (key, step)
            done, weight = target.judge(reached)
            if not done and not reached[2]:
                if weight < closest_estimate:
                    closest_key, closest_estimate = reached, weight
                if weight < in_view_estimate and target.in_view(reached[0]):
                    in_view_key, in_view_estimate = reached, weight
            if settings.reliability_cost:
                doubt[reached] = extra
                weight += extra
            heapq.heappush(frontier, (cost + 1 + weight, cost + 1, counter, reached, done))
            counter += 1
    return SearchResult(
        None,
        expanded,
        _unwind(parent, closest_key) if closest_key is not None else None,
        _unwind(parent, in_view_key) if in_view_key is not None else None,
    )


def _changeable(index: RuleIndex, nearest: NearestInstances | None, start: Observation) -> frozenset[str]:
    """The names a forecast from ``start`` can change: those some rule predicts, and with remembered
    instances those that changed in one (a forecast moves them as they moved there) or whose reading at
    ``start`` lies outside the readings remembered (a forecast keeps a reading within them).

    A condition goal that names none of them holds on every forecast as it holds on ``start``, and
    does not hold there: no search can reach it, and none is made (``docs/algorithm.md``, *A goal no
    forecast can change*)."""
    names: set[str] = set()
    for rule in index.rules():
        names |= rule.predictions.features()
    if nearest is not None:
        names |= nearest.changed
        for name, reading in start.sensors.items():
            low, high = nearest.readings.get(name, (reading, reading))
            if not low <= reading <= high:
                names.add(name)
    return frozenset(names)


def _doubt(index: RuleIndex, step: PlanStep) -> float:
    """How much the step's rules are to be doubted: the sum of their Laplace-smoothed failure rates."""
    rules = (index.get(rule_id) for rule_id in step.rules)
    return sum(1.0 - rule.reliability for rule in rules if rule is not None)


def _unwind(parent: dict[_Key, tuple[_Key, PlanStep]], last: _Key) -> Plan:
    steps: list[PlanStep] = []
    node = last
    while node in parent:
        node, step = parent[node]
        steps.append(step)
    return Plan(tuple(reversed(steps)))


def find_plan(
    rules: RuleIndex | Iterable[Rule],
    start: Observation,
    goal: Goal,
    actions: Sequence[str],
    *,
    matcher: SceneMatcher | None = None,
    settings: PlannerSettings = DEFAULT_SETTINGS,
    avoid: Collection[Transition] = (),
    experience: Iterable[tuple[Observation, str, Observation]] = (),
) -> Plan | None:
    """The plan :func:`search` finds, or ``None``."""
    return search(
        rules, start, goal, actions, matcher=matcher, settings=settings, avoid=avoid, experience=experience
    ).plan
