"""The rule store: the world model's rules in learning order, indexed for selection.

Rules are kept by id in the order they were learned; a rule that is split,
refined or validated is replaced in place. Selection never scans every rule:
rules are grouped by action (abstract rules apart, for the planner) and, within
an action, by a *guard*, one atom that their conditions require (a top-level
conjunct, a presence atom ``(F, %, 0)`` when there is one, which every learned
rule has as ``C1``). A presence guard is looked up through the names present
in the observation, an absence guard through the names missing from it, any
other guard is evaluated once; only rules whose guard holds have their
compiled conditions run, over an :class:`~.selection.ObservationView` that
evaluates each distinct atom once.

Duplicates are found by the normalised clauses: two rules of one action are the
same when their conditions and their predictions are equal in negation normal
form (section VII.I: "all newly created rules are compared against the stored
prediction rules").
"""

from __future__ import annotations

import zlib
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass

from sbl_rules import Clause, Condition, ModelError, Observation, Rule
from sbl_rules.ops import Op
from sbl_rules.walkers import conjuncts, disjuncts, nnf

from .selection import AtomTable, Matcher, ObservationView, compile_conditions

__all__ = ["Equivalence", "RuleMemory"]

Equivalence = Callable[[Clause, Clause], bool]
"""A semantic equivalence test of two clauses (the prover's, for instance)."""

_MASK = (1 << 63) - 1
_GroupKey = tuple[str, bool]


@dataclass(frozen=True, slots=True)
class _Entry:
    matcher: Matcher
    guard: tuple[str, object] | None
    key: tuple[str, bool, Clause, Clause]
    structure: int


def _guard(rule: Rule, table: AtomTable) -> tuple[str, object] | None:
    atoms = [c for c in conjuncts(rule.conditions) if isinstance(c, Condition)]
    for op, kind in ((Op.PRESENT, "present"), (Op.ABSENT, "absent")):
        for atom in atoms:
            if atom.op is op:
                return (kind, atom.feature)
    if atoms:
        return ("atom", table.intern(atoms[0]))
    return None


def _structure(rule: Rule, key: tuple[str, bool, Clause, Clause]) -> int:
    label = zlib.crc32(f"{rule.id}|{rule.action}|{rule.abstract}|{rule.complement}".encode())
    return ((hash(key[2]) * 0x9E3779B1) ^ (hash(key[3]) * 0x85EBCA77) ^ label) & _MASK


