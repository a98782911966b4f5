"""The paper's notation: parsing, canonical printing, errors and deep input."""

from __future__ import annotations

import re
import subprocess
import sys

import catalogue
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_rules import (
    FALSE,
    MAX_DEPTH,
    TRUE,
    And,
    Condition,
    Not,
    NotationError,
    Observation,
    Or,
    Prediction,
    Rule,
    strategies,
)
from sbl_rules.notation import (
    format_clause,
    format_observation,
    format_rule,
    format_value,
    parse_clause,
    parse_condition,
    parse_observation,
    parse_prediction,
    parse_rule,
)

RED, FLOOR = Condition("RedWall", "%"), Condition("WhiteFloor", "%")
A, B, C = Condition("A", "%"), Condition("B", "%"), Condition("C", "%")


def problem(call, *args, **kwargs):
    """The single problem of the NotationError that ``call`` raises."""
    with pytest.raises(NotationError) as caught:
        call(*args, **kwargs)
    assert len(caught.value.problems) == 1, caught.value.problems
    return caught.value.problems[0]


# --- the catalogue -----------------------------------------------------------------------------


@pytest.mark.parametrize(("text", "rule"), catalogue.ALL_RULES, ids=[t[:40] for t, _ in catalogue.ALL_RULES])
def test_catalogue_text_parses_to_its_rule(text, rule):
    assert parse_rule(text) == catalogue.without_instance(rule)


@pytest.mark.parametrize(("text", "rule"), catalogue.ALL_RULES, ids=[t[:40] for t, _ in catalogue.ALL_RULES])
def test_catalogue_rule_round_trips_through_canonical_text(text, rule):
    printed = format_rule(rule)
    assert parse_rule(printed) == catalogue.without_instance(rule)
    assert format_rule(parse_rule(text)) == printed
    assert parse_rule(format_rule(rule, ascii=True)) == catalogue.without_instance(rule)


@pytest.mark.parametrize(("text", "rule"), catalogue.PAPER_RULES, ids=[t[:40] for t, _ in catalogue.PAPER_RULES])
def test_the_papers_own_line_parses_without_the_bookkeeping(text, rule):
    verbatim = re.sub(r"^(?:Abstract )?Rule (\S+)(?: ~ \S+)?(?: from [^:]+)?:", r"Rule \1:", text)
    assert "~ " not in verbatim.split(":")[0] and "from" not in verbatim
    plain = Rule(rule.id, rule.conditions, rule.action, rule.predictions)
    assert parse_rule(verbatim) == plain


def test_catalogue_is_as_large_as_promised():
    assert len({rule.id for _, rule in catalogue.PAPER_RULES}) == 12
    assert len(catalogue.EXAMPLE_RULES) >= 30
    families = {
        atom.op.family
        for _, rule in catalogue.EXAMPLE_RULES
        for clause in (rule.conditions, rule.predictions)
        for atom in clause.atoms()
    }
    assert families == {"presence", "size", "x", "y"}


# --- canonical printing ------------------------------------------------------------------------


def test_printer_puts_parentheses_only_where_needed():
    clause = And(RED, Not(And(Condition("RedWall", ">", 120), FLOOR)))
    assert format_clause(clause) == "(RedWall, %, 0) AND NOT ((RedWall, >, 120) AND (WhiteFloor, %, 0))"
    assert format_clause(Or(A, And(B, C))) == "(A, %, 0) OR (B, %, 0) AND (C, %, 0)"
    assert format_clause(And(A, Or(B, C))) == "(A, %, 0) AND ((B, %, 0) OR (C, %, 0))"
    assert format_clause(Not(Or(A, B))) == "NOT ((A, %, 0) OR (B, %, 0))"
    assert format_clause(Not(A)) == "NOT (A, %, 0)"


def test_printer_writes_atoms_as_the_paper_does():
    assert format_clause(Condition("RedWall", "%", 5)) == "(RedWall, %, 0)"
    assert format_clause(Prediction("RedWall", ">")) == "(RedWall, >)"
    assert format_clause(Prediction("GreenWall", "x<", 0)) == "(GreenWall, x<, 0)"
    assert format_clause(Prediction("GreenWall", "~", 3)) == "(GreenWall, ~)"
    assert format_clause(TRUE) == "TRUE" and format_clause(FALSE) == "FALSE"
    assert str(And(RED, FLOOR)) == "(RedWall, %, 0) AND (WhiteFloor, %, 0)"


