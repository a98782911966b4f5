"""Reading the notation: clauses, rules and observations from text.

The syntax is checked by :mod:`~sbl_rules.notation.syntax`; this module gives
the raw trees their meaning. Atoms are checked here (names, operators,
values), so several bad atoms on one line are reported together, each at its
own line and column. The kind of an atom comes from where it stands: on the
condition side ``(F, op, value)`` is a :class:`~sbl_rules.ast.Condition`, on
the prediction side ``(F, op)`` is a :class:`~sbl_rules.ast.Prediction` and
``(F, op, value)`` a prediction with a value (the paper's Rules 8 and 9).

>>> parse_rule("Rule 2: (RedWall, %, 0) → BACKWARD → (RedWall, <)").predictions
Prediction('RedWall', '<', None)
"""

from __future__ import annotations

import math
import re
from typing import Any, NamedTuple

from lark import Token

from ..ast import FALSE, TRUE, And, Clause, Condition, Kind, Not, Or, Prediction, check_name
from ..errors import ClauseDepthError, ModelError, NotationError, Problem
from ..model import Branch, Rule, check_rule_id
from ..observation import Observation
from ..ops import Op, parse_op
from .syntax import Label, depth_message, located, parse_raw

__all__ = [
    "RuleSite",
    "parse_clause",
    "parse_condition",
    "parse_instance",
    "parse_observation",
    "parse_prediction",
    "parse_rule",
    "parse_rule_site",
]

FLAGS = ("explore",)
"""The flags a rule label may carry in square brackets."""

_NUMBER = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?\Z")
_INTEGER = re.compile(r"[+-]?[0-9]+\Z")
_SYMBOLIC = re.compile(r"Value\d*\Z", re.IGNORECASE)
_OPERATORS = " ".join(op.value for op in Op)


