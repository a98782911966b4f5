"""Clauses in files: notation strings, or a structured form, read iteratively.

A clause field (``when``, ``then``) holds one of:

* a notation string, ``(RedWall, %, 0) AND NOT (WhiteFloor, %, 0)``;
* ``true`` or ``false`` (the clauses ``TRUE`` and ``FALSE``);
* ``{and: [c, ...]}``, ``{or: [c, ...]}`` or ``{not: c}``, where each ``c``
  is again any of these forms;
* an atom ``{feature: RedWall, op: "%", value: 0}``: ``value`` defaults to
  ``0`` in a condition and to none (compare with the value before the
  action) in a prediction.

Files are always written with notation strings (:func:`clause_to_data`); the
structured form is for authors and generators. Reading walks the structure
with an explicit stack, so any nesting the reader accepts is safe, and
collects every problem with its path below the field.
"""

from __future__ import annotations

import math
from typing import Any

from ..ast import FALSE, TRUE, And, Clause, Condition, Constant, Kind, Not, Or, Prediction
from ..errors import ClauseDepthError, ClauseKindError, ModelError, NotationError, SblError
from ..ops import Op, parse_op

__all__ = ["ClauseDataError", "clause_from_data", "clause_json_schema", "clause_to_data", "operator_symbols"]

_ATOM_KEYS = frozenset({"feature", "op", "value"})
_JUNCTIONS = {"and": And, "or": Or}
_FORMS = "a notation string, true, false, {and: [...]}, {or: [...]}, {not: ...} or {feature: F, op: OP, value: V}"

SubProblem = tuple[tuple[str | int, ...], str, int | None, int | None]
_Path = tuple[Any, ...]


class ClauseDataError(SblError, ValueError):
    """Problems in a clause field: ``(path below the field, message, line, column)`` each."""

    def __init__(self, problems: list[SubProblem]) -> None:
        self.problems = tuple(problems)
        super().__init__("; ".join(message for _, message, _, _ in self.problems))


def operator_symbols() -> list[str]:
    """Every spelling of an operator a file may use: the canonical symbols, then the aliases."""
    symbols = [op.value for op in Op]
    aliases = {"<=": "≤", ">=": "≥", "!=": "≠", "=": "=="}
    for op in Op:
        for canonical, alias in aliases.items():
            relation = op.relation
            if relation == canonical:
                symbols.append(op.value[: len(op.value) - len(relation)] + alias)
    return symbols


def _number(value: object) -> bool:
    return not isinstance(value, bool) and isinstance(value, (int, float)) and math.isfinite(value)


def _what(value: object) -> str:
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, (tuple, list)):
        return "a list"
    if value is None:
        return "null"
    return f"{type(value).__name__} {value!r}"


class _Frame:
    __slots__ = ("build", "done", "items", "path")

    def __init__(self, path: _Path, build: Any, items: tuple[Any, ...]) -> None:
        self.path, self.build, self.items = path, build, items
        self.done: list[Clause | None] = []


def clause_from_data(data: object, kind: Kind) -> Clause:
    """The clause written as ``data`` in a file (any form above), of ``kind``.

    Raises:
        ClauseDataError: every problem, each with its path below the field.
    """
    problems: list[SubProblem] = []
    frames: list[_Frame] = []
    pending: list[tuple[object, _Path]] = [(data, ())]
    result: Clause | None = None
    while pending:
        node, path = pending.pop()
        leaf = _leaf(node, path, kind, problems)
        if isinstance(leaf, _Frame) and leaf.items:
            frames.append(leaf)
            pending.append((leaf.items[0], _child_path(leaf, 0)))
            continue
        value = _build(leaf, problems) if isinstance(leaf, _Frame) else leaf
        while frames:
            top = frames[-1]
            top.done.append(value)
            if len(top.done) < len(top.items):
                pending.append((top.items[len(top.done)], _child_path(top, len(top.done))))
                break
            value = _build(frames.pop(), problems)
        else:
            result = value
    if problems or result is None:
        flat = [(_flat(path), message, line, column) for path, message, line, column in problems]
        raise ClauseDataError(flat or [((), "not a clause", None, None)])
    return result


def _child_path(frame: _Frame, index: int) -> _Path:
    return frame.path if frame.build is Not else (frame.path, index)


def _at(path: _Path, part: str | int) -> _Path:
    return (path, part)


def _flat(path: _Path) -> tuple[str | int, ...]:
    """The path as a tuple: paths are kept as ``(parent, part)`` links, which costs O(1) a level."""
    parts: list[str | int] = []
    while path:
        path, part = path  # type: ignore[misc]
        parts.append(part)
    return tuple(reversed(parts))


def _build(frame: _Frame, problems: list[SubProblem]) -> Clause | None:
    if any(child is None for child in frame.done):
        return None
    try:
        return frame.build(*frame.done)  # type: ignore[no-any-return]
    except (ClauseDepthError, ClauseKindError) as error:
        problems.append((frame.path, str(error), None, None))
        return None


