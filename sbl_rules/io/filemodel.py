"""The world-model file format, version 1, as strict pydantic models.

These models describe the data of a ``.yaml`` or ``.json`` world-model file,
not the language itself: :meth:`WorldModelV1.to_ast` builds the
:class:`~sbl_rules.model.WorldModel` and :meth:`WorldModelV1.from_ast`
describes one. Every model is strict: unknown fields are refused, values are
frozen, booleans are not numbers, ``NaN`` and infinities are refused. A later
format version gets its own models beside these and an entry in
:data:`FILE_MODELS`.

Clause fields hold notation strings or the structured form of
:mod:`.clauses`; they are validated by an iterative walker, never by
pydantic's recursion, so clauses of any accepted depth are safe.
"""

from __future__ import annotations

import math
from types import SimpleNamespace
from typing import Annotated, Any, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    PlainSerializer,
    PlainValidator,
    ValidationInfo,
    WithJsonSchema,
    field_validator,
    model_validator,
)

from ..ast import Clause, check_name
from ..errors import ModelError
from ..model import DEFAULT_PRIORITY, FORMAT_VERSION, Provenance, Rule, WorldModel, check_rule_id, model_issues
from ..observation import Observation
from ..ops import Op, parse_op
from .clauses import ClauseDataError, clause_from_data, clause_to_data, operator_symbols
from .located import custom_error

__all__ = [
    "CLAUSE_SCHEMA_MARK",
    "FILE_KIND",
    "FILE_MODELS",
    "FeatureStateV1",
    "ObservationV1",
    "ProvenanceV1",
    "RuleV1",
    "StrictModel",
    "WorldModelV1",
]

FILE_KIND: Literal["world-model"] = "world-model"
"""The value of the ``sbl`` key that marks a world-model file."""

CLAUSE_SCHEMA_MARK = "x-sbl-clause"
"""Placeholder key in a clause field's JSON Schema, replaced by a ``$ref`` in :mod:`.schema`."""

_NAME_PATTERN = "^[A-Za-z_][A-Za-z0-9_]*$"
_ID_PATTERN = "^[A-Za-z0-9_][A-Za-z0-9_.\\-]*$"


class StrictModel(BaseModel):
    """The strict base of every file model."""

    model_config = ConfigDict(
        extra="forbid", frozen=True, strict=True, allow_inf_nan=False, use_attribute_docstrings=True
    )


def _name(value: object) -> str:
    if not isinstance(value, str):
        raise custom_error(f"expected a name such as RedWall, not {_shown(value)}")
    try:
        return check_name(value)
    except ModelError as error:
        raise custom_error(str(error)) from None


def _rule_id(value: object) -> str:
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        raise custom_error(f'a rule id is a string: write it in quotes, e.g. "{value}"')
    try:
        return check_rule_id(value)
    except ModelError as error:
        raise custom_error(str(error)) from None


def _number(value: object) -> int | float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise custom_error(f"expected a number, not {_shown(value)}")
    if not math.isfinite(value):
        raise custom_error(f"must be a finite number, not {value!r}")
    return value


def _size(value: object) -> int | float:
    size = _number(value)
    if size < 0:
        raise custom_error(f"a size is not negative, not {size!r}")
    return size


def _version(value: object) -> Literal[1]:
    if type(value) is not int or value != 1:
        raise custom_error(f"expected the integer 1, not {_shown(value)}")
    return 1


def _operator(value: object) -> Op:
    if isinstance(value, Op):
        return value
    if not isinstance(value, str):
        raise custom_error(f"expected an operator such as '%' or 'x<', not {_shown(value)}")
    try:
        return parse_op(value)
    except ValueError:
        raise custom_error(f"unknown operator {value!r}") from None


def _clause_validator(kind: Literal["condition", "prediction"]) -> Any:
    def validate(value: object) -> Clause:
        try:
            return clause_from_data(value, kind)
        except ClauseDataError as error:
            raise custom_error(str(error), error.problems) from None

    return validate


def _shown(value: object) -> str:
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, (tuple, list)):
        return "a list"
    if value is None:
        return "null"
    return repr(value)


Name = Annotated[str, PlainValidator(_name), WithJsonSchema({"type": "string", "pattern": _NAME_PATTERN})]
RuleId = Annotated[str, PlainValidator(_rule_id), WithJsonSchema({"type": "string", "pattern": _ID_PATTERN})]
Number = Annotated[float, PlainValidator(_number), WithJsonSchema({"type": "number"})]
Size = Annotated[float, PlainValidator(_size), WithJsonSchema({"type": "number", "minimum": 0})]
Operator = Annotated[
    Op, PlainValidator(_operator), PlainSerializer(lambda op: op.value), WithJsonSchema({"enum": operator_symbols()})
]
ConditionClause = Annotated[
    Clause,
    PlainValidator(_clause_validator("condition")),
    PlainSerializer(clause_to_data),
    WithJsonSchema({CLAUSE_SCHEMA_MARK: "condition"}),
]
PredictionClause = Annotated[
    Clause,
    PlainValidator(_clause_validator("prediction")),
    PlainSerializer(clause_to_data),
    WithJsonSchema({CLAUSE_SCHEMA_MARK: "prediction"}),
]


