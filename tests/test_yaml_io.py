"""YAML world-model files: safe located reading, canonical dumping, round trips, limits."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import catalogue
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import BaseModel, ConfigDict

from sbl_rules import (
    DEFAULT_PRIORITY,
    FALSE,
    MAX_DEPTH,
    TRUE,
    And,
    Condition,
    ModelFileError,
    Not,
    Observation,
    Or,
    Prediction,
    Provenance,
    Rule,
    WorldModel,
    strategies,
)
from sbl_rules.io import (
    MAX_ALIAS_NODES,
    MAX_NESTING,
    custom_error,
    dumps_yaml,
    load_located,
    loads_yaml,
    validate_located,
    yamlsafe,
)
from sbl_rules.io.yamlsafe import resolve_plain
from sbl_rules.notation import format_clause

DATA_BAD = Path(__file__).with_name("data") / "bad"
HEADER = "sbl: world-model\nversion: 1\nactions: [FORWARD, BACKWARD]\n"


def rule_yaml(when: str = "(RedWall, %, 0)", then: str = "(RedWall, >)", extra: str = "", rule_id: str = '"1"') -> str:
    return f"rules:\n  - id: {rule_id}\n    when: {when}\n    action: FORWARD\n    then: {then}\n{extra}"


def problems(text: str, source: str = "m.yaml") -> list[str]:
    with pytest.raises(ModelFileError) as caught:
        loads_yaml(text, source=source)
    return [str(p) for p in caught.value.problems]


def deep_clause(depth: int, atom=Condition) -> object:
    clause = atom("A0", "%")
    for level in range(1, depth):
        other = atom(f"A{level % 5}", ">", level)
        clause = And(other, clause) if level % 2 else Or(other, clause)
    return clause


# Loading


def test_the_paper_pair_loads_from_notation_strings():
    model = loads_yaml(
        HEADER
        + "rules:\n"
        + '  - {id: "1", when: "(RedWall, %, 0) AND (WhiteFloor, %, 0)", action: FORWARD,\n'
        + '     then: "(RedWall, >) OR NOT (WhiteFloor, ~)", complement: "3"}\n'
        + '  - {id: "3", when: "(RedWall, %, 0) AND NOT (WhiteFloor, %, 0)", action: FORWARD,\n'
        + '     then: "(RedWall, <=) AND (WhiteFloor, ~)", complement: "1"}\n'
    )
    red, floor = Condition("RedWall", "%"), Condition("WhiteFloor", "%")
    assert model.rule("1").conditions == And(red, floor)
    assert model.rule("1").predictions == Or(Prediction("RedWall", ">"), Not(Prediction("WhiteFloor", "~")))
    assert model.rule("3").conditions == And(red, Not(floor))
    assert [(a.id, b.id) for a, b in model.pairs()] == [("1", "3")]


def test_structured_clauses_equal_their_notation():
    structured = loads_yaml(
        HEADER
        + rule_yaml(
            when="{and: [{feature: RedWall, op: '%'}, {not: {feature: Range, op: '<', value: 50.5}}]}",
            then="{or: [{feature: RedWall, op: '>'}, {feature: RedWall, op: 'x<', value: 3}, '(Range, ~)']}",
        )
    )
    written = loads_yaml(
        HEADER
        + rule_yaml(
            when="(RedWall, %, 0) AND NOT (Range, <, 50.5)", then="(RedWall, >) OR (RedWall, x<, 3) OR (Range, ~)"
        )
    )
    assert structured == written


def test_true_false_and_empty_junctions_are_the_constants():
    model = loads_yaml(
        HEADER
        + rule_yaml(when="true", then="{and: []}")
        + '  - {id: "2", when: false, action: FORWARD, then: {or: []}}\n'
    )
    assert (model.rule("1").conditions, model.rule("1").predictions) == (TRUE, TRUE)
    assert (model.rule("2").conditions, model.rule("2").predictions) == (FALSE, FALSE)


def test_operator_aliases_are_read_and_written_canonically():
    model = loads_yaml(
        HEADER + rule_yaml(when="{feature: RedWall, op: '≥', value: 5}") + 'priority: ["%", "x≤", "=="]\n'
    )
    assert model.rule("1").conditions == Condition("RedWall", ">=", 5)
    assert [op.value for op in model.priority] == ["%", "x<=", "="]
    assert "priority: ['%', x<=, '=']" in dumps_yaml(model)


def test_every_field_is_read():
    text = HEADER + (
        'priority: ["~", "%"]\n'
        "provenance: {world: box, seed: 7, sbl_version: 0.1.0}\n"
        "rules:\n"
        '  - id: "1.1"\n    when: (RedWall, %, 0)\n    action: FORWARD\n    then: (RedWall, >)\n    complement: "1.2"\n'
        "    explore: true\n"
        "    before_past: {features: {RedWall: {size: 4200, x: 160, y: 70.5}}, sensors: {Range: 190}}\n"
        "    after_past: {}\n"
        '  - id: "1.2"\n    when: (RedWall, ~, 0)\n    action: FORWARD\n    then: (RedWall, %)\n    complement: "1.1"\n'
        "  - id: A1\n    when: true\n    action: BACKWARD\n    then: (RedWall, <)\n"
        '    abstract: true\n    sources: ["1.1", "1.2"]\n'
    )
    model = loads_yaml(text)
    first, _, abstract = model.rules
    assert model.priority == (DEFAULT_PRIORITY[1], DEFAULT_PRIORITY[0])
    assert model.provenance == Provenance("box", 7, "0.1.0")
    assert (first.complement, first.explore) == ("1.2", True)
    assert first.before_past == Observation({"RedWall": (4200, 160, 70.5)}, {"Range": 190})
    assert first.after_past == Observation()
    assert (abstract.abstract, abstract.sources) == (True, ("1.1", "1.2"))


def test_defaults_of_an_omitted_header():
    model = loads_yaml("sbl: world-model\nversion: 1\n")
    assert model == WorldModel(priority=DEFAULT_PRIORITY, provenance=Provenance(None, None, None))


def test_scalars_follow_the_yaml_1_2_core_schema():
    assert [resolve_plain(v) for v in ("yes", "no", "on", "off", "y")] == ["yes", "no", "on", "off", "y"]
    assert [resolve_plain(v) for v in ("true", "False", "null", "~", "", "0o17", "0x1f", "012")] == [
        True,
        False,
        None,
        None,
        None,
        15,
        31,
        12,
    ]
    assert [resolve_plain(v) for v in ("1e3", "-.5", "+1.", "0.1.0", "1_000")] == [1000.0, -0.5, 1.0, "0.1.0", "1_000"]
    assert repr(resolve_plain(".nan")) == "nan" and resolve_plain("-.inf") == float("-inf")


def test_an_action_named_like_a_yaml_1_1_boolean_stays_a_string():
    model = loads_yaml("sbl: world-model\nversion: 1\nactions: [ON, OFF, Y]\n")
    assert model.actions == ("ON", "OFF", "Y")
    assert loads_yaml(dumps_yaml(model)) == model


def test_a_byte_order_mark_is_ignored():
    assert loads_yaml("\ufeff" + HEADER) == loads_yaml(HEADER)


def test_standard_tags_are_accepted():
    model = loads_yaml("sbl: !!str world-model\nversion: !!int 1\nprovenance: {seed: !!int '7', world: !!str 12}\n")
    assert model.provenance == Provenance("12", 7, None)


# Located problems


def test_problems_are_located_at_the_offending_node():
    assert problems(HEADER + rule_yaml(extra="    explore: 1\n")) == [
        "m.yaml:9:14: rules[0].explore: expected true or false, not number 1"
    ]
    assert problems(HEADER + rule_yaml(extra="    complment: '2'\n")) == [
        "m.yaml:9:5: unknown field 'complment' (did you mean 'complement'?)"
    ]
    assert problems(HEADER + "rules:\n  - {id: '1', action: FORWARD, then: '(RedWall, >)'}\n") == [
        "m.yaml:5:5: rules[0]: missing field 'when'"
    ]


def test_a_notation_error_is_offset_to_its_place_in_the_file():
    assert problems(HEADER + rule_yaml(when="(RedWall, %, 0) AND (WhiteFloor, %%, 0)")) == [
        "m.yaml:6:44: rules[0].when: unknown operator '%%': expected one of "
        "% ~ < <= = != >= > x< x<= x= x!= x>= x> y< y<= y= y!= y>= y>"
    ]


def test_a_notation_error_in_a_multi_line_plain_scalar_is_exact():
    found = problems(HEADER + rule_yaml(when="(RedWall, %, 0) AND\n      (Blue Wall, %, 0)"))
    assert found[0].startswith("m.yaml:7:13: rules[0].when: ")


@pytest.mark.parametrize(
    ("written", "column"),
    [("'(RedWall, %, 0) AND (Blue Wall, %, 0)'", 38), ('"(RedWall, %, 0) AND (Blue Wall, %, 0)"', 38)],
)
def test_a_notation_error_in_a_quoted_scalar_is_exact(written, column):
    assert problems(HEADER + rule_yaml(when=written))[0].startswith(f"m.yaml:6:{column}: rules[0].when: ")


def test_a_notation_error_in_a_folded_block_scalar_is_exact():
    found = problems(HEADER + rule_yaml(when=">-\n      (RedWall, %, 0) AND\n      (Blue Wall, %, 0)"))
    assert found[0].startswith("m.yaml:8:13: rules[0].when: ")


def test_a_notation_error_after_a_tag_is_exact():
    assert problems(HEADER + rule_yaml(when="!!str '(RedWall, %, 0) AND (Blue Wall, %, 0)'"))[0].startswith(
        "m.yaml:6:44: "
    )


def test_a_notation_error_in_a_scalar_with_escapes_falls_back_to_its_start():
    found = problems(HEADER + rule_yaml(when='"(RedWall, %, 0) AND\\t(Blue Wall, %, 0)"'))
    assert found[0].startswith("m.yaml:6:11: rules[0].when: ")


def test_structured_clause_problems_name_their_path():
    found = problems(HEADER + rule_yaml(when="{and: [{feature: RedWall, op: '%%'}, {feature: 1, op: '<'}, {nor: []}]}"))
    assert found == [
        "m.yaml:6:41: rules[0].when.and[0].op: unknown operator '%%'",
        "m.yaml:6:58: rules[0].when.and[1].feature: a feature name is a string, not int 1",
        "m.yaml:6:72: rules[0].when.and[2].nor: unknown clause key 'nor': a clause is a notation string, true, false, "
        "{and: [...]}, {or: [...]}, {not: ...} or {feature: F, op: OP, value: V}",
    ]


def test_a_clause_of_the_wrong_kind_is_refused():
    assert "rules[0].then" in problems(HEADER + rule_yaml(then="{feature: RedWall, op: '%', value: null, extra: 1}"))[0]
    assert problems(HEADER + rule_yaml(when="{feature: RedWall, op: '>', value: null}")) == [
        "m.yaml:6:46: rules[0].when.value: a comparison value is a finite number, not null"
    ]


def test_every_problem_is_reported_at_once_in_file_order():
    text = HEADER + "actions: [LEFT]\n" + rule_yaml(rule_id="1", extra="    abstract: no\n")
    assert problems(text) == [
        "m.yaml:4:1: duplicate key 'actions' (first at line 3)",
        'm.yaml:6:9: rules[0].id: a rule id is a string: write it in quotes, e.g. "1"',
        "m.yaml:10:15: rules[0].abstract: expected true or false, not string 'no'",
    ]


def test_booleans_are_not_numbers_and_nan_is_refused():
    observation = "    before_past: {features: {A: {size: true, x: .nan, y: -.inf}}}\n    after_past: {}\n"
    assert problems(HEADER + rule_yaml(extra=observation)) == [
        "m.yaml:9:40: rules[0].before_past.features.A.size: expected a number, not True",
        "m.yaml:9:49: rules[0].before_past.features.A.x: must be a finite number, not nan",
        "m.yaml:9:58: rules[0].before_past.features.A.y: must be a finite number, not -inf",
    ]


def test_model_invariants_are_located():
    assert problems(HEADER + rule_yaml(extra="    complement: '9'\n")) == [
        "m.yaml:9:17: rule 1: complement 9 does not exist"
    ]
    assert problems("sbl: world-model\nversion: 1\nactions: [F, G, F]\npriority: ['%', '~', '%']\n") == [
        "m.yaml:3:17: actions[2]: action F is listed twice",
        "m.yaml:4:22: priority[2]: operator % is listed twice",
    ]
    assert problems(HEADER + rule_yaml(extra="    abstract: true\n    complement: '2'\n"))[0].startswith(
        "m.yaml:10:17:"
    )


def test_the_version_and_the_kind_are_checked_first():
    assert problems("sbl: world-model\nversion: 7\nrules: 3\n") == [
        "m.yaml:2:10: unsupported format version 7: this sbl reads version 1"
    ]
    assert problems("sbl: world\nversion: 1\nseed: 3\n") == [
        "m.yaml:1:6: not a world-model file: sbl is 'world', a world model has sbl: world-model"
    ]
    assert problems("version: 1\n") == ["m.yaml:1:1: missing field 'sbl'"]
    assert problems("sbl: world-model\nversion: true\n") == ["m.yaml:2:10: version: expected the integer 1, not True"]
    assert problems("sbl: world-model\nversion: 1.0\n") == ["m.yaml:2:10: version: expected the integer 1, not 1.0"]
    assert problems("sbl: 1\nversion: 1\n") == ["m.yaml:1:6: sbl: input should be 'world-model'"]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("", "m.yaml:1:1: the file is empty: no YAML document in it"),
        ("# just a comment\n", "m.yaml:1:1: the file is empty: no YAML document in it"),
        ("sbl: [\n", "m.yaml:2:1: YAML syntax error: did not find expected node content"),
        ("a: 1\nb:\tx\n\tc: 2\n", "m.yaml:3:1: YAML syntax error: a tab character here"),
        ("sbl: world-model\x00\n", "m.yaml:1:17: a NUL character (is this a binary file?)"),
        ("a: \x07\n", "m.yaml:1:4: control character '\\x07'"),
        ("a: 1\n---\nb: 2\n", "m.yaml:2:1: a second YAML document"),
        ("- 1\n", "m.yaml:1:1: a world-model file holds a mapping"),
        (
            "a: !!python/name:os.system x\n",
            "m.yaml:1:4: unsupported YAML tag 'tag:yaml.org,2002:python/name:os.system'",
        ),
        ("a: !custom x\n", "m.yaml:1:4: unsupported YAML tag '!custom'"),
        ("a: !!int x\n", "m.yaml:1:4: 'x' is not a valid !!int"),
        ("? [a]\n: 1\n", "m.yaml:1:3: a mapping key must be a string"),
        ("a: *nothing\n", "m.yaml:1:4: unknown alias *nothing"),
        ("a: &x [1, *x]\n", "m.yaml:1:11: recursive alias *x"),
        ("a: 1" + "0" * 5000 + "\n", "m.yaml:1:4: cannot read the number"),
    ],
)
def test_refused_yaml_gives_one_located_line(text, expected):
    found = problems(text)
    assert found[-1].startswith(expected), found


def test_an_alias_bomb_is_refused_with_a_clear_message():
    lines = ["a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    lines += [f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 10)}]" for i in range(1, 10)]
    found = problems("\n".join(lines) + "\n")
    assert found == [f"m.yaml:5:45: aliases expand to more than {MAX_ALIAS_NODES} nodes (an alias bomb?)"]


def test_a_problem_in_an_aliased_clause_is_located_at_the_alias_and_inside_the_anchor():
    text = HEADER + rule_yaml(when="&bad (RedWall, %%, 0)") + '  - {id: "2", when: *bad, action: FORWARD, then: true}\n'
    assert [p.split(": rules")[0] for p in problems(text)] == ["m.yaml:6:26", "m.yaml:9:21"]


def test_modest_aliases_are_expanded():
    data, _ = load_located("base: &b {size: 1, x: 2, y: 3}\nuse: [*b, *b]\n")
    assert data == {"base": {"size": 1, "x": 2, "y": 3}, "use": ({"size": 1, "x": 2, "y": 3},) * 2}


@pytest.mark.parametrize("text", ["[" * 100_000 + "]" * 100_000, "a: " + "[" * 100_000, "- " * 100_000 + "x\n"])
def test_nesting_beyond_the_limit_is_refused_without_recursion(text):
    found = problems(text)
    assert found[0].endswith(
        f"nested deeper than {MAX_NESTING} levels, the YAML limit (write deep clauses as notation strings)"
    )


@pytest.fixture(params=["libyaml", "pure Python"])
def parser(request, monkeypatch):
    """Run a test with each parser PyYAML may have: they must agree."""
    if request.param == "pure Python":
        monkeypatch.setattr(yamlsafe, "YAML_LOADER", yaml.SafeLoader)
    else:
        assert yamlsafe.YAML_LOADER is yaml.CSafeLoader
    return request.param


@pytest.mark.parametrize(
    "shape",
    [
        lambda d: "[" * d + "]" * d,
        lambda d: "- " * d + "x\n",
        lambda d: "".join(" " * i + "a:\n" for i in range(d - 1)) + " " * (d - 1) + "a: x\n",
    ],
)
def test_nesting_up_to_the_limit_is_read_by_every_parser(parser, shape):
    data, _ = load_located(shape(MAX_NESTING))
    depth = 0
    while isinstance(data, (tuple, dict)) and data:
        data = data[0] if isinstance(data, tuple) else data["a"]
        depth += 1
    assert depth in (MAX_NESTING - 1, MAX_NESTING)
    with pytest.raises(ModelFileError, match=f"nested deeper than {MAX_NESTING} levels"):
        load_located(shape(MAX_NESTING + 1))


@pytest.mark.parametrize("name", ["paper_box", "examples"])
def test_every_parser_reads_the_same_model(parser, name):
    model = catalogue.EXAMPLE_MODELS[name]
    assert loads_yaml(dumps_yaml(model)) == model


def test_every_parser_reports_the_same_problems(monkeypatch):
    """The same problems at the same places; only the wording of a YAML syntax error may differ."""
    texts = [
        HEADER + rule_yaml(when="(RedWall, %, 0) AND\n      (Blue Wall, %, 0)"),
        "a: [1, 2\nb: 3\n",
        "a: 1\na: 2\nb: &x [*x]\n",
        "rules: " + "[" * 600 + "]" * 600,
        (DATA_BAD / "alias_bomb.yaml").read_text(encoding="utf-8"),
    ]
    found = {}
    for loader in (yaml.CSafeLoader, yaml.SafeLoader):
        monkeypatch.setattr(yamlsafe, "YAML_LOADER", loader)
        found[loader] = [
            [p if "YAML syntax error" not in p else p.split(" YAML")[0] for p in problems(t)] for t in texts
        ]
    assert found[yaml.CSafeLoader] == found[yaml.SafeLoader]


# Deep clauses


def test_a_clause_nested_10000_deep_round_trips_as_a_notation_string():
    conditions, predictions = deep_clause(10_000), deep_clause(10_000, Prediction)
    model = WorldModel(actions=("FORWARD",), rules=(Rule("1", conditions, "FORWARD", predictions),))
    text = dumps_yaml(model)
    loaded = loads_yaml(text)
    assert loaded == model and loaded.rules[0].conditions.depth == 10_000
    assert dumps_yaml(loaded) == text


def test_a_structured_clause_as_deep_as_yaml_allows_loads():
    depth = MAX_NESTING // 2 - 4
    node = "{feature: A0, op: '%'}"
    for level in range(1, depth):
        node = f"{{{'and' if level % 2 else 'or'}: [{{feature: A{level % 5}, op: '>', value: {level}}}, {node}]}}"
    model = loads_yaml(HEADER + rule_yaml(when=node))
    assert model.rules[0].conditions == deep_clause(depth)


def test_a_clause_deeper_than_max_depth_is_refused_naming_the_limit():
    text = format_clause(deep_clause(MAX_DEPTH)) + " AND (Z, %, 0) OR (Y, %, 0)"
    found = problems(HEADER + rule_yaml(when=f"'{text}'"))
    assert len(found) == 1 and found[0].startswith("m.yaml:6:") and str(MAX_DEPTH) in found[0]


# Dumping


def test_dumping_is_canonical_and_readable():
    assert dumps_yaml(catalogue.EXAMPLE_MODELS["paper_box"]).splitlines()[:12] == [
        "sbl: world-model",
        "version: 1",
        "actions: [FORWARD, BACKWARD, LEFT, RIGHT]",
        "priority: ['%', '~', x>, x<, '>', <, '=']",
        "provenance: {world: box, seed: null, sbl_version: 0.1.0}",
        "rules:",
        "  - id: '1'",
        "    when: (RedWall, %, 0) AND (WhiteFloor, %, 0)",
        "    action: FORWARD",
        "    then: (RedWall, >) OR NOT (WhiteFloor, ~)",
        "    complement: '3'",
        "  - id: '2'",
    ]


def test_strings_a_yaml_1_2_reader_would_take_for_numbers_are_quoted():
    model = WorldModel(
        rules=(
            Rule("0o17", TRUE, "F", TRUE),
            Rule("1e5", TRUE, "F", TRUE),
            Rule("0x1F", TRUE, "F", TRUE),
        ),
        provenance=Provenance(".inf", None, "1e3"),
    )
    text = dumps_yaml(model)
    assert "id: '0o17'" in text and "id: '1e5'" in text and "id: '0x1F'" in text
    assert loads_yaml(text) == model


@pytest.mark.parametrize("name", sorted(catalogue.EXAMPLE_MODELS))
def test_every_catalogue_model_round_trips(name):
    model = catalogue.EXAMPLE_MODELS[name]
    text = dumps_yaml(model)
    assert loads_yaml(text) == model
    assert dumps_yaml(loads_yaml(text)) == text


@settings(max_examples=40, deadline=None)
@given(strategies.world_models())
def test_yaml_round_trip_law(model):
    text = dumps_yaml(model)
    assert loads_yaml(text) == model
    assert dumps_yaml(loads_yaml(text)) == text


@settings(max_examples=40, deadline=None)
@given(strategies.rules(with_instance=True))
def test_observations_keep_their_numbers_exactly(rule):
    model = WorldModel(rules=(rule,))
    loaded = loads_yaml(dumps_yaml(model)).rules[0]
    for original, read in ((rule.before_past, loaded.before_past), (rule.after_past, loaded.after_past)):
        assert read == original
        assert [type(v) for s in read.features.values() for v in s] == [
            type(v) for s in original.features.values() for v in s
        ]


# The reusable located core


class Toy(BaseModel):
    """A stand-in for another file format (a world file) built on the same core."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)
    name: str
    size: tuple[int, int]