def test_numbers_print_as_ints_or_exact_floats():
    assert [format_value(v) for v in (120, -3, 0.5, 1e-07, 1e16, -0.0)] == [
        "120",
        "-3",
        "0.5",
        "1e-07",
        "1e+16",
        "-0.0",
    ]
    for value in (0.1, 1 / 3, 2.5e-300, 12345678901234567890, -7):
        parsed = parse_condition(format_clause(Condition("A", ">", value)))
        assert parsed.value == value and type(parsed.value) is type(value)


def test_rule_printing_uses_arrows_and_labels():
    rule = catalogue.PAPER_RULES[3][1]
    assert format_rule(rule) == (
        "Rule 3 ~ 1: (RedWall, %, 0) AND NOT (WhiteFloor, %, 0) → FORWARD → (RedWall, <=) AND (WhiteFloor, ~)"
    )
    assert format_rule(rule, ascii=True).count(" -> ") == 2
    abstract = Rule("5", RED, "FORWARD", Prediction("WhiteFloor", "~"), abstract=True, sources=("1", "3"), explore=True)
    assert format_rule(abstract) == "Abstract Rule 5 from 1, 3 [explore]: (RedWall, %, 0) → FORWARD → (WhiteFloor, ~)"


# --- what the parser accepts -------------------------------------------------------------------


@pytest.mark.parametrize(
    "text",
    [
        "(A, %, 0) AND NOT (B, %, 0) OR (C, %, 0)",
        "(A, %, 0) ∧ ¬(B, %, 0) \u2228 (C, %, 0)",
        "(A, %, 0) ^ not [B, %, 0] or (C, %, 0)",
        "[(A, %, 0) and NOT (B, %, 0)] Or [C, %, 0]",
        "  (A,%,0)AND NOT(B,%,0)OR(C,%,0)  ",
        "(A, %, 0) AND NOT NOT NOT (B, %, 0) OR ((C, %, 0))",
    ],
)
def test_spellings_of_the_same_clause(text):
    assert parse_clause(text) == Or(And(A, Not(B)), C)


def test_precedence_is_not_then_and_then_or():
    assert parse_clause("(A, %, 0) OR (B, %, 0) AND (C, %, 0)") == Or(A, And(B, C))
    assert parse_clause("NOT (A, %, 0) AND (B, %, 0)") == And(Not(A), B)
    assert parse_clause("NOT ((A, %, 0) AND (B, %, 0))") == Not(And(A, B))
    assert parse_clause("TRUE AND (A, %, 0)") == A and parse_clause("false or NOT TRUE") == FALSE


def test_operator_aliases():
    assert parse_condition("(A, ≤, 1) AND (A, x≥, 2) AND (A, y≠, 3) AND (A, ==, 4)") == And(
        Condition("A", "<=", 1), Condition("A", "x>=", 2), Condition("A", "y!=", 3), Condition("A", "=", 4)
    )


def test_kind_follows_the_atoms_or_the_caller():
    assert parse_clause("(RedWall, >)") == Prediction("RedWall", ">")
    assert parse_clause("(RedWall, >, 5)") == Condition("RedWall", ">", 5)
    assert parse_clause("(RedWall, >, 5)", kind="prediction") == Prediction("RedWall", ">", 5)
    assert parse_prediction("(RedWall, x>=) AND (GreenWall, x<, 0)") == And(
        Prediction("RedWall", "x>="), Prediction("GreenWall", "x<", 0)
    )
    assert parse_clause("(RedWall, x>=) AND (GreenWall, x<, 0)") == parse_prediction(
        "(RedWall, x>=) AND (GreenWall, x<, 0)"
    )
    assert parse_clause("TRUE").kind is None
    with pytest.raises(ValueError):
        parse_clause("(A, >)", kind="both")  # type: ignore[arg-type]


def test_rules_without_a_label_take_the_default_id():
    assert parse_rule("(A, %, 0) -> GO -> (A, >)").id == "1"
    assert parse_rule("(A, %, 0) -> GO -> (A, >)", default_id="R9").id == "R9"
    assert parse_rule("Rule 7: (A, %, 0) -> GO -> (A, >)", default_id="R9").id == "7"


def test_keywords_are_not_names_but_names_may_contain_them():
    assert parse_clause("(Notable, %, 0) AND (ORANGE, %, 0) AND (Android, %, 0)").features() == {
        "Notable",
        "ORANGE",
        "Android",
    }
    assert parse_rule("Rule from ~ AND: (A, %, 0) -> GO -> (A, >)").id == "from"


# --- errors ------------------------------------------------------------------------------------