class FeatureStateV1(StrictModel):
    """A present visual feature: its pixel area and centroid."""

    size: Size
    """Pixel area, not negative."""
    x: Number
    """Centroid column."""
    y: Number
    """Centroid row."""


class ObservationV1(StrictModel):
    """What the perceptor saw: the present features and the sensor readings."""

    features: dict[Name, FeatureStateV1] = {}
    """Present features by name; a feature not listed is absent."""
    sensors: dict[Name, Number] = {}
    """Scalar sensor readings by name, e.g. the range sensor."""

    @model_validator(mode="after")
    def _names_unique(self) -> ObservationV1:
        clash = sorted(self.features.keys() & self.sensors.keys())
        if clash:
            problems = [(("sensors", name), f"{name} is both a feature and a sensor", None, None) for name in clash]
            raise custom_error("", problems)
        return self

    def to_ast(self) -> Observation:
        """The :class:`~sbl_rules.observation.Observation` this describes."""
        return Observation({n: (s.size, s.x, s.y) for n, s in self.features.items()}, dict(self.sensors))

    @classmethod
    def from_ast(cls, observation: Observation) -> ObservationV1:
        """The file form of ``observation``."""
        features = {n: FeatureStateV1(size=s.size, x=s.x, y=s.y) for n, s in observation.features.items()}
        return cls(features=features, sensors=dict(observation.sensors))

    def to_data(self) -> dict[str, Any]:
        """Plain data in file order; empty parts are left out."""
        data: dict[str, Any] = {}
        if self.features:
            data["features"] = {n: {"size": s.size, "x": s.x, "y": s.y} for n, s in self.features.items()}
        if self.sensors:
            data["sensors"] = dict(self.sensors)
        return data


class RuleV1(StrictModel):
    """One prediction rule: when (conditions) → action → then (predictions)."""

    id: RuleId
    """Unique within the model, e.g. "3", "1.2" or "R7" (always a string)."""
    when: ConditionClause
    """The conditions, tested on the observation before acting."""
    action: Name
    """The action label."""
    then: PredictionClause
    """The predictions, tested on the (before, after) pair."""
    complement: RuleId | None = None
    """The id of the complementary rule of a split pair; it must name this rule back."""
    abstract: bool = False
    """An abstract rule, used by the planner only."""
    sources: tuple[RuleId, ...] = ()
    """For an abstract rule, the ids of the pair it was abstracted from."""
    explore: bool = False
    """Flagged for further exploration."""
    before_past: ObservationV1 | None = None
    """The observation before the last successful application."""
    after_past: ObservationV1 | None = None
    """The observation after the last successful application."""

    @model_validator(mode="after")
    def _consistent(self) -> RuleV1:
        problems: list[tuple[tuple[str, ...], str, None, None]] = []
        if self.complement is not None and self.complement == self.id:
            problems.append((("complement",), f"rule {self.id}: a rule cannot be its own complement", None, None))
        if self.abstract and self.complement is not None:
            problems.append((("complement",), f"rule {self.id}: an abstract rule has no complement", None, None))
        if self.sources and not self.abstract:
            problems.append((("sources",), f"rule {self.id}: only an abstract rule has sources", None, None))
        if (self.before_past is None) != (self.after_past is None):
            present = "before_past" if self.before_past is not None else "after_past"
            problems.append(((present,), f"rule {self.id}: before_past and after_past go together", None, None))
        if problems:
            raise custom_error("", problems)
        return self

    def to_ast(self) -> Rule:
        """The :class:`~sbl_rules.model.Rule` this describes."""
        return Rule(
            id=self.id,
            conditions=self.when,
            action=self.action,
            predictions=self.then,
            complement=self.complement,
            abstract=self.abstract,
            sources=self.sources,
            explore=self.explore,
            before_past=self.before_past.to_ast() if self.before_past is not None else None,
            after_past=self.after_past.to_ast() if self.after_past is not None else None,
        )

    @classmethod
    def from_ast(cls, rule: Rule) -> RuleV1:
        """The file form of ``rule``."""
        return cls(
            id=rule.id,
            when=rule.conditions,
            action=rule.action,
            then=rule.predictions,
            complement=rule.complement,
            abstract=rule.abstract,
            sources=rule.sources,
            explore=rule.explore,
            before_past=ObservationV1.from_ast(rule.before_past) if rule.before_past is not None else None,
            after_past=ObservationV1.from_ast(rule.after_past) if rule.after_past is not None else None,
        )

    def to_data(self) -> dict[str, Any]:
        """Plain data in file order; fields at their default are left out."""
        data: dict[str, Any] = {
            "id": self.id,
            "when": clause_to_data(self.when),
            "action": self.action,
            "then": clause_to_data(self.then),
        }
        if self.complement is not None:
            data["complement"] = self.complement
        if self.abstract:
            data["abstract"] = True
        if self.sources:
            data["sources"] = list(self.sources)
        if self.explore:
            data["explore"] = True
        if self.before_past is not None and self.after_past is not None:
            data["before_past"] = self.before_past.to_data()
            data["after_past"] = self.after_past.to_data()
        return data


