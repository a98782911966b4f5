"""`sbl check` proves every complementary pair and abstract rule, and locates each violation."""

import catalogue
import pytest

from sbl_engine.cli import main
from sbl_rules import dumps_sbl
from sbl_rules.io import dumps_json, dumps_yaml, rule_positions

NOT_COMPLEMENTARY = """@actions RIGHT
# the paper's Rules 10 and 11 (section VII.C), as printed
Rule 10 ~ 11: (RedWall, %, 0) AND (RedWall, <, 5000) → RIGHT → (RedWall, >)
  Rule 11 ~ 10: (RedWall, %, 0) AND NOT (RedWall, <, 5000) → RIGHT → (RedWall, >=)
Abstract Rule 12 from 10, 11: (RedWall, %, 0) → RIGHT → (RedWall, x<)
"""


def run_check(tmp_path, capsys, name, text):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    status = main(["check", str(path)])
    return status, capsys.readouterr().out.splitlines(), str(path)


def test_a_pair_that_is_not_complementary_is_reported_at_its_rule(tmp_path, capsys):
    status, lines, path = run_check(tmp_path, capsys, "set_c.sbl", NOT_COMPLEMENTARY)
    assert status == 1
    assert any(line.startswith(f"{path}:3:1: ") and "10 and 11" in line and "counterexample" in line for line in lines)
    assert any(line.startswith(f"{path}:5:1: ") and "12" in line for line in lines)


@pytest.mark.parametrize("suffix, dump", [(".yaml", dumps_yaml), (".json", dumps_json)])
def test_violations_are_located_in_yaml_and_json_too(tmp_path, capsys, suffix, dump):
    model = catalogue.EXAMPLE_MODELS["paper_set_c"]
    status, lines, path = run_check(tmp_path, capsys, "set_c" + suffix, dump(model))
    text = (tmp_path / ("set_c" + suffix)).read_text()
    where = rule_positions(text, suffix[1:], path)
    assert status == 1 and lines
    rule_lines = {f"{path}:{line}:{column}:" for line, column in where.values()}
    assert all(line.split(" ", 1)[0] in rule_lines for line in lines)


@pytest.mark.parametrize("name", sorted(set(catalogue.EXAMPLE_MODELS) - {"paper_set_c"}))
def test_every_sound_catalogue_model_proves(tmp_path, capsys, name):
    status, lines, path = run_check(tmp_path, capsys, f"{name}.sbl", dumps_sbl(catalogue.EXAMPLE_MODELS[name]))
    assert (status, lines) == (0, [f"{path}: ok"])


def test_rule_positions_find_labels_and_mappings():
    assert rule_positions(NOT_COMPLEMENTARY, "sbl") == {"10": (3, 1), "11": (4, 3), "12": (5, 1)}
    yaml_text = "sbl: world-model\nversion: 1\nrules:\n  - id: '7'\n    when: TRUE\n    action: A\n    then: TRUE\n"
    assert rule_positions(yaml_text, "yaml") == {"7": (4, 5)}