def test_syntax_error_shows_what_was_expected():
    found = problem(parse_clause, "(RedWall, %")
    assert (found.line, found.column) == (1, 12)
    assert found.message == "unexpected end of input: expected one of: ')', ','"
    found = problem(parse_clause, "(A, %, 0)\n  AND (B, %, 0) (C, %, 0)", source="x.yaml")
    assert (found.source, found.line, found.column) == ("x.yaml", 2, 17)
    assert "expected one of: AND, OR, end of input" in found.message


@pytest.mark.parametrize(
    ("text", "column", "fragment"),
    [
        ("(A, >>, 1)", 5, "unknown operator '>>'"),
        ("(A, >, nan)", 8, "expected a number, not 'nan' (values must be finite)"),
        ("(A, >, inf)", 8, "values must be finite"),
        ("(A, >, 1e400)", 8, "out of range"),
        ("(A, >, Value3)", 8, "symbolic thresholds"),
        ("(A, >, 0x10)", 8, "expected a number"),
        ("(2A, >, 1)", 2, "invalid feature name '2A'"),
        ("(NOT, >, 1)", 5, "unexpected ','"),
        ("(Rule, >, 1)", 2, "it is a keyword"),
        ("(A, %, 0) AND (A %, 0)", 18, "expected ','"),
        ("(A, %, 0) AND (A, %, 0, 1)", 23, "unexpected ',': expected ')'"),
        ("(A, %, 0))", 10, "unexpected ')'"),
        ("(A, %, 0) $", 11, "unexpected '$': expected one of: AND, OR, end of input"),
        ("(OBJ 1 x 0)", 6, "expected ','"),
    ],
)
def test_bad_clauses_give_located_errors(text, column, fragment):
    found = problem(parse_clause, text)
    assert found.line == 1 and found.column == column, found
    assert fragment in found.message, found


def test_every_bad_atom_on_a_line_is_reported():
    with pytest.raises(NotationError) as caught:
        parse_clause("(A, >>, 1) AND (1B, %, 0) OR (C, <, Value2)")
    assert [p.column for p in caught.value.problems] == [5, 17, 37]


def test_condition_side_needs_three_element_atoms():
    found = problem(parse_rule, "Rule 1: (RedWall, >) → FORWARD → (RedWall, >)")
    assert found.column == 20
    assert "a condition needs a value: write (RedWall, >, 0)" in found.message
    found = problem(parse_condition, "(A, %, 0) AND (B, ~)")
    assert found.column == 20


@pytest.mark.parametrize(
    ("text", "column", "fragment"),
    [
        ("Rule 1 ~ 1: TRUE -> GO -> TRUE", 10, "cannot be its own complement"),
        ("Abstract Rule 5 ~ 1: TRUE -> GO -> TRUE", 17, "an abstract rule has no complement"),
        ("Rule 5 from 1: TRUE -> GO -> TRUE", 8, "only an abstract rule has sources"),
        ("Rule 5 [fast]: TRUE -> GO -> TRUE", 9, "unknown flag 'fast'"),
        ("Rule 5 [explore, explore]: TRUE -> GO -> TRUE", 18, "given twice"),
        ("Rule 5: TRUE -> NOT -> TRUE", 17, "invalid action name 'NOT': it is a keyword"),
        ("Rule 5: TRUE -> 9x -> TRUE", 17, "invalid action name '9x'"),
        ("Rule 5: TRUE -> GO", 19, "unexpected end of input: expected '→'"),
        ("Rule: TRUE -> GO -> TRUE", 5, "expected a rule id"),
        ("Rule 5 TRUE -> GO -> TRUE", 8, "unexpected 'TRUE'"),
    ],
)
def test_bad_rules_give_located_errors(text, column, fragment):
    found = problem(parse_rule, text)
    assert found.column == column, found
    assert fragment in found.message, found


def test_non_text_is_refused_plainly():
    with pytest.raises(TypeError):
        parse_clause(b"(A, %, 0)")  # type: ignore[arg-type]


_NOTATION_ALPHABET = st.sampled_from(
    [*"(),[]{}:~ AbNOTR01x<>=!%.-→¬∧\u2228^#\n\x00é", "AND ", "OR ", "NOT ", "Rule ", "->"]
)


@settings(max_examples=300, deadline=None)
@given(st.lists(_NOTATION_ALPHABET, max_size=40).map("".join))
def test_any_text_parses_or_raises_a_located_notation_error(text):
    for parse in (parse_clause, parse_rule, parse_observation):
        try:
            parse(text)
        except NotationError as error:
            assert all(p.line >= 1 and p.column >= 1 and p.message for p in error.problems)


# --- deep input --------------------------------------------------------------------------------


