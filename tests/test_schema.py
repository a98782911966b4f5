"""The committed JSON Schema: current with the file models, and true of the example files."""

from __future__ import annotations

import functools
import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import catalogue
import jsonschema
import pytest
from hypothesis import given, settings

from sbl_rules import strategies
from sbl_rules.io import dumps_json, dumps_yaml, load_located
from sbl_rules.io.schema import SCHEMA_FILE, committed_schema_text, main, schema_text, world_model_schema

ROOT = Path(__file__).resolve().parent.parent
COMMITTED = ROOT / "schemas" / SCHEMA_FILE
MODELS = sorted((ROOT / "tests" / "data" / "models").iterdir())


@functools.cache
def validator() -> jsonschema.protocols.Validator:
    schema = json.loads(COMMITTED.read_text(encoding="utf-8"))
    cls = jsonschema.validators.validator_for(schema)
    cls.check_schema(schema)
    return cls(schema)


def plain(path_or_text: Path | str, syntax: str = "yaml") -> object:
    """The data of a file as ``json`` would give it (lists, not tuples)."""
    text = path_or_text.read_text(encoding="utf-8") if isinstance(path_or_text, Path) else path_or_text
    data, _ = load_located(text, syntax=syntax)  # type: ignore[arg-type]
    return json.loads(json.dumps(data))


def test_the_committed_schema_is_current():
    assert COMMITTED.read_text(encoding="utf-8") == schema_text(), "regenerate: python scripts/generate_schemas.py"


def test_the_schema_is_valid_draft_2020_12():
    schema = world_model_schema()
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    jsonschema.Draft202012Validator.check_schema(schema)
    assert set(schema["$defs"]) >= {"ConditionClause", "PredictionClause", "RuleV1", "ObservationV1"}


def test_the_installed_schema_is_the_committed_one(monkeypatch):
    if importlib.util.find_spec("sbl_rules.schemas") is None:
        # A source checkout: map the package onto schemas/ as the installed package-dir does.
        spec = importlib.util.spec_from_file_location(
            "sbl_rules.schemas", ROOT / "schemas" / "__init__.py", submodule_search_locations=[str(ROOT / "schemas")]
        )
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        monkeypatch.setitem(sys.modules, "sbl_rules.schemas", module)
    assert committed_schema_text() == schema_text()


@pytest.mark.parametrize("path", MODELS, ids=lambda p: p.name)
def test_every_example_model_file_meets_the_schema(path):
    errors = list(validator().iter_errors(plain(path, "json" if path.suffix == ".json" else "yaml")))
    assert errors == []


@pytest.mark.parametrize(
    ("name", "complaint"),
    [
        ("unknown_field.yaml", "'complment' was unexpected"),
        ("unknown_field.json", "'comment' was unexpected"),
        ("wrong_types.yaml", "is not of type 'string'"),
        ("wrong_types.json", "is not of type 'array'"),
        ("unsupported_version.yaml", "1 was expected"),
        ("unknown_operator_structured.yaml", "is not valid under any of the given schemas"),
        ("unknown_priority_operator.yaml", "'z>' is not one of"),
        ("not_a_world_model.yaml", "'world-model' was expected"),
    ],
)
def test_the_schema_refuses_what_sbl_refuses(name, complaint):
    path = ROOT / "tests" / "data" / "bad" / name
    messages = [
        error.message for error in validator().iter_errors(plain(path, path.suffix.lstrip(".").replace("yml", "yaml")))
    ]
    assert any(complaint in message for message in messages), messages


def test_the_schema_accepts_structured_clauses_and_refuses_unknown_clause_keys():
    check = validator()
    rule = {"id": "1", "action": "F", "then": {"or": [{"feature": "A", "op": ">"}, "(B, ~)", False]}}
    good = {
        "sbl": "world-model",
        "version": 1,
        "rules": [{**rule, "when": {"not": {"feature": "A", "op": "x≤", "value": 3}}}],
    }
    bad = {"sbl": "world-model", "version": 1, "rules": [{**rule, "when": {"nand": []}}]}
    assert list(check.iter_errors(good)) == []
    assert list(check.iter_errors(bad)) != []


@pytest.mark.parametrize("name", sorted(catalogue.EXAMPLE_MODELS))
def test_dumped_catalogue_models_meet_the_schema(name):
    model = catalogue.EXAMPLE_MODELS[name]
    check = validator()
    assert list(check.iter_errors(plain(dumps_yaml(model)))) == []
    assert list(check.iter_errors(json.loads(dumps_json(model)))) == []


@settings(max_examples=20, deadline=None)
@given(strategies.world_models())
def test_every_dumped_model_meets_the_schema(model):
    assert list(validator().iter_errors(json.loads(dumps_json(model)))) == []


def test_the_generator_checks_and_writes(tmp_path, capsys):
    target = tmp_path / SCHEMA_FILE
    assert main(["--check", str(target)]) == 1
    assert main([str(target)]) == 0
    assert target.read_text(encoding="utf-8") == schema_text()
    assert main(["--check", str(target)]) == 0
    assert "out of date" in capsys.readouterr().out


def test_the_schema_module_imports_nothing_heavy():
    code = "import sys, sbl_rules.io.schema; print(' '.join(sys.modules))"
    loaded = set(
        subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    )
    assert not {m for m in loaded if m.split(".")[0] in ("numpy", "cv2", "pymunk", "z3", "gymnasium", "sbl_engine")}
