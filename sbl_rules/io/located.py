"""Located data: plain values read from a file, with the position of every node.

A reader (:mod:`.yamlsafe`, :mod:`.jsonsafe`) turns text into plain data
(``dict``, ``tuple``, ``str``, ``int``, ``float``, ``bool``, ``None``) and a
:class:`Locator` that knows where each node of that data was written. With it,
:func:`validate_located` validates the data with any pydantic model and
reports every validation error as ``FILE:LINE:COL: message`` at the offending
node, all at once. This is the whole toolkit a file format needs: the world
model format and the world-file format both stand on it.

>>> from pydantic import BaseModel, ConfigDict
>>> class Point(BaseModel):
...     model_config = ConfigDict(extra="forbid", strict=True)
...     x: int
>>> data, locator = load_located("x: 1\\ny: 2\\n", "p.yaml")
>>> try:
...     validate_located(Point, data, locator)
... except ModelFileError as error:
...     print(error)
p.yaml:2:1: unknown field 'y' (expected one of: x)
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Iterable, Sequence
from typing import Any, Literal, NamedTuple, TypeVar

from pydantic import BaseModel, ValidationError
from pydantic_core import PydanticCustomError

from ..errors import ModelFileError, Problem

__all__ = [
    "SBL_ERROR",
    "Locator",
    "Span",
    "custom_error",
    "format_path",
    "load_located",
    "validate_located",
]

SBL_ERROR = "sbl"
"""The pydantic error type of :func:`custom_error`; its context carries located sub-problems."""

Path = tuple[str | int, ...]
M = TypeVar("M", bound=BaseModel)

_PROPERTIES = re.compile(r"(?:[&!]\S*\s+)+")
_BREAKS = {"yaml": re.compile(r"\r\n|[\n\r\x85\u2028\u2029]"), "json": re.compile(r"\r\n|[\n\r]")}


class Span(NamedTuple):
    """Where one node was written.

    Attributes:
        line: 1-based line of the node's first character.
        column: 1-based column of the node's first character.
        start: character offset of the node's first character in the text.
        end: character offset just past the node.
        style: for scalars, how the text was written: ``""`` plain, ``"'"`` or
            ``'"'`` quoted, ``"|"`` or ``">"`` a block scalar; ``None`` for a
            mapping, a sequence or an alias.
    """

    line: int
    column: int
    start: int
    end: int
    style: str | None = None


class Locator:
    """Maps paths into located data (pydantic ``loc`` tuples) to :class:`Span` s.

    Args:
        source: the file name shown in problems.
        text: the text the data was read from.
        syntax: ``"yaml"`` or ``"json"``, which decides what counts as a line break.
        root: the data.
        root_span: where the data starts.
        children: for each container (by ``id``), the spans of its members:
            for a mapping, key to ``(key span, value span)``; for a sequence,
            one span per item.
        problems: problems found while reading that did not stop it (such as
            duplicate keys); :func:`validate_located` reports them too.
    """

    def __init__(
        self,
        source: str,
        text: str,
        syntax: Literal["yaml", "json"],
        root: object,
        root_span: Span,
        children: dict[int, Any],
        problems: Sequence[Problem] = (),
    ) -> None:
        self.source = source
        self.text = text
        self.syntax = syntax
        self.root = root
        self.root_span = root_span
        self._children = children
        self.problems: tuple[Problem, ...] = tuple(problems)

    def walk(self, path: Iterable[object]) -> tuple[object, Span, Span | None]:
        """The node at ``path`` (as far as it exists), its span and its key's span.

        Path parts that do not lead into the data (a missing key, pydantic's own
        parts) stop the walk at the deepest node reached; ``"[key]"`` (pydantic's
        marker for an invalid mapping key) returns the key as the node.
        """
        node, span, key_span = self.root, self.root_span, None
        for part in path:
            table: Any = self._children.get(id(node))
            if part == "[key]" and key_span is not None:
                return node, key_span, key_span
            if isinstance(node, dict) and isinstance(table, dict) and part in table:
                key_span, span = table[part]
                node = node[part]
            elif isinstance(node, tuple) and isinstance(part, int) and _index_in(part, table):
                span, key_span = table[part], None
                node = node[part]
            else:
                break
        return node, span, key_span

    def problem(self, path: Iterable[object], message: str, *, at_key: bool = False) -> Problem:
        """A problem located at the node ``path`` names (at its key with ``at_key``)."""
        _, span, key_span = self.walk(path)
        if at_key and key_span is not None:
            span = key_span
        return Problem(self.source, span.line, span.column, message)

    def problem_in_text(self, path: Iterable[object], line: int, column: int, message: str) -> Problem:
        """A problem at ``line``, ``column`` of the string at ``path`` (1, 1 = its start).

        Exact for plain scalars, block scalars, quoted scalars without escapes
        and JSON strings without escapes; anywhere else the string's start.
        """
        node, span, _ = self.walk(path)
        if isinstance(node, str):
            index = self._index_in_text(node, span, line, column)
            if index is not None:
                found_line, found_column = self._position(span, index)
                return Problem(self.source, found_line, found_column, message)
        return Problem(self.source, span.line, span.column, message)

    def _index_in_text(self, value: str, span: Span, line: int, column: int) -> int | None:
        if span.style is None:
            return None
        lines = value.split("\n")
        if not 1 <= line <= len(lines) or column < 1:
            return None
        offset = sum(len(text) + 1 for text in lines[: line - 1]) + column - 1
        raw_start, raw = self._raw(span)
        if raw is None:
            return None
        return _align(value, raw, min(offset, len(value)), raw_start)

    def _raw(self, span: Span) -> tuple[int, str | None]:
        """Where the scalar's own text starts, and that text (None when it cannot be aligned)."""
        properties = _PROPERTIES.match(self.text, span.start, span.end)
        start = properties.end() if properties else span.start
        raw = self.text[start : span.end]
        span = span._replace(start=start)
        if span.style in ("'", '"'):
            escaped = "''" if span.style == "'" else "\\"
            if len(raw) < 2 or escaped in raw[1:-1]:
                return 0, None
            return span.start + 1, raw[1:-1]
        if span.style in ("|", ">"):
            first_break = _BREAKS["yaml"].search(raw)
            if first_break is None:
                return 0, None
            return span.start + first_break.end(), raw[first_break.end() :]
        return span.start, raw

    def _position(self, span: Span, index: int) -> tuple[int, int]:
        breaks = list(_BREAKS[self.syntax].finditer(self.text, span.start, index))
        if not breaks:
            return span.line, span.column + index - span.start
        return span.line + len(breaks), index - breaks[-1].end() + 1


