"""The dividing clause of a complementary pair, consistent with every remembered instance.

A pair ``C1 ∧ D → A → P`` / ``C1 ∧ ¬D → A → ¬P`` is a classifier: over the
region ``C1`` of action ``A``, ``D`` says on which observations ``P`` comes
true. The paper chooses each reason from two instances, the last success and
the current failure (sections VI.E, VI.F), and conjoins it to ``D``. A reason
that tells those two apart says nothing of the other instances the pair has
met, so the next refinement moves some of them to the wrong side, the one
after moves them back, and ``D`` grows by a reason each time.

Here ``D`` is chosen against every remembered instance of the region
(:class:`~.evidence.Experience`): each is labelled by whether the rule's
predictions held on it, and ``D`` is the shortest clause of condition atoms
true on every instance labelled ``True`` and false on every other
(:func:`dividing_clause`). A refinement then keeps every remembered success
on its own side, so none undoes another, and a pair that has met the states
of its region is no longer surprised there. Among clauses of one length the
paper's order decides: operators in priority order, features by name.

The search tries single atoms, then two atoms joined by ``AND`` or ``OR``,
then a disjunction of conjunctions built greedily (sequential covering) and
the negation of one built for the swapped labels, up to :data:`MAX_ATOMS`
atoms. When none is consistent, the instances differ in no way the sensors
show within that bound, and :func:`dividing_clause` says how many the best
clause gets wrong; the learner then makes the rule probabilistic
(:mod:`.cycle`).

>>> from sbl_rules import DEFAULT_PRIORITY, Observation
>>> near = Observation({"RedWall": (7200, 160, 70)})
>>> far = Observation({"RedWall": (3600, 160, 70), "WhiteFloor": (3000, 160, 200)})
>>> farther = Observation({"RedWall": (2400, 160, 70), "WhiteFloor": (3000, 160, 200)})
>>> dividing_clause([(far, True), (farther, True), (near, False)], DEFAULT_PRIORITY).clause
Condition('WhiteFloor', '%', 0)
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from itertools import pairwise

from sbl_engine.semantics import attribute, condition_holds, holds, is_present
from sbl_rules import And, Clause, Condition, Observation, Or, Prediction, Rule
from sbl_rules.ops import Op
from sbl_rules.walkers import negate

from .evidence import Experience
from .surprise import EXACT, Significance, extended_priority, feature_order
from .validation import predictions_hold, validate

__all__ = [
    "MAX_ATOMS",
    "Division",
    "Inseparable",
    "candidate_atoms",
    "common_outcome",
    "dividing_clause",
    "outcomes",
    "remembered",
]

MAX_ATOMS = 6
"""The most atoms a dividing clause may have; a rule's conditions add ``C1``'s one."""

Labelled = Sequence[tuple[Observation, bool]]


@dataclass(frozen=True, slots=True)
class Division:
    """A dividing clause and how many of the labelled instances it gets wrong (0: consistent)."""

    clause: Clause
    errors: int


@dataclass(frozen=True, slots=True)
class Inseparable:
    """No clause of at most :data:`MAX_ATOMS` atoms divides the remembered instances of a region.

    Attributes:
        held: how many of them the surprised rule's predictions held on.
        failed: how many they failed on.
    """

    held: int
    failed: int

    @classmethod
    def of(cls, labels: Iterable[tuple[object, object, bool]]) -> Inseparable:
        """The counts of ``outcomes``' labels."""
        flags = [label for *_, label in labels]
        return cls(sum(flags), len(flags) - sum(flags))


@dataclass(frozen=True, slots=True)
class _Literal:
    atom: Condition
    truth: int
    rank: int


def remembered(
    conditions: Clause,
    rules: Sequence[Rule],
    experience: Experience,
    instance: tuple[Observation, Observation],
) -> list[tuple[Observation, Observation]]:
    """The evidence of a region: the last successes of ``rules``, the remembered instances of their
    action on which ``conditions`` held, and the surprising ``instance``."""
    past = [(r.before_past, r.after_past) for r in rules if r.before_past is not None and r.after_past is not None]
    return [*past, *experience.region(conditions, rules[0].action), instance]


