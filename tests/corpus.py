"""The bad-input corpus: what it covers, the inputs made at run time, and the bad command lines.

Shared by ``tests/test_bad_input.py`` and ``benchmarks/bad_input_times.py``.
The committed files live in ``tests/data/bad/`` (each one's expected first
problem is asserted by ``test_cli_files.py``, ``test_world_check.py`` and,
for ``.sbl`` files, by their own ``# expect`` lines in ``test_sbl_file.py``).
Inputs too big to commit (files over the size limit, clauses nested 100,000
deep) are written at run time by :func:`write_generated`. The command lines
are ``tests/data/bad/cli/arguments.yaml``, read by :func:`cli_cases`.
"""

from __future__ import annotations

import contextlib
import io
import os
import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import NamedTuple

import yaml

from sbl_engine.cli import main
from sbl_rules.ast import MAX_DEPTH
from sbl_rules.io import MAX_FILE_SIZE, MAX_JSON_NESTING, MAX_NESTING, load_model
from sbl_rules.notation import dumps_sbl

__all__ = [
    "BAD",
    "CLI_CASES",
    "DEPTH",
    "KINDS",
    "ROOT",
    "CliCase",
    "Expected",
    "cli_cases",
    "corpus_files",
    "fill",
    "run_in_process",
    "run_process",
    "write_generated",
]

ROOT = Path(__file__).resolve().parent.parent
BAD = ROOT / "tests" / "data" / "bad"
CLI_CASES = BAD / "cli" / "arguments.yaml"

KINDS: dict[str, tuple[str, ...]] = {
    "syntax errors": (
        "syntax_error.json", "single_quotes.json", "bad_indentation.yaml", "tab_indentation.yml",
        "unquoted_notation_in_flow.yaml", "notation_error.yaml", "notation_error.json", "missing_arrow.sbl",
        "mismatched_brackets.sbl", "unclosed_atom.sbl", "fig4_trace.sbl", "two_documents.yaml",
    ),
    "duplicate keys": (
        "duplicate_key.yaml", "duplicate_key.json", "world_duplicate_key.yaml", "duplicate_directive.sbl",
        "duplicate_rule_id.yaml", "duplicate_rule_id.sbl", "world_duplicate_label.yaml",
    ),
    "unknown fields": (
        "unknown_field.yaml", "unknown_field.json", "learner_unknown_field.yaml", "world_unknown_field.yaml",
        "world_unknown_field.json", "unknown_directive.sbl", "bad_provenance.sbl",
    ),
    "unknown operators": (
        "unknown_operator.yaml", "unknown_operator_structured.yaml", "unknown_priority_operator.yaml",
        "unknown_operator.sbl",
    ),
    "wrong types": (
        "wrong_types.yaml", "wrong_types.json", "wrong_types.sbl", "world_colour_name.yaml", "not_a_mapping.yml",
        "clause_kind_mismatch.yaml", "condition_without_value.sbl", "symbolic_value.sbl", "learner_bad_rng.yaml",
    ),
    "NaN and infinite numbers": (
        "nan_value.yaml", "nan_value.json", "nan_value.sbl", "infinite_value.yaml", "infinite_value.json",
        "world_nan.yaml", "world_infinite.yaml",
    ),
    "unsupported versions and kinds": (
        "unsupported_version.yaml", "unsupported_version.json", "unsupported_format.sbl", "missing_version.yaml",
        "world_wrong_version.yaml", "not_a_world_model.yaml", "world_wrong_kind.yaml", "world_untagged.yaml",
    ),
    "dangling or one-sided complement ids": (
        "dangling_complement.yaml", "dangling_complement.sbl", "one_sided_complement.yaml",
        "one_sided_complement.sbl", "self_complement.yaml", "missing_source.sbl",
    ),
    "complementary pairs that are not complementary": (
        "not_complementary.yaml", "overlapping_pair.json", "pair_of_two_actions.yaml", "bad_abstraction.yaml",
        "abstract_with_complement.yaml", "abstract_with_complement.sbl",
    ),
    "YAML alias bombs": ("alias_bomb.yaml", "world_alias_bomb.yaml"),
    "unsafe YAML tags": ("python_tag.yaml",),
    "nesting beyond the limits": ("too_deep.yaml", "too_deep.json"),
    "empty files": ("empty.yaml", "empty.json", "only_comments.yml", "world_empty.yaml"),
    "binary junk": ("binary_junk.yaml", "zeros.json", "nul_byte.yaml", "nul_byte.sbl"),
    "non-UTF-8": ("non_utf8.yaml", "world_non_utf8.yaml"),
    "a world with no walls": ("world_no_walls.yaml", "world_empty_walls.yaml"),
    "an action set of one": ("world_one_action.yaml",),
}  # fmt: skip
"""Each kind of bad input, with the committed files that are of it."""

