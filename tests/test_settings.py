"""The settings object: one set of defaults, files any subset may be given in, saved with the model."""

import json
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import ValidationError

from sbl_engine.cli import main
from sbl_engine.experiments.run import run_learning
from sbl_engine.learner import Agent
from sbl_engine.learner.agent import planner_settings, resumed_settings
from sbl_engine.settings import (
    ActingSettings,
    BeyondSettings,
    LearnerSettings,
    PlanningSettings,
    Settings,
    load_settings,
    parse_settings,
    settings_json_schema,
    settings_schema_text,
    settings_yaml,
)
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import ModelError, ModelFileError
from sbl_rules.io.formats import load_model

ROOT = Path(__file__).resolve().parents[1]

SECTIONS = {"learner": LearnerSettings, "planner": PlanningSettings, "acting": ActingSettings, "beyond": BeyondSettings}


def _values(model: type) -> st.SearchStrategy:
    """Valid values for every field of a section, drawn from its JSON Schema's types and bounds (a rule's
    trials before forgetting below half the default horizon, which must be twice them)."""
    fields = {}
    for name, spec in model.model_json_schema()["properties"].items():
        if "enum" in spec:
            fields[name] = st.sampled_from(spec["enum"])
        elif "anyOf" in spec:
            choices = [option.get("enum", [None]) for option in spec["anyOf"]]
            fields[name] = st.sampled_from([value for group in choices for value in group])
        elif spec["type"] == "boolean":
            fields[name] = st.booleans()
        elif spec["type"] == "integer":
            fields[name] = st.integers(spec.get("minimum", 0), 16 if name == "forget_min_trials" else 5000)
        else:
            fields[name] = st.floats(spec.get("minimum", 0.0), spec.get("maximum", 100.0), allow_nan=False)
    return st.fixed_dictionaries({}, optional=fields)


any_settings = st.builds(
    lambda parts: Settings.model_validate(parts),
    st.fixed_dictionaries({}, optional={name: _values(model) for name, model in SECTIONS.items()}),
)


def test_agent_run_learning_and_the_command_line_share_one_set_of_defaults(monkeypatch, capsys):
    import sbl_engine.experiments.run as run

    assert Agent(SymbolicWorld()).settings == Settings()
    assert run_learning(max_actions=1).agent.settings == Settings()
    seen = []

    def recording(**arguments):
        result = run_learning(**arguments)
        seen.append(result.agent.settings)
        return result

    monkeypatch.setattr(run, "run_learning", recording)
    assert main(["learn", "--max-actions", "1", "--json"]) == 0
    capsys.readouterr()
    assert seen == [Settings()]


def test_the_defaults_are_the_robots():
    defaults = Settings()
    assert (defaults.learner.reasons, defaults.acting.explore_by, defaults.acting.approach) == (
        "evidence",
        "effect",
        "in-view",
    )
    assert (defaults.acting.step_check, defaults.acting.until) == ("rules", "plan")
    assert (defaults.planner.magnitudes, defaults.planner.combinations) == ("feature", 1)
    assert not any(getattr(defaults.beyond, name) for name in ("branching", "success_rates", "forget"))


def test_of_names_fields_alone_and_refuses_a_name_that_is_no_setting():
    chosen = Settings.of(reasons="first", budget=900, forget=True)
    assert chosen.changes() == {"learner": {"reasons": "first"}, "planner": {"budget": 900}, "beyond": {"forget": True}}
    assert Settings().changes() == {}
    with pytest.raises(ModelError, match="no setting named 'budgt'"):
        Settings.of(budgt=3)
    with pytest.raises(ValidationError):
        Settings.of(budget=0)
    with pytest.raises(ValidationError):
        Settings(planner={"budget": 10, "depth": 3})


def test_settings_are_immutable():
    with pytest.raises(ValidationError):
        Settings().planner.budget = 3  # type: ignore[misc]


@settings(max_examples=60, deadline=None)
@given(any_settings)
def test_the_commented_yaml_reads_back_as_the_same_settings(chosen):
    assert parse_settings(settings_yaml(chosen)) == chosen
    assert Settings.from_data(chosen.to_data()) == chosen
    assert Settings.model_validate(chosen.changes()) == chosen


