"""Rule selection (section VI.D): the stored rules of an action whose conditions match now.

"The rule selection process filters the stored prediction rules by this
action. It then matches the current state of the environment against the
conditions of each of these rules so as to return only the applicable
prediction rules." Abstract rules are never selected for prediction.

Matching is shared: every distinct condition atom gets an index in an
:class:`AtomTable`, each rule's conditions are compiled once into a matcher
over those indices, and an :class:`ObservationView` evaluates each atom at
most once per observation, however many rules mention it. The rule store
(:class:`~sbl_engine.learner.memory.RuleMemory`) adds the index by action and
by a guard atom, so that most rules are never looked at. :func:`naive_select`
is the plain scan, kept for tests and the benchmark's comparison.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

from sbl_engine.semantics import condition_holds, evaluate, holds
from sbl_rules import And, Atom, Clause, Condition, Constant, Not, Observation, Rule

__all__ = ["AtomTable", "Matcher", "ObservationView", "compile_conditions", "naive_select"]

Matcher = Callable[["ObservationView"], bool]
"""A compiled condition clause: true when it holds on the view's observation."""

_COMPILE_DEPTH = 200


class AtomTable:
    """Interns condition atoms: each distinct atom has one index for the table's life."""

    __slots__ = ("_index", "atoms")

    def __init__(self) -> None:
        self._index: dict[Atom, int] = {}
        self.atoms: list[Atom] = []

    def intern(self, atom: Atom) -> int:
        """The index of ``atom``, given a new one on first sight."""
        index = self._index.get(atom)
        if index is None:
            index = self._index[atom] = len(self.atoms)
            self.atoms.append(atom)
        return index

    def __len__(self) -> int:
        return len(self.atoms)


class ObservationView:
    """An observation with each interned atom evaluated at most once.

    Attributes:
        observation: the observation.
        names: the names present in it (features and sensors), for guard lookups.
        evaluations: how many atoms were evaluated so far (each at most once).
    """

    __slots__ = ("_table", "_values", "evaluations", "names", "observation")

    def __init__(self, observation: Observation, table: AtomTable) -> None:
        self.observation = observation
        self.names = frozenset(observation.names())
        self._table = table
        self._values: dict[int, bool] = {}
        self.evaluations = 0

    def truth(self, index: int) -> bool:
        """Whether the atom with ``index`` holds on the observation."""
        value = self._values.get(index)
        if value is None:
            value = condition_holds(self._table.atoms[index], self.observation)  # type: ignore[arg-type]
            self._values[index] = value
            self.evaluations += 1
        return value


def _all(parts: tuple[Matcher, ...]) -> Matcher:
    def matcher(view: ObservationView) -> bool:
        for part in parts:
            if not part(view):
                return False
        return True

    return matcher


def _any(parts: tuple[Matcher, ...]) -> Matcher:
    def matcher(view: ObservationView) -> bool:
        for part in parts:
            if part(view):
                return True
        return False

    return matcher


def _atom(index: int) -> Matcher:
    return lambda view: view.truth(index)


def _compile(clause: Clause, table: AtomTable) -> Matcher:
    if isinstance(clause, Condition):
        return _atom(table.intern(clause))
    if isinstance(clause, Constant):
        truth = clause.truth
        return lambda view: truth
    if isinstance(clause, Not):
        inner = _compile(clause.arg, table)
        return lambda view: not inner(view)
    parts = tuple(_compile(arg, table) for arg in clause.args)
    return _all(parts) if isinstance(clause, And) else _any(parts)


def compile_conditions(clause: Clause, table: AtomTable) -> Matcher:
    """A matcher for the condition clause ``clause``, its atoms interned in ``table``.

    Clauses deeper than a few hundred levels are evaluated iteratively instead.
    """
    if clause.depth <= _COMPILE_DEPTH:
        return _compile(clause, table)
    indices = {atom: table.intern(atom) for atom in clause.atoms()}

    def deep(view: ObservationView) -> bool:
        return evaluate(clause, lambda atom: view.truth(indices[atom]))

    return deep


def naive_select(rules: Iterable[Rule], action: str, observation: Observation) -> list[Rule]:
    """Every non-abstract rule of ``action`` whose conditions hold, by scanning them all."""
    return [r for r in rules if not r.abstract and r.action == action and holds(r.conditions, observation)]