DEPTH = 100_000
"""How deep the generated clauses are nested: five times :data:`~sbl_rules.ast.MAX_DEPTH`."""


def corpus_files() -> list[Path]:
    """Every committed bad file (the command lines in ``cli/`` aside), sorted."""
    return sorted(p for p in BAD.iterdir() if p.is_file())


class Expected(NamedTuple):
    """The one problem a generated input must give: where, and how its message starts."""

    line: int
    column: int
    message: str


_YAML_HEAD = 'sbl: world-model\nversion: 1\nactions: [GO]\nrules:\n  - id: "1"\n    action: GO\n    then: (A, >)\n'
_YAML_WHEN = "    when: "
_JSON_HEAD = '{"sbl": "world-model", "version": 1, "actions": ["GO"], "rules": [{"id": "1", "action": "GO", '
_JSON_WHEN = '"then": "(A, >)", "when": '
_JSON_NOT = '{"not": '
_DEEP = "(" * DEPTH + "(A, %, 0)" + ")" * DEPTH
_TOO_DEEP = f"clause nested deeper than the limit of {MAX_DEPTH} levels"
_TOO_BIG = f"the file is larger than {MAX_FILE_SIZE // 2**20} MiB, the limit"


def _deep_inputs() -> dict[str, tuple[str, Expected]]:
    """A clause nested :data:`DEPTH` deep in every format, as notation and as structure.

    The problem sits at the first bracket past the limit: the clause limit
    counts the brackets of the clause, the YAML and JSON limits every level
    of the document (three above the clause: the file, ``rules``, the rule).
    """
    json_column = len(_JSON_HEAD) + len(_JSON_WHEN) + 1
    yaml_line = _YAML_HEAD.count("\n") + 1
    return {
        "deep.sbl": (
            f"@actions GO\nRule 1: {_DEEP} -> GO -> (A, >)\n",
            Expected(2, len("Rule 1: ") + MAX_DEPTH + 1, _TOO_DEEP),
        ),
        "deep_notation.yaml": (
            f"{_YAML_HEAD}{_YAML_WHEN}{_DEEP}\n",
            Expected(yaml_line, len(_YAML_WHEN) + MAX_DEPTH + 1, f"rules[0].when: {_TOO_DEEP}"),
        ),
        "deep_quoted_notation.yml": (
            f'{_YAML_HEAD}{_YAML_WHEN}"{_DEEP}"\n',
            Expected(yaml_line, len(_YAML_WHEN) + 1 + MAX_DEPTH + 1, f"rules[0].when: {_TOO_DEEP}"),
        ),
        "deep_structure.yaml": (
            f'{_YAML_HEAD}{_YAML_WHEN}{"{not: " * DEPTH}"(A, %, 0)"{"}" * DEPTH}\n',
            Expected(
                yaml_line,
                len(_YAML_WHEN) + len("{not: ") * (MAX_NESTING - 3) + 1,
                f"nested deeper than {MAX_NESTING} levels",
            ),
        ),
        "deep_notation.json": (
            f'{_JSON_HEAD}{_JSON_WHEN}"{_DEEP}"}}]}}\n',
            Expected(1, json_column + 1 + MAX_DEPTH, f"rules[0].when: {_TOO_DEEP}"),
        ),
        "deep_structure.json": (
            f'{_JSON_HEAD}{_JSON_WHEN}{_JSON_NOT * DEPTH}"(A, %, 0)"{"}" * DEPTH}}}]}}\n',
            Expected(
                1,
                json_column + len(_JSON_NOT) * (MAX_JSON_NESTING - 3),
                f"nested deeper than {MAX_JSON_NESTING} levels, the JSON limit",
            ),
        ),
    }


