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
pydantic's recursion, so clauses of any accepted depth are safe. The
building blocks are in :mod:`.filetypes`, the optional ``learner`` section
(the saved state of the learner that made the model) in :mod:`.learnerfile`.
"""

from __future__ import annotations

from types import SimpleNamespace
from typing import Annotated, Any, Literal

from pydantic import Field, PlainValidator, ValidationInfo, WithJsonSchema, field_validator, model_validator

from ..ast import Or
from ..model import DEFAULT_PRIORITY, FORMAT_VERSION, MIN_BRANCHES, Branch, Provenance, Rule, WorldModel, model_issues
from ..ops import Op
from .clauses import clause_to_data
from .filetypes import (
    CLAUSE_SCHEMA_MARK,
    ConditionClause,
    FeatureStateV1,
    Name,
    ObservationV1,
    Operator,
    PredictionClause,
    RuleId,
    StrictModel,
    shown,
)
from .learnerfile import Count, LearnerV1
from .located import custom_error

__all__ = [
    "CLAUSE_SCHEMA_MARK",
    "FILE_KIND",
    "FILE_MODELS",
    "BranchV1",
    "FeatureStateV1",
    "LearnerV1",
    "ObservationV1",
    "ProvenanceV1",
    "RuleV1",
    "StrictModel",
    "WorldModelV1",
]

FILE_KIND: Literal["world-model"] = "world-model"
"""The value of the ``sbl`` key that marks a world-model file."""


def _version(value: object) -> Literal[1]:
    if type(value) is not int or value != 1:
        raise custom_error(f"expected the integer 1, not {shown(value)}")
    return 1


class BranchV1(StrictModel):
    """One alternative outcome of a probabilistic rule."""

    then: PredictionClause
    """What happens after the action in this branch."""
    count: Annotated[int, Field(ge=1)]
    """How many of the rule's outcomes this branch described."""

    def to_data(self) -> dict[str, Any]:
        """Plain data in file order."""
        return {"then": clause_to_data(self.then), "count": self.count}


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
    branches: tuple[BranchV1, ...] = ()
    """For a probabilistic rule, its alternative outcomes with their counts (at least two); then
    ``then`` is their disjunction, and the first branch is what it predicted before. Absent otherwise."""
    trials: Count = 0
    """How many times the rule was selected and validated while its learner counted (success rates)."""
    successes: Count = 0
    """How many of those trials its predictions held (at most trials)."""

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
        problems.extend(self._branch_problems())
        if self.successes > self.trials:
            message = f"rule {self.id}: successes ({self.successes}) exceed trials ({self.trials})"
            problems.append((("successes",), message, None, None))
        if problems:
            raise custom_error("", problems)
        return self

    def _branch_problems(self) -> list[tuple[tuple[str, ...], str, None, None]]:
        if not self.branches:
            return []
        clauses = [branch.then for branch in self.branches]
        messages = []
        if len(clauses) < MIN_BRANCHES:
            messages.append(f"rule {self.id}: a probabilistic rule has at least {MIN_BRANCHES} branches")
        if self.abstract:
            messages.append(f"rule {self.id}: an abstract rule has no branches")
        if len(set(clauses)) != len(clauses):
            messages.append(f"rule {self.id}: two branches predict the same")
        elif self.then != Or(*clauses):
            messages.append(f"rule {self.id}: 'then' must be the disjunction of the branches")
        return [(("branches",), message, None, None) for message in messages]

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
            branches=tuple(Branch(branch.then, branch.count) for branch in self.branches),
            trials=self.trials,
            successes=self.successes,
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
            branches=tuple(BranchV1(then=branch.prediction, count=branch.count) for branch in rule.branches),
            trials=rule.trials,
            successes=rule.successes,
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
        if self.branches:
            data["branches"] = [branch.to_data() for branch in self.branches]
        if self.trials:
            data["trials"] = self.trials
        if self.successes:
            data["successes"] = self.successes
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
    learner: LearnerV1 | None = None
    """The saved state of the learner that made the model, to resume it exactly; absent for an authored model."""

    @field_validator("actions", "priority")
    @classmethod
    def _listed_once(cls, values: tuple[Any, ...], info: ValidationInfo) -> tuple[Any, ...]:
        what = "action" if info.field_name == "actions" else "operator"
        seen: set[object] = set()
        problems = []
        for index, value in enumerate(values):
            if value in seen:
                text = value.value if isinstance(value, Op) else value
                problems.append(((index,), f"{what} {text} is listed twice", None, None))
            seen.add(value)
        if problems:
            raise custom_error("", problems)
        return values

    def issues(self) -> list[tuple[tuple[str | int, ...], str]]:
        """Every violated model invariant, as ``(path in the file, message)``."""
        rules = tuple(rule.to_ast() for rule in self.rules)
        learner = self.learner.to_ast() if self.learner is not None else None
        shape = SimpleNamespace(
            actions=self.actions, priority=self.priority, rules=rules, format_version=self.version, learner=learner
        )
        found = []
        for issue in model_issues(shape):  # type: ignore[arg-type]
            field = _ISSUE_FIELDS.get(issue.field, issue.field)
            path: tuple[str | int, ...]
            if issue.rule_index is not None:
                path = ("rules", issue.rule_index, field)
            else:
                path = tuple(int(part) if part.isdigit() else part for part in field.split("."))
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
            learner=self.learner.to_ast() if self.learner is not None else None,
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
            learner=LearnerV1.from_ast(model.learner) if model.learner is not None else None,
        )

    def to_data(self) -> dict[str, Any]:
        """Plain data in file order: the header always, then the rules, then the learner when there is one."""
        provenance = self.provenance
        data: dict[str, Any] = {
            "sbl": self.sbl,
            "version": self.version,
            "actions": list(self.actions),
            "priority": [op.value for op in self.priority],
            "provenance": {"world": provenance.world, "seed": provenance.seed, "sbl_version": provenance.sbl_version},
            "rules": [rule.to_data() for rule in self.rules],
        }
        if self.learner is not None:
            data["learner"] = self.learner.to_data()
        return data


FILE_MODELS: dict[int, type[WorldModelV1]] = {FORMAT_VERSION: WorldModelV1}
"""The file model of each format version this sbl reads."""
