"""``sbl export`` and the Graphviz DOT text of a world model."""

from __future__ import annotations

import dataclasses
import re
import subprocess
import sys
from pathlib import Path

import catalogue
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_engine.cli import main
from sbl_rules import Condition, Prediction, Provenance, Rule, WorldModel
from sbl_rules.io import dumps, dumps_dot, load_model, save_model
from sbl_rules.io.dot import dot_quote, node_id
from sbl_rules.notation import format_clause
from sbl_rules.notation.printer import format_label
from sbl_rules.strategies import world_models

DATA = Path(__file__).with_name("data")
_TOKEN = re.compile(r'\s+|//[^\n]*|"(?:[^"\\]|\\.)*"|->|[{}\[\];=,]|[A-Za-z_][A-Za-z_0-9]*|[^\s]', re.S)
_ESCAPE = re.compile(r"\\(.)", re.S)
_UNESCAPED = {"n": "\n", "r": "\r"}


def tokens(text: str) -> list[str]:
    """The DOT tokens of ``text``, whitespace and comments dropped; an unclosed string fails."""
    found = [m.group(0) for m in _TOKEN.finditer(text)]
    assert "".join(found) == text
    kept = [t for t in found if not t.isspace() and not t.startswith("//")]
    assert all(t != '"' for t in kept), "an unterminated string"
    return kept


def unquote(token: str) -> str:
    """The text of a double-quoted DOT string as Graphviz shows it."""
    assert token.startswith('"') and token.endswith('"') and len(token) >= 2
    return _ESCAPE.sub(lambda m: _UNESCAPED.get(m.group(1), m.group(1)), token[1:-1])


def parse(text: str) -> dict:
    """A tiny reader of the DOT dumps_dot writes: nodes with attributes, edges, clusters.

    Checks braces and brackets balance and every statement ends with ``;``.
    """
    kept = tokens(text)
    assert kept[:3] == ["digraph", '"world model"', "{"] and kept[-1] == "}"
    depth, nodes, edges, clusters = 0, {}, [], []
    index = 2
    while index < len(kept):
        token = kept[index]
        if token == "{":
            depth += 1
        elif token == "}":
            depth -= 1
            assert depth >= 0
        elif token == "subgraph":
            clusters.append(unquote(kept[index + 1]))
            index += 1
        elif token.startswith('"') and kept[index + 1] == "->":
            end = kept.index("]", index)
            edges.append((unquote(token), unquote(kept[index + 2]), attributes(kept[index + 3 : end + 1])))
            assert kept[end + 1] == ";"
            index = end + 1
        elif token.startswith('"') and kept[index + 1] == "[":
            end = kept.index("]", index)
            nodes[unquote(token)] = attributes(kept[index + 1 : end + 1])
            assert kept[end + 1] == ";"
            index = end + 1
        index += 1
    assert depth == 0
    return {"nodes": nodes, "edges": edges, "clusters": clusters}


def attributes(part: list[str]) -> dict[str, str]:
    assert part[0] == "[" and part[-1] == "]"
    inner = [t for t in part[1:-1] if t != ","]
    assert len(inner) % 3 == 0 and all(inner[i + 1] == "=" for i in range(0, len(inner), 3))
    return {inner[i]: unquote(inner[i + 2]) for i in range(0, len(inner), 3)}


def expected_label(rule: Rule) -> str:
    conditions, predictions = format_clause(rule.conditions), format_clause(rule.predictions)
    return f"{format_label(rule)}\n{conditions}\n→ {rule.action} →\n{predictions}"


