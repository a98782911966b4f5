"""The journal of a sweep: every finished trial on disk as it finishes, so a long sweep can resume.

The paper's Table 2 over 20 seeds a set is hours of both cores; a sweep
stopped by Ctrl-C, a reboot or the end of a working day must not lose the
trials it finished. :class:`Journal` keeps one JSON line a finished trial in
``trials.jsonl`` of the sweep's ``--out`` folder: the trial it ran
(a :class:`~.sweep.Trial`), the code that ran it (:func:`code_version`), and
its result. Each :meth:`~Journal.record` rewrites the file atomically, so a kill
at any moment leaves the journal before or after that trial, never a torn line.
:meth:`~Journal.finished` gives back the results of the trials recorded by this
very code with the same settings, which :func:`~.sweep.sweep` does not run again; trials
recorded by other code (another learner, another world file) or other settings are left out, and a line that
is not a record of this form makes loading fail with its line number.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Iterator, Mapping
from functools import cache
from pathlib import Path
from typing import Any

from sbl_rules import ModelError
from sbl_rules._version import __version__
from sbl_rules.io import atomic_write

from .sweep import Trial

__all__ = ["JOURNAL_NAME", "Journal", "code_version"]

JOURNAL_NAME = "trials.jsonl"
"""The journal's file name in a sweep's output folder."""

_FIELDS = ("preset", "seed", "world", "goal", "goal_after", "max_actions")


_DATA_PACKAGES = {"sbl_rules": "schemas", "sbl_engine": "worlds"}
"""The packages' data folders: the top-level ``schemas/`` and ``worlds/`` in a source tree, inside the
packages when installed. Their files are left out of the walk (the worlds are hashed by name), so that a
source tree and an installed sbl of the same commit have the same :func:`code_version`."""


def _sources() -> Iterator[tuple[str, Path]]:
    import sbl_engine
    import sbl_rules
    from sbl_engine.robot.worldfile import find_world, world_names

    for package in (sbl_rules, sbl_engine):
        root = Path(next(iter(package.__path__)))
        for path in sorted(p for pattern in ("*.py", "*.lark") for p in root.rglob(pattern)):
            relative = path.relative_to(root)
            if relative.parts[0] != _DATA_PACKAGES[package.__name__]:
                yield f"{package.__name__}/{relative.as_posix()}", path
    for name in world_names():
        yield f"worlds/{name}.yaml", find_world(name)


@cache
def code_version() -> str:
    """The sbl version and a digest of what decides a trial's result: the packages' sources, grammar and worlds.

    The version string alone does not change while sbl is being developed, so a journal
    written by yesterday's learner would be taken for today's; the digest tells them apart.
    """
    digest = hashlib.sha256()
    for name, path in _sources():
        digest.update(name.encode() + b"\0" + path.read_bytes() + b"\0")
    return f"{__version__}+{digest.hexdigest()[:16]}"


def _trial_of(record: Mapping[str, Any]) -> Trial:
    fields = record["trial"]
    if not isinstance(fields, Mapping) or set(fields) != set(_FIELDS):
        raise ValueError(f"a trial has the fields {', '.join(_FIELDS)}")
    return Trial(
        str(fields["preset"]),
        int(fields["seed"]),
        str(fields["world"]),
        str(fields["goal"]),
        int(fields["goal_after"]),
        int(fields["max_actions"]),
    )


class Journal:
    """The finished trials of a sweep in ``path`` (one JSON object a line), written atomically.

    Args:
        path: the journal file.
        resume: read the trials ``path`` holds already; otherwise the journal starts empty and
            the first :meth:`record` replaces whatever the file held.
        settings: the settings the sweep runs with, as :meth:`~sbl_engine.settings.Settings.changes` gives
            them; a trial recorded with other settings is not finished for this sweep.

    Raises:
        ModelError: ``resume`` and the file cannot be read, or a line is not a journal record
            (the message names the file and line).
    """

    def __init__(
        self, path: str | os.PathLike[str], resume: bool = False, settings: Mapping[str, Any] | None = None
    ) -> None:
        self.path = Path(path)
        self.settings = dict(settings or {})
        self._lines: list[str] = []
        self._finished: dict[Trial, dict[str, Any]] = {}
        self.other_versions = 0
        if resume and self.path.exists():
            self._load()

    def _load(self) -> None:
        try:
            text = self.path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as error:
            raise ModelError(f"{self.path}: cannot read the sweep's journal: {error}") from None
        for number, line in enumerate(text.splitlines(), start=1):
            if not line.strip():
                continue
            try:
                record = json.loads(line)
                trial = _trial_of(record)
                result = dict(record["result"])
                version = str(record["version"])
                settings = dict(record.get("settings", {}))
            except (ValueError, KeyError, TypeError) as error:
                raise ModelError(f"{self.path}:{number}:1: not a trial of a sweep's journal ({error})") from None
            self._lines.append(line)
            if version == code_version() and settings == self.settings:
                self._finished[trial] = result
            else:
                self.other_versions += 1

    def finished(self) -> dict[Trial, dict[str, Any]]:
        """The results of the trials this very code (:func:`code_version`) recorded with these settings, by trial."""
        return dict(self._finished)

    def record(self, trial: Trial, result: Mapping[str, Any]) -> None:
        """Add ``trial``'s ``result`` and rewrite the journal atomically."""
        record = {
            "trial": {name: getattr(trial, name) for name in _FIELDS},
            "version": code_version(),
            "result": dict(result),
        }
        if self.settings:
            record["settings"] = self.settings
        self._lines.append(json.dumps(record, sort_keys=True))
        self._finished[trial] = dict(result)
        atomic_write(self.path, "\n".join(self._lines) + "\n")
