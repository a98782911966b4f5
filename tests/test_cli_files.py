"""``sbl check``, ``sbl convert`` and ``sbl fmt`` on files; atomic saving."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import catalogue
import pytest

from sbl_engine.cli import check as check_command
from sbl_engine.cli import main
from sbl_rules import Problem
from sbl_rules.io import MAX_FILE_SIZE, dumps_json, dumps_yaml, load_model, save_model
from sbl_rules.io import formats as formats_module
from sbl_rules.notation import dumps_sbl

DATA = Path(__file__).with_name("data")
# World files (world_*) have their own corpus test in test_world_check.py.
BAD = sorted(
    p for p in (DATA / "bad").iterdir() if p.suffix in (".yaml", ".yml", ".json") and not p.name.startswith("world_")
)
GOOD = sorted((DATA / "models").iterdir())

EXPECTED_FIRST_PROBLEM = {
    "abstract_with_complement.yaml": "10:17: rules[0].complement: rule 5: an abstract rule has no complement",
    "alias_bomb.yaml": "6:8: aliases expand to more than 100000 nodes (an alias bomb?)",
    "bad_abstraction.yaml": "17:5: the predictions of abstract rule 5 are not the difference of rules 1 and 3;",
    "bad_indentation.yaml": "7:4: YAML syntax error: did not find expected '-' indicator",
    "bad_observation.yaml": "11:25: rules[0].before_past.features.RedWall.size: a size is not negative, not -5",
    "binary_junk.yaml": "1:1: not UTF-8 text: byte 0x89 cannot be decoded",
    "clause_kind_mismatch.yaml": "6:22: rules[0].when: a condition needs a value",
    "dangling_complement.yaml": "9:17: rule 1: complement 3 does not exist",
    "duplicate_key.yaml": "9:5: duplicate key 'action' (first at line 7)",
    "duplicate_rule_id.yaml": "9:9: duplicate rule id 1",
    "empty.yaml": "1:1: the file is empty: no YAML document in it",
    "infinite_value.yaml": "6:46: rules[0].when.value: a comparison value is a finite number, not float inf",
    "learner_bad_rng.yaml": "11:14: learner.rng_state: expected an integer, not string '2097420877583534791616957",
    "learner_unknown_field.yaml": "18:3: unknown field 'goal_scen' (did you mean 'goal_scene'?)",
    "learner_unknown_rule.yaml": "13:17: learner: next_rule_id must be at least 1",
    "missing_version.yaml": "1:1: missing field 'version'",
    "nan_value.yaml": "11:25: rules[0].before_past.features.RedWall.size: must be a finite number, not nan",
    "non_utf8.yaml": "3:6: not UTF-8 text: byte 0xe9 cannot be decoded",
    "not_complementary.yaml": "7:5: the predictions of rules 1 and 2 are not exact complements;",
    "not_a_world_model.yaml": "1:6: not a world-model file: sbl is 'world', a world model has sbl: world-model",
    "notation_error.yaml": "7:46: rules[0].when: unexpected end of input: expected ')'",
    "nul_byte.yaml": "3:14: a NUL character (is this a binary file?): not allowed in a YAML file",
    "one_sided_complement.yaml": "9:17: rule 1: complement 2 does not name 1 back",
    "pair_of_two_actions.yaml": "10:17: rule 1: complement 2 has another action",
    "python_tag.yaml": "3:10: unsupported YAML tag 'tag:yaml.org,2002:python/object/apply:os.system'",
    "self_complement.yaml": "9:17: rules[0].complement: rule 1: a rule cannot be its own complement",
    "several_problems.yaml": "3:20: actions[1]: action FORWARD is listed twice",
    "too_deep.yaml": "3:507: nested deeper than 500 levels, the YAML limit",
    "two_documents.yaml": "4:1: a second YAML document: a file holds one document",
    "undeclared_action.yaml": "7:13: rule 1: action LEFT is not among the model's actions",
    "unknown_field.yaml": "9:5: unknown field 'complment' (did you mean 'complement'?)",
    "unknown_operator.yaml": "6:44: rules[0].when: unknown operator '%%'",
    "unknown_operator_structured.yaml": "9:37: rules[0].when.and[1].op: unknown operator '=>'",
    "unknown_priority_operator.yaml": "4:22: priority[2]: unknown operator 'z>'",
    "unquoted_notation_in_flow.yaml": "5:29: YAML syntax error: found character that cannot start any token",
    "unsupported_version.yaml": "2:10: unsupported format version 2: this sbl reads version 1",
    "wrong_types.yaml": "4:32: provenance.seed: expected an integer, not string '7'",
    "not_a_mapping.yml": "1:1: a world-model file holds a mapping",
    "only_comments.yml": "1:1: the file is empty: no YAML document in it",
    "tab_indentation.yml": "4:1: YAML syntax error: a tab character here; YAML indents with spaces",
    "duplicate_key.json": "4:3: duplicate key 'version' (first at line 3)",
    "empty.json": "1:1: the file is empty: no JSON value in it",
    "infinite_value.json": "2:66: rules[0].when.value: a comparison value is a finite number, not float inf",
    "nan_value.json": "6:66: NaN is not a JSON value (JSON has no NaN or infinity)",
    "notation_error.json": "6:52: rules[0].when: unexpected 'Wall': expected ','",
    "overlapping_pair.json": "6:5: the conditions of rules 1 and 2 overlap;",
    "single_quotes.json": "1:2: expected a string key in double quotes",
    "syntax_error.json": "1:60: expected a JSON value, found '],'",
    "too_deep.json": "1:50046: nested deeper than 50000 levels, the JSON limit",
    "unknown_field.json": "5:89: unknown field 'comment'",
    "unsupported_version.json": "3:14: unsupported format version 3: this sbl reads version 1",
    "wrong_types.json": "4:14: actions: expected a list, not string 'FORWARD'",
    "zeros.json": "1:1: a NUL character (is this a binary file?): not allowed in a JSON file",
    "settings_bad_value.yaml": "3:10: acting.until: input should be 'plan' or 'seen'",
    "settings_unknown_key.yaml": "3:3: unknown field 'budgt' (did you mean 'budget'?)",
}


def run(capsys, *argv: str) -> tuple[int, str, str]:
    status = main(list(argv))
    captured = capsys.readouterr()
    return status, captured.out, captured.err


# sbl check


def test_the_corpus_is_large_enough_and_fully_expected():
    assert len(BAD) >= 20
    assert sorted(EXPECTED_FIRST_PROBLEM) == sorted(p.name for p in BAD)


@pytest.mark.parametrize("path", BAD, ids=lambda p: p.name)
def test_every_bad_file_gives_located_problems_and_exit_1(capsys, path):
    status, out, err = run(capsys, "check", str(path))
    assert status == 1 and err == ""
    lines = out.splitlines()
    assert lines and all(re.match(rf"{re.escape(str(path))}:\d+:\d+: \S", line) for line in lines), lines
    assert lines[0].startswith(f"{path}:{EXPECTED_FIRST_PROBLEM[path.name]}"), lines[0]


def test_every_problem_of_a_file_is_printed(capsys):
    path = DATA / "bad" / "several_problems.yaml"
    _, out, _ = run(capsys, "check", str(path))
    assert [line.removeprefix(f"{path}:") for line in out.splitlines()] == [
        "3:20: actions[1]: action FORWARD is listed twice",
        "8:21: rules[0].then: unknown operator '>>': expected one of "
        "% ~ < <= = != >= > x< x<= x= x!= x>= x> y< y<= y= y!= y>= y>",
        "9:15: rules[0].abstract: expected true or false, not string 'no'",
        "10:9: rules[1].id: invalid rule id 'two words': expected e.g. 3, 1.2 or R7",
    ]


@pytest.mark.parametrize("path", GOOD, ids=lambda p: p.name)
def test_every_example_model_checks_ok(capsys, path):
    assert run(capsys, "check", str(path)) == (0, f"{path}: ok\n", "")


def test_check_reports_each_file_and_is_quiet_with_q(capsys):
    good, bad = str(GOOD[0]), str(DATA / "bad" / "empty.yaml")
    status, out, _ = run(capsys, "check", good, bad)
    assert status == 1 and out == f"{good}: ok\n{bad}:1:1: the file is empty: no YAML document in it\n"
    assert run(capsys, "check", "-q", good) == (0, "", "")


def test_check_reads_sbl_files_too(capsys):
    assert run(capsys, "check", str(DATA / "catalogue" / "paper.sbl"))[0] == 0
    status, out, _ = run(capsys, "check", str(DATA / "bad" / "unknown_operator.sbl"))
    assert status == 1 and re.match(r".*unknown_operator\.sbl:\d+:\d+: ", out)


def test_missing_files_directories_and_unknown_extensions_are_problems(capsys, tmp_path):
    text_file = tmp_path / "notes.txt"
    text_file.write_text("hello", encoding="utf-8")
    status, out, _ = run(capsys, "check", str(tmp_path / "none.yaml"), str(tmp_path), str(text_file))
    assert status == 1
    assert out.splitlines() == [
        f"{tmp_path / 'none.yaml'}:1:1: cannot read the file: No such file or directory",
        f"{tmp_path}:1:1: is a directory, not a model file",
        f"{text_file}:1:1: extension '.txt': expected .yaml, .yml, .json or .sbl",
    ]


def test_a_file_over_the_size_limit_is_refused(capsys, tmp_path):
    huge = tmp_path / "huge.yaml"
    with open(huge, "wb") as stream:
        stream.truncate(MAX_FILE_SIZE + 1)
    assert run(capsys, "check", str(huge)) == (1, f"{huge}:1:1: the file is larger than 64 MiB, the limit\n", "")


def test_a_plugged_in_checker_runs_on_every_loaded_model(capsys, monkeypatch):
    seen = []

    def no_abstract_rules(model, source):
        seen.append(source)
        return [Problem(source, 1, 1, f"rule {r.id} is abstract") for r in model.rules if r.abstract]

    monkeypatch.setattr(check_command, "CHECKERS", [no_abstract_rules])
    path, empty = str(DATA / "models" / "paper_box.yaml"), str(DATA / "bad" / "empty.yaml")
    assert run(capsys, "check", path, empty) == (
        1,
        f"{path}:1:1: rule 5 is abstract\n{empty}:1:1: the file is empty: no YAML document in it\n",
        "",
    )
    assert seen == [path]


def test_check_as_a_process_prints_no_traceback():
    paths = [str(DATA / "bad" / name) for name in ("binary_junk.yaml", "too_deep.json", "alias_bomb.yaml")]
    result = subprocess.run(
        [sys.executable, "-m", "sbl_engine.cli", "check", *paths], capture_output=True, text=True, check=False
    )
    assert result.returncode == 1
    assert "Traceback" not in result.stdout + result.stderr
    assert len(result.stdout.splitlines()) == 3 and result.stderr == ""


# sbl convert


@pytest.mark.parametrize(("source", "target"), [("yaml", "json"), ("json", "sbl"), ("sbl", "yml"), ("yaml", "yaml")])
def test_convert_keeps_the_model(capsys, tmp_path, source, target):
    model = catalogue.EXAMPLE_MODELS["examples"]
    origin = tmp_path / f"in.{source}"
    origin.write_text({"yaml": dumps_yaml, "json": dumps_json, "sbl": dumps_sbl}[source](model), encoding="utf-8")
    output = tmp_path / f"out.{target}"
    assert run(capsys, "convert", str(origin), str(output)) == (0, "", "")
    assert load_model(output) == model
    assert output.read_text(encoding="utf-8") == {
        "yaml": dumps_yaml,
        "yml": dumps_yaml,
        "json": dumps_json,
        "sbl": dumps_sbl,
    }[target](model)


def test_convert_refuses_an_unknown_extension_as_a_usage_error(capsys, tmp_path):
    status, out, err = run(capsys, "convert", str(GOOD[0]), str(tmp_path / "out.toml"))
    assert (status, out) == (2, "") and "extension '.toml': expected .yaml, .yml, .json or .sbl" in err
    assert not (tmp_path / "out.toml").exists()


def test_convert_of_a_bad_file_leaves_the_output_alone(capsys, tmp_path):
    output = tmp_path / "out.json"
    output.write_text("old", encoding="utf-8")
    bad = DATA / "bad" / "unknown_field.yaml"
    assert run(capsys, "convert", str(bad), str(output)) == (
        1,
        f"{bad}:9:5: unknown field 'complment' (did you mean 'complement'?)\n",
        "",
    )
    assert output.read_text(encoding="utf-8") == "old"


def test_argparse_usage_errors_exit_2(capsys):
    with pytest.raises(SystemExit) as caught:
        main(["convert", "only-one.yaml"])
    assert caught.value.code == 2


# sbl fmt


def test_fmt_rewrites_canonically_keeping_the_leading_comments(capsys, tmp_path):
    path = tmp_path / "authored.yaml"
    shutil.copy(DATA / "models" / "authored.yaml", path)
    assert run(capsys, "fmt", "--check", str(path)) == (1, f"{path}: would reformat\n", "")
    assert path.read_bytes() == (DATA / "models" / "authored.yaml").read_bytes()
    assert run(capsys, "fmt", str(path)) == (0, f"{path}: reformatted\n", "")
    text = path.read_text(encoding="utf-8")
    assert text.startswith(
        "# yaml-language-server: $schema=../../../schemas/world-model.schema.json\n#\n# A hand-written"
    )
    assert text.endswith(dumps_yaml(load_model(DATA / "models" / "authored.yaml")))
    assert load_model(path) == load_model(DATA / "models" / "authored.yaml")
    inode = path.stat().st_ino
    assert run(capsys, "fmt", str(path)) == (0, "", "")
    assert run(capsys, "fmt", "--check", str(path)) == (0, "", "")
    assert path.stat().st_ino == inode


@pytest.mark.parametrize("name", ["authored.json", "minimal.yml"])
def test_fmt_of_other_files(capsys, tmp_path, name):
    path = tmp_path / name
    shutil.copy(DATA / "models" / name, path)
    assert run(capsys, "fmt", str(path)) == (0, f"{path}: reformatted\n", "")
    assert run(capsys, "fmt", "--check", str(path)) == (0, "", "")


def test_fmt_leaves_canonical_files_and_reports_bad_ones(capsys, tmp_path):
    canonical = tmp_path / "paper.sbl"
    shutil.copy(DATA / "catalogue" / "paper.sbl", canonical)
    bad = tmp_path / "bad.json"
    shutil.copy(DATA / "bad" / "wrong_types.json", bad)
    before = bad.read_bytes()
    status, out, _ = run(capsys, "fmt", str(canonical), str(bad))
    assert status == 1 and out.splitlines()[0] == f"{bad}:4:14: actions: expected a list, not string 'FORWARD'"
    assert bad.read_bytes() == before


def test_the_committed_canonical_examples_are_current():
    for name, model in (("paper_box", "paper_box"), ("examples", "examples")):
        expected = catalogue.EXAMPLE_MODELS[model]
        assert (DATA / "models" / f"{name}.yaml").read_text(encoding="utf-8") == dumps_yaml(expected)
        assert (DATA / "models" / f"{name}.json").read_text(encoding="utf-8") == dumps_json(expected)


# Atomic saving


def test_save_model_writes_by_extension(tmp_path):
    model = catalogue.EXAMPLE_MODELS["paper_box"]
    for name in ("m.yaml", "m.json", "m.sbl"):
        save_model(model, tmp_path / name)
        assert load_model(tmp_path / name) == model
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.json", "m.sbl", "m.yaml"]


def test_a_failed_save_keeps_the_old_file_and_leaves_no_temporary(tmp_path, monkeypatch):
    path = tmp_path / "model.yaml"
    path.write_text("old contents\n", encoding="utf-8")

    def failing_fsync(fd):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fsync", failing_fsync)
    with pytest.raises(OSError, match="No space left"):
        save_model(catalogue.EXAMPLE_MODELS["examples"], path)
    assert path.read_text(encoding="utf-8") == "old contents\n"
    assert [p.name for p in tmp_path.iterdir()] == ["model.yaml"]


def test_a_dump_that_fails_midway_writes_nothing(tmp_path, monkeypatch):
    path = tmp_path / "model.json"
    path.write_text("old\n", encoding="utf-8")

    def broken(model):
        raise RuntimeError("dump failed")

    monkeypatch.setattr(formats_module, "dumps_json", broken)
    with pytest.raises(RuntimeError):
        save_model(catalogue.EXAMPLE_MODELS["examples"], path)
    assert path.read_text(encoding="utf-8") == "old\n" and len(list(tmp_path.iterdir())) == 1


def test_saving_keeps_permissions_and_follows_symbolic_links(tmp_path):
    real = tmp_path / "real.yaml"
    real.write_text("old\n", encoding="utf-8")
    real.chmod(0o640)
    link = tmp_path / "link.yaml"
    link.symlink_to(real)
    save_model(catalogue.EXAMPLE_MODELS["paper_box"], link)
    assert link.is_symlink() and load_model(real) == catalogue.EXAMPLE_MODELS["paper_box"]
    assert real.stat().st_mode & 0o777 == 0o640
