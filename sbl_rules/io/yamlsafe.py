"""Safe, located YAML reading: one document of plain data, every node's position.

The document is composed here from the parser's event stream (libyaml's C
parser where available, PyYAML's own otherwise), iteratively, instead of by
PyYAML's recursive composer. That gives a :class:`~.located.Span` for every
node and lets the reader refuse, with a located message, what a model file
never needs and an attacker would send:

* duplicate mapping keys;
* tags other than the standard ``!!str !!int !!float !!bool !!null !!map
  !!seq`` (no ``!!python/...``, no application tags);
* alias expansion beyond :data:`MAX_ALIAS_NODES` nodes (a "billion laughs"
  bomb is refused after reading its first few lines) and recursive aliases;
* nesting deeper than :data:`MAX_NESTING` levels;
* more than one document, an empty document, control characters.

Scalars are resolved by the YAML 1.2 core schema, as JSON is: ``true`` and
``false`` are the only booleans (``yes``, ``no``, ``on`` and ``off`` are
strings), ``null``, ``~`` and an empty value are null, numbers are decimal,
``0o`` octal or ``0x`` hexadecimal integers and decimal floats with
``.inf`` and ``.nan``. Mapping keys are always strings. Sequences are read as
tuples.
"""

from __future__ import annotations

import re
from typing import Any

import yaml

from ..errors import ModelFileError, Problem
from .located import Locator, Span

__all__ = ["MAX_ALIAS_NODES", "MAX_NESTING", "YAML_LOADER", "compose_yaml", "resolve_plain"]

MAX_NESTING = 500
"""The deepest nesting of YAML mappings and sequences accepted.

Below libyaml's own limit (1,000), so that every parser refuses the same
files with the same message. The parsers' work grows with the square of the
flow nesting depth, so a high limit would let a small file cost seconds;
deeper clauses are written as notation strings (or in JSON).
"""

MAX_ALIAS_NODES = 100_000
"""The most nodes that aliases may add to a document by repeating anchored ones."""

YAML_LOADER: type = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
"""The loader whose parser produces the events: libyaml's when PyYAML has it."""

_STR = "tag:yaml.org,2002:str"
_SCALAR_TAGS = {_STR} | {f"tag:yaml.org,2002:{name}" for name in ("int", "float", "bool", "null")}
_MAP_TAG = "tag:yaml.org,2002:map"
_SEQ_TAG = "tag:yaml.org,2002:seq"

_NULL = frozenset({"", "~", "null", "Null", "NULL"})
_BOOL = {"true": True, "True": True, "TRUE": True, "false": False, "False": False, "FALSE": False}
_INT = re.compile(r"[-+]?[0-9]+\Z")
_OCT = re.compile(r"0o[0-7]+\Z")
_HEX = re.compile(r"0x[0-9a-fA-F]+\Z")
_FLOAT = re.compile(r"[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?\Z")
_INF = re.compile(r"([-+]?)\.(?:inf|Inf|INF)\Z")
_NAN = re.compile(r"\.(?:nan|NaN|NAN)\Z")
_FORBIDDEN_CHARS = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x84\x86-\x9f\ud800-\udfff\ufffe\uffff]")
_NESTING_MESSAGE = f"nested deeper than {MAX_NESTING} levels, the YAML limit (write deep clauses as notation strings)"


class _Fatal(Exception):
    def __init__(self, line: int, column: int, message: str) -> None:
        super().__init__(message)
        self.line, self.column, self.message = line, column, message


def resolve_plain(value: str) -> object:
    """The value of a plain (unquoted, untagged) scalar under the YAML 1.2 core schema.

    >>> resolve_plain("yes"), resolve_plain("0x1F"), resolve_plain("1e3"), resolve_plain("~")
    ('yes', 31, 1000.0, None)
    """
    if value in _NULL:
        return None
    if value in _BOOL:
        return _BOOL[value]
    if _INT.match(value):
        return int(value)
    if _OCT.match(value):
        return int(value[2:], 8)
    if _HEX.match(value):
        return int(value[2:], 16)
    if _FLOAT.match(value):
        return float(value)
    inf = _INF.match(value)
    if inf:
        return float(f"{inf.group(1)}inf")
    if _NAN.match(value):
        return float("nan")
    return value


