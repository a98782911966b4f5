"""Fuzz inputs and fuzz targets shared by ``tests/test_fuzz.py`` and ``benchmarks/fuzz_long.py``.

The inputs are hypothesis strategies: random text and bytes, and mutations
(byte flips, deletions, duplications, splices and inserted tokens) of the
valid files that ship with sbl. The targets are the readers of untrusted
input: the notation parser, the YAML, JSON and ``.sbl`` model loaders and the
world-file loader. :func:`check_refusal` is the one property every target
must keep: the only exception that escapes is sbl's own located error
(:class:`sbl_rules.LocatedError`, an :class:`sbl_rules.SblError`), naming the
source and a place that exists in the text.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

from hypothesis import strategies as st

from sbl_engine.robot.worldfile import load_world, parse_world
from sbl_rules import LocatedError
from sbl_rules.io import load_model, loads_json, loads_yaml
from sbl_rules.notation import loads_sbl, parse_clause, parse_observation, parse_rule

__all__ = [
    "MODEL_SEEDS",
    "SOURCE",
    "TEXT_TARGETS",
    "TOKENS",
    "WORLD_SEEDS",
    "check_refusal",
    "fuzz_bytes",
    "fuzz_text",
    "load_file",
    "mutated",
    "seed_files",
]

ROOT = Path(__file__).resolve().parent.parent
SOURCE = "fuzz.input"
"""The source name given to every text target; a located problem must name it."""


def seed_files(*patterns: str) -> dict[str, bytes]:
    """The bytes of the valid files matching ``patterns`` (globs under the project root), by relative path."""
    found = sorted({p for pattern in patterns for p in ROOT.glob(pattern) if p.is_file()})
    return {p.relative_to(ROOT).as_posix(): p.read_bytes() for p in found}


MODEL_SEEDS = seed_files(
    "examples/*.yaml", "examples/*.json", "examples/*.sbl", "tests/data/models/*", "tests/data/catalogue/*.sbl"
)
"""Valid world-model files: every format, with pairs, abstract rules, instances and learner state."""

WORLD_SEEDS = seed_files("worlds/*.yaml")
"""The shipped world files."""

TOKENS: tuple[bytes, ...] = (
    b"\x00", b"\xff", b"\xe9", b"\xef\xbb\xbf", b"\t", b"\r", b"\n", b"\x85", "\u2028".encode(),
    b"[", b"]", b"{", b"}", b"(", b")", b",", b":", b"- ", b"-", b"#", b"'", b'"', b"\\",
    b"&a ", b"*a", b"<<: ", b"!!python/object:os.system ", b"!!binary ", b"!tag ", b"---\n", b"...\n", b"? ",
    b"nan", b".nan", b"NaN", b"inf", b"-.inf", b"Infinity", b"1e999", b"-0", b"0x1F", b"1_000", b"9" * 40,
    b"true", b"null", b"~", b"%", b"x<", b"=>", b"AND", b"OR", b"NOT", b"\xe2\x86\x92", b"->",
    b"@format 2", b"@actions", b"@instance", b"@learner", b"Rule", b"Abstract Rule", b"from", b"[explore]",
)  # fmt: skip
"""Fragments worth inserting: what each reader treats specially, and what a careless reader trips on."""


@st.composite
def mutated(draw: st.DrawFn, seeds: dict[str, bytes], max_mutations: int = 4) -> bytes:
    """A seed file with one to ``max_mutations`` mutations: flip, delete, duplicate, splice or insert a token."""
    names = sorted(seeds)
    data = bytearray(seeds[draw(st.sampled_from(names))])
    for _ in range(draw(st.integers(1, max_mutations))):
        kind = draw(st.sampled_from(("flip", "delete", "duplicate", "splice", "token")))
        at = draw(st.integers(0, len(data)))
        length = draw(st.integers(1, 64))
        if kind == "flip" and data:
            index = min(at, len(data) - 1)
            data[index] ^= 1 << draw(st.integers(0, 7))
        elif kind == "delete":
            del data[at : at + length]
        elif kind == "duplicate":
            data[at:at] = data[at : at + length]
        elif kind == "splice":
            other = seeds[draw(st.sampled_from(names))]
            start = draw(st.integers(0, len(other)))
            data[at : at + draw(st.integers(0, 64))] = other[start : start + length]
        else:
            data[at:at] = draw(st.sampled_from(TOKENS))
    return bytes(data)


def fuzz_bytes(seeds: dict[str, bytes]) -> st.SearchStrategy[bytes]:
    """Random bytes, random text as UTF-8, and mutations of ``seeds``."""
    return st.one_of(st.binary(max_size=512), st.text(max_size=512).map(str.encode), mutated(seeds))


def fuzz_text(seeds: dict[str, bytes]) -> st.SearchStrategy[str]:
    """Random text and mutations of ``seeds`` decoded as UTF-8 (undecodable bytes replaced)."""
    return st.one_of(st.text(max_size=512), mutated(seeds).map(lambda data: data.decode("utf-8", "replace")))


def _bounds(text: str) -> tuple[int, int]:
    """The last line and column any reader can name in ``text``.

    The most lines come from counting every break YAML and Python know, the
    widest line from counting ``\\n`` alone; the end of the input may sit
    one column past the last character.
    """
    return len(text.splitlines()) + 1, max(len(line) for line in text.split("\n")) + 1


def check_refusal(read: Callable[[], object], text: str, source: str) -> None:
    """Run ``read``; it may succeed or raise :class:`LocatedError`, nothing else.

    Every reader here reads a text with a name, so every refusal can say
    where: the error must name ``source`` and point inside ``text`` (a line
    that exists, a column not past the end of the longest line) with a
    message of one line. Any other exception, an unlocated
    :class:`SblError` among them, fails.
    """
    try:
        read()
    except LocatedError as error:
        last_line, last_column = _bounds(text)
        for problem in error.problems:
            assert problem.source == source, problem
            assert 1 <= problem.line <= last_line, (problem, last_line)
            assert 1 <= problem.column <= last_column, (problem, last_column)
            assert problem.message.strip() and "\n" not in problem.message, problem
            assert "Traceback" not in problem.message, problem


TEXT_TARGETS: dict[str, Callable[[str, str], object]] = {
    "clause": lambda text, source: parse_clause(text, source=source),
    "condition": lambda text, source: parse_clause(text, kind="condition", source=source),
    "rule": lambda text, source: parse_rule(text, source=source),
    "observation": lambda text, source: parse_observation(text, source=source),
    "sbl": lambda text, source: loads_sbl(text, source=source),
    "yaml": lambda text, source: loads_yaml(text, source=source),
    "json": lambda text, source: loads_json(text, source=source),
    "world": lambda text, source: parse_world(text, source),
    "world-json": lambda text, source: parse_world(text, source, syntax="json"),
}
"""Every reader of untrusted text, by name: ``(text, source) -> result``."""


def load_file(folder: Path, data: bytes, suffix: str) -> tuple[Callable[[], object], str, str]:
    """Write ``data`` to a file with ``suffix`` in ``folder``; the reader of that file, its text and its name.

    ``suffix`` ``.world.yaml`` reads the file as a world, any other as a model.
    """
    path = folder / f"fuzz{suffix}"
    path.write_bytes(data)
    text = data.decode("utf-8", "replace").removeprefix("\ufeff")
    if suffix == ".world.yaml":
        return (lambda: load_world(path)), text, os.fspath(path)
    return (lambda: load_model(path)), text, os.fspath(path)