@settings(max_examples=60, deadline=None)
@given(any_settings, any_settings)
def test_differences_name_exactly_the_fields_that_differ(one, other):
    named = one.differences(other)
    assert (named == []) == (one == other)
    for name in named:
        section, field = name.split(".")
        assert getattr(getattr(one, section), field) != getattr(getattr(other, section), field)


def test_the_planner_pays_for_doubt_only_when_success_rates_are_counted():
    assert planner_settings(Settings()).reliability_cost == 0.0
    assert planner_settings(Settings.of(success_rates=True)).reliability_cost == Settings().planner.reliability_cost
    assert planner_settings(Settings.of(budget=77)).budget == 77


def test_a_subset_file_keeps_the_defaults_for_the_rest(tmp_path):
    path = tmp_path / "mine.yaml"
    path.write_text("acting:\n  explore_by: action\n", encoding="utf-8")
    assert load_settings(path) == Settings.of(explore_by="action")
    nothing = tmp_path / "nothing.yaml"
    nothing.write_text("kind: settings\n", encoding="utf-8")
    assert load_settings(nothing) == Settings()
    nothing.write_text("", encoding="utf-8")
    with pytest.raises(ModelFileError, match="the file is empty"):
        load_settings(nothing)
    as_json = tmp_path / "mine.json"
    as_json.write_text(json.dumps({"planner": {"budget": 50}}), encoding="utf-8")
    assert load_settings(as_json) == Settings.of(budget=50)


@pytest.mark.parametrize(
    ("text", "where", "message"),
    [
        ("kind: settings\nlearner:\n  reasns: first\n", "3:3", "unknown field 'reasns' (did you mean 'reasons'?)"),
        ("kind: settings\nplanner:\n  budget: 0\n", "3:11", "greater than or equal to 1"),
        ("kind: settings\nacting:\n  approach: sometimes\n", "3:13", "'in-view' or 'off'"),
        ("kind: world\n", "1:7", "not a settings file"),
        ("kind: settings\nplannr: {}\n", "2:1", "unknown field 'plannr' (did you mean 'planner'?)"),
    ],
)
def test_a_bad_settings_file_is_located(tmp_path, text, where, message):
    path = tmp_path / "bad.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ModelFileError) as raised:
        load_settings(path)
    first = str(raised.value).splitlines()[0]
    assert first.startswith(f"{path}:{where}: ") and message in first


def test_sbl_check_validates_settings_files(tmp_path, capsys):
    good, bad = tmp_path / "good.yaml", tmp_path / "bad.yaml"
    good.write_text(settings_yaml(Settings.of(reasons="first")), encoding="utf-8")
    bad.write_text("kind: settings\nbeyond:\n  forget: maybe\n", encoding="utf-8")
    assert main(["check", str(good)]) == 0
    assert capsys.readouterr().out == f"{good}: ok\n"
    assert main(["check", str(bad)]) == 1
    assert capsys.readouterr().out.startswith(f"{bad}:3:11: ")


def test_sbl_settings_prints_the_defaults_with_the_schema_line(capsys, tmp_path):
    assert main(["settings"]) == 0
    text = capsys.readouterr().out
    first = text.splitlines()[0]
    assert first.startswith("# yaml-language-server: $schema=") and first.endswith("settings.schema.json")
    assert parse_settings(text) == Settings()
    assert max(len(line) for line in text.splitlines()[1:]) <= 100
    out = tmp_path / "all.yaml"
    source = tmp_path / "some.yaml"
    source.write_text("planner: {budget: 5}\n", encoding="utf-8")
    assert main(["settings", "--from", str(source), "--out", str(out)]) == 0
    assert load_settings(out) == Settings.of(budget=5)


def test_the_committed_schema_is_generated_and_describes_every_field():
    committed = (ROOT / "schemas" / "settings.schema.json").read_text(encoding="utf-8")
    assert committed == settings_schema_text(), "regenerate with python scripts/generate_schemas.py"
    schema = settings_json_schema()
    for section, model in SECTIONS.items():
        properties = schema["$defs"][model.__name__]["properties"]
        assert set(properties) == set(model.model_fields)
        assert all(spec.get("description") for spec in properties.values()), section


