"""The settings of the learner and the planner: one typed, immutable object, saved with the model.

Every knob of a run that is not the world, the preset, the seed or the goal is
a field of :class:`Settings`, in four sections:

* ``learner``: how splitting and refinement choose their reasons (section VI.E, VI.F);
* ``planner``: the plan search's bounds and forecasts (section VI.G);
* ``acting``: exploration while a goal stands, detours after failed plans, when a goal counts as reached;
* ``beyond``: section VIII's extensions, each off by default.

The defaults are the robot's, and the same for :class:`~sbl_engine.learner.Agent`,
:func:`~sbl_engine.experiments.run_learning`, ``sbl learn``, ``sbl plan`` and
``sbl experiments``. A settings file (YAML or JSON, ``kind: settings``) gives any
subset; ``sbl settings`` prints every field with its default and what it does, and
``schemas/settings.schema.json`` is its JSON Schema. The settings a learner ran
with are saved in the model's learner state and restored when it resumes, so a
resumed run needs nothing typed again.

>>> Settings().learner.reasons, Settings().planner.budget
('evidence', 600)
>>> Settings.of(reasons="first", budget=900).changes()
{'learner': {'reasons': 'first'}, 'planner': {'budget': 900}}
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from sbl_rules import ModelError, ModelFileError
from sbl_rules.io import Locator, load_located, read_text, validate_located

__all__ = [
    "SETTINGS_KIND",
    "SETTINGS_SCHEMA_FILE",
    "ActingSettings",
    "BeyondSettings",
    "LearnerSettings",
    "PlanningSettings",
    "Settings",
    "installed_schema",
    "load_settings",
    "parse_settings",
    "settings_from_located",
    "settings_json_schema",
    "settings_schema_text",
    "settings_yaml",
]

SETTINGS_KIND: Literal["settings"] = "settings"
"""The value of the top-level ``kind`` key that marks a settings file."""

SETTINGS_SCHEMA_FILE = "settings.schema.json"
"""The name of the settings file's JSON Schema in ``schemas/``."""

Positive = Annotated[int, Field(strict=True, ge=1)]
Count = Annotated[int, Field(strict=True, ge=0)]
Cost = Annotated[float, Field(ge=0)]
Fraction = Annotated[float, Field(ge=0, le=1)]


class _Section(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False, use_attribute_docstrings=True)


class LearnerSettings(_Section):
    """How the learner explains a surprise (sections VI.E, VI.F)."""

    reasons: Literal["evidence", "first"] = "evidence"
    """How splitting and refinement choose their reason: the shortest clause consistent with every remembered
    instance, a region none divides becoming probabilistic (evidence); or the first difference in priority order
    between the last success and the surprise, as the paper's learner (first)."""
    semantic_duplicates: bool = True
    """A new rule that the prover finds equivalent to a stored one is not stored."""
    verify: bool = False
    """The prover checks every split, refinement and abstraction as it is made (slow; for testing)."""


class PlanningSettings(_Section):
    """The plan search (section VI.G)."""

    budget: Positive = 600
    """The most nodes one search expands before it gives up."""
    max_length: Positive = 30
    """The longest plan considered, in actions."""
    abstract: bool = True
    """Plans may hope for abstract rules' transitions, as well as prediction rules'."""
    magnitudes: Literal["feature", "nearest", "last"] = "feature"
    """Where a forecast takes its magnitudes from: for each feature, the remembered instance in which it looked
    most like it does now (feature); the remembered instance most like the whole state (nearest); or each
    rule's last success, the paper's record (last)."""
    combinations: Positive = 1
    """How many ways the matching rules of an action may come true together in a forecast (1: as they last came
    true)."""
    uncertainty_cost: Cost = 1.0
    """What a plan pays for each feature it counts on that appeared along it, unseen when the plan began."""
    reliability_cost: Cost = 1.0
    """What a step pays for each rule it relies on, times the rule's doubt, when beyond.success_rates counts
    them."""


class ActingSettings(_Section):
    """What the robot draws when it explores, and what it does while a goal stands."""

    explore_by: Literal["effect", "action"] = "effect"
    """What exploration draws equally often: while a goal stands, every group of actions with alike learned
    effects, leaving out any action just tried in vain from the same view, and without a goal the actions never
    tried from the same view (effect); or every action, as the paper's robot (action)."""
    approach: Literal["in-view", "off"] = "in-view"
    """After a search that finds no plan, take the first step towards the forecast it estimated nearest the goal
    among those that keep the goal scene's features in view (in-view); or draw the action (off, the paper's)."""
    step_check: Literal["rules", "forecast"] = "rules"
    """A plan step came out as expected when none of the rules it relied on was surprised, or, for a hope, when
    its outcome matches its forecast (rules); or only when its outcome matches its forecast (forecast)."""
    patience: Positive = 3
    """Plans dropped in a row before the robot explores instead."""
    detour: Count = 3
    """Exploratory actions taken after that many failed plans."""
    until: Literal["plan", "seen"] = "plan"
    """A goal is reached only by a plan, and seen by chance it stays the goal (plan); or when it is first seen,
    by plan or not, the paper's trial (seen)."""


