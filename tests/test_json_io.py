"""JSON world-model files, and conversion between YAML, JSON and ``.sbl`` without loss."""

from __future__ import annotations

import dataclasses
import json

import catalogue
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_rules import MAX_DEPTH, And, Condition, ModelFileError, Not, Or, Prediction, Rule, WorldModel, strategies
from sbl_rules.io import MAX_JSON_NESTING, dumps, dumps_json, dumps_yaml, load_located, loads, loads_json, loads_yaml
from sbl_rules.notation import dumps_sbl, loads_sbl

HEADER = '{"sbl": "world-model", "version": 1, "actions": ["FORWARD"]'


def problems(text: str, source: str = "m.json") -> list[str]:
    with pytest.raises(ModelFileError) as caught:
        loads_json(text, source=source)
    return [str(p) for p in caught.value.problems]


def one_rule(when: str, then: str = '"(RedWall, >)"', extra: str = "") -> str:
    return (
        HEADER + f',\n "rules": [\n  {{"id": "1", "when": {when}, "action": "FORWARD", "then": {then}{extra}}}\n ]}}\n'
    )


def deep_clause(depth: int, atom=Condition):
    clause = atom("A0", "%")
    for level in range(1, depth):
        other = atom(f"A{level % 5}", ">", level)
        clause = And(other, clause) if level % 2 else Or(other, clause)
    return clause


def structured_json(depth: int) -> str:
    """The JSON text of :func:`structured` (``json.dumps`` itself recurses, so it is built here)."""
    text = '{"feature": "A0", "op": "%"}'
    for level in range(1, depth):
        word = "and" if level % 2 else "or"
        text = f'{{"{word}": [{{"feature": "A{level % 5}", "op": ">", "value": {level}}}, {text}]}}'
    return text


def test_a_json_model_loads():
    model = loads_json(one_rule('"(RedWall, %, 0) AND NOT (WhiteFloor, %, 0)"'))
    conditions = And(Condition("RedWall", "%"), Not(Condition("WhiteFloor", "%")))
    assert model.rules[0] == Rule("1", conditions, "FORWARD", Prediction("RedWall", ">"))


def test_json_and_yaml_read_the_same_data():
    yaml_text = dumps_yaml(catalogue.EXAMPLE_MODELS["examples"])
    json_text = dumps_json(catalogue.EXAMPLE_MODELS["examples"])
    assert load_located(yaml_text)[0] == load_located(json_text, syntax="json")[0]


def test_json_output_is_canonical():
    text = dumps_json(catalogue.EXAMPLE_MODELS["paper_box"])
    assert text.endswith("}\n") and text.startswith('{\n  "sbl": "world-model",\n  "version": 1,\n  "actions": [\n')
    assert json.loads(text)["rules"][4] == {
        "id": "5",
        "when": "(RedWall, %, 0)",
        "action": "FORWARD",
        "then": "(WhiteFloor, ~)",
        "abstract": True,
        "sources": ["1", "3"],
    }


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("", "m.json:1:1: the file is empty: no JSON value in it"),
        ('{"sbl": "world-model",}', "m.json:1:23: expected a string key in double quotes, found '}'"),
        ('{"sbl": "world-model"', "m.json:1:22: expected ',' or '}', found the end of the file"),
        ('{"sbl" "world-model"}', "m.json:1:8: expected ':' after the key"),
        ('{"a": [1, 2,]}', "m.json:1:13: expected a JSON value, found ']}'"),
        ('{"a": 1} x', "m.json:1:10: extra data after the JSON value: 'x'"),
        ('{"a": "tab\tin a string"}', "m.json:1:11: JSON syntax error: invalid control character"),
        ('{"a": "\\x"}', "m.json:1:8: JSON syntax error: invalid \\escape"),
        ('{"a": "never closed}', "m.json:1:7: JSON syntax error: unterminated string"),
        ('{\n  "a": NaN}', "m.json:2:8: NaN is not a JSON value (JSON has no NaN or infinity)"),
        ('{"a": -Infinity}', "m.json:1:7: -Infinity is not a JSON value"),
        ('{"a": 01}', "m.json:1:8: expected ',' or '}', found '1}'"),
        ("\x00\x00\x00", "m.json:1:1: a NUL character (is this a binary file?): not allowed in a JSON file"),
        ("[1]", "m.json:1:1: a world-model file holds a mapping (sbl: world-model, version: 1, ...), not a list"),
        (
            '{"sbl": "world-model", "version": 1, "version": 1}',
            "m.json:1:38: duplicate key 'version' (first at line 1)",
        ),
        ('{"sbl": "world-model", "version": 2}', "m.json:1:35: unsupported format version 2: this sbl reads version 1"),
        ('{"sbl": "world-model", "version": true}', "m.json:1:35: version: expected the integer 1, not True"),
        ('{"sbl": "world-model", "version": 1.0}', "m.json:1:35: version: expected the integer 1, not 1.0"),
    ],
)
def test_refused_json_gives_located_lines(text, expected):
    assert problems(text)[0] == expected or problems(text)[0].startswith(expected)


