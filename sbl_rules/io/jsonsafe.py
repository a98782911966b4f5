"""Located JSON reading: strict RFC 8259 JSON, every node's position, no recursion.

A small iterative parser (strings are decoded by the standard library's
scanner) that records a :class:`~.located.Span` for every value, reports
duplicate keys, refuses ``NaN`` and ``Infinity`` (not JSON) and nesting beyond
:data:`MAX_JSON_NESTING` levels, and never recurses, so any depth up to the
limit costs linear time. Arrays are read as tuples.
"""

from __future__ import annotations

import json
import re
from bisect import bisect_right
from json.decoder import scanstring  # type: ignore[attr-defined]
from typing import Any

from ..errors import ModelFileError, Problem
from .located import Locator, Span

__all__ = ["MAX_JSON_NESTING", "compose_json"]

MAX_JSON_NESTING = 50_000
"""The deepest nesting of JSON objects and arrays accepted.

Enough for a structured clause nested to :data:`sbl_rules.ast.MAX_DEPTH`
(``{"and": [...]}`` takes two levels a clause level), so the clause limit is
the one a user meets.
"""

_WS = re.compile(r"[ \t\n\r]*")
_NUMBER = re.compile(r"-?(?:0|[1-9][0-9]*)(\.[0-9]+)?([eE][-+]?[0-9]+)?")
_LITERALS = {"true": True, "false": False, "null": None}
_NOT_JSON = ("NaN", "Infinity", "-Infinity")
_BREAK = re.compile(r"\r\n|[\n\r]")


class _Failure(Exception):
    def __init__(self, index: int, message: str) -> None:
        super().__init__(message)
        self.index, self.message = index, message


class _Lines:
    """Line and column of a character offset (lines end at LF, CR LF or CR)."""

    def __init__(self, text: str) -> None:
        self.starts = [0] + [m.end() for m in _BREAK.finditer(text)]

    def position(self, index: int) -> tuple[int, int]:
        line = bisect_right(self.starts, index)
        return line, index - self.starts[line - 1] + 1


class _Container:
    __slots__ = ("index", "is_object", "items", "key", "key_span", "spans")

    def __init__(self, is_object: bool, index: int) -> None:
        self.is_object, self.index = is_object, index
        self.items: Any = {} if is_object else []
        self.spans: Any = {} if is_object else []
        self.key: str | None = None
        self.key_span: Span | None = None