class RuleMemory:
    """The rules of a world model with their selection index.

    Args:
        rules: the initial rules, in order.

    Raises:
        ModelError: two rules share an id.
    """

    def __init__(self, rules: Iterable[Rule] = ()) -> None:
        self._rules: dict[str, Rule] = {}
        self._position: dict[str, int] = {}
        self._entries: dict[str, _Entry] = {}
        self._table = AtomTable()
        self._groups: dict[_GroupKey, _Group] = {}
        self._keys: dict[tuple[str, bool, Clause, Clause], str] = {}
        self._holders: dict[tuple[str, bool, Clause, Clause], list[str]] = {}
        self._lineage: dict[tuple[str, Clause], list[str]] = {}
        self._by_features: dict[tuple, list[str]] = {}
        self._fingerprint = 0
        self._next_position = 0
        for rule in rules:
            self.add(rule)

    def __len__(self) -> int:
        return len(self._rules)

    def __iter__(self) -> Iterator[Rule]:
        return iter(self._rules.values())

    def __contains__(self, rule_id: object) -> bool:
        return rule_id in self._rules

    def get(self, rule_id: str) -> Rule | None:
        """The rule with ``rule_id``, or ``None``."""
        return self._rules.get(rule_id)

    def rules(self) -> tuple[Rule, ...]:
        """Every rule, in learning order."""
        return tuple(self._rules.values())

    @property
    def fingerprint(self) -> int:
        """A number that changes when any rule's id, conditions or predictions change.

        It is the same in every process for the same rules; recording a last
        success does not change it.
        """
        return self._fingerprint

    @property
    def atoms(self) -> int:
        """How many distinct condition atoms the index holds."""
        return len(self._table)

    def view(self, observation: Observation) -> ObservationView:
        """A view of ``observation`` that evaluates each atom of this memory at most once."""
        return ObservationView(observation, self._table)

    def add(self, rule: Rule) -> None:
        """Store a new rule after the others.

        Raises:
            ModelError: a rule with that id is stored already.
        """
        if rule.id in self._rules:
            raise ModelError(f"rule {rule.id} is stored already")
        self._position[rule.id] = self._next_position
        self._next_position += 1
        self._store(rule)

    def replace(self, rule: Rule) -> None:
        """Put ``rule`` in the place of the stored rule with its id.

        Raises:
            ModelError: no rule has that id.
        """
        old = self._rules.get(rule.id)
        if old is None:
            raise ModelError(f"rule {rule.id} is not stored")
        if old.conditions is rule.conditions and old.predictions is rule.predictions and _same_links(old, rule):
            self._rules[rule.id] = rule
            return
        self._unindex(old)
        self._store(rule)

    def remove(self, rule_id: str) -> Rule:
        """Take the rule with ``rule_id`` out of the store (forgetting); the rule removed.

        Raises:
            ModelError: no rule has that id.
        """
        rule = self._rules.get(rule_id)
        if rule is None:
            raise ModelError(f"rule {rule_id} is not stored")
        self._unindex(rule)
        del self._rules[rule_id]
        del self._position[rule_id]
        return rule

    def _store(self, rule: Rule) -> None:
        key = (rule.action, rule.abstract, nnf(rule.conditions), nnf(rule.predictions))
        entry = _Entry(
            compile_conditions(rule.conditions, self._table), _guard(rule, self._table), key, _structure(rule, key)
        )
        self._rules[rule.id] = rule
        self._entries[rule.id] = entry
        group = self._groups.get((rule.action, rule.abstract))
        if group is None:
            group = self._groups[(rule.action, rule.abstract)] = _Group()
        group.ids(entry.guard).append(rule.id)
        self._keys.setdefault(key, rule.id)
        self._holders.setdefault(key, []).append(rule.id)
        self._by_features.setdefault(_feature_key(rule), []).append(rule.id)
        if not rule.abstract:
            for part in disjuncts(rule.predictions):
                self._lineage.setdefault((rule.action, part), []).append(rule.id)
        self._fingerprint ^= entry.structure

    def _unindex(self, rule: Rule) -> None:
        entry = self._entries.pop(rule.id)
        self._groups[(rule.action, rule.abstract)].discard(entry.guard, rule.id)
        holders = self._holders[entry.key]
        holders.remove(rule.id)
        if not holders:
            del self._holders[entry.key]
            del self._keys[entry.key]
        elif self._keys[entry.key] == rule.id:
            self._keys[entry.key] = holders[0]
        if not rule.abstract:
            for part in disjuncts(rule.predictions):
                ids = self._lineage[(rule.action, part)]
                ids.remove(rule.id)
                if not ids:
                    del self._lineage[(rule.action, part)]
        similar = self._by_features[_feature_key(rule)]
        similar.remove(rule.id)
        if not similar:
            del self._by_features[_feature_key(rule)]
        self._fingerprint ^= entry.structure

    def select(self, action: str, observation: Observation | ObservationView, *, abstract: bool = False) -> list[Rule]:
        """The rules of ``action`` whose conditions hold on ``observation``, in learning order.

        Args:
            action: the action label.
            observation: the observation, or a view of it shared between calls.
            abstract: select abstract rules (for the planner) instead of prediction rules.
        """
        view = observation if isinstance(observation, ObservationView) else self.view(observation)
        group = self._groups.get((action, abstract))
        if group is None:
            return []
        candidates: list[str] = []
        present = group.present
        for name in view.names:
            ids = present.get(name)
            if ids:
                candidates.extend(ids)
        for name, ids in group.absent.items():
            if name not in view.names:
                candidates.extend(ids)
        for index, ids in group.atoms.items():
            if view.truth(index):
                candidates.extend(ids)
        candidates.extend(group.free)
        entries = self._entries
        matched = [rule_id for rule_id in candidates if entries[rule_id].matcher(view)]
        if len(matched) > 1:
            matched.sort(key=self._position.__getitem__)
        return [self._rules[rule_id] for rule_id in matched]

    def duplicate_of(self, rule: Rule, equivalent: Equivalence | None = None) -> Rule | None:
        """A stored rule (other than ``rule`` itself) that says the same as ``rule``, or ``None``.

        The same action and kind, and conditions and predictions equal in
        negation normal form; with ``equivalent``, also any rule whose clauses
        name the same features and are equivalent by that test.
        """
        key = (rule.action, rule.abstract, nnf(rule.conditions), nnf(rule.predictions))
        found = self._keys.get(key)
        if found is not None and found != rule.id:
            return self._rules[found]
        if equivalent is None:
            return None
        for other_id in self._by_features.get(_feature_key(rule), ()):
            other = self._rules[other_id]
            if other.id == rule.id:
                continue
            if equivalent(other.conditions, rule.conditions) and equivalent(other.predictions, rule.predictions):
                return other
        return None

    def descendant_of(self, rule: Rule) -> Rule | None:
        """A stored prediction rule of ``rule``'s action that was made from ``rule`` by splits
        and refinements, or ``None``.

        A rule ``C1 → A → P1`` lives on after it is split as ``C1 ∧ C2 → A → P1 ∨ ¬P2``
        and after refinements as ``C1 ∧ ... → A → P1 ∨ ¬P2``: a stored rule descends from
        it when ``C1`` is one of its top-level conjuncts and ``P1`` one of its disjuncts.
        """
        wanted = set(conjuncts(rule.conditions))
        for other in self._lineage.get((rule.action, rule.predictions), ()):
            candidate = self._rules[other]
            if candidate.id != rule.id and wanted <= set(conjuncts(candidate.conditions)):
                return candidate
        return None

    def abstraction_of(self, sources: tuple[str, ...]) -> Rule | None:
        """The abstract rule inferred from the pair ``sources`` (in either order), or ``None``."""
        wanted = set(sources)
        for rule in self._rules.values():
            if rule.abstract and set(rule.sources) == wanted:
                return rule
        return None