def _deep_clause(levels: int) -> str:
    return "(A, %, 0) AND NOT (" * levels + "(B, %, 0)" + ")" * levels


def test_a_clause_ten_thousand_deep_parses_prints_and_compares():
    clause = parse_clause(_deep_clause(5_000))
    assert clause.depth == 10_001
    text = format_clause(clause)
    again = parse_clause(text)
    assert again == clause and format_clause(again) == text
    assert repr(clause) == "<And of depth 10001>"


def test_ten_thousand_nots_and_brackets_collapse():
    assert parse_clause("NOT " * 10_000 + "(A, %, 0)") == A
    assert parse_clause("NOT " * 10_001 + "(A, %, 0)") == Not(A)
    assert parse_clause("(" * 10_000 + "(A, %, 0)" + ")" * 10_000) == A
    assert parse_clause("[" * 10_000 + "A, %, 0" + "]" * 10_000) == A


@pytest.mark.parametrize(
    ("text", "column"),
    [
        ("(" * 100_000 + "(A, %, 0)" + ")" * 100_000, MAX_DEPTH + 1),
        ("NOT " * 100_000 + "(A, %, 0)", 4 * MAX_DEPTH + 1),
        (_deep_clause(100_000), len("(A, %, 0) AND NOT (") * (MAX_DEPTH // 2) + 1),
    ],
)
def test_nesting_beyond_the_limit_is_refused_with_the_limit_named(text, column):
    found = problem(parse_clause, text)
    assert (found.line, found.column) == (1, column)
    assert str(MAX_DEPTH) in found.message and "MAX_DEPTH" in found.message


def test_a_clause_deeper_than_its_brackets_is_refused_when_built():
    text = "(C, %, 0) OR (D, %, 0) AND NOT (" * 7_000 + "(B, %, 0)" + ")" * 7_000
    found = problem(parse_clause, text)
    assert "MAX_DEPTH" in found.message
    assert text[found.column - 1 : found.column + 2] in ("OR ", "AND")


# --- property tests ----------------------------------------------------------------------------


@settings(max_examples=200, deadline=None)
@given(strategies.condition_clauses(max_leaves=10))
def test_condition_clauses_round_trip(clause):
    text = format_clause(clause)
    assert parse_condition(text) == clause
    assert parse_clause(text) == clause
    assert format_clause(parse_condition(text)) == text


@settings(max_examples=200, deadline=None)
@given(strategies.prediction_clauses(max_leaves=8))
def test_prediction_clauses_round_trip(clause):
    text = format_clause(clause)
    assert parse_prediction(text) == clause
    assert format_clause(parse_prediction(text)) == text


@settings(max_examples=150, deadline=None)
@given(strategies.rules())
def test_rules_round_trip(rule):
    text = format_rule(rule)
    assert parse_rule(text) == catalogue.without_instance(rule)
    assert format_rule(parse_rule(text)) == text
    assert parse_rule(format_rule(rule, ascii=True)) == catalogue.without_instance(rule)


@settings(max_examples=100, deadline=None)
@given(strategies.complementary_pairs().flatmap(lambda pair: st.tuples(st.just(pair), strategies.abstract_rules(pair))))
def test_complementary_pairs_and_abstract_rules_round_trip(drawn):
    (first, second), abstract = drawn
    for rule in (first, second, abstract):
        assert parse_rule(format_rule(rule)) == rule


@settings(max_examples=200, deadline=None)
@given(strategies.observations())
def test_observations_round_trip(obs):
    text = format_observation(obs)
    assert parse_observation(text) == obs
    assert format_observation(parse_observation(text)) == text


def test_observation_syntax():
    obs = parse_observation("{RedWall: 1200 160 70, WhiteFloor: 9000 160.5 200, Range: 190}")
    assert obs == Observation({"RedWall": (1200, 160, 70), "WhiteFloor": (9000, 160.5, 200)}, {"Range": 190})
    assert parse_observation("{ }") == Observation()
    found = problem(parse_observation, "{A: 1 2 3, A: 4}")
    assert (found.column, found.message) == (12, "A is listed twice in one observation")
    assert "got 2 numbers" in problem(parse_observation, "{A: 1 2}").message


def test_importing_the_notation_pulls_in_no_engine_or_numeric_stack():
    code = (
        "import sys, sbl_rules.notation as n; n.parse_rule('(A, %, 0) -> GO -> (A, >)');"
        "bad = [m for m in ('numpy', 'cv2', 'pymunk', 'z3', 'sbl_engine') if m in sys.modules]; print(bad)"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == "[]"
