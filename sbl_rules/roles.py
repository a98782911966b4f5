"""Feature abstraction (section VIII): rules that are the same up to a renaming of one feature.

The paper's future work: "recognizing that there are four identical features
such as the four colored walls and creating abstract rules that replace these
common rules". Here a :class:`FeatureSchema` is a rule over a *feature
variable* (:data:`VARIABLE`) with the features it stands for: every rule of
the model that the schema, its variable renamed to one of those features, is
(the same action, kind, conditions and predictions; the instances do not
count). :func:`feature_schemas` finds them: each rule is renamed, feature by
feature, into a template, and the rules that share a template about at least
two different features form a schema. A rule belongs to at most one schema
(the largest, ties by the first rule in learning order), so
:func:`rules_saved` is the number of rules a model would need fewer if each
schema replaced its rules.

Schemas are an analysis of a model, not a part of the file format: they are
recomputed from the rules whenever they are needed (``sbl export MODEL --to
schemas`` prints them, :func:`schemas_text`; the learner's
``feature_abstraction`` instantiates them for a feature they do not stand for
yet, :mod:`sbl_engine.learner.transfer`). A schema's variable may stand in the
conditions only (an abstract rule "when any of these is seen, turning shows
the red wall") as well as in the predictions.

>>> from sbl_rules import Condition, Prediction, Rule
>>> walls = [Rule(str(i), Condition(w, "%"), "FORWARD", Prediction(w, ">")) for i, w in enumerate(["Red", "Blue"], 1)]
>>> (schema,) = feature_schemas(walls)
>>> schema.features, schema.rules, rules_saved([schema])
(('Blue', 'Red'), ('2', '1'), 1)
>>> instantiate(schema, "Green").predictions
Prediction('Green', '>', None)
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import lru_cache

from .ast import Atom, Clause, Condition, Prediction
from .model import Rule
from .walkers import substitute

__all__ = [
    "VARIABLE",
    "FeatureSchema",
    "feature_schemas",
    "format_schema",
    "instantiate",
    "rename",
    "rules_saved",
    "schemas_text",
]

VARIABLE = "_F"
"""The name of a schema's feature variable (a rule whose features include it is never part of a schema)."""


@dataclass(frozen=True, slots=True)
class FeatureSchema:
    """A rule over the feature variable and the features it stands for.

    Attributes:
        action: the rules' action.
        conditions: the conditions, :data:`VARIABLE` for the feature.
        predictions: the predictions, :data:`VARIABLE` for the feature.
        abstract: whether the rules are abstract (planning) rules.
        features: the features the variable stands for, in name order.
        rules: the ids of the rules it stands for, one a feature, in the order of ``features``.
    """

    action: str
    conditions: Clause
    predictions: Clause
    abstract: bool
    features: tuple[str, ...]
    rules: tuple[str, ...]


def rename(clause: Clause, old: str, new: str) -> Clause:
    """``clause`` with every atom about feature ``old`` made about ``new`` (the structure kept)."""
    mapping: dict[Clause, Clause] = {}
    for atom in clause.atoms():
        if atom.feature == old:
            mapping[atom] = _renamed(atom, new)
    return substitute(clause, mapping) if mapping else clause


def _renamed(atom: Atom, name: str) -> Atom:
    if isinstance(atom, Condition):
        return Condition(name, atom.op, atom.value if atom.value is not None else 0)
    return Prediction(name, atom.op, atom.value)


Template = tuple[str, bool, Clause, Clause]
"""A rule's action, kind, conditions and predictions, one feature renamed to :data:`VARIABLE`."""


@lru_cache(maxsize=8192)
def _templates(
    action: str, abstract: bool, conditions: Clause, predictions: Clause
) -> tuple[tuple[str, Template], ...]:
    """For each feature of the rule, in name order, the rule with that feature renamed to the variable."""
    names = conditions.features() | predictions.features()
    if VARIABLE in names:
        return ()
    return tuple(
        (name, (action, abstract, rename(conditions, name, VARIABLE), rename(predictions, name, VARIABLE)))
        for name in sorted(names)
    )


def feature_schemas(rules: Iterable[Rule]) -> tuple[FeatureSchema, ...]:
    """The schemas of ``rules``: templates shared by rules about two or more features.

    Deterministic: schemas come largest first, ties by their first rule in the
    order of ``rules``; each rule is in at most one schema.
    """
    ordered = list(rules)
    groups: dict[Template, dict[str, tuple[int, Rule]]] = {}
    for index, rule in enumerate(ordered):
        for name, key in _templates(rule.action, rule.abstract, rule.conditions, rule.predictions):
            groups.setdefault(key, {}).setdefault(name, (index, rule))
    candidates = sorted(
        (group for group in groups.items() if len(group[1]) >= 2),
        key=lambda group: (-len(group[1]), min(index for index, _ in group[1].values())),
    )
    taken: set[str] = set()
    schemas = []
    for (action, abstract, conditions, predictions), members in candidates:
        free = {name: rule for name, (_, rule) in members.items() if rule.id not in taken}
        if len(free) < 2:
            continue
        names = tuple(sorted(free))
        taken.update(free[name].id for name in names)
        schemas.append(
            FeatureSchema(action, conditions, predictions, abstract, names, tuple(free[name].id for name in names))
        )
    position = {rule.id: index for index, rule in enumerate(ordered)}
    schemas.sort(key=lambda schema: (-len(schema.rules), min(position[rule_id] for rule_id in schema.rules)))
    return tuple(schemas)


def rules_saved(schemas: Sequence[FeatureSchema]) -> int:
    """How many rules fewer a model needs when each schema replaces the rules it stands for."""
    return sum(len(schema.rules) - 1 for schema in schemas)


def instantiate(schema: FeatureSchema, feature: str, rule_id: str = "0") -> Rule:
    """The schema's rule about ``feature`` (without an instance)."""
    return Rule(
        rule_id,
        rename(schema.conditions, VARIABLE, feature),
        schema.action,
        rename(schema.predictions, VARIABLE, feature),
        abstract=schema.abstract,
    )


def format_schema(schema: FeatureSchema) -> str:
    """One line: ``for _F in {Blue, Red}: RULE (_F, %, 0) -> FORWARD -> (_F, >)  [rules 2, 1]``."""
    from .notation import format_clause

    kind = "ABSTRACT" if schema.abstract else "RULE"
    body = f"{format_clause(schema.conditions)} -> {schema.action} -> {format_clause(schema.predictions)}"
    return f"for {VARIABLE} in {{{', '.join(schema.features)}}}: {kind} {body}  [rules {', '.join(schema.rules)}]"


def schemas_text(rules: Sequence[Rule]) -> str:
    """The schemas of ``rules``, one line each (:func:`format_schema`), and a last line of what they save."""
    schemas = feature_schemas(rules)
    covered = sum(len(schema.rules) for schema in schemas)
    lines = [format_schema(schema) for schema in schemas]
    lines.append(
        f"{len(schemas)} schemas stand for {covered} of {len(rules)} rules: "
        f"{len(rules) - rules_saved(schemas)} rules would say the same ({rules_saved(schemas)} fewer)"
    )
    return "\n".join(lines) + "\n"