def check_graph(model: WorldModel) -> dict:
    graph = parse(dumps_dot(model))
    nodes = graph["nodes"]
    assert set(nodes) == {f"rule {rule.id}" for rule in model.rules}
    for rule in model.rules:
        node = nodes[f"rule {rule.id}"]
        assert node["label"] == expected_label(rule)
        assert ("dashed" in node.get("style", "")) == rule.abstract
        assert (node.get("peripheries") == "2") == rule.explore
    for source, target, _ in graph["edges"]:
        assert source in nodes and target in nodes
    complements = {frozenset((s, t)) for s, t, a in graph["edges"] if a.get("label") == "complement"}
    assert complements == {frozenset((f"rule {a.id}", f"rule {b.id}")) for a, b in model.pairs()}
    assert all(a["dir"] == "none" for _, _, a in graph["edges"] if a["label"] == "complement")
    sources = {(s, t) for s, t, a in graph["edges"] if a.get("label") == "abstracted"}
    assert sources == {(f"rule {s}", f"rule {r.id}") for r in model.rules for s in r.sources}
    assert all(a["style"] == "dashed" for _, _, a in graph["edges"] if a["label"] == "abstracted")
    return graph


@pytest.mark.parametrize("name", sorted(catalogue.EXAMPLE_MODELS))
def test_the_dot_of_each_catalogue_model_has_its_rules_pairs_and_abstractions(name):
    model = catalogue.EXAMPLE_MODELS[name]
    graph = check_graph(model)
    used = [action for action in model.actions if any(rule.action == action for rule in model.rules)]
    assert len(graph["clusters"]) == len(used)
    assert dumps_dot(model) == dumps_dot(dataclasses.replace(model))


def test_the_paper_box_graph_draws_rules_1_to_5():
    text = dumps_dot(catalogue.EXAMPLE_MODELS["paper_box"])
    graph = parse(text)
    assert sorted(graph["nodes"]) == ["rule 1", "rule 2", "rule 3", "rule 4", "rule 5"]
    assert '"rule 1" -> "rule 3" [dir="none", label="complement"];' in text
    assert '"rule 2" -> "rule 4" [dir="none", label="complement"];' in text
    assert '"rule 1" -> "rule 5" [style="dashed", label="abstracted"];' in text
    assert '"rule 3" -> "rule 5" [style="dashed", label="abstracted"];' in text
    assert graph["nodes"]["rule 5"]["label"].startswith("Abstract Rule 5 from 1, 3:\n(RedWall, %, 0)\n")
    forward = text.index('label="FORWARD"')
    assert forward < text.index('"rule 1" [') < text.index('"rule 5" [') < text.index('label="BACKWARD"')


def test_a_rule_flagged_for_exploration_is_marked():
    rule = Rule("7", Condition("GreenWall", "~"), "LEFT", Prediction("GreenWall", "%"), explore=True)
    node = parse(dumps_dot(WorldModel(actions=("LEFT",), rules=(rule,))))["nodes"]["rule 7"]
    assert node["peripheries"] == "2" and "[explore]" in node["label"]


@settings(max_examples=40, deadline=None)
@given(world_models())
def test_the_dot_of_any_model_parses_with_every_edge_between_declared_nodes(model):
    check_graph(model)


@settings(max_examples=200, deadline=None)
@given(st.text(alphabet=st.sampled_from('ab "\\→¬\n\r{}[];=,-><%~\t') | st.characters(), max_size=40))
def test_quoting_keeps_every_character_literal(text):
    quoted = dot_quote(text)
    assert tokens(quoted) == [quoted]
    assert unquote(quoted) == text
    assert "\n" not in quoted and "\r" not in quoted


def test_quoting_of_the_notation_s_special_characters():
    assert dot_quote('"') == '"\\""'
    assert dot_quote("\\") == '"\\\\"'
    assert dot_quote("→ ¬") == '"→ ¬"'
    assert dot_quote("a\\nb") == '"a\\\\nb"'
    assert node_id("1.2") == '"rule 1.2"'


@settings(max_examples=60, deadline=None)
@given(st.text(max_size=30), st.integers(-5, 5))
def test_any_provenance_text_stays_inside_its_label(world, seed):
    model = dataclasses.replace(catalogue.EXAMPLE_MODELS["paper_box"], provenance=Provenance(world, seed, None))
    graph = check_graph(model)
    title = [t for t in tokens(dumps_dot(model)) if t.startswith('"world model, world')]
    assert [unquote(t) for t in title] == [f"world model, world {world}, seed {seed}"]
    assert len(graph["nodes"]) == 5


