"""The syntax layer of the notation: Lark LALR, raw trees and located syntax errors.

The grammar (``grammar.lark``) is parsed with Lark's LALR parser and an
inline transformer: each reduction builds a small *raw* node (a tuple that
keeps the tokens, so later checks can point at a line and column). Raw trees
say nothing about the meaning yet; :mod:`sbl_rules.notation.parser` turns
them into clauses, rules and observations. Both the LALR stack and every
walk here are iterative, so deeply nested input never meets Python's
recursion limit, and :func:`check_nesting` refuses input nested beyond
:data:`~sbl_rules.ast.MAX_DEPTH` before Lark sees it.

Raw nodes:

* ``("atom", open, name, op, value_or_None, close)`` with Lark tokens;
* ``("not", child, not_token)``, ``("and", children, first_and_token)``,
  ``("or", children, first_or_token)``, ``("const", token)``;
* ``("rule", label_or_None, conditions, action_token, predictions)`` where
  the label is a :class:`Label` and the predictions are a clause's raw node
  or ``("branches", [("branch", clause, count_token)])``;
* ``("observation", open_token, [("entry", name_token, [value_tokens])])``;
* ``("instance", id_token, before, after)``.
"""

from __future__ import annotations

import functools
import re
from pathlib import Path
from typing import Any, NamedTuple

from lark import Lark, Token, Transformer
from lark.exceptions import UnexpectedCharacters, UnexpectedInput, UnexpectedToken

from ..ast import MAX_DEPTH
from ..errors import NotationError, Problem

__all__ = ["Label", "check_nesting", "depth_message", "located", "parse_raw", "position"]

_GRAMMAR = Path(__file__).with_name("grammar.lark")

_DISPLAY = {
    "LPAR": "'('",
    "RPAR": "')'",
    "LSQB": "'['",
    "RSQB": "']'",
    "LBRACE": "'{'",
    "RBRACE": "'}'",
    "COMMA": "','",
    "COLON": "':'",
    "TILDE": "'~'",
    "BAR": "'|'",
    "ARROW": "'→'",
    "INSTANCE": "@instance",
    "AND": "AND",
    "OR": "OR",
    "NOT": "NOT",
    "TRUE": "TRUE",
    "FALSE": "FALSE",
    "RULE": "Rule",
    "ABSTRACT": "Abstract",
    "FROM": "from",
    "BEFORE": "before",
    "AFTER": "after",
    "NAME": "a name",
    "FLAG": "a flag",
    "RULE_ID": "a rule id",
    "OP": "an operator",
    "VALUE": "a number",
    "$END": "end of input",
}


class Label(NamedTuple):
    """The tokens of a rule label ``[Abstract] Rule ID [~ ID] [from ID, ...] [[flag, ...]]:``."""

    start: Token
    abstract: Token | None
    rule_id: Token
    tilde: Token | None
    complement: Token | None
    from_: Token | None
    sources: tuple[Token, ...]
    flags: tuple[Token, ...]


class _Raw(Transformer):
    """Reduction callbacks: build raw nodes, keep the tokens."""

    def clause_text(self, children: list[Any]) -> Any:
        return children[0]

    def observation_text(self, children: list[Any]) -> Any:
        return children[0]

    def rule_text(self, children: list[Any]) -> tuple:
        label, conditions, _arrow, action, _arrow2, predictions = children
        return ("rule", label, conditions, action, predictions)

    def branches(self, children: list[Any]) -> tuple:
        return ("branches", children[::2])

    def branch(self, children: list[Any]) -> tuple:
        clause, _open, count, _close = children
        return ("branch", clause, count)

    def instance_text(self, children: list[Any]) -> tuple:
        _kw, rule_id, _before, before, _after, after = children
        return ("instance", rule_id, before, after)

    def label(self, children: list[Any]) -> Label:
        tokens = [c for c in children if c is not None]
        abstract = tokens[0] if tokens[0].type == "ABSTRACT" else None
        ids = iter(tokens[1:] if abstract is not None else tokens)
        next(ids)
        rule_id = next(ids)
        tilde = complement = from_ = None
        sources: list[Token] = []
        flags: list[Token] = []
        for token in ids:
            if token.type == "TILDE":
                tilde = token
                complement = next(ids)
            elif token.type == "FROM":
                from_ = token
            elif token.type == "RULE_ID":
                sources.append(token)
            elif token.type == "FLAG":
                flags.append(token)
        return Label(tokens[0], abstract, rule_id, tilde, complement, from_, tuple(sources), tuple(flags))

    def disjunction(self, children: list[Any]) -> tuple:
        return ("or", children[::2], children[1])

    def conjunction(self, children: list[Any]) -> tuple:
        return ("and", children[::2], children[1])

    def negation(self, children: list[Any]) -> tuple:
        return ("not", children[1], children[0])

    def group(self, children: list[Any]) -> Any:
        return children[1]

    def constant(self, children: list[Any]) -> tuple:
        return ("const", children[0])

    def atom(self, children: list[Any]) -> tuple:
        open_, name, _comma, op, _comma2, value, close = children
        return ("atom", open_, name, op, value, close)

    def observation(self, children: list[Any]) -> tuple:
        return ("observation", children[0], [c for c in children[1:-1] if isinstance(c, tuple)])

    def entry(self, children: list[Any]) -> tuple:
        return ("entry", children[0], children[2:])