class ProvenanceV1(StrictModel):
    """Where the model came from."""

    world: str | None = None
    """The world it was learned in, e.g. "box"."""
    seed: int | None = None
    """The random seed of the run."""
    sbl_version: str | None = None
    """The sbl version that wrote it."""


_ISSUE_FIELDS = {"format_version": "version", "conditions": "when", "predictions": "then"}


class WorldModelV1(StrictModel):
    """A world-model file, format version 1."""

    sbl: Literal["world-model"]
    """Marks the file as a world model."""
    version: Annotated[Literal[1], PlainValidator(_version), WithJsonSchema({"const": 1, "type": "integer"})]
    """The format version."""
    actions: tuple[Name, ...] = ()
    """The action labels, in the order the robot was given them."""
    priority: tuple[Operator, ...] = DEFAULT_PRIORITY
    """The surprise-analysis operator priority, highest first."""
    provenance: ProvenanceV1 = ProvenanceV1()
    """World, seed and sbl version that produced the model."""
    rules: tuple[RuleV1, ...] = ()
    """The rules, in the order they were learned or written."""

    @field_validator("actions", "priority")
    @classmethod
    def _listed_once(cls, values: tuple[Any, ...], info: ValidationInfo) -> tuple[Any, ...]:
        what = "action" if info.field_name == "actions" else "operator"
        seen: set[object] = set()
        problems = []
        for index, value in enumerate(values):
            if value in seen:
                shown = value.value if isinstance(value, Op) else value
                problems.append(((index,), f"{what} {shown} is listed twice", None, None))
            seen.add(value)
        if problems:
            raise custom_error("", problems)
        return values

    def issues(self) -> list[tuple[tuple[str | int, ...], str]]:
        """Every violated model invariant, as ``(path in the file, message)``."""
        rules = tuple(rule.to_ast() for rule in self.rules)
        shape = SimpleNamespace(actions=self.actions, priority=self.priority, rules=rules, format_version=self.version)
        found = []
        for issue in model_issues(shape):  # type: ignore[arg-type]
            field = _ISSUE_FIELDS.get(issue.field, issue.field)
            path: tuple[str | int, ...] = (field,) if issue.rule_index is None else ("rules", issue.rule_index, field)
            found.append((path, issue.message))
        return found

    def to_ast(self) -> WorldModel:
        """The :class:`~sbl_rules.model.WorldModel` this describes.

        Raises:
            ModelError: a model invariant is violated (see :meth:`issues`).
        """
        provenance = Provenance(self.provenance.world, self.provenance.seed, self.provenance.sbl_version)
        return WorldModel(
            actions=self.actions,
            priority=self.priority,
            rules=tuple(rule.to_ast() for rule in self.rules),
            provenance=provenance,
            format_version=self.version,
        )

    @classmethod
    def from_ast(cls, model: WorldModel) -> WorldModelV1:
        """The file form of ``model``."""
        provenance = model.provenance
        return cls(
            sbl=FILE_KIND,
            version=1,
            actions=model.actions,
            priority=model.priority,
            provenance=ProvenanceV1(world=provenance.world, seed=provenance.seed, sbl_version=provenance.sbl_version),
            rules=tuple(RuleV1.from_ast(rule) for rule in model.rules),
        )

    def to_data(self) -> dict[str, Any]:
        """Plain data in file order: the header always, then the rules."""
        provenance = self.provenance
        return {
            "sbl": self.sbl,
            "version": self.version,
            "actions": list(self.actions),
            "priority": [op.value for op in self.priority],
            "provenance": {"world": provenance.world, "seed": provenance.seed, "sbl_version": provenance.sbl_version},
            "rules": [rule.to_data() for rule in self.rules],
        }


FILE_MODELS: dict[int, type[WorldModelV1]] = {FORMAT_VERSION: WorldModelV1}
"""The file model of each format version this sbl reads."""