# --- sbl export -------------------------------------------------------------


@pytest.fixture
def model_file(tmp_path):
    path = tmp_path / "box.sbl"
    save_model(catalogue.EXAMPLE_MODELS["paper_box"], path)
    return path


@pytest.mark.parametrize("target", ["yaml", "json", "sbl", "dot"])
def test_export_prints_the_model_in_the_format(model_file, target, capsys):
    assert main(["export", str(model_file), "--to", target]) == 0
    out = capsys.readouterr().out
    model = catalogue.EXAMPLE_MODELS["paper_box"]
    assert out == (dumps_dot(model) if target == "dot" else dumps(model, target))


def test_export_writes_the_file_when_asked(model_file, tmp_path, capsys):
    out = tmp_path / "box.dot"
    out.write_text("old", encoding="utf-8")
    assert main(["export", str(model_file), "--to", "dot", "--out", str(out)]) == 0
    assert capsys.readouterr().out == ""
    assert out.read_text(encoding="utf-8") == dumps_dot(catalogue.EXAMPLE_MODELS["paper_box"])
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []
    yaml_out = tmp_path / "box.txt"
    assert main(["export", str(model_file), "--to", "yaml", "--out", str(yaml_out)]) == 0
    assert load_model_text(yaml_out) == catalogue.EXAMPLE_MODELS["paper_box"]


def load_model_text(path: Path) -> WorldModel:
    copy = path.with_suffix(".yaml")
    copy.write_bytes(path.read_bytes())
    return load_model(copy)


def test_a_bad_model_is_located_exits_1_and_leaves_the_output(tmp_path, capsys):
    out = tmp_path / "out.dot"
    out.write_text("keep", encoding="utf-8")
    bad = DATA / "bad" / "dangling_complement.yaml"
    assert main(["export", str(bad), "--to", "dot", "--out", str(out)]) == 1
    captured = capsys.readouterr()
    assert captured.out == f"{bad}:9:17: rule 1: complement 3 does not exist\n"
    assert out.read_text(encoding="utf-8") == "keep"


def test_a_missing_model_or_an_unwritable_output_exits_1(model_file, tmp_path, capsys):
    assert main(["export", str(tmp_path / "nothing.yaml"), "--to", "json"]) == 1
    assert capsys.readouterr().out.startswith(f"{tmp_path / 'nothing.yaml'}:1:1: ")
    target = tmp_path / "no" / "such" / "dir.dot"
    assert main(["export", str(model_file), "--to", "dot", "--out", str(target)]) == 1
    assert capsys.readouterr().out.startswith(f"{target}:1:1: cannot write the file")


def test_usage_errors_exit_2(model_file, tmp_path, capsys):
    assert main(["export", str(tmp_path / "model.txt"), "--to", "dot"]) == 2
    assert "sbl export:" in capsys.readouterr().err
    for argv in (["export", str(model_file)], ["export", str(model_file), "--to", "png"]):
        with pytest.raises(SystemExit) as stop:
            main(argv)
        assert stop.value.code == 2
        assert "--to" in capsys.readouterr().err


def test_the_command_prints_no_traceback_on_a_bad_model():
    bad = DATA / "bad" / "several_problems.yaml"
    result = subprocess.run(
        [sys.executable, "-m", "sbl_engine.cli", "export", str(bad), "--to", "dot"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert result.returncode == 1
    assert "Traceback" not in result.stdout + result.stderr
    assert result.stdout.splitlines()[0].startswith(f"{bad}:3:20: ")


def test_the_dot_module_s_examples_run():
    import doctest

    from sbl_rules.io import dot

    result = doctest.testmod(dot)
    assert result.attempted >= 3 and result.failed == 0