def test_settings_files_validate_against_the_schema():
    import jsonschema

    schema = settings_json_schema()
    jsonschema.validate(Settings.of(reasons="first").model_dump(), schema)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({"planner": {"budget": 0}}, schema)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({"planner": {"budgt": 3}}, schema)


def test_the_settings_are_saved_with_the_model_and_restored_on_resume():
    chosen = Settings.of(explore_by="action", budget=300)
    agent = Agent(SymbolicWorld(), seed=3, settings=chosen)
    agent.run(20)
    model = agent.to_model()
    assert model.learner is not None and Settings.from_data(model.learner.settings) == chosen
    again = Agent.resume(model, environment=SymbolicWorld())
    assert again.settings == chosen
    with pytest.raises(ModelError, match=r"settings planner\.budget is 600, but the model was learned with 300"):
        Agent.resume(model, environment=SymbolicWorld(), settings=Settings.of(explore_by="action"))


def test_a_state_saved_without_settings_resumes_with_the_given_or_the_defaults():
    from dataclasses import replace

    state = replace(Agent(SymbolicWorld()).state(), settings=None)
    assert resumed_settings(state) == Settings()
    assert resumed_settings(state, Settings.of(budget=9)) == Settings.of(budget=9)
    broken = replace(state, settings={"planner": {"budget": -1}})
    with pytest.raises(ModelError, match=r"the model's saved settings: planner\.budget"):
        resumed_settings(broken)


def _learn(*argv: str) -> int:
    return main(["learn", "--preset", "B", "--max-actions", "30", "--goal-scene", "red-blue", *argv])


def test_a_run_stopped_and_resumed_with_no_flags_saves_the_model_an_uninterrupted_run_saves(tmp_path, capsys):
    mine = tmp_path / "mine.yaml"
    mine.write_text("acting:\n  explore_by: action\nplanner:\n  budget: 200\n", encoding="utf-8")
    whole, part = tmp_path / "whole.yaml", tmp_path / "part.yaml"
    base = ["--seed", "4", "--settings", str(mine), "--goal-after", "12"]
    assert _learn(*base, "--out", str(whole), "--json") == 0
    assert (
        main(["learn", "--preset", "B", *base, "--max-actions", "8", "--goal-scene", "red-blue", "--out", str(part)])
        == 0
    )
    assert main(["learn", "--resume", str(part), "--max-actions", "30", "--out", str(part)]) == 0
    capsys.readouterr()
    assert part.read_bytes() == whole.read_bytes()
    assert Settings.from_data(load_model(part).learner.settings) == load_settings(mine)


@pytest.mark.parametrize(
    ("option", "value", "named"),
    [
        ("--seed", "5", "--seed 5 conflicts with"),
        ("--preset", "C", "--preset C conflicts with"),
        ("--world", "box-quiet", "--world box-quiet conflicts with"),
        ("--settings", "OTHER", "settings planner.budget is 600, but the model was learned with 200"),
    ],
)
def test_a_resume_that_names_another_seed_preset_world_or_settings_exits_2_naming_it(
    tmp_path, capsys, option, value, named
):
    mine, other = tmp_path / "mine.yaml", tmp_path / "other.yaml"
    mine.write_text("planner:\n  budget: 200\n", encoding="utf-8")
    other.write_text("planner:\n  budget: 600\n", encoding="utf-8")
    saved = tmp_path / "saved.yaml"
    assert (
        main(
            [
                "learn",
                "--preset",
                "B",
                "--seed",
                "4",
                "--settings",
                str(mine),
                "--max-actions",
                "3",
                "--out",
                str(saved),
            ]
        )
        == 0
    )
    capsys.readouterr()
    given = str(other) if value == "OTHER" else value
    assert main(["learn", "--resume", str(saved), "--max-actions", "6", option, given]) == 2
    err = capsys.readouterr().err.strip()
    assert named in err and len(err.splitlines()) == 1 and "Traceback" not in err
    same = ["--seed", "4", "--preset", "B", "--world", "box", "--settings", str(mine)]
    assert main(["learn", "--resume", str(saved), "--max-actions", "6", "--json", *same]) == 0
