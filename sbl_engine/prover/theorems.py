"""The identities of SBL logic, proved on concrete rules.

SBL's model is only sound if every complementary pair partitions its parent
condition and predicts complementary outcomes. Each theorem here states that
for rules built by :mod:`sbl_engine.logic` and proves it, or refutes it with
a counterexample the evaluator confirms:

* :func:`split_identity` (eqs. 5, 6): ``C1 ∧ C2`` and ``C1 ∧ ¬C2`` partition
  ``C1``, the predictions are exact complements, ``P1`` implies the kept
  prediction ``P1 OR NOT P2``, one action, complement ids that point at each other;
* :func:`refinement_identity` (eqs. 7-10): the refined pair still partitions
  what the old pair covered, each rule keeps its predictions and they stay
  complementary;
* :func:`abstraction_identity` (section VI.G): an abstract rule's conditions
  are the pair's intersection and its prediction their difference (Rule 5
  from Rules 1 and 3);
* :func:`pair_identity`: a stored pair has disjoint conditions and exactly
  complementary predictions;
* :func:`branches_identity` and :func:`branch_identity` (section VIII): a
  probabilistic rule predicts exactly the disjunction of its branches, its
  first branch implies it, its last success satisfies it, and becoming
  probabilistic or gaining a branch only adds alternatives and counts one
  outcome.

A probabilistic rule takes part in the pair identities by its first branch,
what it predicted when its pair was split
(:attr:`~sbl_rules.model.Rule.base_predictions`): the complement still predicts
exactly its negation, and a refinement keeps every branch. For a rule without
branches that is its predictions, so the identities are the paper's.

:func:`check_model` proves every pair and abstract rule of a world model;
:func:`model_problems` reports the failures as located problems for
``sbl check``.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

from sbl_engine.semantics import holds_on_pair
from sbl_rules import And, Not, Or, Problem, Rule, SblError, WorldModel

from ..logic import intersection, prediction_difference
from .formula import AllOf, Formula, Neg, disjointness, equivalence, implication
from .queries import prove
from .solver import ProverError, decide
from .witness import Example, describe, describe_inline

__all__ = [
    "IdentityViolation",
    "Verdict",
    "abstraction_formula",
    "abstraction_identity",
    "branch_identity",
    "branches_formula",
    "branches_identity",
    "check_model",
    "joint_identity",
    "model_problems",
    "pair_formula",
    "pair_identity",
    "refinement_formula",
    "refinement_identity",
    "split_formula",
    "split_identity",
]


@dataclass(frozen=True, slots=True)
class Verdict:
    """Whether a named identity holds for concrete rules.

    Attributes:
        holds: True when every part of the identity is proved.
        theorem: ``split_identity``, ``refinement_identity``, ``abstraction_identity``, ``pair_identity``,
            ``branches_identity`` or ``branch_identity``.
        rule_ids: the rules the identity is about.
        counterexample: an observation (or pair) refuting it, confirmed by evaluation; ``None``
            when it holds or when a structural part (ids, action) fails.
        message: what failed, naming the rules; empty when it holds.
        names: every name the failed property reads (for printing absent features).
    """

    holds: bool
    theorem: str
    rule_ids: tuple[str, ...]
    counterexample: Example | None = None
    message: str = ""
    names: frozenset[str] = frozenset()

    def describe(self) -> str:
        """The message followed by the counterexample, one line per name."""
        if self.holds:
            return f"{self.theorem} holds for rules {', '.join(self.rule_ids)}"
        if self.counterexample is None:
            return self.message
        return f"{self.message}\ncounterexample:\n{describe(self.counterexample, sorted(self.names))}"

    def raise_if_violated(self) -> Verdict:
        """Return the verdict when it holds.

        Raises:
            IdentityViolation: the identity does not hold.
        """
        if not self.holds:
            raise IdentityViolation(self)
        return self


class IdentityViolation(SblError):
    """An identity of SBL logic fails for concrete rules; ``.verdict`` says how."""

    def __init__(self, verdict: Verdict) -> None:
        self.verdict = verdict
        super().__init__(verdict.describe())


@dataclass(frozen=True, slots=True)
class _Part:
    """One part of an identity: a property to prove and what it means when it fails."""

    formula: Formula
    failure: str


def _judge(
    theorem: str,
    rule_ids: Sequence[str],
    structural: Iterable[tuple[bool, str]],
    parts: Sequence[_Part],
    sensors: Iterable[str],
) -> Verdict:
    ids = tuple(rule_ids)
    for ok, failure in structural:
        if not ok:
            return Verdict(False, theorem, ids, message=failure)
    sensor_names = frozenset(sensors)
    if not decide(Neg(AllOf(tuple(p.formula for p in parts))), sensor_names).satisfiable:
        return Verdict(True, theorem, ids)
    for part in parts:
        result = prove(part.formula, theorem, (), sensor_names)
        if not result.holds:
            return Verdict(False, theorem, ids, result.counterexample, part.failure, result.names)
    raise ProverError(f"internal error: {theorem} failed as a whole but in none of its parts")


def _rules(*rules: Rule) -> str:
    ids = [r.id for r in rules]
    return f"rule {ids[0]}" if len(ids) == 1 else "rules " + ", ".join(ids[:-1]) + f" and {ids[-1]}"


def _pair_structure(first: Rule, second: Rule) -> list[tuple[bool, str]]:
    return [
        (
            first.complement == second.id and second.complement == first.id,
            f"{_rules(first, second)} are not marked complementary (their complement ids must name each other)",
        ),
        (first.action == second.action, f"{_rules(first, second)} have different actions"),
    ]


def _pair_parts(first: Rule, second: Rule) -> list[_Part]:
    return [
        _Part(disjointness(first.conditions, second.conditions), f"the conditions of {_rules(first, second)} overlap"),
        _Part(
            equivalence(first.base_predictions, Not(second.base_predictions)),
            f"the predictions of {_rules(first, second)} are not exact complements",
        ),
    ]


def _split_parts(original: Rule, first: Rule, second: Rule) -> list[_Part]:
    cover = _Part(
        equivalence(Or(first.conditions, second.conditions), original.conditions),
        f"the conditions of {_rules(first, second)} together are not those of the original rule {original.id}",
    )
    keeps = _Part(
        implication(original.predictions, first.predictions),
        f"the predictions of rule {original.id} before the split do not imply those of rule {first.id}",
    )
    return [*_pair_parts(first, second), cover, keeps]


def split_formula(original: Rule, first: Rule, second: Rule) -> Formula:
    """The property :func:`split_identity` proves (without its structural checks)."""
    return AllOf(tuple(p.formula for p in _split_parts(original, first, second)))


def split_identity(original: Rule, first: Rule, second: Rule, *, sensors: Iterable[str] = ()) -> Verdict:
    """Eqs. 5, 6: splitting ``original`` into ``first`` and ``second`` is sound.

    ``first.conditions`` and ``second.conditions`` partition
    ``original.conditions``; ``first.predictions ≡ ¬second.predictions``;
    ``original.predictions`` implies ``first.predictions``; all three rules
    have one action and the two name each other as complements.
    """
    structural = [
        *_pair_structure(first, second),
        (first.action == original.action, f"{_rules(first, second)} do not keep the action of rule {original.id}"),
    ]
    parts = _split_parts(original, first, second)
    return _judge("split_identity", (first.id, second.id), structural, parts, sensors)


def _matched(old_pair: tuple[Rule, Rule], new_pair: tuple[Rule, Rule]) -> list[tuple[Rule, Rule]] | None:
    old = {r.id: r for r in old_pair}
    if len(old) != 2 or {r.id for r in new_pair} != set(old):
        return None
    return [(old[new.id], new) for new in new_pair]


def _refinement_parts(old_pair: tuple[Rule, Rule], new_pair: tuple[Rule, Rule]) -> list[_Part]:
    (old_a, old_b), (new_a, new_b) = old_pair, new_pair
    cover = _Part(
        equivalence(Or(new_a.conditions, new_b.conditions), Or(old_a.conditions, old_b.conditions)),
        f"refining {_rules(new_a, new_b)} changed the union of their conditions",
    )
    kept = [
        _Part(equivalence(new.predictions, old.predictions), f"refining changed the predictions of rule {new.id}")
        for old, new in _matched(old_pair, new_pair) or []
    ]
    return [*_pair_parts(new_a, new_b), cover, *kept]


def refinement_formula(old_pair: tuple[Rule, Rule], new_pair: tuple[Rule, Rule]) -> Formula:
    """The property :func:`refinement_identity` proves (without its structural checks)."""
    return AllOf(tuple(p.formula for p in _refinement_parts(old_pair, new_pair)))


def refinement_identity(
    old_pair: tuple[Rule, Rule], new_pair: tuple[Rule, Rule], *, sensors: Iterable[str] = ()
) -> Verdict:
    """Eqs. 7-10: refining either rule of a pair keeps the pair sound.

    The new conditions are disjoint and cover exactly what the old ones did
    (``old.first OR old.second`` is equivalent to ``new.first OR new.second``, which is ``C1``);
    each rule keeps its predictions, which stay exact complements; the rules
    keep their ids, their action and their complement ids.
    """
    new_a, new_b = new_pair
    actions = {r.action for r in (*old_pair, *new_pair)}
    structural = [
        (_matched(old_pair, new_pair) is not None, f"{_rules(new_a, new_b)} are not the rules of the refined pair"),
        *_pair_structure(new_a, new_b),
        (len(actions) == 1, f"refining {_rules(new_a, new_b)} changed their action"),
    ]
    parts = _refinement_parts(old_pair, new_pair)
    return _judge("refinement_identity", (new_a.id, new_b.id), structural, parts, sensors)


def _orientations(pair: tuple[Rule, Rule], abstract: Rule) -> list[tuple[Rule, Rule]]:
    first, second = pair
    if abstract.sources == (second.id, first.id):
        return [(second, first), (first, second)]
    return [(first, second), (second, first)]


def _abstraction_parts(pair: tuple[Rule, Rule], abstract: Rule) -> list[_Part] | None:
    for a, b in _orientations(pair, abstract):
        difference = prediction_difference(a, b)
        if difference is not None:
            return [
                _Part(
                    equivalence(abstract.conditions, intersection(a, b)),
                    f"the conditions of abstract rule {abstract.id} are not the intersection of {_rules(a, b)}",
                ),
                _Part(
                    equivalence(abstract.predictions, difference),
                    f"the predictions of abstract rule {abstract.id} are not the difference of {_rules(a, b)}",
                ),
            ]
    return None


def abstraction_formula(pair: tuple[Rule, Rule], abstract: Rule) -> Formula | None:
    """The property :func:`abstraction_identity` proves; ``None`` when the pair has no ``P2``."""
    parts = _abstraction_parts(pair, abstract)
    return None if parts is None else AllOf(tuple(p.formula for p in parts))


def abstraction_identity(pair: tuple[Rule, Rule], abstract: Rule, *, sensors: Iterable[str] = ()) -> Verdict:
    """Section VI.G: ``abstract`` is the pair's intersection and difference.

    Its conditions are equivalent to the conditions the pair shares
    (:func:`sbl_engine.logic.intersection`) and its predictions to what the
    second rule predicts beyond ``¬P1`` (:func:`sbl_engine.logic.prediction_difference`),
    as Rule 5 is inferred from Rules 1 and 3. It is marked abstract, names the
    pair as its sources and has their action.
    """
    first, second = pair
    parts = _abstraction_parts(pair, abstract)
    structural = [
        (abstract.abstract, f"rule {abstract.id} is not marked abstract"),
        (
            set(abstract.sources) == {first.id, second.id} and len(abstract.sources) == 2,
            f"abstract rule {abstract.id} does not name {_rules(first, second)} as its sources",
        ),
        *_pair_structure(first, second),
        (abstract.action == first.action, f"abstract rule {abstract.id} has another action than its sources"),
        (
            parts is not None,
            f"abstract rule {abstract.id}: {_rules(first, second)} hold no feature transition (no P2) to abstract",
        ),
    ]
    return _judge("abstraction_identity", (abstract.id, first.id, second.id), structural, parts or [], sensors)


def pair_formula(first: Rule, second: Rule) -> Formula:
    """The property :func:`pair_identity` proves (without its structural checks)."""
    return AllOf(tuple(p.formula for p in _pair_parts(first, second)))


def pair_identity(first: Rule, second: Rule, *, sensors: Iterable[str] = ()) -> Verdict:
    """A stored complementary pair: disjoint conditions and exactly complementary predictions."""
    structural, parts = _pair_structure(first, second), _pair_parts(first, second)
    return _judge("pair_identity", (first.id, second.id), structural, parts, sensors)


def _branches_structure(rule: Rule) -> list[tuple[bool, str]]:
    before, after = rule.before_past, rule.after_past
    recorded = before is None or after is None or holds_on_pair(rule.predictions, before, after)
    return [
        (bool(rule.branches), f"rule {rule.id} has no branches"),
        (all(branch.count >= 1 for branch in rule.branches), f"a branch of rule {rule.id} counts no outcome"),
        (recorded, f"the last success of rule {rule.id} satisfies none of its branches"),
    ]


def _branches_parts(rule: Rule) -> list[_Part]:
    return [
        _Part(
            equivalence(rule.predictions, Or(*(branch.prediction for branch in rule.branches))),
            f"the predictions of rule {rule.id} are not the disjunction of its branches",
        ),
        _Part(
            implication(rule.base_predictions, rule.predictions),
            f"the first branch of rule {rule.id} does not imply its predictions",
        ),
    ]


def branches_formula(rule: Rule) -> Formula:
    """The property :func:`branches_identity` proves (without its structural checks)."""
    return AllOf(tuple(p.formula for p in _branches_parts(rule)))


def branches_identity(rule: Rule, *, sensors: Iterable[str] = ()) -> Verdict:
    """A probabilistic rule predicts exactly the disjunction of its branches.

    Proved: ``predictions ≡ B1 ∨ ... ∨ Bn`` and ``B1 → predictions`` (the first
    branch, what the pair identities are about). Checked: it has branches,
    each counts at least one outcome, and its last success, a recorded
    outcome, satisfies the disjunction.
    """
    structural = _branches_structure(rule)
    return _judge("branches_identity", (rule.id,), structural, _branches_parts(rule) if rule.branches else [], sensors)


def _identity(rule: Rule) -> tuple[object, ...]:
    return (rule.id, rule.action, rule.conditions, rule.complement, rule.abstract)


def branch_identity(old: Rule, new: Rule, *, sensors: Iterable[str] = ()) -> Verdict:
    """Becoming probabilistic, or gaining a branch, is sound (section VIII).

    ``new`` satisfies :func:`branches_identity`; it keeps ``old``'s id, action,
    conditions and complement; ``old``'s predictions imply ``new``'s (only
    alternatives are added: every outcome ``old`` foretold, ``new`` does), and
    the first branch is unchanged (``old``'s predictions when it had none); one
    outcome more is counted (two when it just became probabilistic: its last
    success and this outcome).
    """
    counted = new.branch_trials == (old.branch_trials + 1 if old.branches else 2)
    structural = [
        *_branches_structure(new),
        (
            _identity(old) == _identity(new),
            f"rule {new.id} changed more than its predictions when it branched",
        ),
        (new.base_predictions == old.base_predictions, f"rule {new.id} lost its first branch"),
        (counted, f"rule {new.id} did not count exactly the one new outcome"),
    ]
    parts = [
        *(_branches_parts(new) if new.branches else []),
        _Part(
            implication(old.predictions, new.predictions),
            f"the predictions of rule {old.id} before branching do not imply those after",
        ),
    ]
    return _judge("branch_identity", (new.id,), structural, parts, sensors)


def joint_identity(first: Rule, second: Rule, joined: Rule, *, sensors: Iterable[str] = ()) -> Verdict:
    """Two probabilistic rules of one experiment joined into one are sound.

    ``joined`` satisfies :func:`branches_identity`, keeps the conditions and
    action of both, and predicts exactly what both predicted:
    ``joined.predictions ≡ first.predictions ∧ second.predictions``.
    """
    structural = [
        *_branches_structure(joined),
        (
            first.conditions == second.conditions == joined.conditions
            and first.action == second.action == joined.action,
            f"{_rules(first, second)} and rule {joined.id} differ in conditions or action",
        ),
    ]
    parts = [
        *_branches_parts(joined),
        _Part(
            equivalence(joined.predictions, And(first.predictions, second.predictions)),
            f"rule {joined.id} does not predict exactly what {_rules(first, second)} predicted",
        ),
    ]
    return _judge("joint_identity", (joined.id, first.id, second.id), structural, parts, sensors)


def check_model(model: WorldModel, *, sensors: Iterable[str] = ()) -> list[Verdict]:
    """Prove every complementary pair, probabilistic rule and abstract rule of ``model``; the failed verdicts.

    Pairs come first, then probabilistic rules, then abstract rules, each in rule order.

    An abstract rule is checked against the pair named by its ``sources``;
    one without sources cannot be checked and is skipped.
    """
    names = frozenset(sensors)
    by_id = {rule.id: rule for rule in model.rules}
    failed: list[Verdict] = []
    for first, second in model.pairs():
        verdict = pair_identity(first, second, sensors=names)
        if not verdict.holds:
            failed.append(verdict)
    for rule in model.rules:
        if rule.branches:
            verdict = branches_identity(rule, sensors=names)
            if not verdict.holds:
                failed.append(verdict)
    for rule in model.rules:
        if not rule.abstract or not rule.sources:
            continue
        if len(rule.sources) != 2:
            message = f"abstract rule {rule.id} must name the two rules of a complementary pair as its sources"
            failed.append(Verdict(False, "abstraction_identity", (rule.id, *rule.sources), message=message))
            continue
        pair = (by_id[rule.sources[0]], by_id[rule.sources[1]])
        verdict = abstraction_identity(pair, rule, sensors=names)
        if not verdict.holds:
            failed.append(verdict)
    return failed


Locate = Callable[[str], "tuple[int, int] | None"]


def _one_line(verdict: Verdict) -> str:
    if verdict.counterexample is None:
        return verdict.message
    return f"{verdict.message}; counterexample: {describe_inline(verdict.counterexample, sorted(verdict.names))}"


def model_problems(
    model: WorldModel, source: str, locate: Locate | None = None, *, sensors: Iterable[str] = ()
) -> list[Problem]:
    """One located :class:`~sbl_rules.Problem` per identity that fails in ``model``.

    ``locate(rule_id)`` gives the ``(line, column)`` of a rule in ``source``
    (``1, 1`` when it is ``None`` or returns ``None``); each problem is placed
    at the first rule its verdict names. For ``sbl check``'s list of checkers.
    """
    problems = []
    for verdict in check_model(model, sensors=sensors):
        where = locate(verdict.rule_ids[0]) if locate is not None else None
        line, column = where if where is not None else (1, 1)
        problems.append(Problem(source, line, column, _one_line(verdict)))
    return problems
