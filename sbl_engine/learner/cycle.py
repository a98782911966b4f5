"""One learning cycle of Algorithm 1 (lines 14 and 18-31) on a rule store.

Given the rules selected before an action (:meth:`Learner.select`) and what was
observed before and after it, :meth:`Learner.learn` validates each selected
rule in learning order; a rule whose predictions held records the instance as
its last success, a surprised rule is split when it was never split and
refined with its complement otherwise, and each split or refinement is followed
by abstraction. When no rule was selected — or a selected rule was flagged for
exploration (section VII.I) — a new rule is created, unless it duplicates a
stored one (the same clauses in negation normal form, then the prover's
equivalence), or is the ancestor of a stored rule
(:meth:`~.memory.RuleMemory.descendant_of`). The cycle knows nothing of
environments or plans.

With success rates on (``counting``), every validation goes on the rule's
record (trials, successes); with forgetting on, a selected rule whose rate fell
below the threshold is forgotten after maintenance and before creation
(:mod:`.forgetting`). Both are off by default, as in the paper.

With ``verify=True`` the prover checks every split, refinement, abstraction
and forgetting against the identities of eqs. 5-10 and raises
:class:`~sbl_engine.prover.theorems.IdentityViolation` on any violation.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

from sbl_rules import Clause, Observation, Rule
from sbl_rules.ops import Op

from .abstraction import abstract_pair
from .branching import Branching, add_branch, count_outcome, make_probabilistic, undivided
from .creation import candidates
from .division import Inseparable, remembered
from .events import (
    Event,
    NoChange,
    PredictionSucceeded,
    RuleAbstracted,
    RuleBranched,
    RuleCreated,
    RuleForgotten,
    RuleRefined,
    RuleSplit,
    Surprise,
    SurpriseUnexplained,
)
from .evidence import Experience
from .forgetting import Forgetting, counted, forget
from .joint import joint, partner
from .memory import Equivalence, RuleMemory
from .priority import OperatorRecord
from .refinement import refine_on_surprise
from .splitting import split_on_surprise
from .surprise import EXACT, Significance
from .transfer import transfers
from .validation import record_success, validate

__all__ = ["CycleOutcome", "Learner"]


@dataclass(frozen=True, slots=True)
class CycleOutcome:
    """What one cycle did: its events and whether any selected rule was surprised."""

    events: tuple[Event, ...]
    surprised: bool


class Learner:
    """Rule selection, validation and maintenance on a :class:`RuleMemory`.

    Args:
        memory: the rule store, changed in place.
        priority: the surprise-analysis operator priority.
        next_rule_id: the number of the next rule id (ids are ``"1"``, ``"2"``, ...).
        verify: check every split, refinement and abstraction with the prover.
        semantic_duplicates: also compare a new rule with the stored rules that name the
            same features by the prover's equivalence (after the comparison of normalised
            clauses, which is always made).
        significance: the smallest differences surprise analysis notices.
        experience: the recent instances that choose among reasons (:mod:`.evidence`); ``None``
            chooses as the paper does, the first reason in priority order. Each cycle records
            its instance in it.
        branching: make a rule probabilistic where no reason explains its surprise
            (:mod:`.branching`); ``None`` (default) leaves it unexplained, as the paper does.
        operators: per operator, the validations and surprises of the rules it made; when given,
            creation orders ``priority`` by them (:mod:`.priority`), else it uses ``priority`` as given.
        feature_abstraction: after each cycle, give a feature no rule of the action names yet the
            rules of the action's feature schemas that hold on the instance (:mod:`.transfer`).
        counting: count each rule's trials and successes (its success rate,
            :mod:`.forgetting`); off, rules are saved exactly as the paper's learner saves them.
        forgetting: forget rules whose success rate falls below its threshold (counting them
            whatever ``counting`` says); ``None`` keeps every rule, as the paper does.

    Attributes:
        transferred: rules stored by feature abstraction since this learner was made (not saved).
    """

    def __init__(
        self,
        memory: RuleMemory,
        priority: Sequence[Op],
        *,
        next_rule_id: int = 1,
        verify: bool = False,
        semantic_duplicates: bool = True,
        significance: Significance = EXACT,
        experience: Experience | None = None,
        branching: Branching | None = None,
        operators: OperatorRecord | None = None,
        feature_abstraction: bool = False,
        counting: bool = False,
        forgetting: Forgetting | None = None,
    ) -> None:
        self.memory = memory
        self.branching = branching
        self.operators = operators
        self.feature_abstraction = feature_abstraction
        self.transferred = 0
        self.counting = counting or forgetting is not None
        self.forgetting = forgetting
        self.horizon = forgetting.horizon if forgetting is not None else None
        self.experience = experience
        self.priority = tuple(priority)
        self.next_rule_id = next_rule_id
        self.verify = verify
        self.semantic_duplicates = semantic_duplicates
        self.significance = significance
        self.counts = {"predictions": 0, "surprises": 0, "created": 0, "splits": 0, "refinements": 0, "unexplained": 0}

    def creation_priority(self, action: str | None = None) -> tuple[Op, ...]:
        """The operator order creation uses now (for ``action``): ``priority``, adapted when the learner learns it."""
        return self.operators.order(self.priority, action) if self.operators is not None else self.priority

    def select(self, action: str, observation: Observation) -> list[Rule]:
        """The prediction rules of ``action`` whose conditions hold on ``observation`` (line 14)."""
        return self.memory.select(action, observation)

    def learn(
        self, step: int, before: Observation, action: str, after: Observation, selected: Sequence[Rule]
    ) -> CycleOutcome:
        """Lines 18-31 of Algorithm 1 for the instance (``before``, ``action``, ``after``)."""
        events: list[Event] = []
        surprised = False
        for chosen in selected:
            rule = self.memory.get(chosen.id)
            if rule is None:
                continue
            self.counts["predictions"] += 1
            held = validate(rule, before, after, self.significance)
            if self.operators is not None:
                self.operators.validated(rule, not held)
            if held:
                succeeded = record_success(rule, before, after)
                if rule.branches:
                    succeeded = count_outcome(succeeded, before, after, self.significance)
                self.memory.replace(counted(succeeded, True, self.horizon) if self.counting else succeeded)
                events.append(PredictionSucceeded(step, rule.id))
                continue
            if self.counting:
                rule = counted(rule, False, self.horizon)
                self.memory.replace(rule)
            surprised = True
            self.counts["surprises"] += 1
            events.append(Surprise(step, rule.id, before, after))
            events.extend(self._maintain(step, rule, before, after))
        if self.feature_abstraction:
            events.extend(self._transfer(step, before, action, after))
        if self.forgetting is not None:
            events.extend(self._forget(step, selected, before, after))
        if not selected or any(rule.explore for rule in selected):
            events.extend(self._create(step, before, action, after, _told(selected)))
        if self.experience is not None:
            self.experience.record(before, action, after)
        return CycleOutcome(tuple(events), surprised)

    def _new_id(self) -> str:
        while str(self.next_rule_id) in self.memory:
            self.next_rule_id += 1
        rule_id = str(self.next_rule_id)
        self.next_rule_id += 1
        return rule_id

    def _peek_id(self) -> str:
        number = self.next_rule_id
        while str(number) in self.memory:
            number += 1
        return str(number)

    def _create(
        self, step: int, before: Observation, action: str, after: Observation, told: frozenset[str] = frozenset()
    ) -> list[Event]:
        found = False
        priority = self.creation_priority(action)
        for rule in candidates(self._peek_id(), before, action, after, priority, self.significance):
            found = True
            if rule.predictions.features() & told:
                continue
            if self.memory.descendant_of(rule) is not None or self._duplicate(rule, before, after):
                continue
            self._new_id()
            self.memory.add(rule)
            self.counts["created"] += 1
            if self.operators is not None:
                self.operators.created(rule)
            return [RuleCreated(step, rule)]
        return [] if found else [NoChange(step, action)]

    def _transfer(self, step: int, before: Observation, action: str, after: Observation) -> list[Event]:
        events: list[Event] = []
        for instance in transfers(self.memory.rules(), before, action, after, self.significance):
            rule = replace(instance, id=self._peek_id())
            if self.memory.descendant_of(rule) is not None or self._duplicate(rule, before, after):
                continue
            self._new_id()
            self.memory.add(rule)
            self.transferred += 1
            events.append(RuleCreated(step, rule))
        return events

    def _duplicate(self, rule: Rule, before: Observation, after: Observation) -> bool:
        equivalent = _prover_equivalence(_sensors(before, after)) if self.semantic_duplicates else None
        return self.memory.duplicate_of(rule, equivalent) is not None

    def _maintain(self, step: int, rule: Rule, before: Observation, after: Observation) -> list[Event]:
        if rule.branches:
            return self._unexplained(step, rule, before, after)
        if rule.complement is None:
            return self._split(step, rule, before, after)
        complement = self.memory.get(rule.complement)
        if complement is None:
            return self._unexplained(step, rule, before, after)
        return self._refine(step, rule, complement, before, after)

    def _unexplained(self, step: int, rule: Rule, before: Observation, after: Observation) -> list[Event]:
        """No reason explains the surprise: with branching on (or for a rule that is probabilistic
        already, as a model may bring one), the outcome becomes a branch of the rule."""
        branched = self._branched(rule, before, after) if self.branching is not None or rule.branches else None
        if branched is None:
            self.counts["unexplained"] += 1
            return [SurpriseUnexplained(step, rule.id)]
        if self.verify:
            _verify_branching(rule, branched, self.memory.get(rule.complement) if rule.complement else None)
        self.memory.replace(branched)
        return [RuleBranched(step, branched, branched.branches[-1].prediction, not rule.branches)]

    def _branched(self, rule: Rule, before: Observation, after: Observation) -> Rule | None:
        if rule.branches:
            bound = (self.branching or Branching()).max_branches
            return add_branch(rule, before, after, self.priority, self.significance, bound)
        return make_probabilistic(rule, before, after, self.priority, self.significance)

    def _undivided(
        self, step: int, rule: Rule, found: Inseparable, before: Observation, after: Observation
    ) -> list[Event]:
        """No clause divides the region's remembered instances: the rule, or its pair joined again over
        ``C1``, predicts both outcomes with the frequencies the instances gave them (:func:`~.branching.undivided`)."""
        complement = self.memory.get(rule.complement) if rule.complement is not None else None
        joined = undivided(rule, complement, found, (before, after))
        if self.verify:
            _verify_joined(joined)
        removed: list[str] = []
        if complement is not None:
            other = complement if joined.id == rule.id else rule
            abstraction = self.memory.abstraction_of((rule.id, complement.id))
            if abstraction is not None:
                self.memory.remove(abstraction.id)
                removed.append(abstraction.id)
            self.memory.remove(other.id)
            removed.append(other.id)
        self.memory.replace(joined)
        joined = self._joint(joined, (before, after), removed)
        return [RuleBranched(step, joined, joined.branches[-1].prediction, True, tuple(removed))]

    def _joint(self, rule: Rule, instance: tuple[Observation, Observation], removed: list[str]) -> Rule:
        """``rule``, or the rule of its joint outcomes with the probabilistic rule of its experiment
        (:mod:`.joint`); the id of the rule that went is added to ``removed``."""
        other = partner(rule, self.memory.rules()) if self.experience is not None else None
        if other is None:
            return rule
        assert self.experience is not None
        instances = remembered(rule.conditions, [rule, other], self.experience, instance)
        bound = (self.branching or Branching()).max_branches
        found = joint(rule, other, instances, bound, self.significance, _sensors(*instance))
        if found is None:
            return rule
        if self.verify:
            _verify_joint(rule, other, found)
        gone = other if found.id == rule.id else rule
        self.memory.remove(gone.id)
        self.memory.replace(found)
        removed.append(gone.id)
        return found

    def _split(self, step: int, rule: Rule, before: Observation, after: Observation) -> list[Event]:
        result = split_on_surprise(
            rule, before, after, self.priority, self._peek_id(), self.significance, self.experience
        )
        if isinstance(result, Inseparable):
            return self._undivided(step, rule, result, before, after)
        if result is None:
            return self._unexplained(step, rule, before, after)
        if self.verify:
            _verify_split(rule, result.first, result.second, before, after)
        self._new_id()
        self.memory.replace(result.first)
        self.memory.add(result.second)
        self.counts["splits"] += 1
        if self.operators is not None:
            self.operators.split(result.first.id, result.second.id)
        events: list[Event] = [RuleSplit(step, result.first, result.second, result.reason, result.new_predictions)]
        return events + self._abstract(step, result.first, result.second, before, after)

    def _refine(
        self, step: int, failed: Rule, complement: Rule, before: Observation, after: Observation
    ) -> list[Event]:
        result = refine_on_surprise(
            failed, complement, before, after, self.priority, self.significance, self.experience
        )
        if isinstance(result, Inseparable):
            return self._undivided(step, failed, result, before, after)
        if result is None:
            return self._unexplained(step, failed, before, after)
        if self.verify:
            _verify_refinement((failed, complement), (result.failed, result.complement), before, after)
        self.memory.replace(result.failed)
        self.memory.replace(result.complement)
        self.counts["refinements"] += 1
        events: list[Event] = [RuleRefined(step, result.failed, result.complement, result.reason)]
        return events + self._abstract(step, result.failed, result.complement, before, after)

    def _forget(self, step: int, selected: Sequence[Rule], before: Observation, after: Observation) -> list[Event]:
        assert self.forgetting is not None
        events: list[Event] = []
        for chosen in selected:
            rule = self.memory.get(chosen.id)
            if rule is None or not self.forgetting.due(rule):
                continue
            complement = self.memory.get(rule.complement) if rule.complement is not None else None
            done = forget(self.memory, rule.id)
            if self.verify and complement is not None and done.repaired is not None:
                _verify_forgetting(rule, complement, done.repaired, before, after)
            events.append(RuleForgotten(step, rule, done.repaired, tuple(r.id for r in done.abstract)))
        return events

    def _abstract(self, step: int, first: Rule, second: Rule, before: Observation, after: Observation) -> list[Event]:
        existing = self.memory.abstraction_of((first.id, second.id))
        rule_id = existing.id if existing is not None else self._peek_id()
        inferred = abstract_pair(first, second, rule_id)
        if inferred is None:
            return []
        if existing is not None and (existing.conditions, existing.predictions) == (
            inferred.conditions,
            inferred.predictions,
        ):
            return []
        if self._duplicate(inferred, before, after):
            return []
        if self.verify:
            _verify_abstraction((first, second), inferred, before, after)
        if existing is not None:
            self.memory.replace(inferred)
        else:
            self._new_id()
            self.memory.add(inferred)
        return [RuleAbstracted(step, inferred)]


def _told(selected: Sequence[Rule]) -> frozenset[str]:
    """The features that selected rules not flagged for exploration make predictions about.

    Creation forced by a flagged rule (section VII.I) explores changes nothing
    selected foretells; a change of a feature that an unflagged selected rule
    already predicts is that rule's business: its surprise was just split or
    refined on this very instance, and a second rule created from it would
    contradict the first on every later instance.
    """
    return frozenset(name for rule in selected if not rule.explore for name in rule.predictions.features())


def _sensors(*observations: Observation) -> frozenset[str]:
    return frozenset(name for obs in observations for name in obs.sensors)


def _prover_equivalence(sensors: frozenset[str]) -> Equivalence:
    """The prover's equivalence of two clauses, with ``sensors`` read as sensors; an
    undecided query counts as "not equivalent", which keeps the rule."""
    from sbl_engine.prover import ProverError, equivalent

    def same(left: Clause, right: Clause) -> bool:
        try:
            return equivalent(left, right, sensors=sensors).holds
        except ProverError:
            return False

    return same


def _verify_split(original: Rule, first: Rule, second: Rule, before: Observation, after: Observation) -> None:
    from sbl_engine.prover.theorems import split_identity

    split_identity(original, first, second, sensors=_sensors(before, after)).raise_if_violated()


def _verify_refinement(old: tuple[Rule, Rule], new: tuple[Rule, Rule], before: Observation, after: Observation) -> None:
    from sbl_engine.prover.theorems import refinement_identity

    refinement_identity(old, new, sensors=_sensors(before, after)).raise_if_violated()


def _verify_branching(old: Rule, new: Rule, complement: Rule | None) -> None:
    from sbl_engine.prover.theorems import branch_identity, pair_identity

    sensors = _sensors(*(obs for obs in (new.before_past, new.after_past) if obs is not None))
    branch_identity(old, new, sensors=sensors).raise_if_violated()
    if complement is not None:
        pair_identity(new, complement, sensors=sensors).raise_if_violated()


def _verify_joined(rule: Rule) -> None:
    from sbl_engine.prover.theorems import branches_identity

    sensors = _sensors(*(obs for obs in (rule.before_past, rule.after_past) if obs is not None))
    branches_identity(rule, sensors=sensors).raise_if_violated()


def _verify_joint(first: Rule, second: Rule, rule: Rule) -> None:
    from sbl_engine.prover.theorems import joint_identity

    sensors = _sensors(*(obs for obs in (rule.before_past, rule.after_past) if obs is not None))
    joint_identity(first, second, rule, sensors=sensors).raise_if_violated()


def _verify_abstraction(pair: tuple[Rule, Rule], rule: Rule, before: Observation, after: Observation) -> None:
    from sbl_engine.prover.theorems import abstraction_identity

    abstraction_identity(pair, rule, sensors=_sensors(before, after)).raise_if_violated()


def _verify_forgetting(rule: Rule, complement: Rule, repaired: Rule, before: Observation, after: Observation) -> None:
    from sbl_engine.prover.forgetting import forgetting_identity

    forgetting_identity(rule, complement, repaired, sensors=_sensors(before, after)).raise_if_violated()
