"""Bad input of every kind: located one-line errors, non-zero exits, no traceback, no hang, nothing executed.

The corpus is ``tests/data/bad/`` (see :mod:`corpus`); each committed file's
exact first problem is asserted by the format's own suite, this one asserts
what holds for all of them, the inputs made at run time, and the bad command
lines of ``tests/data/bad/cli/arguments.yaml``. Speed is not asserted here
(``benchmarks/bad_input_times.py`` measures it against the 1 s limit); a hang
is caught by a process timeout, or by a watchdog that ends the test run.
"""

from __future__ import annotations

import ast
import faulthandler
import os
import re
from pathlib import Path

import corpus
import pytest

from sbl_engine.cli import COMMANDS
from sbl_engine.cli.check import check_file
from sbl_engine.robot.worldfile import load_world
from sbl_rules import ModelFileError

HANG_SECONDS = 60
"""Far beyond the 1 s a bad input may take: reaching it means a hang, not a slow machine."""

CASES = corpus.cli_cases()


def test_the_corpus_holds_every_kind_of_bad_input():
    names = {p.name for p in corpus.corpus_files()}
    missing = {kind: [n for n in files if n not in names] for kind, files in corpus.KINDS.items()}
    assert not any(missing.values()), missing
    assert len(names) >= 60 and len(CASES) >= 40


def test_every_corpus_file_is_refused_by_one_process_with_located_lines_only():
    paths = [os.fspath(p) for p in corpus.corpus_files()]
    status, out, err = corpus.run_process(["check", *paths], timeout=HANG_SECONDS)
    assert (status, err) == (1, "")
    lines = out.splitlines()
    located = re.compile(r"(?P<file>.+?):(?P<line>[1-9]\d*):(?P<column>[1-9]\d*): \S")
    matches = [located.match(line) for line in lines]
    assert all(matches), [line for line, match in zip(lines, matches, strict=True) if not match]
    assert {m["file"] for m in matches if m} == set(paths)
    assert "Traceback" not in out


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    return corpus.write_generated(tmp_path_factory.mktemp("generated"))


def test_the_generated_inputs_cover_size_depth_pairs_and_junk(generated):
    names = sorted(p.name for p in generated)
    assert [n for n in names if n.startswith("too_big")] == [
        "too_big.json", "too_big.sbl", "too_big.yaml", "too_big_world.yaml"
    ]  # fmt: skip
    assert {Path(n).suffix for n in names if n.startswith("deep")} == {".sbl", ".yaml", ".yml", ".json"}
    assert all(p.stat().st_size > 2 * corpus.DEPTH for p in generated if p.name.startswith("deep"))


def test_every_generated_input_gives_its_one_located_problem(generated):
    for path, expected in generated.items():
        problems = check_file(os.fspath(path))
        assert len(problems) == 1, (path.name, problems)
        (problem,) = problems
        assert (problem.source, problem.line, problem.column) == (os.fspath(path), expected.line, expected.column)
        assert problem.message.startswith(expected.message), (path.name, problem.message[:200])


def test_a_world_file_over_the_size_limit_or_not_utf8_is_refused_by_the_world_loader(generated):
    big = next(p for p in generated if p.name == "too_big_world.yaml")
    with pytest.raises(ModelFileError) as caught:
        load_world(big)
    assert str(caught.value) == f"{big}:1:1: the file is larger than 64 MiB, the limit"
    latin = corpus.BAD / "world_non_utf8.yaml"
    with pytest.raises(ModelFileError) as caught:
        load_world(latin)
    assert str(caught.value) == f"{latin}:1:54: not UTF-8 text: byte 0xe9 cannot be decoded"


def test_a_deep_clause_fails_through_the_cli_as_one_line_without_a_traceback(generated):
    path = next(p for p in generated if p.name == "deep.sbl")
    status, out, err = corpus.run_process(["check", os.fspath(path)], timeout=HANG_SECONDS)
    assert (status, err) == (1, "")
    assert out == f"{path}:2:20009: clause nested deeper than the limit of 20000 levels (sbl_rules.ast.MAX_DEPTH)\n"


# The bad command lines


def test_every_sub_command_has_bad_command_lines():
    commands = {case.argv[0] for case in CASES if case.argv}
    assert commands >= set(COMMANDS)
    assert commands - set(COMMANDS) == {"nosuch", "--bogus"}
    assert any(not case.argv for case in CASES)
    assert sum(case.process for case in CASES) >= 5


def _check_answer(case: corpus.CliCase, answer: tuple[int, str, str], tmp: Path) -> None:
    status, out, err = answer
    shown, silent = (out, err) if case.stream == "stdout" else (err, out)
    assert status == case.status, (status, out, err)
    assert silent == "", silent
    assert "Traceback" not in out + err
    lines = shown.splitlines()
    assert len(lines) == 1, lines
    assert lines[0].startswith(case.line), lines[0]
    assert case.contains in lines[0], lines[0]
    assert list(tmp.iterdir()) == [], "a refused command wrote a file"


@pytest.mark.parametrize("case", [c for c in CASES if not c.process], ids=lambda c: c.name)
def test_a_bad_command_line_in_process(case, tmp_path):
    filled = corpus.fill(case, tmp_path)
    faulthandler.dump_traceback_later(HANG_SECONDS, exit=True)
    try:
        answer = corpus.run_in_process(filled.argv)
    finally:
        faulthandler.cancel_dump_traceback_later()
    _check_answer(filled, answer, tmp_path)