def _leaf(node: object, path: _Path, kind: Kind, problems: list[SubProblem]) -> Clause | _Frame | None:
    """The clause of a leaf form, or a frame for a compound one, or None after a problem."""
    if isinstance(node, bool):
        return TRUE if node else FALSE
    if isinstance(node, Clause):
        if node.kind not in (None, kind):
            problems.append((path, f"expected a {kind} clause, not a {node.kind} clause", None, None))
            return None
        return node
    if isinstance(node, str):
        return _notation(node, path, kind, problems)
    if not isinstance(node, dict):
        problems.append((path, f"expected a clause ({_FORMS}), not {_what(node)}", None, None))
        return None
    keys = set(node)
    if len(keys) == 1 and keys <= {"and", "or", "not"}:
        (word,) = keys
        inner = node[word]
        if word == "not":
            return _Frame(_at(path, "not"), Not, (inner,))
        if not isinstance(inner, (tuple, list)):
            problems.append((_at(path, word), f"{word} takes a list of clauses, not {_what(inner)}", None, None))
            return None
        return _Frame(_at(path, word), _JUNCTIONS[word], tuple(inner))
    if "feature" in keys or "op" in keys or keys <= _ATOM_KEYS:
        return _atom(node, path, kind, problems)
    unknown = sorted(keys - {"and", "or", "not"}) or sorted(keys)
    problems.append(
        (_at(_at(path, unknown[0]), "[key]"), f"unknown clause key {unknown[0]!r}: a clause is {_FORMS}", None, None)
    )
    return None


def _notation(text: str, path: _Path, kind: Kind, problems: list[SubProblem]) -> Clause | None:
    from ..notation import parse_clause

    try:
        return parse_clause(text, kind=kind)
    except NotationError as error:
        problems.extend((path, p.message, p.line, p.column) for p in error.problems)
    except SblError as error:
        problems.append((path, str(error), None, None))
    return None


def _atom(node: dict[str, Any], path: _Path, kind: Kind, problems: list[SubProblem]) -> Clause | None:
    count = len(problems)
    for key in sorted(set(node) - _ATOM_KEYS):
        problems.append(
            (_at(_at(path, key), "[key]"), f"unknown atom key {key!r}: an atom has feature, op and value", None, None)
        )
    for key in ("feature", "op"):
        if key not in node:
            problems.append((path, f"an atom needs {key!r}", None, None))
    feature, op, value = node.get("feature"), node.get("op"), node.get("value")
    if "feature" in node and not isinstance(feature, str):
        problems.append((_at(path, "feature"), f"a feature name is a string, not {_what(feature)}", None, None))
    if "op" in node and not isinstance(op, str):
        problems.append((_at(path, "op"), f"an operator is a string such as '%' or 'x<', not {_what(op)}", None, None))
    if "value" in node and not (_number(value) or (value is None and kind == "prediction")):
        problems.append((_at(path, "value"), f"a comparison value is a finite number, not {_what(value)}", None, None))
    if len(problems) > count:
        return None
    try:
        operator = parse_op(op)  # type: ignore[arg-type]
    except ValueError:
        problems.append((_at(path, "op"), f"unknown operator {op!r}", None, None))
        return None
    try:
        if kind == "condition":
            return Condition(feature, operator, 0 if value is None else value)  # type: ignore[arg-type]
        return Prediction(feature, operator, value)  # type: ignore[arg-type]
    except ModelError as error:
        problems.append((_at(path, "feature"), str(error), None, None))
        return None


def clause_to_data(clause: Clause) -> str | bool:
    """What a file holds for ``clause``: its canonical notation, ``true`` or ``false``."""
    if isinstance(clause, Constant):
        return clause.truth
    from ..notation import format_clause

    return format_clause(clause)


def clause_json_schema(kind: Kind) -> dict[str, Any]:
    """The JSON Schema of a clause field of ``kind`` (recursive through ``$defs``)."""
    name = "ConditionClause" if kind == "condition" else "PredictionClause"
    ref = {"$ref": f"#/$defs/{name}"}
    value: dict[str, Any] = {"type": "number"} if kind == "condition" else {"type": ["number", "null"]}
    example = "(RedWall, %, 0) AND (WhiteFloor, %, 0)" if kind == "condition" else "(RedWall, >) OR (WhiteFloor, ~)"
    return {
        "title": name,
        "description": f"A {kind} clause: notation such as {example!r}, true, false, or the structured form.",
        "anyOf": [
            {"type": "string", "description": "The clause in the paper's notation."},
            {"type": "boolean", "description": "true is TRUE, false is FALSE."},
            _one_key("and", {"type": "array", "items": ref}),
            _one_key("or", {"type": "array", "items": ref}),
            _one_key("not", ref),
            {
                "type": "object",
                "description": "An atom: (feature, op, value).",
                "properties": {
                    "feature": {"type": "string", "pattern": "^[A-Za-z_][A-Za-z0-9_]*$"},
                    "op": {"enum": operator_symbols()},
                    "value": value,
                },
                "required": ["feature", "op"],
                "additionalProperties": False,
            },
        ],
    }


def _one_key(word: str, schema: dict[str, Any]) -> dict[str, Any]:
    return {"type": "object", "properties": {word: schema}, "required": [word], "additionalProperties": False}