class BeyondSettings(_Section):
    """Section VIII's extensions of the algorithm, each off by default."""

    branching: bool = False
    """With learner.reasons first: a rule whose surprise no reason explains becomes probabilistic."""
    max_branches: Annotated[int, Field(strict=True, ge=2)] = 4
    """The most branches a probabilistic rule carries (with branching)."""
    priority_learning: Literal["action", "operator"] | None = None
    """Learn creation's operator order from the surprises of each operator's rules: one order an action, or one
    for all (operator); null keeps the preset's order."""
    feature_abstraction: bool = False
    """Instantiate learned feature schemas for features an action's rules do not name yet."""
    success_rates: bool = False
    """Count each rule's trials and successes, and plan preferring reliable rules."""
    forget: bool = False
    """Forget rules whose success rate falls below forget_threshold after forget_min_trials trials."""
    forget_threshold: Fraction = 0.3
    """The success rate below which a rule is forgotten (with forget)."""
    forget_min_trials: Positive = 8
    """The trials before a rule may be forgotten (with forget)."""
    forget_horizon: Positive | None = 32
    """The trials after which a rule's record is halved, so that its rate follows the recent ones (at least
    twice forget_min_trials); null keeps lifetime records (with forget)."""

    @model_validator(mode="after")
    def _horizon(self) -> BeyondSettings:
        if self.forget_horizon is not None and self.forget_horizon < 2 * self.forget_min_trials:
            raise ValueError(
                f"forget_horizon must be at least twice forget_min_trials ({2 * self.forget_min_trials}), "
                f"not {self.forget_horizon}"
            )
        return self


_SECTIONS: dict[str, type[_Section]] = {
    "learner": LearnerSettings,
    "planner": PlanningSettings,
    "acting": ActingSettings,
    "beyond": BeyondSettings,
}


class Settings(_Section):
    """Every setting of the learner and the planner (``Agent(settings=...)``, ``sbl learn --settings FILE``).

    Sections may be given as mappings: ``Settings(learner={"reasons": "first"})``;
    :meth:`of` takes field names alone, since each names one field of one section.

    Raises:
        pydantic.ValidationError: an unknown section or field, or a value out of range.
    """

    kind: Literal["settings"] = SETTINGS_KIND
    """Marks a settings file (``sbl check`` tells files apart by it)."""
    learner: LearnerSettings = LearnerSettings()
    """How the learner explains a surprise."""
    planner: PlanningSettings = PlanningSettings()
    """The plan search."""
    acting: ActingSettings = ActingSettings()
    """What the robot does while a goal stands."""
    beyond: BeyondSettings = BeyondSettings()
    """Section VIII's extensions."""

    @classmethod
    def of(cls, **fields: Any) -> Settings:
        """The defaults with the named fields changed: ``Settings.of(reasons="first", budget=900)``.

        Raises:
            ModelError: a name that is no setting.
        """
        return cls().replace(**fields)

    def replace(self, **fields: Any) -> Settings:
        """These settings with the named fields changed (each name belongs to one section).

        Raises:
            ModelError: a name that is no setting.
            pydantic.ValidationError: a value out of range.
        """
        data = self.model_dump()
        for name, value in fields.items():
            section = _section_of(name)
            data[section][name] = value
        return Settings.model_validate(data)

    def changes(self) -> dict[str, dict[str, Any]]:
        """The fields that differ from the defaults, by section (empty: the defaults)."""
        default = Settings().model_dump()
        found: dict[str, dict[str, Any]] = {}
        for section, values in self.model_dump().items():
            if section == "kind":
                continue
            differ = {name: value for name, value in values.items() if default[section][name] != value}
            if differ:
                found[section] = differ
        return found

    def to_data(self) -> dict[str, dict[str, Any]]:
        """Every field by section, as the learner state saves them."""
        return {section: values for section, values in self.model_dump().items() if section != "kind"}

    @classmethod
    def from_data(cls, data: object, source: str = "the saved settings") -> Settings:
        """Settings from plain data (:meth:`to_data`, or a learner state's ``settings``).

        Raises:
            ModelError: the data are not valid settings; the message names ``source`` and the field.
        """
        from pydantic import ValidationError

        try:
            return cls.model_validate(data)
        except ValidationError as error:
            first = error.errors()[0]
            where = ".".join(str(part) for part in first["loc"])
            raise ModelError(f"{source}: {where}: {first['msg']}") from None

    def differences(self, other: Settings) -> list[str]:
        """``section.field`` of every field whose value differs between the two, in section order."""
        mine, theirs = self.model_dump(), other.model_dump()
        return [
            f"{section}.{name}"
            for section in _SECTIONS
            for name in mine[section]
            if mine[section][name] != theirs[section][name]
        ]


