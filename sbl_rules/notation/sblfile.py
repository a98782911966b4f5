"""``.sbl`` files: a world model in the paper's notation, one rule a line.

A file is a sequence of lines; ``#`` starts a comment (outside a quoted
string), blank lines are ignored. A line is a rule in the notation of
:func:`~sbl_rules.notation.parse_rule` or a directive::

    # sbl world model
    @format 1
    @actions FORWARD BACKWARD LEFT RIGHT
    @priority % ~ x> x< > < =
    @provenance world=box seed=7 sbl=0.1.0

    Rule 1 ~ 3: (RedWall, %, 0) AND (WhiteFloor, %, 0) → FORWARD → (RedWall, >) OR NOT (WhiteFloor, ~)
    Rule 3 ~ 1 [explore]: (RedWall, %, 0) AND NOT (WhiteFloor, %, 0) → FORWARD → (RedWall, <=) AND (WhiteFloor, ~)
    Abstract Rule 5 from 1, 3: (RedWall, %, 0) → FORWARD → (WhiteFloor, ~)

    @instance 1 before {RedWall: 1200 160 70, WhiteFloor: 9000 160 200, Range: 190} after {RedWall: 1500 160 70}

    @record 1 9 7

    @learner {"seed": 7, "rng_state": 1234, "rng_inc": 5679, ...}

Header directives are optional, each at most once, anywhere in the file; a
missing one takes the :class:`~sbl_rules.model.WorldModel` default. A rule
without a label takes its 1-based position among the file's rule lines as
its id, or the next integer no other rule uses. ``@record ID TRIALS
SUCCESSES`` gives a rule's success record (its trials and successes), written
only for rules whose learner counted. ``@learner`` carries the
saved state of the learner that made the model, as the canonical one-line
JSON of the ``learner`` section of a YAML or JSON file
(:mod:`sbl_rules.io.learnerfile`), so that converting between the three
formats keeps it. ``docs/language.md`` is the full reference.
"""

from __future__ import annotations

import dataclasses
import json
import re
from typing import NamedTuple, cast

from lark import Token

from ..ast import check_name
from ..errors import ModelError, ModelFileError, NotationError, Problem
from ..io.learnerfile import LearnerV1
from ..io.located import Locator, load_located, validate_located
from ..learning import LearnerState
from ..model import DEFAULT_PRIORITY, FORMAT_VERSION, Provenance, Rule, WorldModel, model_issues
from ..observation import Observation
from ..ops import Op, parse_op
from .parser import RuleSite, parse_instance, parse_rule_site
from .printer import format_observation, format_rule

__all__ = ["DIRECTIVES", "dumps_sbl", "learner_json", "loads_sbl"]

DIRECTIVES = ("format", "actions", "priority", "provenance", "instance", "record", "learner")
"""The directives of a ``.sbl`` file, in the order a canonical file writes them."""

_HEADER = "# sbl world model"
_WORD = re.compile(r"\S+")
_BARE = re.compile(r'[^\s"#=\\]+\Z')
_PAIR = re.compile(r'\s*(?P<key>[A-Za-z_]\w*)=(?P<value>"(?:[^"\\]|\\.)*"|[^\s"]*)')
_SEED = re.compile(r"[+-]?[0-9]{1,4000}\Z")
_VERSION = re.compile(r"[0-9]{1,9}\Z")
_COUNT = re.compile(r"[0-9]{1,18}\Z")
_PROVENANCE_KEYS = {"world": "world", "seed": "seed", "sbl": "sbl_version"}


class _Draft(NamedTuple):
    """The parts of a model being read, checked with :func:`model_issues` before building it."""

    actions: tuple[str, ...]
    priority: tuple[Op, ...]
    rules: tuple[Rule, ...]
    provenance: Provenance
    format_version: int
    learner: LearnerState | None


def _quote(text: str) -> str:
    return text if _BARE.match(text) else json.dumps(text, ensure_ascii=False)