def _feature_key(rule: Rule) -> tuple[str, bool, frozenset[str], frozenset[str]]:
    return (rule.action, rule.abstract, rule.conditions.features(), rule.predictions.features())


def _same_links(old: Rule, new: Rule) -> bool:
    return (old.action, old.abstract, old.complement) == (new.action, new.abstract, new.complement)


class _Group:
    """The rules of one action and kind, by guard."""

    __slots__ = ("absent", "atoms", "free", "present")

    def __init__(self) -> None:
        self.present: dict[str, list[str]] = {}
        self.absent: dict[str, list[str]] = {}
        self.atoms: dict[int, list[str]] = {}
        self.free: list[str] = []

    def _bucket(self, guard: tuple[str, object] | None) -> tuple[dict | None, object]:
        if guard is None:
            return None, None
        kind, what = guard
        tables: dict[object, dict] = {"present": self.present, "absent": self.absent, "atom": self.atoms}
        return tables[kind], what

    def ids(self, guard: tuple[str, object] | None) -> list[str]:
        table, what = self._bucket(guard)
        if table is None:
            return self.free
        return table.setdefault(what, [])

    def discard(self, guard: tuple[str, object] | None, rule_id: str) -> None:
        table, what = self._bucket(guard)
        ids = self.free if table is None else table[what]
        ids.remove(rule_id)
        if table is not None and not ids:
            del table[what]