def _tagged(value: str, tag: str, span: Span) -> object:
    """A scalar with an explicit standard tag such as ``!!int 3``."""
    if tag == _STR:
        return value
    resolved = resolve_plain(value)
    wanted = tag.rsplit(":", 1)[1]
    kinds: dict[str, type | tuple[type, ...]] = {"int": int, "float": (int, float), "bool": bool, "null": type(None)}
    if (isinstance(resolved, bool) and wanted != "bool") or not isinstance(resolved, kinds[wanted]):
        raise _Fatal(span.line, span.column, f"{value!r} is not a valid !!{wanted}")
    return float(resolved) if wanted == "float" else resolved  # type: ignore[arg-type]


def _scalar(event: Any, span: Span) -> object:
    tag = event.tag
    if tag is None:
        if span.style == "" and event.implicit[0]:
            try:
                return resolve_plain(event.value)
            except ValueError as error:
                raise _Fatal(span.line, span.column, f"cannot read the number: {error}") from None
        return event.value
    if tag == "!":
        return event.value
    if tag in _SCALAR_TAGS:
        try:
            return _tagged(event.value, tag, span)
        except ValueError as error:
            raise _Fatal(span.line, span.column, f"cannot read the number: {error}") from None
    raise _Fatal(span.line, span.column, _tag_message(tag))


def _tag_message(tag: str) -> str:
    return f"unsupported YAML tag {tag!r}: only the standard tags are allowed"


def _span(event: Any, style: str | None = None) -> Span:
    start, end = event.start_mark, event.end_mark
    return Span(start.line + 1, start.column + 1, start.index, end.index, style)


class _Frame:
    __slots__ = ("anchor", "items", "key", "key_span", "kind", "size", "span", "spans")

    def __init__(self, kind: str, span: Span, anchor: str | None) -> None:
        self.kind, self.span, self.anchor = kind, span, anchor
        self.items: Any = {} if kind == "map" else []
        self.spans: Any = {} if kind == "map" else []
        self.key: str | None = None
        self.key_span: Span | None = None
        self.size = 1


