"""The building blocks of the file models: the strict base, names, numbers, clauses, observations.

Shared by the world-model file (:mod:`.filemodel`) and the learner state it
may carry (:mod:`.learnerfile`). Each annotated type validates one kind of
value with sbl's own messages (:func:`~.located.custom_error`) and describes
itself in the JSON Schema.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, PlainSerializer, PlainValidator, WithJsonSchema, model_validator

from ..ast import Clause, check_name
from ..errors import ModelError
from ..model import check_rule_id
from ..observation import Observation
from ..ops import Op, parse_op
from .clauses import ClauseDataError, clause_from_data, clause_to_data, operator_symbols
from .located import custom_error

__all__ = [
    "CLAUSE_SCHEMA_MARK",
    "ConditionClause",
    "FeatureStateV1",
    "Name",
    "Number",
    "ObservationV1",
    "Operator",
    "PredictionClause",
    "RuleId",
    "Size",
    "StrictModel",
    "shown",
]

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
        raise custom_error(f"expected a name such as RedWall, not {shown(value)}")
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
        raise custom_error(f"expected a number, not {shown(value)}")
    if not math.isfinite(value):
        raise custom_error(f"must be a finite number, not {value!r}")
    return value


def _size(value: object) -> int | float:
    size = _number(value)
    if size < 0:
        raise custom_error(f"a size is not negative, not {size!r}")
    return size


def _operator(value: object) -> Op:
    if isinstance(value, Op):
        return value
    if not isinstance(value, str):
        raise custom_error(f"expected an operator such as '%' or 'x<', not {shown(value)}")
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


def shown(value: object) -> str:
    """How ``value`` is named in a message: a mapping, a list, null or its repr."""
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