def dumps_sbl(model: WorldModel) -> str:
    """The canonical ``.sbl`` text of ``model``: same model, same text.

    Order: the ``# sbl world model`` line, the header (``@format``,
    ``@actions``, ``@priority``, ``@provenance``, every one always written),
    when there are rules a blank line and the rules in model order, and, when any rule records its
    last successful instance, a blank line and one ``@instance`` line a rule
    in rule order; when any rule has a success record, a blank line and one
    ``@record`` line a rule in rule order; when the model carries a learner state, a blank line and
    its ``@learner`` line.
    """
    provenance = model.provenance
    pairs = [
        f"{key}={_quote(str(value))}"
        for key, value in (("world", provenance.world), ("seed", provenance.seed), ("sbl", provenance.sbl_version))
        if value is not None
    ]
    lines = [
        _HEADER,
        f"@format {model.format_version}",
        " ".join(["@actions", *model.actions]),
        " ".join(["@priority", *(op.value for op in model.priority)]),
        " ".join(["@provenance", *pairs]),
    ]
    if model.rules:
        lines.append("")
        lines += [format_rule(rule) for rule in model.rules]
    instances = [rule for rule in model.rules if rule.has_instance]
    if instances:
        lines.append("")
        lines += [_instance_line(rule) for rule in instances]
    records = [rule for rule in model.rules if rule.trials or rule.successes]
    if records:
        lines.append("")
        lines += [f"@record {rule.id} {rule.trials} {rule.successes}" for rule in records]
    if model.learner is not None:
        lines += ["", f"@learner {learner_json(model.learner)}"]
    return "\n".join(lines) + "\n"


def learner_json(state: LearnerState) -> str:
    """The canonical one-line JSON of ``state``: the ``learner`` section of a JSON file, without line breaks."""
    return json.dumps(LearnerV1.from_ast(state).to_data(), ensure_ascii=False, allow_nan=False)


def _instance_line(rule: Rule) -> str:
    before, after = format_observation(rule.before_past), format_observation(rule.after_past)  # type: ignore[arg-type]
    return f"@instance {rule.id} before {before} after {after}"


def _strip_comment(line: str) -> str:
    quoted = escaped = False
    for index, char in enumerate(line):
        if escaped:
            escaped = False
        elif char == "\\" and quoted:
            escaped = True
        elif char == '"':
            quoted = not quoted
        elif char == "#" and not quoted:
            return line[:index]
    return line