@pytest.mark.parametrize("case", [c for c in CASES if c.process], ids=lambda c: c.name)
def test_a_bad_command_line_as_a_process(case, tmp_path):
    filled = corpus.fill(case, tmp_path)
    _check_answer(filled, corpus.run_process(filled.argv, timeout=HANG_SECONDS), tmp_path)


def test_a_usage_error_is_one_line_naming_the_command_and_its_usage():
    status, out, err = corpus.run_in_process(["world", "show", "--seed", "3"])
    assert (status, out) == (2, "")
    assert err == (
        "sbl world show: error: the following arguments are required: --out/-o "
        "(usage: sbl world show [-h] [--goal NAME | --pose X,Y,THETA] [--seed N] --out FILE.png [world])\n"
    )


def test_an_output_that_cannot_be_written_is_one_line_naming_the_target(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("", encoding="utf-8")
    target = blocker / "model.yaml"
    model = corpus.ROOT / "tests" / "data" / "models" / "paper_box.yaml"
    argv = ["plan", "--model", os.fspath(model), "--goal-scene", "red-blue", "--max-actions", "0", "--json"]
    status, out, err = corpus.run_in_process([*argv, "--out", os.fspath(target)])
    assert (status, out, err) == (1, "", f"sbl plan: {target}: Not a directory\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file"]


# Nothing untrusted is executed

_SOURCES = sorted(p for folder in ("sbl_rules", "sbl_engine") for p in (corpus.ROOT / folder).rglob("*.py"))
_SAFE_LOADERS = {"SafeLoader", "CSafeLoader", "BaseLoader", "CBaseLoader"}
_UNSAFE_YAML = {"load_all", "full_load", "full_load_all", "unsafe_load", "unsafe_load_all"}
_UNSAFE_NAMES = {"FullLoader", "CFullLoader", "UnsafeLoader", "CUnsafeLoader", "Loader", "CLoader"}
_UNSAFE_MODULES = {"pickle", "cPickle", "_pickle", "marshal", "shelve", "dill", "cloudpickle"}


def _unsafe_uses(tree: ast.AST) -> list[str]:
    """Every use in ``tree`` of a way to run code from data: eval, exec, pickle, marshal, unsafe YAML."""
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in {"eval", "exec"}:
            found.append(f"{node.func.id}(")
        elif isinstance(node, ast.Import | ast.ImportFrom):
            modules = [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module or ""]
            found += [f"import {m}" for m in modules if m.split(".")[0] in _UNSAFE_MODULES]
            if isinstance(node, ast.ImportFrom) and node.module == "yaml":
                found += [f"from yaml import {a.name}" for a in node.names if a.name in _UNSAFE_NAMES | _UNSAFE_YAML]
        elif isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id == "yaml":
            if node.attr in _UNSAFE_YAML | _UNSAFE_NAMES:
                found.append(f"yaml.{node.attr}")
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == "load":
            if isinstance(node.func.value, ast.Name) and node.func.value.id == "yaml":
                loaders = [k.value for k in node.keywords if k.arg == "Loader"] + node.args[1:2]
                names = [getattr(n, "attr", getattr(n, "id", None)) for n in loaders]
                if not names or not set(names) <= _SAFE_LOADERS:
                    found.append(f"yaml.load( with Loader {names or 'missing'}")
    return found


def test_the_source_runs_no_code_from_data():
    assert len(_SOURCES) > 50
    found = {
        os.fspath(p.relative_to(corpus.ROOT)): uses
        for p in _SOURCES
        if (uses := _unsafe_uses(ast.parse(p.read_text(encoding="utf-8"), os.fspath(p))))
    }
    assert found == {}
    text = "\n".join(p.read_text(encoding="utf-8") for p in _SOURCES)
    assert not re.search(r"\byaml\.(unsafe_load|full_load|FullLoader|UnsafeLoader)\b", text)


@pytest.mark.parametrize(
    ("source", "use"),
    [
        ("eval(text)", "eval("),
        ("exec(code, {})", "exec("),
        ("import pickle", "import pickle"),
        ("from marshal import loads", "import marshal"),
        ("yaml.load(text)", "yaml.load( with Loader missing"),
        ("yaml.load(text, Loader=yaml.FullLoader)", "yaml.FullLoader"),
        ("yaml.unsafe_load(text)", "yaml.unsafe_load"),
        ("from yaml import FullLoader", "from yaml import FullLoader"),
    ],
)
def test_the_safety_scan_finds_each_unsafe_use(source, use):
    assert use in _unsafe_uses(ast.parse(source))


def test_the_safety_scan_allows_safe_loading_and_method_calls_named_eval():
    source = "yaml.load(text, Loader=yaml.CSafeLoader)\nyaml.parse(text, Loader=yaml.SafeLoader)\nmodel.eval(x)"
    assert _unsafe_uses(ast.parse(source)) == []


def test_a_python_tag_is_refused_and_runs_nothing(tmp_path):
    marker = tmp_path / "ran"
    text = (corpus.BAD / "python_tag.yaml").read_text(encoding="utf-8")
    evil = tmp_path / "evil.yaml"
    evil.write_text(text.replace('"echo hacked"', f'"touch {marker}"'), encoding="utf-8")
    assert f'os.system ["touch {marker}"]' in evil.read_text(encoding="utf-8")
    problems = check_file(os.fspath(evil))
    assert len(problems) == 1
    assert problems[0].message.startswith("unsupported YAML tag 'tag:yaml.org,2002:python/object/apply:os.system'")
    assert not marker.exists()