def test_the_located_core_serves_another_format():
    data, locator = load_located("name: box\nsize: [3, 4]\n", "box.yaml")
    assert validate_located(Toy, data, locator) == Toy(name="box", size=(3, 4))
    data, locator = load_located("name: box\nsize: [3]\n", "box.yaml")
    with pytest.raises(ModelFileError, match=r"box\.yaml:2:7: size: too few items: item 1 is missing"):
        validate_located(Toy, data, locator)
    data, locator = load_located("name: box\nsize: [3, four]\nname: again\ncolour: red\n", "box.yaml")
    with pytest.raises(ModelFileError) as caught:
        validate_located(Toy, data, locator)
    assert [str(p) for p in caught.value.problems] == [
        "box.yaml:2:11: size[1]: expected an integer, not string 'four'",
        "box.yaml:3:1: duplicate key 'name' (first at line 1)",
        "box.yaml:4:1: unknown field 'colour' (expected one of: name, size)",
    ]


def test_a_validator_can_locate_problems_below_its_field():
    from pydantic import field_validator

    class Grid(BaseModel):
        model_config = ConfigDict(extra="forbid", strict=True)
        cells: tuple[tuple[int, ...], ...]

        @field_validator("cells")
        @classmethod
        def _square(cls, cells):
            bad = [
                ((row, 0), f"row {row} is not {len(cells)} long", None, None)
                for row, r in enumerate(cells)
                if len(r) != len(cells)
            ]
            if bad:
                raise custom_error("not square", bad)
            return cells

    data, locator = load_located("cells:\n  - [1, 2]\n  - [3]\n", "g.yaml")
    with pytest.raises(ModelFileError) as caught:
        validate_located(Grid, data, locator)
    assert [str(p) for p in caught.value.problems] == ["g.yaml:3:6: cells[1][0]: row 1 is not 2 long"]