def outcomes(
    rule: Rule,
    conditions: Clause,
    instances: Iterable[tuple[Observation, Observation]],
    significance: Significance = EXACT,
) -> list[tuple[Observation, Observation, bool]]:
    """Each distinct instance on which ``conditions`` held, with whether ``rule``'s predictions held on it."""
    seen = dict.fromkeys((b, a) for b, a in instances if holds(conditions, b))
    return [(b, a, validate(rule, b, a, significance)) for b, a in seen]


def candidate_atoms(labelled: Labelled, priority: Sequence[Op]) -> list[Condition]:
    """Every condition atom that may divide ``labelled``, in the paper's order.

    A presence atom for every name; for every strict relation of the extended
    priority that compares an attribute (a sensor's reading only by size), an
    atom at the midpoint between each two neighbouring values whose instances
    are not all labelled alike (thresholds elsewhere divide them no
    differently).
    """
    observations = [obs for obs, _ in labelled]
    names = feature_order(*observations)
    sensors = {name for obs in observations for name in obs.sensors}
    atoms: list[Condition] = []
    for op in extended_priority(priority):
        for name in names:
            if op is Op.PRESENT:
                atoms.append(Condition(name, op))
            elif op.relation in (">", "<") and (name not in sensors or op.family == "size"):
                atoms.extend(Condition(name, op, cut) for cut in _cuts(name, op.family, labelled))
    return list(dict.fromkeys(atoms))


def _cuts(name: str, family: str, labelled: Labelled) -> list[float | int]:
    by_value: dict[float, set[bool]] = {}
    for obs, label in labelled:
        if is_present(name, obs):
            by_value.setdefault(attribute(name, family, obs), set()).add(label)
    values = sorted(by_value)
    return [
        _midpoint(low, high)
        for low, high in pairwise(values)
        if by_value[low] != by_value[high] or len(by_value[low]) > 1
    ]


def _midpoint(low: float, high: float) -> float | int:
    if isinstance(low, int) and isinstance(high, int) and (low + high) % 2 == 0:
        return (low + high) // 2
    return (low + high) / 2


def _literals(labelled: Labelled, priority: Sequence[Op]) -> list[_Literal]:
    """Each candidate atom and its complement, with its truth over the instances as a bit mask;
    one literal for each distinct division, the first in the paper's order."""
    literals: list[_Literal] = []
    seen: set[int] = set()
    full = (1 << len(labelled)) - 1
    for rank, atom in enumerate(candidate_atoms(labelled, priority)):
        truth = sum(1 << i for i, (obs, _) in enumerate(labelled) if condition_holds(atom, obs))
        complement = Condition(atom.feature, atom.op.complement, atom.value if atom.value is not None else 0)
        for literal, mask in ((atom, truth), (complement, full & ~truth)):
            if mask not in seen and mask not in (0, full):
                seen.add(mask)
                literals.append(_Literal(literal, mask, rank))
    return literals


def _errors(mask: int, positives: int, negatives: int) -> int:
    return (positives & ~mask).bit_count() + (negatives & mask).bit_count()


def dividing_clause(labelled: Labelled, priority: Sequence[Op], max_atoms: int = MAX_ATOMS) -> Division | None:
    """The shortest clause true on the instances labelled ``True`` and false on the others.

    When none of at most ``max_atoms`` atoms is consistent, the one found with the fewest
    errors (``TRUE`` when no atom tells any two apart). ``None`` when the instances are all
    labelled alike.
    """
    positives = sum(1 << i for i, (_, label) in enumerate(labelled) if label)
    negatives = sum(1 << i for i, (_, label) in enumerate(labelled) if not label)
    if not positives or not negatives:
        return None
    literals = _literals(labelled, priority)
    if not literals:
        return Division(And(), negatives.bit_count())
    found = [min(literals, key=lambda lit: (_errors(lit.truth, positives, negatives), lit.rank))]
    single = Division(found[0].atom, _errors(found[0].truth, positives, negatives))
    if single.errors == 0:
        return single
    pair = _pair(literals, positives, negatives)
    if pair is not None:
        return pair
    options = [single]
    covering = _covering(literals, positives, negatives, max_atoms)
    if covering is not None:
        options.append(covering)
    dual = _covering(literals, negatives, positives, max_atoms)
    if dual is not None:
        options.append(Division(negate(dual.clause), dual.errors))
    return min(options, key=lambda d: (d.errors, sum(1 for _ in d.clause.atoms())))