def write_generated(folder: Path) -> dict[Path, Expected]:
    """Write the inputs too big to commit, and those a committed file cannot hold, into ``folder``.

    Files one byte over :data:`~sbl_rules.io.MAX_FILE_SIZE` in every format
    and as a world file (sparse: they cost no disk), clauses nested
    :data:`DEPTH` deep (:func:`_deep_inputs`), a ``.sbl`` pair that is not
    complementary and binary junk named ``.sbl`` (``test_sbl_file.py`` reads
    every committed ``.sbl`` as UTF-8 text, so neither can be committed).

    Returns:
        Each file and the one problem ``sbl check`` must report for it.
    """
    written: dict[Path, Expected] = {}
    for name in ("too_big.yaml", "too_big.json", "too_big.sbl", "too_big_world.yaml"):
        path = folder / name
        with open(path, "wb") as stream:
            stream.truncate(MAX_FILE_SIZE + 1)
        written[path] = Expected(1, 1, _TOO_BIG)
    for name, (text, expected) in _deep_inputs().items():
        (folder / name).write_text(text, encoding="utf-8")
        written[folder / name] = expected
    pair = folder / "not_complementary.sbl"
    pair.write_text(dumps_sbl(load_model(BAD / "not_complementary.yaml")), encoding="utf-8")
    written[pair] = Expected(7, 1, "the predictions of rules 1 and 2 are not exact complements; counterexample:")
    junk = folder / "binary_junk.sbl"
    junk.write_bytes((BAD / "binary_junk.yaml").read_bytes())
    written[junk] = Expected(1, 1, "not UTF-8 text: byte 0x89 cannot be decoded")
    return written


class CliCase(NamedTuple):
    """One bad command line and what ``sbl`` must answer (see ``cli/arguments.yaml``)."""

    argv: tuple[str, ...]
    status: int
    stream: str
    line: str
    contains: str
    process: bool

    @property
    def name(self) -> str:
        """A short id for test reports: the command line with the placeholders left in."""
        return " ".join(self.argv)[:80] or "(no arguments)"


def cli_cases() -> list[CliCase]:
    """The cases of ``cli/arguments.yaml``, their placeholders not yet filled (:func:`fill` does)."""
    raw = yaml.safe_load(CLI_CASES.read_text(encoding="utf-8"))
    return [
        CliCase(
            tuple(case["argv"]),
            case["status"],
            case.get("stream", "stderr"),
            case["line"],
            case.get("contains", ""),
            bool(case.get("process", False)),
        )
        for case in raw["cases"]
    ]


def fill(case: CliCase, tmp: Path) -> CliCase:
    """``case`` with ``{root}``, ``{bad}``, ``{models}`` and ``{tmp}`` replaced by real paths."""
    places = {"{root}": ROOT, "{bad}": BAD, "{models}": ROOT / "tests" / "data" / "models", "{tmp}": tmp}

    def sub(text: str) -> str:
        for key, value in places.items():
            text = text.replace(key, os.fspath(value))
        return text

    return case._replace(argv=tuple(sub(a) for a in case.argv), line=sub(case.line), contains=sub(case.contains))


def run_in_process(argv: Sequence[str]) -> tuple[int, str, str]:
    """Run ``sbl ARGV`` by :func:`~sbl_engine.cli.main`: exit status, standard output, standard error."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = main(list(argv))
        except SystemExit as stop:
            status = stop.code if isinstance(stop.code, int) else 1
    return status, out.getvalue(), err.getvalue()


def run_process(argv: Sequence[str], timeout: float) -> tuple[int, str, str]:
    """Run ``python -m sbl_engine.cli ARGV`` as a process; raises :class:`subprocess.TimeoutExpired` on a hang."""
    environment = {**os.environ, "PYTHONPATH": os.pathsep.join([os.fspath(ROOT), os.environ.get("PYTHONPATH", "")])}
    result = subprocess.run(
        [sys.executable, "-m", "sbl_engine.cli", *argv],
        capture_output=True,
        text=True,
        timeout=timeout,
        check=False,
        cwd=ROOT,
        env=environment,
    )
    return result.returncode, result.stdout, result.stderr