def _index_in(part: int, table: object) -> bool:
    return isinstance(table, tuple) and not isinstance(part, bool) and 0 <= part < len(table)


def _align(value: str, raw: str, offset: int, raw_start: int) -> int | None:
    """The text index of ``value[offset]``, matching non-blank characters in order."""
    raw_positions = [i for i, ch in enumerate(raw) if not ch.isspace()]
    value_positions = [i for i, ch in enumerate(value) if not ch.isspace()]
    if len(raw_positions) != len(value_positions):
        return None
    if any(raw[r] != value[v] for r, v in zip(raw_positions, value_positions, strict=True)):
        return None
    before = [k for k, v in enumerate(value_positions) if v <= offset]
    if not before:
        return raw_start + (raw_positions[0] if raw_positions else 0)
    k = before[-1]
    return raw_start + raw_positions[k] + (offset - value_positions[k])


SubProblem = tuple[Path, str, int | None, int | None]


def custom_error(message: str, problems: Sequence[SubProblem] = ()) -> PydanticCustomError:
    """A pydantic error for a validator, with sub-problems below the field.

    Args:
        message: the message when no sub-problem is given.
        problems: ``(sub_path, message, line, column)`` tuples: the path below
            the validated field, and optionally a 1-based position inside the
            string found there (for a syntax error in a notation string).
    """
    return PydanticCustomError(SBL_ERROR, "{message}", {"message": message, "problems": tuple(problems)})


def format_path(path: Iterable[object]) -> str:
    """``rules[0].when.and[1]`` for the path ``("rules", 0, "when", "and", 1)``."""
    text = ""
    for part in path:
        if isinstance(part, int):
            text += f"[{part}]"
        elif part != "[key]":
            text += f".{part}" if text else str(part)
    return text


def _type_name(value: object) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return f"boolean {str(value).lower()}"
    if isinstance(value, (int, float)):
        return f"number {value!r}"
    if isinstance(value, str):
        shown = value if len(value) <= 40 else value[:37] + "..."
        return f"string {shown!r}"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, (tuple, list)):
        return "a list"
    return type(value).__name__


_EXPECTED = {
    "string_type": "a string",
    "int_type": "an integer",
    "bool_type": "true or false",
    "float_type": "a number",
    "tuple_type": "a list",
    "list_type": "a list",
    "dict_type": "a mapping",
    "model_type": "a mapping",
    "model_attributes_type": "a mapping",
    "none_required": "null",
}