# The learner section


@st.composite
def models_with_learners(draw):
    model = draw(strategies.world_models(max_rules=3))
    state = draw(strategies.learner_states(tuple(rule.id for rule in model.rules)))
    return dataclasses.replace(model, learner=state)


@settings(max_examples=40, deadline=None)
@given(models_with_learners())
def test_a_learner_state_round_trips_exactly_through_yaml(model):
    text = dumps_yaml(model)
    loaded = loads_yaml(text)
    assert loaded == model and loaded.learner == model.learner
    assert loaded.learner.rng_state == model.learner.rng_state and loaded.learner.rng_inc == model.learner.rng_inc
    assert dumps_yaml(loaded) == text
    assert text.index("\nlearner:\n") > text.index("\nrules:")


def test_a_model_without_a_learner_writes_no_learner_section():
    assert "learner" not in dumps_yaml(WorldModel(actions=("FORWARD",)))


LEARNER = "learner:\n  seed: 7\n  rng_state: 340282366920938463463374607431768211455\n  rng_inc: 3\n"


@pytest.mark.parametrize(
    ("extra", "expected"),
    [
        ("  actions: true\n", "m.yaml:13:12: learner.actions: expected an integer, not boolean true"),
        ("  surprises: -1\n", "m.yaml:13:14: learner.surprises: must not be negative, not -1"),
        ("  rng_uinteger: 4294967296\n", "m.yaml:13:17: learner.rng_uinteger: must be at least 0 and below 4294967296"),
        (
            "  plan_failed_model: 5\n",
            "m.yaml:13:22: learner.plan_failed_model: plan_failed_at and plan_failed_model go",
        ),
        (
            "  goal_scene: {}\n  goal_condition: (RedWall, %, 0)\n",
            "m.yaml:14:19: learner.goal_condition: a goal is a scene or a condition, not both",
        ),
        ("  goal_condition: (RedWall, >)\n", "m.yaml:13:30: learner.goal_condition: a condition needs a value"),
        (
            "  plan:\n    - {action: FORWARD, rules: ['2'], expected: {}}\n",
            "m.yaml:14:33: learner: plan step 0: rule 2 does not exist",
        ),
        (
            "  failed_transitions:\n    - {before: {features: {RedWall: {size: -1, x: 0, y: 0}}}, rules: ['1']}\n",
            "m.yaml:14:44: learner.failed_transitions[0].before.features.RedWall.size: a size is not negative",
        ),
    ],
)
def test_a_bad_learner_section_is_refused_with_located_problems(extra, expected):
    found = problems(HEADER + rule_yaml() + LEARNER + extra)
    assert found[0].startswith(expected), found
