"""Success rates and forgetting (beyond the paper's section VIII).

The paper's rules are kept forever: a rule is split or refined on each
surprise, never dropped, so after the world changes a model can carry rules
that mostly fail. With success rates on, every rule counts its *trials* (the
times it was selected and validated, its predictions put to the test before
the outcome was seen) and its *successes*; with forgetting on, a rule whose
success rate falls below a threshold after enough trials is forgotten.

How the counts move:

* a validated rule gains a trial and a success; a surprised one gains a trial
  only, *before* it is split or refined, so the surprise stays on its record;
* splitting keeps the original rule's record on the first rule (eq. 5): it is
  the same rule under its id, and its weaker predictions ``P1 ∨ ¬P2`` hold
  wherever ``P1`` held; the new complement (eq. 6) starts at ``0 / 0``: the
  surprising instance it was made from was not a prediction it made;
* refinement (eqs. 7-10) changes no prediction, so both rules keep their records;
* created rules start at ``0 / 0``, for the same reason as the complement;
* an abstract rule counts the plan steps that relied on it: a trial each
  time such a step is taken, a success when the outcome matched the step's
  expected observation (abstract rules are never validated).

Forgetting rule ``R`` removes it and every abstract rule made from it. Its
complement ``K`` (when it has one) is repaired: with ``R = C1 ∧ D → A → PR``
and ``K = C1 ∧ ¬D → A → PK`` (eqs. 5-10 keep the pair in that shape, with
``PK ≡ ¬PR``), ``K`` becomes the unsplit rule ``C1 → A → PK``: its
conditions the union of the pair's (``C1``, by the split and refinement
identities), its predictions and record unchanged, no complement. On ``R``'s
old region it predicts ``¬PR``, exactly the outcomes that made ``R`` fail
there; :func:`~sbl_engine.prover.forgetting.forgetting_identity` proves it.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from sbl_engine.logic import pair_parts
from sbl_rules import ModelError, Rule

from .memory import RuleMemory

__all__ = ["RELIABILITY_COST", "Forgetting", "Forgotten", "counted", "forget", "repaired_complement"]

RELIABILITY_COST = 1.0
"""The planner's ``reliability_cost`` when success rates are on (``run_learning``, ``sbl learn``):
a step on a rule never tried (reliability 0.5) costs half an action more, one on a rule that
always held next to nothing."""


@dataclass(frozen=True, slots=True)
class Forgetting:
    """When a rule is forgotten: its success rate below ``threshold`` after at least ``min_trials`` trials.

    The rate is the plain ``successes / trials`` (the planner's preference uses
    the smoothed :attr:`~sbl_rules.Rule.reliability`). Abstract rules are never
    forgotten on their own; they go with the rules they were made from.

    With a ``horizon``, a record ages: when a rule's trials reach it, both
    counts are halved (successes rounded to the nearest, half to even), so the
    rate follows roughly the last ``horizon`` trials and a rule that held for a
    long life and fails ever since the world changed is judged by the change,
    not by its past. ``None`` keeps lifetime records.

    Raises:
        ModelError: ``threshold`` is not in [0, 1], ``min_trials`` is below 1, or
            ``horizon`` is below ``2 * min_trials``.
    """

    threshold: float = 0.3
    min_trials: int = 8
    horizon: int | None = 32

    def __post_init__(self) -> None:
        if not 0.0 <= self.threshold <= 1.0:
            raise ModelError(f"forgetting threshold must be from 0 to 1, not {self.threshold!r}")
        if not _whole(self.min_trials) or self.min_trials < 1:
            raise ModelError(f"forgetting min_trials must be an integer of at least 1, not {self.min_trials!r}")
        if self.horizon is not None and (not _whole(self.horizon) or self.horizon < 2 * self.min_trials):
            raise ModelError(
                f"forgetting horizon must be an integer of at least 2 * min_trials ({2 * self.min_trials}),"
                f" not {self.horizon!r}"
            )

    def due(self, rule: Rule) -> bool:
        """Whether ``rule`` is to be forgotten now."""
        if rule.abstract or rule.trials < self.min_trials:
            return False
        return rule.successes < self.threshold * rule.trials


@dataclass(frozen=True, slots=True)
class Forgotten:
    """What forgetting one rule did.

    Attributes:
        rule: the rule forgotten, as it was.
        repaired: its complement made an unsplit rule, or ``None`` when it had none.
        abstract: the abstract rules removed with it, in rule order.
    """

    rule: Rule
    repaired: Rule | None
    abstract: tuple[Rule, ...]

    @property
    def removed(self) -> frozenset[str]:
        """The ids no longer in the model."""
        return frozenset((self.rule.id, *(rule.id for rule in self.abstract)))


def counted(rule: Rule, success: bool, horizon: int | None = None) -> Rule:
    """``rule`` with one more trial, and one more success when ``success``; aged at ``horizon``.

    See :class:`Forgetting` for the ageing.
    """
    trials, successes = rule.trials + 1, rule.successes + (1 if success else 0)
    if horizon is not None and trials >= horizon:
        trials, successes = trials // 2, _halved(successes, trials)
    return replace(rule, trials=trials, successes=successes)


def _halved(successes: int, trials: int) -> int:
    """``successes * (trials // 2) / trials`` rounded to the nearest integer, half to even (exact)."""
    numerator, denominator = successes * (trials // 2), trials
    whole, rest = divmod(numerator, denominator)
    if 2 * rest > denominator or (2 * rest == denominator and whole % 2):
        whole += 1
    return whole


def _whole(value: object) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def repaired_complement(complement: Rule, forgotten: Rule) -> Rule:
    """The complement of ``forgotten`` as an unsplit rule ``C1 → A → PK`` (see the module docstring).

    A hand-written pair that is not of the split shape ``C1 ∧ D`` / ``C1 ∧ ¬D``
    keeps its conditions and only loses the complement link.
    """
    try:
        c1, _ = pair_parts(complement, forgotten)
    except ModelError:
        c1 = complement.conditions
    return replace(complement, conditions=c1, complement=None)


def forget(memory: RuleMemory, rule_id: str) -> Forgotten:
    """Forget rule ``rule_id`` in ``memory``: remove it and its abstract rules, repair its complement.

    Raises:
        ModelError: no rule has that id.
    """
    rule = memory.get(rule_id)
    if rule is None:
        raise ModelError(f"rule {rule_id} is not stored")
    abstract = tuple(other for other in memory if other.abstract and rule_id in other.sources)
    for other in abstract:
        memory.remove(other.id)
    repaired = None
    complement = memory.get(rule.complement) if rule.complement is not None else None
    if complement is not None:
        repaired = repaired_complement(complement, rule)
        memory.replace(repaired)
    memory.remove(rule_id)
    return Forgotten(rule, repaired, abstract)