def _section_of(name: str) -> str:
    for section, model in _SECTIONS.items():
        if name in model.model_fields:
            return section
    known = ", ".join(name for model in _SECTIONS.values() for name in model.model_fields)
    raise ModelError(f"no setting named {name!r} (known: {known})")


def settings_yaml(settings: Settings | None = None, schema: str | None = None) -> str:
    """``settings`` (the defaults when ``None``) as a YAML settings file, every field after a comment saying
    what it does.

    The first line names the JSON Schema for editors: ``schema`` (a path or URI), else the schema installed
    with sbl (:func:`installed_schema`).
    """
    chosen = settings if settings is not None else Settings()
    data = chosen.model_dump()
    lines = [
        f"# yaml-language-server: $schema={schema if schema is not None else installed_schema()}",
        "# sbl settings: any subset may be given; the rest keep the values shown here.",
        f"kind: {SETTINGS_KIND}",
    ]
    for section, model in _SECTIONS.items():
        lines += ["", f"# {(model.__doc__ or '').strip().splitlines()[0]}", f"{section}:"]
        for name, field in model.model_fields.items():
            for line in _wrapped(field.description or "", 96):
                lines.append(f"  # {line}")
            lines.append(f"  {name}: {_yaml_value(data[section][name])}")
    return "\n".join(lines) + "\n"


def _yaml_value(value: object) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return json.dumps(value)
    return repr(value)


def installed_schema() -> str:
    """The ``file:`` URI of ``settings.schema.json`` as installed with sbl (the source tree's when run from it)."""
    from importlib import resources

    try:
        root = Path(str(resources.files("sbl_rules.schemas")))
    except ModuleNotFoundError:
        root = Path(__file__).resolve().parents[1] / "schemas"
    return (root / SETTINGS_SCHEMA_FILE).resolve().as_uri()


def _wrapped(text: str, width: int) -> list[str]:
    words = " ".join(text.split()).split(" ")
    lines: list[str] = []
    line = ""
    for word in words:
        if line and len(line) + 1 + len(word) > width:
            lines.append(line)
            line = word
        else:
            line = f"{line} {word}" if line else word
    if line:
        lines.append(line)
    return lines


def load_settings(path: str | Path) -> Settings:
    """The settings file at ``path`` (YAML, or JSON by its ``.json`` suffix), validated.

    Raises:
        sbl_rules.ModelFileError: the file cannot be read or is not valid settings,
            every problem as ``FILE:LINE:COL: message``.
    """
    source = Path(path)
    syntax: Literal["yaml", "json"] = "json" if source.suffix.lower() == ".json" else "yaml"
    return parse_settings(read_text(source), str(source), syntax=syntax)


def parse_settings(text: str, source: str = "<settings>", *, syntax: Literal["yaml", "json"] = "yaml") -> Settings:
    """Parse and validate the text of a settings file; errors name ``source:line:col``.

    Raises:
        sbl_rules.ModelFileError: the text is not valid YAML (JSON) or not valid settings.
    """
    return settings_from_located(*load_located(text, source, syntax=syntax))


def settings_from_located(data: object, locator: Locator) -> Settings:
    """The settings in located ``data`` (from :func:`sbl_rules.io.load_located`), validated.

    A document of ``null`` is the defaults. A ``kind`` other than ``settings`` is reported alone.

    Raises:
        sbl_rules.ModelFileError: every problem, ``FILE:LINE:COL: message``.
    """
    if data is None:
        return Settings()
    if isinstance(data, dict):
        kind = data.get("kind")
        if isinstance(kind, str) and kind != SETTINGS_KIND:
            message = f"not a settings file: kind is {kind!r}, a settings file has kind: {SETTINGS_KIND}"
            raise ModelFileError([*locator.problems, locator.problem(("kind",), message)])
    return validate_located(Settings, data, locator)


def settings_json_schema() -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of a settings file, as ``schemas/settings.schema.json`` holds it."""
    body = Settings.model_json_schema()
    header = {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "sbl settings",
        "description": "The settings of the SBL learner and planner (docs/settings.md).",
        "$comment": "Generated by python scripts/generate_schemas.py from sbl_engine.settings; do not edit.",
    }
    body.pop("title", None)
    body.pop("description", None)
    return {**header, **body}


def settings_schema_text() -> str:
    """The settings schema as the committed file holds it: two-space indents, a final newline."""
    return json.dumps(settings_json_schema(), indent=2, ensure_ascii=False) + "\n"