def _fields_of(model: type[BaseModel] | None) -> list[str]:
    return list(model.model_fields) if model is not None else []


def _model_at(model: type[BaseModel], path: Path) -> type[BaseModel] | None:
    """The pydantic model that validates the mapping at ``path``, for suggestions.

    Indices and mapping keys that are not field names (a feature name) keep
    the model their container's items are validated with.
    """
    current: type[BaseModel] | None = model
    for part in path:
        if current is not None and isinstance(part, str) and part in current.model_fields:
            current = _inner_model(current.model_fields[part].annotation)
    return current


def _inner_model(annotation: object) -> type[BaseModel] | None:
    stack = [annotation]
    while stack:
        item = stack.pop()
        if isinstance(item, type) and issubclass(item, BaseModel):
            return item
        stack.extend(getattr(item, "__args__", ()))
    return None


def _sub_problems(locator: Locator, loc: Path, error: Any) -> list[Problem]:
    """The problems of a :func:`custom_error`, each at its own place below ``loc``."""
    subs = error.get("ctx", {}).get("problems") or ()
    if not subs:
        return [locator.problem(loc, _prefixed(format_path(loc), error["msg"]))]
    found = []
    for sub_path, message, line, column in subs:
        path = loc + tuple(sub_path)
        text = _prefixed(format_path(path), message)
        if line is None or column is None:
            found.append(locator.problem(path, text))
        else:
            found.append(locator.problem_in_text(path, line, column, text))
    return found


def _messages(model: type[BaseModel], locator: Locator, error: Any) -> list[Problem]:
    """The located problems of one pydantic error, in sbl's words."""
    loc: Path = tuple(error["loc"])
    kind = error["type"]
    where = format_path(loc)
    if kind == SBL_ERROR:
        return _sub_problems(locator, loc, error)
    if kind == "missing" and isinstance(loc[-1], int):
        return [locator.problem(loc, _prefixed(format_path(loc[:-1]), f"too few items: item {loc[-1]} is missing"))]
    if kind == "missing":
        return [locator.problem(loc, _prefixed(format_path(loc[:-1]), f"missing field {loc[-1]!r}"))]
    if kind == "extra_forbidden":
        name = str(loc[-1])
        known = _fields_of(_model_at(model, loc[:-1]))
        close = difflib.get_close_matches(name, known, n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else f" (expected one of: {', '.join(known)})" if known else ""
        return [locator.problem(loc, f"unknown field {name!r}{hint}", at_key=True)]
    node, _, _ = locator.walk(loc)
    if kind in _EXPECTED:
        return [locator.problem(loc, _prefixed(where, f"expected {_EXPECTED[kind]}, not {_type_name(node)}"))]
    if kind == "finite_number":
        return [locator.problem(loc, _prefixed(where, f"must be a finite number, not {node!r}"))]
    return [locator.problem(loc, _prefixed(where, _sentence(error["msg"])))]


def _prefixed(where: str, message: str) -> str:
    return f"{where}: {message}" if where else message


def _sentence(message: str) -> str:
    return message[:1].lower() + message[1:]


def validate_located(model: type[M], data: object, locator: Locator) -> M:
    """Validate ``data`` with ``model``; every problem located in the file.

    Problems the reader collected on its way (duplicate keys) are reported
    together with the validation errors, in file order.

    Raises:
        ModelFileError: one or more problems, each ``FILE:LINE:COL: message``.
    """
    problems = list(locator.problems)
    result: M | None = None
    try:
        result = model.model_validate(data)
    except ValidationError as error:
        for item in error.errors(include_url=False):
            problems.extend(_messages(model, locator, item))
    if problems or result is None:
        raise ModelFileError(sorted(set(problems), key=lambda p: (p.line, p.column, p.message)))
    return result


def load_located(
    text: str, source: str = "<string>", *, syntax: Literal["yaml", "json"] = "yaml"
) -> tuple[object, Locator]:
    """Read ``text`` as YAML (safely) or JSON into plain data and its :class:`Locator`.

    Raises:
        ModelFileError: a syntax error, an empty document, a refused construct
            (a tag, an alias bomb, nesting beyond the limit), located.
    """
    if syntax == "json":
        from .jsonsafe import compose_json

        return compose_json(text, source)
    from .yamlsafe import compose_yaml

    return compose_yaml(text, source)