class _Composer:
    """Builds plain data from events with an explicit stack (no recursion)."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.stack: list[_Frame] = []
        self.children: dict[int, Any] = {}
        self.anchors: dict[str, tuple[object, Span, int]] = {}
        self.open_anchors: set[str] = set()
        self.alias_nodes = 0
        self.problems: list[Problem] = []
        self.documents = 0
        self.root: object = None
        self.root_span: Span | None = None

    def feed(self, event: Any) -> None:
        if isinstance(event, yaml.DocumentStartEvent):
            self.documents += 1
            if self.documents > 1:
                span = _span(event)
                raise _Fatal(span.line, span.column, "a second YAML document: a file holds one document")
        elif isinstance(event, yaml.ScalarEvent):
            style = event.style or ""
            span = _span(event, style)
            if self._awaiting_key():
                self._key(event, span)
                return
            value = _scalar(event, span)
            self._anchor(event.anchor, value, span, 1)
            self._add(value, span, 1)
        elif isinstance(event, yaml.AliasEvent):
            self._alias(event)
        elif isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
            self._start(event)
        elif isinstance(event, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
            self._end()

    def _awaiting_key(self) -> bool:
        return bool(self.stack) and self.stack[-1].kind == "map" and self.stack[-1].key is None

    def _key(self, event: Any, span: Span) -> None:
        if event.tag not in (None, "!", _STR):
            raise _Fatal(span.line, span.column, f"unsupported tag {event.tag!r} on a mapping key: keys are strings")
        frame = self.stack[-1]
        frame.key, frame.key_span = event.value, span

    def _start(self, event: Any) -> None:
        kind = "map" if isinstance(event, yaml.MappingStartEvent) else "seq"
        span = _span(event)
        if self._awaiting_key():
            raise _Fatal(span.line, span.column, "a mapping key must be a string, not a mapping or a list")
        if event.tag not in (None, "!", _MAP_TAG if kind == "map" else _SEQ_TAG):
            raise _Fatal(span.line, span.column, _tag_message(event.tag))
        if len(self.stack) >= MAX_NESTING:
            raise _Fatal(span.line, span.column, _NESTING_MESSAGE)
        if event.anchor is not None:
            self.open_anchors.add(event.anchor)
        self.stack.append(_Frame(kind, span, event.anchor))

    def _end(self) -> None:
        frame = self.stack.pop()
        value: object
        if frame.kind == "map":
            value = frame.items
            self.children[id(value)] = frame.spans
        else:
            value = tuple(frame.items)
            self.children[id(value)] = tuple(frame.spans)
        if frame.anchor is not None:
            self.open_anchors.discard(frame.anchor)
            self._anchor(frame.anchor, value, frame.span, frame.size)
        self._add(value, frame.span, frame.size)

    def _alias(self, event: Any) -> None:
        span = _span(event)
        name = event.anchor
        if self._awaiting_key():
            raise _Fatal(span.line, span.column, "an alias cannot be a mapping key")
        if name in self.open_anchors:
            raise _Fatal(span.line, span.column, f"recursive alias *{name}: an anchored node cannot contain itself")
        if name not in self.anchors:
            raise _Fatal(span.line, span.column, f"unknown alias *{name}: no anchor &{name} before it")
        value, _, size = self.anchors[name]
        self.alias_nodes += size
        if self.alias_nodes > MAX_ALIAS_NODES:
            raise _Fatal(
                span.line, span.column, f"aliases expand to more than {MAX_ALIAS_NODES} nodes (an alias bomb?)"
            )
        self._add(value, span, size)

    def _anchor(self, name: str | None, value: object, span: Span, size: int) -> None:
        if name is not None:
            self.anchors[name] = (value, span, size)

    def _add(self, value: object, span: Span, size: int) -> None:
        if not self.stack:
            self.root, self.root_span = value, span
            return
        frame = self.stack[-1]
        frame.size += size
        if frame.kind == "seq":
            frame.items.append(value)
            frame.spans.append(span)
            return
        key, key_span = frame.key, frame.key_span
        frame.key = frame.key_span = None
        assert key is not None and key_span is not None
        if key in frame.items:
            first = frame.spans[key][0]
            message = f"duplicate key {key!r} (first at line {first.line})"
            self.problems.append(Problem(self.source, key_span.line, key_span.column, message))
            return
        frame.items[key] = value
        frame.spans[key] = (key_span, span)


def _character_at(text: str, mark: Any) -> str:
    lines = text.splitlines()
    if mark is None or mark.line >= len(lines) or mark.column >= len(lines[mark.line]):
        return ""
    return lines[mark.line][mark.column]


def _syntax_problem(source: str, text: str, error: yaml.YAMLError) -> Problem:
    mark = getattr(error, "problem_mark", None) or getattr(error, "context_mark", None)
    problem = getattr(error, "problem", None) or str(error)
    if "maximum nesting depth" in problem:
        message = _NESTING_MESSAGE
    elif _character_at(text, mark) == "\t":
        message = "YAML syntax error: a tab character here; YAML indents with spaces"
    else:
        context = getattr(error, "context", None)
        message = f"YAML syntax error: {problem}"
        context_mark = getattr(error, "context_mark", None)
        if context and context_mark is not None and context_mark is not mark:
            message += f" ({context} at line {context_mark.line + 1}, column {context_mark.column + 1})"
    if mark is None:
        return Problem(source, 1, 1, message)
    return Problem(source, mark.line + 1, mark.column + 1, message)


def _check_characters(text: str, source: str) -> None:
    bad = _FORBIDDEN_CHARS.search(text)
    if bad is None:
        return
    before = text[: bad.start()]
    line = before.count("\n") + 1
    column = bad.start() - (before.rfind("\n") + 1) + 1
    what = "a NUL character (is this a binary file?)" if bad.group() == "\x00" else f"control character {bad.group()!r}"
    raise ModelFileError([Problem(source, line, column, f"{what}: not allowed in a YAML file")])


def compose_yaml(text: str, source: str = "<string>") -> tuple[object, Locator]:
    """Read one YAML document into plain data and its :class:`~.located.Locator`.

    Raises:
        ModelFileError: a syntax error or a refused construct, located.
    """
    if text.startswith("\ufeff"):
        text = text[1:]
    _check_characters(text, source)
    composer = _Composer(source)
    try:
        for event in yaml.parse(text, Loader=YAML_LOADER):
            composer.feed(event)
    except _Fatal as fatal:
        raise ModelFileError([*composer.problems, Problem(source, fatal.line, fatal.column, fatal.message)]) from None
    except yaml.YAMLError as error:
        raise ModelFileError([*composer.problems, _syntax_problem(source, text, error)]) from None
    if composer.root_span is None:
        raise ModelFileError([Problem(source, 1, 1, "the file is empty: no YAML document in it")])
    locator = Locator(source, text, "yaml", composer.root, composer.root_span, composer.children, composer.problems)
    return composer.root, locator
