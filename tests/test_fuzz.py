"""Fuzzing the readers of untrusted input: only sbl's own located error may escape.

Random text and bytes, and mutations of the valid files sbl ships (byte
flips, deletions, duplications, splices, inserted tokens), go to the notation
parser, the YAML, JSON and ``.sbl`` model loaders and the world-file loader,
as text and as files (:mod:`fuzzing`). Each may accept its input or refuse it
with a :class:`~sbl_rules.LocatedError` that points inside the text; any
other exception fails. ``benchmarks/fuzz_long.py`` runs the same with many
more examples.
"""

from __future__ import annotations

import fuzzing
import pytest
from hypothesis import HealthCheck, given, settings

from sbl_rules import LocatedError, ModelError, Problem
from sbl_rules.io import load_model

TEXT_EXAMPLES = 200
FILE_EXAMPLES = 200

_FILE_TARGETS = (".yaml", ".json", ".sbl", ".world.yaml")


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return tmp_path_factory.mktemp("fuzz")


@pytest.mark.parametrize("target", sorted(fuzzing.TEXT_TARGETS))
def test_a_reader_of_text_refuses_junk_with_a_located_error_only(target):
    read = fuzzing.TEXT_TARGETS[target]
    seeds = fuzzing.WORLD_SEEDS if target.startswith("world") else fuzzing.MODEL_SEEDS

    @settings(max_examples=TEXT_EXAMPLES, deadline=None, database=None)
    @given(fuzzing.fuzz_text(seeds))
    def check(text: str) -> None:
        fuzzing.check_refusal(lambda: read(text, fuzzing.SOURCE), text, fuzzing.SOURCE)

    check()


@pytest.mark.parametrize("suffix", _FILE_TARGETS)
def test_a_file_loader_refuses_junk_bytes_with_a_located_error_only(suffix, folder):
    seeds = fuzzing.WORLD_SEEDS if suffix == ".world.yaml" else fuzzing.MODEL_SEEDS

    @settings(
        max_examples=FILE_EXAMPLES,
        deadline=None,
        database=None,
        suppress_health_check=[HealthCheck.function_scoped_fixture],
    )
    @given(fuzzing.fuzz_bytes(seeds))
    def check(data: bytes) -> None:
        read, text, source = fuzzing.load_file(folder, data, suffix)
        fuzzing.check_refusal(read, text, source)

    check()


def test_the_seeds_are_valid_files_of_every_format():
    suffixes = {name.rsplit(".", 1)[1] for name in fuzzing.MODEL_SEEDS}
    assert suffixes >= {"yaml", "yml", "json", "sbl"}
    for name in fuzzing.MODEL_SEEDS:
        load_model(fuzzing.ROOT / name)
    assert {"worlds/box.yaml", "worlds/box-inverted.yaml"} <= set(fuzzing.WORLD_SEEDS)


def _raise(error: BaseException):
    def read() -> None:
        raise error

    return read


def test_the_check_passes_an_accepted_input_and_a_well_located_refusal():
    fuzzing.check_refusal(lambda: None, "anything", "f")
    fuzzing.check_refusal(_raise(LocatedError([Problem("f", 2, 4, "bad")])), "one\ntwo\n", "f")


@pytest.mark.parametrize(
    ("error", "caught"),
    [
        (ValueError("a stray ValueError"), ValueError),
        (RecursionError(), RecursionError),
        (ModelError("an unlocated sbl error"), ModelError),
        (LocatedError([Problem("other", 1, 1, "bad")]), AssertionError),
        (LocatedError([Problem("f", 9, 1, "past the last line")]), AssertionError),
        (LocatedError([Problem("f", 1, 40, "past the end of the line")]), AssertionError),
        (LocatedError([Problem("f", 1, 1, "two\nlines")]), AssertionError),
    ],
)
def test_the_check_fails_on_any_other_error_or_a_wrong_location(error, caught):
    with pytest.raises(caught):
        fuzzing.check_refusal(_raise(error), "one\ntwo\n", "f")