@functools.cache
def _lark() -> Lark:
    return Lark(
        _GRAMMAR.read_text(encoding="utf-8"),
        parser="lalr",
        lexer="contextual",
        start=["clause_text", "rule_text", "observation_text", "instance_text"],
        transformer=_Raw(),
        maybe_placeholders=True,
    )


def position(text: str, offset: int) -> tuple[int, int]:
    """The 1-based (line, column) of character ``offset`` in ``text``."""
    line = text.count("\n", 0, offset) + 1
    column = offset - (text.rfind("\n", 0, offset) + 1) + 1
    return line, column


def located(source: str, token: Token, message: str) -> Problem:
    """A problem at ``token``'s position."""
    return Problem(source, token.line or 1, token.column or 1, message)


def depth_message() -> str:
    """The message for input nested too deep; it names the limit."""
    return f"clause nested deeper than the limit of {MAX_DEPTH} levels (sbl_rules.ast.MAX_DEPTH)"


_NESTING = re.compile(r"[(\[]|[)\]]|¬|[A-Za-z0-9_]+")


def check_nesting(text: str, source: str) -> Problem | None:
    """A problem if ``text`` nests brackets and ``NOT`` beyond :data:`MAX_DEPTH`.

    Every open bracket adds a level until it closes; every ``NOT`` adds one
    until its operand ends. This runs before Lark, so absurdly deep input is
    refused after one linear scan rather than parsed first.
    """
    depth = 0
    pending: list[int] = []
    for match in _NESTING.finditer(text):
        token = match.group()
        if token in "([":
            depth += 1
        elif token in ")]":
            depth = max(depth - 1, 0)
            while pending and pending[-1] >= depth:
                pending.pop()
            continue
        elif token == "¬" or token.upper() == "NOT":
            pending.append(depth)
        else:
            while pending and pending[-1] >= depth:
                pending.pop()
            continue
        if depth + len(pending) > MAX_DEPTH:
            line, column = position(text, match.start())
            return Problem(source, line, column, depth_message())
    return None


def _expected(names: set[str] | frozenset[str]) -> str:
    shown = sorted({_DISPLAY.get(name, name) for name in names})
    if len(shown) == 1:
        return f"expected {shown[0]}"
    return "expected one of: " + ", ".join(shown)


def _end_position(text: str) -> tuple[int, int]:
    return position(text, len(text.rstrip()))


def _syntax_problem(text: str, source: str, error: UnexpectedInput) -> Problem:
    if isinstance(error, UnexpectedToken):
        expected = _expected(error.accepts or error.expected)
        if error.token.type == "$END":
            line, column = _end_position(text)
            return Problem(source, line, column, f"unexpected end of input: {expected}")
        token = error.token
        return Problem(source, token.line or 1, token.column or 1, f"unexpected {token.value!r}: {expected}")
    if isinstance(error, UnexpectedCharacters):
        offset = error.pos_in_stream or 0
        char = text[offset] if offset < len(text) else ""
        return Problem(source, error.line, error.column, f"unexpected character {char!r}: {_expected(error.allowed)}")
    line, column = _end_position(text)
    return Problem(source, line, column, f"syntax error: {error}")


def parse_raw(text: str, start: str, source: str) -> Any:
    """Parse ``text`` from the grammar's ``start`` symbol into a raw tree.

    Raises:
        NotationError: a syntax error, or nesting beyond the depth limit,
            located relative to ``text`` (line 1, column 1 is its start).
        TypeError: ``text`` is not a string.
    """
    if not isinstance(text, str):
        raise TypeError(f"the notation is text (str), not {type(text).__name__}; decode bytes as UTF-8 first")
    deep = check_nesting(text, source)
    if deep is not None:
        raise NotationError([deep])
    try:
        return _lark().parse(text, start=start)
    except UnexpectedInput as error:
        raise NotationError([_syntax_problem(text, source, error)]) from None