def test_line_endings_count_as_json_lines():
    assert problems('{"sbl": "world-model",\r\n "version": 1,\r\n "x": 1}') == [
        "m.json:3:2: unknown field 'x' (expected one of: sbl, version, actions, priority, provenance, rules, learner)"
    ]


def test_pydantic_problems_are_mapped_to_json_positions():
    found = problems(one_rule('{"feature": "A", "op": ">", "value": 1e999}', then="7", extra=', "explore": 0'))
    assert found == [
        "m.json:3:60: rules[0].when.value: a comparison value is a finite number, not float inf",
        "m.json:3:97: rules[0].then: expected a clause (a notation string, true, false, {and: [...]}, {or: [...]}, "
        "{not: ...} or {feature: F, op: OP, value: V}), not int 7",
        "m.json:3:111: rules[0].explore: expected true or false, not number 0",
    ]


def test_a_notation_error_in_a_json_string_is_exact():
    assert problems(one_rule('"(RedWall, %, 0) AND (Blue Wall, %, 0)"'))[0].startswith("m.json:3:50: rules[0].when: ")
    escaped = problems(one_rule('"(RedWall, %, 0) AND\\t(Blue Wall, %, 0)"'))
    assert escaped[0].startswith("m.json:3:23: rules[0].when: ")


def test_nesting_beyond_the_json_limit_is_refused():
    assert problems("[" * 100_000) == [
        f"m.json:1:{MAX_JSON_NESTING + 1}: nested deeper than {MAX_JSON_NESTING} levels, the JSON limit"
    ]
    assert problems('{"a": ' * 100_000)[0].endswith("the JSON limit")


def test_a_structured_clause_nested_10000_deep_loads_dumps_and_compares():
    text = one_rule(structured_json(10_000))
    model = loads_json(text)
    assert model.rules[0].conditions == deep_clause(10_000)
    assert loads_json(dumps_json(model)) == model


def test_a_notation_clause_nested_10000_deep_round_trips():
    model = WorldModel(rules=(Rule("1", deep_clause(10_000), "F", deep_clause(10_000, Prediction)),))
    text = dumps_json(model)
    assert loads_json(text) == model
    assert dumps_json(loads_json(text)) == text


def test_a_structured_clause_beyond_max_depth_is_refused_naming_the_limit():
    found = problems(one_rule(structured_json(MAX_DEPTH + 1)))
    assert len(found) == 1
    assert found[0].startswith("m.json:3:") and found[0].endswith(
        f"clause nested {MAX_DEPTH + 1} deep: the limit is {MAX_DEPTH}"
    )


@pytest.mark.parametrize("name", sorted(catalogue.EXAMPLE_MODELS))
def test_every_catalogue_model_round_trips(name):
    model = catalogue.EXAMPLE_MODELS[name]
    text = dumps_json(model)
    assert loads_json(text) == model
    assert dumps_json(loads_json(text)) == text


@settings(max_examples=40, deadline=None)
@given(strategies.world_models())
def test_json_round_trip_law(model):
    text = dumps_json(model)
    assert loads_json(text) == model
    assert dumps_json(loads_json(text)) == text


@settings(max_examples=25, deadline=None)
@given(strategies.world_models())
def test_conversion_between_the_three_forms_keeps_the_model(model):
    sbl, yaml_text, json_text = dumps_sbl(model), dumps_yaml(model), dumps_json(model)
    assert loads_sbl(sbl) == loads_yaml(yaml_text) == loads_json(json_text) == model
    assert dumps_yaml(loads_sbl(sbl)) == yaml_text
    assert dumps_json(loads_yaml(yaml_text)) == json_text
    assert dumps_sbl(loads_json(json_text)) == sbl


@pytest.mark.parametrize("name", sorted(catalogue.EXAMPLE_MODELS))
@pytest.mark.parametrize("source", ["yaml", "json", "sbl"])
@pytest.mark.parametrize("target", ["yaml", "json", "sbl"])
def test_every_catalogue_model_converts_without_loss(name, source, target):
    model = catalogue.EXAMPLE_MODELS[name]
    converted = dumps(loads(dumps(model, source), source), target)
    assert loads(converted, target) == model
    assert converted == dumps(model, target)


@settings(max_examples=30, deadline=None)
@given(strategies.world_models(max_rules=3), st.data())
def test_a_learner_state_converts_between_the_three_forms_without_loss(model, data):
    state = data.draw(strategies.learner_states(tuple(rule.id for rule in model.rules)))
    model = dataclasses.replace(model, learner=state)
    json_text = dumps_json(model)
    assert json.loads(json_text)["learner"]["rng_state"] == state.rng_state
    for form in ("yaml", "json", "sbl"):
        assert loads(dumps(model, form), form) == model
        assert dumps_json(loads(dumps(model, form), form)) == json_text


def test_a_string_where_the_learner_wants_an_integer_is_located():
    text = HEADER + ', "learner": {"seed": 1, "rng_state": "5", "rng_inc": 3.0}}'
    assert problems(text) == [
        "m.json:1:98: learner.rng_state: expected an integer, not string '5'",
        "m.json:1:114: learner.rng_inc: expected an integer, not number 3.0",
    ]