class _Reader:
    """Reads a ``.sbl`` text line by line, collecting every problem."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.problems: list[Problem] = []
        self.seen: dict[str, int] = {}
        self.directive_lines: dict[str, tuple[int, int]] = {}
        self.actions: tuple[str, ...] = ()
        self.priority: tuple[Op, ...] = DEFAULT_PRIORITY
        self.provenance = Provenance()
        self.format_version = FORMAT_VERSION
        self.sites: list[tuple[int, RuleSite]] = []
        self.rule_lines = 0
        self.instances: list[tuple[int, Token, Observation, Observation]] = []
        self.records: list[tuple[int, str, int, int, int]] = []
        self.learner: LearnerState | None = None
        self.learner_site: tuple[Locator, int, int] | None = None

    def fail(self, line: int, column: int, message: str) -> None:
        self.problems.append(Problem(self.source, line, column, message))

    def shifted(self, error: NotationError, line: int) -> None:
        self.problems.extend(p._replace(source=self.source, line=p.line + line - 1) for p in error.problems)

    def read_line(self, number: int, text: str) -> None:
        content = _strip_comment(text)
        stripped = content.strip()
        if not stripped:
            return
        if stripped.startswith("@"):
            self.directive(number, content)
            return
        self.rule_lines += 1
        try:
            site = parse_rule_site(content, source=self.source, default_id=str(self.rule_lines))
        except NotationError as error:
            self.shifted(error, number)
            return
        self.sites.append((number, site))

    def directive(self, number: int, content: str) -> None:
        at = content.index("@")
        word = _WORD.match(content, at)
        name = word.group()[1:]  # type: ignore[union-attr]
        column = at + 1
        if name not in DIRECTIVES:
            known = ", ".join(f"@{d}" for d in sorted(DIRECTIVES))
            self.fail(number, column, f"unknown directive '@{name}': expected one of {known}")
            return
        if name == "instance":
            self.instance(number, content)
            return
        if name == "record":
            args = [(m.group(), m.start() + 1) for m in _WORD.finditer(content, word.end())]  # type: ignore[union-attr]
            self.record(number, column, args)
            return
        if name in self.seen:
            self.fail(number, column, f"@{name} is given twice (first on line {self.seen[name]})")
            return
        self.seen[name] = number
        self.directive_lines[name] = (number, column)
        args = [(m.group(), m.start() + 1) for m in _WORD.finditer(content, word.end())]  # type: ignore[union-attr]
        getattr(self, f"read_{name}")(number, column, args, content[word.end() :])  # type: ignore[union-attr]

    def read_format(self, number: int, column: int, args: list[tuple[str, int]], rest: str) -> None:
        if len(args) != 1 or not _VERSION.match(args[0][0]):
            where = args[0][1] if args else column
            self.fail(number, where, "@format takes one integer, the format version, e.g. @format 1")
            return
        self.format_version = int(args[0][0])

    def read_actions(self, number: int, column: int, args: list[tuple[str, int]], rest: str) -> None:
        actions = []
        for word, where in args:
            try:
                actions.append(check_name(word, "action"))
            except ModelError as error:
                self.fail(number, where, str(error))
        self.actions = tuple(actions)

    def read_priority(self, number: int, column: int, args: list[tuple[str, int]], rest: str) -> None:
        ops = []
        for word, where in args:
            try:
                ops.append(parse_op(word))
            except ValueError:
                self.fail(number, where, f"unknown operator {word!r} in @priority")
        self.priority = tuple(ops)

    def read_provenance(self, number: int, column: int, args: list[tuple[str, int]], rest: str) -> None:
        offset = column + len("@provenance")
        values: dict[str, object] = {"world": None, "seed": None, "sbl_version": None}
        given: set[str] = set()
        position = 0
        while rest[position:].strip():
            match = _PAIR.match(rest, position)
            where = offset + position + len(rest[position:]) - len(rest[position:].lstrip())
            if match is None:
                self.fail(number, where, "expected key=value with a key among world, seed, sbl")
                return
            key, raw = match.group("key"), match.group("value")
            position = match.end()
            field = _PROVENANCE_KEYS.get(key)
            if field is None:
                self.fail(number, where, f"unknown provenance key {key!r}: expected one of world, seed, sbl")
            elif field in given:
                self.fail(number, where, f"provenance key {key} is given twice")
            else:
                given.add(field)
                value = self._provenance_value(number, where, key, raw)
                values[field] = value
        self.provenance = Provenance(**values)  # type: ignore[arg-type]

    def _provenance_value(self, number: int, where: int, key: str, raw: str) -> object:
        text: str = raw
        if raw.startswith('"'):
            try:
                text = json.loads(raw)
            except ValueError:
                self.fail(number, where, f"bad quoted string for {key}")
                return None
        if key != "seed":
            return text
        if not _SEED.match(text):
            self.fail(number, where, f"seed must be an integer of at most 4000 digits, not {text[:40]!r}")
            return None
        return int(text)

    def read_learner(self, number: int, column: int, args: list[tuple[str, int]], rest: str) -> None:
        text = rest.strip()
        start = column + len("@learner") + len(rest) - len(rest.lstrip())
        if not text:
            self.fail(number, column, '@learner takes the learner state as one line of JSON: @learner {"seed": 0, ...}')
            return
        try:
            data, locator = load_located(text, self.source, syntax="json")
            section = validate_located(LearnerV1, data, locator)
            self.learner = section.to_ast()
        except ModelFileError as error:
            self.problems.extend(_on_line(problem, number, start) for problem in error.problems)
            return
        except ModelError as error:
            self.fail(number, start, str(error))
            return
        self.learner_site = (locator, number, start)

    def instance(self, number: int, content: str) -> None:
        try:
            id_token, before, after = parse_instance(content, source=self.source)
        except NotationError as error:
            self.shifted(error, number)
            return
        self.instances.append((number, id_token, before, after))

    def record(self, number: int, column: int, args: list[tuple[str, int]]) -> None:
        usage = "@record takes a rule id, its trials and its successes, e.g. @record 3 9 7"
        if len(args) != 3:
            self.fail(number, args[3][1] if len(args) > 3 else column, usage)
            return
        (rule_id, where), (trials, at_trials), (successes, at_successes) = args
        for word, at in ((trials, at_trials), (successes, at_successes)):
            if not _COUNT.match(word):
                self.fail(number, at, f"{usage}; {word!r} is not a count (an integer of at least 0)")
                return
        self.records.append((number, rule_id, where, int(trials), int(successes)))

    def number_unlabelled(self) -> None:
        """Give each unlabelled rule its position, or the next integer no rule uses."""
        used = {site.rule.id for _line, site in self.sites if site.labelled}
        for index, (line, site) in enumerate(self.sites):
            if site.labelled:
                continue
            candidate = int(site.rule.id)
            while str(candidate) in used:
                candidate += 1
            used.add(str(candidate))
            if str(candidate) != site.rule.id:
                self.sites[index] = (line, site._replace(rule=dataclasses.replace(site.rule, id=str(candidate))))

    def attach_instances(self) -> list[Rule]:
        rules = [site.rule for _line, site in self.sites]
        index_of: dict[str, int] = {}
        for index, rule in enumerate(rules):
            index_of.setdefault(rule.id, index)
        attached: dict[str, int] = {}
        for number, id_token, before, after in self.instances:
            rule_id, column = id_token.value, id_token.column or 1
            if rule_id not in index_of:
                self.fail(number, column, f"@instance names rule {rule_id}, which this file does not define")
            elif rule_id in attached:
                self.fail(number, column, f"rule {rule_id} has a second @instance (first on line {attached[rule_id]})")
            else:
                attached[rule_id] = number
                index = index_of[rule_id]
                rules[index] = dataclasses.replace(rules[index], before_past=before, after_past=after)
        recorded: dict[str, int] = {}
        for number, rule_id, column, trials, successes in self.records:
            if rule_id not in index_of:
                self.fail(number, column, f"@record names rule {rule_id}, which this file does not define")
            elif rule_id in recorded:
                self.fail(number, column, f"rule {rule_id} has a second @record (first on line {recorded[rule_id]})")
            elif successes > trials:
                self.fail(number, column, f"@record {rule_id}: successes ({successes}) exceed trials ({trials})")
            else:
                recorded[rule_id] = number
                index = index_of[rule_id]
                rules[index] = dataclasses.replace(rules[index], trials=trials, successes=successes)
        return rules

    def model_problems(self, draft: _Draft) -> None:
        directive = {"format_version": "format", "actions": "actions", "priority": "priority"}
        for issue in model_issues(cast(WorldModel, draft)):
            if issue.field.startswith("learner.") and self.learner_site is not None:
                locator, number, start = self.learner_site
                path = [int(part) if part.isdigit() else part for part in issue.field.split(".")[1:]]
                self.problems.append(_on_line(locator.problem(path, issue.message), number, start))
                continue
            if issue.rule_index is None:
                line, column = self.directive_lines.get(directive.get(issue.field, ""), (1, 1))
                self.fail(line, column, issue.message)
                continue
            line, site = self.sites[issue.rule_index]
            token = site.where.get(issue.field)
            if issue.field == "sources":
                token = next((t for t in site.sources if f"source {t.value} " in issue.message), token)
            self.fail(line, (token.column or 1) if token is not None else 1, issue.message)


def _on_line(problem: Problem, number: int, start: int) -> Problem:
    """A problem found in the one-line JSON of ``@learner``, moved to its place in the file."""
    column = start + problem.column - 1 if problem.line == 1 else start
    return problem._replace(line=number, column=column)


def loads_sbl(text: str, *, source: str = "<string>") -> WorldModel:
    """Read a world model from ``.sbl`` text (see the module docstring).

    Every line is read even after a bad one, so all syntax problems come at
    once; the model's invariants (unique ids, two-sided complements, existing
    sources, declared actions, a supported format) are checked when every
    line is well formed, each problem at the line of the offending rule.

    Raises:
        NotationError: every problem found, located in ``source``.
        TypeError: ``text`` is not a string.
    """
    if not isinstance(text, str):
        raise TypeError(f"loads_sbl takes text (str), not {type(text).__name__}; decode bytes as UTF-8 first")
    reader = _Reader(source)
    for number, line in enumerate(text.removeprefix("\ufeff").split("\n"), start=1):
        reader.read_line(number, line.removesuffix("\r"))
    if not reader.problems:
        reader.number_unlabelled()
        rules = reader.attach_instances()
        draft = _Draft(
            reader.actions, reader.priority, tuple(rules), reader.provenance, reader.format_version, reader.learner
        )
        reader.model_problems(draft)
    if reader.problems:
        raise NotationError(sorted(reader.problems, key=lambda p: (p.line, p.column)))
    try:
        return WorldModel(
            draft.actions, draft.priority, draft.rules, draft.provenance, draft.format_version, draft.learner
        )
    except ModelError as error:
        raise NotationError([Problem(source, 1, 1, str(error))]) from None
