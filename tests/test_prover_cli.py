"""`sbl prove`: the command-line contract people script against."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import pytest

from sbl_engine.cli.main import main
from sbl_engine.semantics import holds
from sbl_rules import Observation
from sbl_rules.notation import parse_clause


def run(capsys, *args):
    status = main(["prove", *args])
    out, err = capsys.readouterr()
    return status, out, err


def test_equivalent_prints_proved(capsys):
    assert run(capsys, "equivalent", "(RedWall, >, 100) AND (RedWall, >, 50)", "(RedWall, >, 100)") == (
        0,
        "proved\n",
        "",
    )


def test_a_refuted_equivalence_prints_a_pair(capsys):
    status, out, _ = run(capsys, "equivalent", "(RedWall, >)", "(RedWall, >=)")
    lines = out.splitlines()
    assert status == 1
    assert lines[0] == "counterexample:" and lines[1] == "  before:" and "  after:" in lines
    assert all(line.startswith("    RedWall: ") for line in lines if line.strip().startswith("RedWall"))


def test_implies_and_its_counterexample(capsys):
    assert run(capsys, "implies", "(RedWall, >, 100)", "(RedWall, >, 50)")[:2] == (0, "proved\n")
    status, out, _ = run(capsys, "implies", "(RedWall, >, 50)", "(RedWall, >, 100)")
    assert status == 1 and out.startswith("counterexample:\n  RedWall: present, size=")


def test_satisfiable_prints_a_witness_one_line_per_feature(capsys):
    status, out, _ = run(capsys, "satisfiable", "(RedWall, =, 120) AND (WhiteFloor, ~, 0)")
    assert status == 0
    assert out == "witness:\n  RedWall: present, size=120, x=0, y=0\n  WhiteFloor: absent\n"


def test_unsatisfiable(capsys):
    assert run(capsys, "satisfiable", "(RedWall, >, 100) AND (RedWall, <, 50)")[:2] == (1, "unsatisfiable\n")
    assert run(capsys, "satisfiable", "(RedWall, %, 0) AND (RedWall, ~, 0)")[:2] == (1, "unsatisfiable\n")


def test_valid_and_disjoint(capsys):
    assert run(capsys, "valid", "(RedWall, %, 0) OR (RedWall, ~, 0)")[:2] == (0, "proved\n")
    assert run(capsys, "disjoint", "(RedWall, %, 0)", "(RedWall, ~, 0)")[:2] == (0, "proved\n")
    status, out, _ = run(capsys, "disjoint", "(RedWall, %, 0)", "(RedWall, x>, 3)")
    assert status == 1 and "x=" in out


def test_sensors_can_be_declared(capsys):
    assert run(capsys, "valid", "(Range, x=, 0)", "--sensor", "Range")[:2] == (0, "proved\n")
    status, out, _ = run(capsys, "valid", "(Range, >=, 0) OR (Range, ~, 0)", "--sensor", "Range")
    assert status == 1 and "Range: present, reading=-" in out


def test_kind_forces_predictions(capsys):
    status, out, _ = run(capsys, "satisfiable", "--kind", "prediction", "(GreenWall, x<, 0)")
    assert status == 0 and "before:" in out and "after:" in out


def test_json_output_is_one_object(capsys):
    status, out, _ = run(capsys, "implies", "--json", "(RedWall, >, 50)", "(RedWall, >, 100)")
    data = json.loads(out)
    assert status == 1 and data["property"] == "implies" and data["holds"] is False
    assert data["clauses"] == ["(RedWall, >, 50)", "(RedWall, >, 100)"]
    state = data["counterexample"]["observation"]["RedWall"]
    obs = Observation({"RedWall": (state["size"], state["x"], state["y"])})
    assert holds(parse_clause("(RedWall, >, 50)"), obs) and not holds(parse_clause("(RedWall, >, 100)"), obs)
    status, out, _ = run(capsys, "equivalent", "--json", "(RedWall, >, 1)", "(RedWall, >, 1)")
    assert json.loads(out)["proof"]["solver"].startswith("z3 ")


def test_output_is_deterministic(capsys):
    """The same query gives the same counterexample, whatever was asked before it in the process."""
    args = ("equivalent", "(RedWall, >) OR (Range, <, 3)", "(RedWall, >=)")
    first = run(capsys, *args)
    for other in ("(Range, <, 3)", "(RedWall, >) AND (BlueWall, x<)", "(RedWall, >=) OR (Range, >, 1)"):
        run(capsys, "equivalent", other, "(RedWall, >=)")
    assert run(capsys, *args) == first


def test_a_syntax_error_is_located_and_exits_2(capsys):
    status, out, err = run(capsys, "implies", "(RedWall, >, 100", "(RedWall, >, 50)")
    assert status == 2 and out == ""
    assert err.startswith("<A>:1:") and "Traceback" not in err
    status, _, err = run(capsys, "equivalent", "(RedWall, >, 1)", "(RedWall, ?, 1)")
    assert status == 2 and err.startswith("<B>:1:")


def test_missing_arguments_are_a_usage_error(capsys):
    with pytest.raises(SystemExit) as caught:
        main(["prove", "equivalent", "(RedWall, %, 0)"])
    assert caught.value.code == 2


def test_the_installed_module_runs_as_a_program():
    done = subprocess.run(
        [sys.executable, "-m", "sbl_engine.cli", "prove", "satisfiable", "(RedWall, >, 100)"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0
    found = re.fullmatch(r"witness:\n  RedWall: present, size=(\d+), x=-?\d+, y=-?\d+\n", done.stdout)
    assert found is not None and int(found.group(1)) > 100