class _Parser:
    def __init__(self, text: str, source: str) -> None:
        self.text, self.source = text, source
        self.lines = _Lines(text)
        self.children: dict[int, Any] = {}
        self.problems: list[Problem] = []

    def span(self, start: int, end: int, style: str | None = None) -> Span:
        line, column = self.lines.position(start)
        return Span(line, column, start, end, style)

    def skip(self, index: int) -> int:
        return _WS.match(self.text, index).end()  # type: ignore[union-attr]

    def scalar(self, index: int) -> tuple[object, int]:
        text = self.text
        char = text[index]
        if char == '"':
            return self.string(index)
        for word, literal in _LITERALS.items():
            if text.startswith(word, index):
                return literal, index + len(word)
        for word in _NOT_JSON:
            if text.startswith(word, index):
                raise _Failure(index, f"{word} is not a JSON value (JSON has no NaN or infinity)")
        match = _NUMBER.match(text, index)
        if match is None or match.end() == index:
            raise _Failure(index, f"expected a JSON value, found {_shown(text, index)}")
        number = match.group()
        value: object
        try:
            value = float(number) if match.group(1) or match.group(2) else int(number)
        except ValueError as error:
            raise _Failure(index, f"cannot read the number: {error}") from None
        return value, match.end()

    def string(self, index: int) -> tuple[str, int]:
        try:
            return scanstring(self.text, index + 1, True)  # type: ignore[no-any-return]
        except json.JSONDecodeError as error:
            raise _Failure(error.pos, f"JSON syntax error: {error.msg.lower()}") from None

    def parse(self) -> tuple[object, Span]:
        text = self.text
        stack: list[_Container] = []
        index = self.skip(0)
        if index >= len(text):
            raise _Failure(0, "the file is empty: no JSON value in it")
        while True:
            # A value starts here.
            char = text[index] if index < len(text) else ""
            if char in ("{", "["):
                if len(stack) >= MAX_JSON_NESTING:
                    raise _Failure(index, f"nested deeper than {MAX_JSON_NESTING} levels, the JSON limit")
                stack.append(_Container(char == "{", index))
                index = self.skip(index + 1)
                closer = "}" if char == "{" else "]"
                if index < len(text) and text[index] == closer:
                    value, span = self.close(stack.pop(), index + 1)
                    index = index + 1
                elif char == "{":
                    index = self.key(stack[-1], index)
                    continue
                else:
                    continue
            else:
                if not char:
                    raise _Failure(index, "unexpected end of the file: a value is missing")
                start = index
                value, index = self.scalar(index)
                span = self.span(start, index, '"' if char == '"' else "")
            # A value ended: attach it, then find what follows.
            while True:
                if not stack:
                    end = self.skip(index)
                    if end < len(text):
                        raise _Failure(end, f"extra data after the JSON value: {_shown(text, end)}")
                    return value, span
                self.attach(stack[-1], value, span)
                index = self.skip(index)
                top = stack[-1]
                closer = "}" if top.is_object else "]"
                char = text[index] if index < len(text) else ""
                if char == ",":
                    index = self.skip(index + 1)
                    if top.is_object:
                        index = self.key(top, index)
                    break
                if char == closer:
                    value, span = self.close(stack.pop(), index + 1)
                    index += 1
                    continue
                expected = "',' or '}'" if top.is_object else "',' or ']'"
                raise _Failure(index, f"expected {expected}, found {_shown(text, index)}")

    def key(self, container: _Container, index: int) -> int:
        text = self.text
        if index >= len(text) or text[index] != '"':
            raise _Failure(index, f"expected a string key in double quotes, found {_shown(text, index)}")
        key, end = self.string(index)
        container.key, container.key_span = key, self.span(index, end, '"')
        index = self.skip(end)
        if index >= len(text) or text[index] != ":":
            raise _Failure(index, f"expected ':' after the key, found {_shown(text, index)}")
        return self.skip(index + 1)

    def attach(self, container: _Container, value: object, span: Span) -> None:
        if not container.is_object:
            container.items.append(value)
            container.spans.append(span)
            return
        key, key_span = container.key, container.key_span
        assert key is not None and key_span is not None
        if key in container.items:
            first = container.spans[key][0]
            message = f"duplicate key {key!r} (first at line {first.line})"
            self.problems.append(Problem(self.source, key_span.line, key_span.column, message))
            return
        container.items[key] = value
        container.spans[key] = (key_span, span)

    def close(self, container: _Container, end: int) -> tuple[object, Span]:
        value: object
        if container.is_object:
            value = container.items
            self.children[id(value)] = container.spans
        else:
            value = tuple(container.items)
            self.children[id(value)] = tuple(container.spans)
        return value, self.span(container.index, end)


def _shown(text: str, index: int) -> str:
    if index >= len(text):
        return "the end of the file"
    return repr(text[index : index + 12].split("\n")[0])


def compose_json(text: str, source: str = "<string>") -> tuple[object, Locator]:
    """Read one JSON value into plain data and its :class:`~.located.Locator`.

    Raises:
        ModelFileError: a syntax error, a NUL or control character, ``NaN``,
            nesting beyond the limit; located.
    """
    if text.startswith("\ufeff"):
        text = text[1:]
    parser = _Parser(text, source)
    try:
        value, span = parser.parse()
    except _Failure as failure:
        line, column = parser.lines.position(min(failure.index, len(text)))
        message = failure.message
        if text[failure.index : failure.index + 1] == "\x00":
            message = "a NUL character (is this a binary file?): not allowed in a JSON file"
        raise ModelFileError([*parser.problems, Problem(source, line, column, message)]) from None
    return value, Locator(source, text, "json", value, span, parser.children, parser.problems)