class _Checker:
    """Turns raw nodes into values, collecting every problem it finds."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.problems: list[Problem] = []

    def fail(self, token: Token, message: str) -> None:
        self.problems.append(located(self.source, token, message))

    def raise_if_failed(self) -> None:
        if self.problems:
            raise NotationError(sorted(self.problems, key=lambda p: (p.line, p.column)))

    def name(self, token: Token, what: str = "feature") -> str | None:
        try:
            return check_name(token.value, what)
        except ModelError as error:
            self.fail(token, str(error))
            return None

    def rule_id(self, token: Token) -> str | None:
        try:
            return check_rule_id(token.value)
        except ModelError as error:
            self.fail(token, str(error))
            return None

    def number(self, token: Token) -> int | float | None:
        text = token.value
        if not _NUMBER.match(text):
            hint = ""
            if _SYMBOLIC.match(text):
                hint = " (replace the paper's symbolic thresholds such as Value2 by numbers)"
            elif text.lstrip("+-").lower() in ("nan", "inf", "infinity"):
                hint = " (values must be finite)"
            self.fail(token, f"expected a number, not {text!r}{hint}")
            return None
        try:
            value: int | float = int(text) if _INTEGER.match(text) else float(text)
        except ValueError:
            self.fail(token, f"number {text[:20]}... has too many digits")
            return None
        if isinstance(value, float) and not math.isfinite(value):
            self.fail(token, f"value {text!r} is out of range: values must be finite")
            return None
        return value

    def op(self, token: Token) -> Op | None:
        try:
            return parse_op(token.value)
        except ValueError:
            self.fail(token, f"unknown operator {token.value!r}: expected one of {_OPERATORS}")
            return None

    def atom(self, node: tuple, kind: Kind) -> Clause:
        _tag, _open, name_token, op_token, value_token, close = node
        name = self.name(name_token)
        op = self.op(op_token)
        value = None if value_token is None else self.number(value_token)
        if kind == "condition" and value_token is None:
            self.fail(
                close,
                f"a condition needs a value: write ({name_token.value}, {op_token.value}, 0); "
                "a two-element atom (feature, op) is a prediction",
            )
            return TRUE
        if name is None or op is None or (value_token is not None and value is None):
            return TRUE
        if kind == "condition":
            return Condition(name, op, value)  # type: ignore[arg-type]
        return Prediction(name, op, value)

    def clause(self, raw: Any, kind: Kind) -> Clause:
        """Build the clause of a raw tree, iteratively (post-order with a value stack)."""
        values: list[Clause] = []
        stack: list[tuple[Any, bool]] = [(raw, False)]
        while stack:
            node, expanded = stack.pop()
            tag = node[0]
            if tag == "atom":
                values.append(self.atom(node, kind))
            elif tag == "const":
                values.append(TRUE if node[1].type == "TRUE" else FALSE)
            elif not expanded:
                stack.append((node, True))
                children = (node[1],) if tag == "not" else node[1]
                stack.extend((child, False) for child in reversed(children))
            else:
                count = 1 if tag == "not" else len(node[1])
                args = values[-count:]
                del values[-count:]
                try:
                    values.append(Not(args[0]) if tag == "not" else (And if tag == "and" else Or)(*args))
                except ClauseDepthError:
                    self.fail(node[2], depth_message())
                    self.raise_if_failed()
        return values[0]

    def observation(self, raw: tuple) -> Observation | None:
        _tag, open_, entries = raw
        features: dict[str, tuple] = {}
        sensors: dict[str, int | float] = {}
        for _entry, name_token, value_tokens in entries:
            name = self.name(name_token)
            numbers = [self.number(token) for token in value_tokens]
            if name is None or None in numbers:
                continue
            if name in features or name in sensors:
                self.fail(name_token, f"{name} is listed twice in one observation")
            elif len(numbers) == 3 and numbers[0] < 0:  # type: ignore[operator]
                self.fail(value_tokens[0], f"feature {name}: size must not be negative")
            elif len(numbers) == 3:
                features[name] = tuple(numbers)
            elif len(numbers) == 1:
                sensors[name] = numbers[0]  # type: ignore[assignment]
            else:
                self.fail(
                    name_token,
                    f"{name}: expected 'size x y' for a feature or one reading for a sensor, "
                    f"got {len(numbers)} numbers",
                )
        try:
            return Observation(features, sensors)
        except ModelError as error:
            self.fail(open_, str(error))
            return None


def _has_bare_atom(raw: Any) -> bool:
    stack = [raw]
    while stack:
        node = stack.pop()
        tag = node[0]
        if tag == "atom":
            if node[4] is None:
                return True
        elif tag == "not":
            stack.append(node[1])
        elif tag in ("and", "or"):
            stack.extend(node[1])
    return False


def parse_clause(text: str, *, kind: Kind | None = None, source: str = "<string>") -> Clause:
    """Parse a clause such as ``(RedWall, %, 0) AND NOT (WhiteFloor, %, 0)``.

    Args:
        text: the clause; line 1, column 1 of every problem is its start.
        kind: ``"condition"``, ``"prediction"``, or ``None`` to infer it: a
            clause with a two-element atom ``(F, op)`` is a prediction clause
            (its three-element atoms are predictions with a value), any other
            is a condition clause.
        source: the file name shown in problems.

    Raises:
        NotationError: a syntax error, a bad name, operator or value, or
            nesting beyond the depth limit; each problem is located.
    """
    if kind not in (None, "condition", "prediction"):
        raise ValueError(f"kind must be 'condition', 'prediction' or None, not {kind!r}")
    raw = parse_raw(text, "clause_text", source)
    if kind is None:
        kind = "prediction" if _has_bare_atom(raw) else "condition"
    checker = _Checker(source)
    clause = checker.clause(raw, kind)
    checker.raise_if_failed()
    return clause


def parse_condition(text: str, *, source: str = "<string>") -> Clause:
    """Parse a condition clause: every atom is ``(feature, op, value)``."""
    return parse_clause(text, kind="condition", source=source)


def parse_prediction(text: str, *, source: str = "<string>") -> Clause:
    """Parse a prediction clause: atoms ``(feature, op)`` or ``(feature, op, value)``."""
    return parse_clause(text, kind="prediction", source=source)


class RuleSite(NamedTuple):
    """A parsed rule with where its parts stand, for locating model problems.

    Attributes:
        rule: the rule (its id is the default id when it has no label).
        labelled: whether the text carried a ``Rule N:`` label.
        where: field name (``label``, ``id``, ``action``, ``complement``,
            ``sources``) to the token of that field; ``label`` is the label's
            first token and ``sources`` the first source.
        sources: the tokens of the abstract rule's sources, in order.
    """

    rule: Rule
    labelled: bool
    where: dict[str, Token]
    sources: tuple[Token, ...]


def _label_fields(checker: _Checker, label: Label) -> dict[str, Any]:
    fields: dict[str, Any] = {"id": checker.rule_id(label.rule_id), "abstract": label.abstract is not None}
    if label.complement is not None:
        complement = checker.rule_id(label.complement)
        if label.abstract is not None:
            checker.fail(label.tilde, "an abstract rule has no complement")  # type: ignore[arg-type]
        elif complement is not None and complement == fields["id"]:
            checker.fail(label.complement, f"rule {complement} cannot be its own complement")
        fields["complement"] = complement
    if label.from_ is not None and label.abstract is None:
        checker.fail(label.from_, "only an abstract rule has sources: write 'Abstract Rule ... from ...'")
    fields["sources"] = tuple(checker.rule_id(token) for token in label.sources)
    explore = False
    for token in label.flags:
        flag = token.value.lower()
        if flag not in FLAGS:
            checker.fail(token, f"unknown flag {token.value!r}: expected one of {', '.join(FLAGS)}")
        elif explore:
            checker.fail(token, f"flag {flag} is given twice")
        else:
            explore = True
    fields["explore"] = explore
    return fields


def parse_rule_site(text: str, *, source: str = "<string>", default_id: str | None = None) -> RuleSite:
    """Parse one rule line and keep the positions of its parts (see :func:`parse_rule`)."""
    raw = parse_raw(text, "rule_text", source)
    _tag, label, raw_conditions, action_token, raw_predictions = raw
    checker = _Checker(source)
    fields: dict[str, Any] = {"id": default_id or "1"}
    where: dict[str, Token] = {"action": action_token}
    sources: tuple[Token, ...] = ()
    if label is not None:
        fields = _label_fields(checker, label)
        where.update(id=label.rule_id, label=label.start)
        if label.complement is not None:
            where["complement"] = label.complement
        if label.sources:
            where["sources"] = label.sources[0]
            sources = label.sources
    action = checker.name(action_token, "action")
    conditions = checker.clause(raw_conditions, "condition")
    if raw_predictions[0] == "branches":
        fields["branches"] = _branches(checker, raw_predictions[1])
        predictions = Or(*(branch.prediction for branch in fields["branches"]))
    else:
        predictions = checker.clause(raw_predictions, "prediction")
    checker.raise_if_failed()
    try:
        rule = Rule(conditions=conditions, action=action, predictions=predictions, **fields)  # type: ignore[arg-type]
    except ModelError as error:
        anchor = label.start if label is not None else action_token
        raise NotationError([located(source, anchor, str(error))]) from None
    return RuleSite(rule, label is not None, where, sources)


def _branches(checker: _Checker, raw: list[tuple]) -> tuple[Branch, ...]:
    """The branches ``P1 [7] | P2 [3]`` of a probabilistic rule; a bad count is a located problem."""
    found = []
    for _tag, raw_clause, count_token in raw:
        clause = checker.clause(raw_clause, "prediction")
        text = count_token.value
        if not _INTEGER.match(text) or int(text) < 1:
            checker.fail(count_token, f"a branch's count must be a positive integer, not {text!r}")
            continue
        found.append(Branch(clause, int(text)))
    return tuple(found)


def parse_rule(text: str, *, source: str = "<string>", default_id: str | None = None) -> Rule:
    """Parse one rule: ``[label] conditions → ACTION → predictions``.

    The predictions of a probabilistic rule are its branches, each a
    prediction clause with its count in square brackets, separated by ``|``:
    ``→ FORWARD → (RedWall, >) [7] | (RedWall, <=) [3]``.

    The label is ``Rule ID:``, optionally with annotations:
    ``Rule 1 ~ 3 [explore]:`` (complement 3, flagged for exploration) or
    ``Abstract Rule 5 from 1, 3:`` (abstract, abstracted from rules 1 and 3).
    A rule without a label gets ``default_id`` (``"1"`` when that is None).

    Raises:
        NotationError: a syntax error or a bad part, located relative to ``text``.
    """
    return parse_rule_site(text, source=source, default_id=default_id).rule


def parse_observation(text: str, *, source: str = "<string>") -> Observation:
    """Parse an observation ``{RedWall: 1200 160 70, Range: 190}``.

    A visual feature is ``Name: size x y``; a scalar sensor is
    ``Name: reading``. Features that are not listed are absent.

    Raises:
        NotationError: a syntax error or a bad entry, located relative to ``text``.
    """
    raw = parse_raw(text, "observation_text", source)
    checker = _Checker(source)
    observation = checker.observation(raw)
    checker.raise_if_failed()
    return observation  # type: ignore[return-value]


def parse_instance(text: str, *, source: str = "<string>") -> tuple[Token, Observation, Observation]:
    """Parse an ``@instance ID before {...} after {...}`` line of a ``.sbl`` file.

    Returns:
        The rule id token and the two observations.
    """
    _tag, id_token, raw_before, raw_after = parse_raw(text, "instance_text", source)
    checker = _Checker(source)
    checker.rule_id(id_token)
    before = checker.observation(raw_before)
    after = checker.observation(raw_after)
    checker.raise_if_failed()
    return id_token, before, after  # type: ignore[return-value]
