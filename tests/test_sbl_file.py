"""``.sbl`` world-model files: canonical output, loading, defaults and located problems."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import catalogue
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_rules import (
    DEFAULT_PRIORITY,
    FORMAT_VERSION,
    Condition,
    NotationError,
    Observation,
    Op,
    Prediction,
    Provenance,
    Rule,
    WorldModel,
    __version__,
    strategies,
)
from sbl_rules.notation import dumps_sbl, loads_sbl

DATA = Path(__file__).with_name("data")
BAD_FILES = sorted((DATA / "bad").glob("*.sbl"))
_EXPECT = re.compile(r"^# expect (\d+):(\d+) (.*)$", re.MULTILINE)


def problems_of(text: str, source: str = "<string>"):
    with pytest.raises(NotationError) as caught:
        loads_sbl(text, source=source)
    return caught.value.problems


@pytest.mark.parametrize("name", sorted(catalogue.EXAMPLE_MODELS))
def test_every_catalogue_model_round_trips(name):
    model = catalogue.EXAMPLE_MODELS[name]
    text = dumps_sbl(model)
    assert loads_sbl(text) == model
    assert dumps_sbl(loads_sbl(text)) == text


@pytest.mark.parametrize(("file", "name"), sorted(catalogue.CATALOGUE_FILES.items()))
def test_catalogue_files_are_current_and_load_back_equal(file, name):
    text = (DATA / "catalogue" / file).read_text(encoding="utf-8")
    assert text == dumps_sbl(catalogue.EXAMPLE_MODELS[name]), "regenerate with: python tests/catalogue.py"
    assert loads_sbl(text, source=file) == catalogue.EXAMPLE_MODELS[name]


def test_canonical_output_of_the_paper_box_model():
    assert dumps_sbl(catalogue.EXAMPLE_MODELS["paper_box"]).splitlines()[:7] == [
        "# sbl world model",
        "@format 1",
        "@actions FORWARD BACKWARD LEFT RIGHT",
        "@priority % ~ x> x< > < =",
        "@provenance world=box sbl=0.1.0",
        "",
        "Rule 1 ~ 3: (RedWall, %, 0) AND (WhiteFloor, %, 0) → FORWARD → (RedWall, >) OR NOT (WhiteFloor, ~)",
    ]


@settings(max_examples=60, deadline=None)
@given(strategies.world_models())
def test_generated_world_models_round_trip(model):
    text = dumps_sbl(model)
    assert loads_sbl(text) == model
    assert dumps_sbl(loads_sbl(text)) == text


def test_instances_round_trip_with_floats_and_sensors():
    before = Observation({"RedWall": (1200, 160.5, 70)}, {"Range": 190})
    after = Observation({"RedWall": (1500, 160.25, 70.125)}, {})
    rule = Rule(
        "1", Condition("RedWall", "%"), "FORWARD", Prediction("RedWall", ">"), before_past=before, after_past=after
    )
    text = dumps_sbl(WorldModel(actions=("FORWARD",), rules=(rule,)))
    assert "@instance 1 before {RedWall: 1200 160.5 70, Range: 190} after {RedWall: 1500 160.25 70.125}" in text
    assert loads_sbl(text).rules == (rule,)


def test_a_file_without_header_takes_the_defaults():
    model = loads_sbl("Rule 1: (RedWall, %, 0) → FORWARD → (RedWall, >)\n")
    assert model.actions == () and model.priority == DEFAULT_PRIORITY
    assert model.format_version == FORMAT_VERSION and model.provenance == Provenance()
    assert model.provenance.sbl_version == __version__
    assert loads_sbl("") == WorldModel()


def test_an_empty_provenance_line_means_nothing_is_known():
    assert loads_sbl("@provenance\n").provenance == Provenance(None, None, None)
    assert loads_sbl("@provenance seed=-3\n").provenance == Provenance(None, -3, None)


def test_provenance_values_with_spaces_and_hashes_are_quoted():
    model = WorldModel(provenance=Provenance('a "box" # 2', 5, "0.1.0+dev"))
    text = dumps_sbl(model)
    assert '@provenance world="a \\"box\\" # 2" seed=5 sbl=0.1.0+dev' in text
    assert loads_sbl(text) == model


def test_unlabelled_rules_are_numbered_by_position_skipping_used_ids():
    text = "\n".join(
        [
            "(A, %, 0) -> GO -> (A, >)",
            "Rule 2: (B, %, 0) -> GO -> (B, >)",
            "(C, %, 0) -> GO -> (C, >)",
            "Rule 4: (D, %, 0) -> GO -> (D, >)",
            "(E, %, 0) -> GO -> (E, >)",
        ]
    )
    assert [r.id for r in loads_sbl(text).rules] == ["1", "2", "3", "4", "5"]
    text = "\n".join(
        [
            "(A, %, 0) -> GO -> (A, >)",
            "(B, %, 0) -> GO -> (B, >)",
            "Rule 2: (C, %, 0) -> GO -> (C, >)",
            "Rule 3: (D, %, 0) -> GO -> (D, >)",
        ]
    )
    assert [r.id for r in loads_sbl(text).rules] == ["1", "4", "2", "3"]


def test_comments_blank_lines_crlf_bom_and_directives_anywhere():
    text = (
        "\ufeff# a model\r\n\r\nRule 1: (A, %, 0) -> GO -> (A, >)  # the first rule\r\n"
        "@instance 1 before {A: 1 2 3} after {A: 4 2 3}\r\n   @actions GO   # trailing\r\n"
    )
    model = loads_sbl(text)
    assert model.actions == ("GO",)
    assert model.rules[0].after_past == Observation({"A": (4, 2, 3)})


def test_priority_accepts_aliases_and_keeps_order():
    assert loads_sbl("@priority ≥ x> ~\n").priority == (Op.GE, Op.X_GT, Op.ABSENT)


def test_all_line_problems_are_reported_at_once():
    found = problems_of("Rule 1: (A, >>, 0) -> GO -> (A, >)\n@nope\nRule 2: (A, %, 0 -> GO -> (A, >)\n", source="m.sbl")
    assert [(p.source, p.line) for p in found] == [("m.sbl", 1), ("m.sbl", 2), ("m.sbl", 3)]


def test_model_problems_wait_until_every_line_is_well_formed():
    found = problems_of("Rule 1 ~ 2: (A, %, 0) -> GO -> (A, >)\nRule 2 ~ 1: (A, %, 0 -> GO -> (A, <=)\n")
    assert [p.line for p in found] == [2]


@pytest.mark.parametrize("path", BAD_FILES, ids=[p.name for p in BAD_FILES])
def test_every_bad_file_gives_exactly_its_expected_located_problems(path):
    text = path.read_text(encoding="utf-8")
    expected = [(int(line), int(column), message) for line, column, message in _EXPECT.findall(text)]
    assert expected, f"{path.name} declares no '# expect LINE:COL message' lines"
    found = problems_of(text, source=path.name)
    assert len(found) == len(expected), found
    for (line, column, message), problem in zip(expected, found, strict=True):
        assert (problem.source, problem.line, problem.column) == (path.name, line, column), problem
        assert message in problem.message, problem


def test_there_are_enough_bad_files():
    assert len(BAD_FILES) >= 12


def test_a_deep_rule_line_is_refused_with_its_file_line():
    text = "@actions GO\nRule 1: " + "NOT " * 30_000 + "(A, %, 0) -> GO -> (A, >)\n"
    found = problems_of(text, source="deep.sbl")
    assert [(p.line, p.column) for p in found] == [(2, 9 + 4 * 20_000)]
    assert "MAX_DEPTH" in found[0].message


def test_loads_takes_text_only():
    with pytest.raises(TypeError):
        loads_sbl(b"Rule 1: (A, %, 0) -> GO -> (A, >)")  # type: ignore[arg-type]


@settings(max_examples=40, deadline=None)
@given(strategies.world_models(max_rules=3), st.data())
def test_a_learner_state_round_trips_on_one_learner_line(model, data):
    state = data.draw(strategies.learner_states(tuple(rule.id for rule in model.rules)))
    model = dataclasses.replace(model, learner=state)
    text = dumps_sbl(model)
    assert text.endswith("}\n") and text.splitlines()[-1].startswith('@learner {"seed": ')
    assert text.splitlines()[-2] == ""
    assert loads_sbl(text) == model and dumps_sbl(loads_sbl(text)) == text


def test_learner_line_problems_are_located_inside_its_json():
    text = '@actions GO\nRule 1: (A, %, 0) → GO → (A, >)\n@learner {"seed": 1, "rng_state": -1, "rng_inc": 1, "x": 2}\n'
    found = problems_of(text, source="m.sbl")
    assert [(p.line, p.column, p.message) for p in found] == [
        (3, 35, "rng_state: must be at least 0 and below 340282366920938463463374607431768211456, not -1"),
        (3, 53, "unknown field 'x' (expected one of: " + found[1].message.split("(expected one of: ")[1]),
    ]
    assert problems_of('@learner {"seed": 1,\n', source="m.sbl")[0].line == 1
    assert "one line of JSON" in problems_of("@learner\n")[0].message