def _pair(literals: Sequence[_Literal], positives: int, negatives: int) -> Division | None:
    keep_all = [lit for lit in literals if positives & ~lit.truth == 0]
    for i, first in enumerate(keep_all):
        for second in keep_all[i + 1 :]:
            if negatives & first.truth & second.truth == 0:
                return Division(And(first.atom, second.atom), 0)
    exclude_all = [lit for lit in literals if negatives & lit.truth == 0]
    for i, first in enumerate(exclude_all):
        for second in exclude_all[i + 1 :]:
            if positives & ~(first.truth | second.truth) == 0:
                return Division(Or(first.atom, second.atom), 0)
    return None


def _covering(literals: Sequence[_Literal], positives: int, negatives: int, max_atoms: int) -> Division | None:
    """A disjunction of conjunctions: each term adds the literal that best keeps the positives
    not yet covered while excluding negatives, until it excludes them all (sequential covering)."""
    terms: list[list[_Literal]] = []
    left, used, mask = positives, 0, 0
    while left and used < max_atoms:
        term: list[_Literal] = []
        covered = -1
        while negatives & covered and used < max_atoms:
            best = max(literals, key=lambda lit: (_gain(covered & lit.truth, left, negatives), -lit.rank))
            if covered & best.truth & left == 0 or negatives & covered & best.truth == negatives & covered:
                break
            term.append(best)
            covered &= best.truth
            used += 1
        if not term or covered & left == 0:
            break
        terms.append(term)
        left &= ~covered
        mask |= covered
    if not terms:
        return None
    clause = Or(*(And(*(lit.atom for lit in term)) for term in terms))
    return Division(clause, _errors(mask, positives, negatives))


def _gain(mask: int, positives: int, negatives: int) -> int:
    return (mask & positives).bit_count() - 2 * (mask & negatives).bit_count()


def common_outcome(
    reason: Clause,
    rule: Rule,
    failures: Sequence[tuple[Observation, Observation]],
    priority: Sequence[Op],
    significance: Significance = EXACT,
) -> Clause | None:
    """``P2`` consistent with every remembered failure of ``rule``, or ``None``.

    Section VI.E: "if the new conditions refer to a new set of features, then a
    new set of predictions (P2) will be generated". For each feature of
    ``reason`` that ``rule`` does not predict, ``P2`` has the first outcome that
    held on every failure: its vanishing, its appearance (when it was absent
    before every failure), a change or state in the extended priority order (a
    sensor's only by its reading), and last its presence.
    A feature with no common outcome gets no prediction.
    """
    sensors = {name for pair in failures for obs in pair for name in obs.sensors}
    atoms: list[Prediction] = []
    for name in sorted(reason.features() - rule.predictions.features()):
        appeared = all(not is_present(name, b) for b, _ in failures)
        ops = [Op.ABSENT, *([Op.PRESENT] if appeared else [])]
        ops += [op for op in extended_priority(priority) if not op.is_presence]
        for op in (*ops, Op.PRESENT):
            if name in sensors and op.family not in ("size", "presence"):
                continue
            candidate = Prediction(name, op)
            if failures and all(predictions_hold(candidate, b, a, significance) for b, a in failures):
                atoms.append(candidate)
                break
    return And(*atoms) if atoms else None
