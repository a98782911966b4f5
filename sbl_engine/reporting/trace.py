"""The event trace: every learner event as one JSON object a line (JSON Lines).

A :class:`TraceWriter` is a subscriber (:meth:`Agent.subscribe
<sbl_engine.learner.agent.Agent.subscribe>`) that writes each event as it
happens, flushed line by line, so a trace survives a run that is stopped. A
record holds ``step`` (the number of actions performed before the event: the
events of the first action have step 0), ``event`` (the event's class name,
e.g. ``Surprise``) and the event's own fields in their declared order: rules
in the paper's notation (``"Rule 3 ~ 1: ... → FORWARD → ..."``), clauses in
the notation, observations as ``{"features": {name: [size, x, y]}, "sensors":
{name: reading}}``, plans as their steps, goals as ``{"scene": ..., "name": ...}`` or
``{"condition": ...}``::

    {"step": 4, "event": "PredictionSucceeded", "rule_id": "3"}

The same events give the same bytes: there is no time stamp unless one is
asked for (``timestamps=True`` adds ``"time"``, ISO 8601 in UTC).
:func:`read_trace` reads a trace back as plain records and locates any line
that is not one.
"""

from __future__ import annotations

import contextlib
import dataclasses
import errno
import json
import os
from collections.abc import Iterator, Mapping
from datetime import UTC, datetime
from pathlib import Path
from types import TracebackType
from typing import IO, Any

from sbl_rules import Clause, LocatedError, Observation, Problem, Rule
from sbl_rules.notation import format_clause, format_rule

from ..learner.events import Event
from ..planning.goals import GoalCondition, GoalScene
from ..planning.planner import Plan, PlanStep

__all__ = [
    "TraceError",
    "TraceRecord",
    "TraceWriter",
    "event_record",
    "observation_data",
    "read_trace",
    "trace_file",
]

TraceRecord = dict[str, Any]
"""One line of a trace: ``step``, ``event`` and the event's fields as JSON data."""


class TraceError(LocatedError):
    """A trace file with a line that is not a trace record."""


def observation_data(observation: Observation) -> dict[str, Any]:
    """``observation`` as JSON data: ``{"features": {name: [size, x, y]}, "sensors": {...}}``."""
    return {
        "features": {name: list(state) for name, state in observation.features.items()},
        "sensors": dict(observation.sensors),
    }


def _step_data(step: PlanStep) -> dict[str, Any]:
    return {
        "action": step.action,
        "rules": list(step.rules),
        "expected": observation_data(step.expected),
        "uncertain": list(step.uncertain),
    }


def _data(value: object) -> Any:
    if value is None or isinstance(value, (str, int, float)):
        return value
    if isinstance(value, Rule):
        return format_rule(value)
    if isinstance(value, Clause):
        return format_clause(value)
    if isinstance(value, Observation):
        return observation_data(value)
    if isinstance(value, Plan):
        return {"actions": list(value.actions), "steps": [_step_data(step) for step in value.steps]}
    if isinstance(value, GoalScene):
        scene: dict[str, Any] = {"scene": observation_data(value.scene)}
        if value.name is not None:
            scene["name"] = value.name
        return scene
    if isinstance(value, GoalCondition):
        return {"condition": format_clause(value.clause)}
    if isinstance(value, tuple):
        return [_data(item) for item in value]
    raise TypeError(f"cannot write {type(value).__name__} to a trace")


def event_record(event: Event) -> TraceRecord:
    """The trace record of ``event``: ``step``, ``event`` and its fields as JSON data."""
    record: TraceRecord = {"step": event.step, "event": type(event).__name__}
    for field in dataclasses.fields(event):
        if field.name != "step":
            record[field.name] = _data(getattr(event, field.name))
    return record


class TraceWriter:
    """A subscriber that writes every event to a JSON Lines file opened for the run.

    Args:
        path: the trace file; created, or emptied if it exists.
        timestamps: add ``"time"`` (UTC, ISO 8601) to each record; off by
            default, since it makes the trace differ between runs.

    Use it as a context manager, or call :meth:`close`::

        with TraceWriter("run/trace.jsonl") as trace:
            agent.subscribe(trace)
            agent.run(100)

    Raises:
        OSError: the file cannot be created.
    """

    def __init__(self, path: str | os.PathLike[str], *, timestamps: bool = False) -> None:
        self.path = os.fspath(path)
        self.timestamps = timestamps
        self.count = 0
        self._stream: IO[str] | None = open(self.path, "w", encoding="utf-8", newline="\n")

    def __call__(self, event: Event) -> None:
        """Write ``event`` as one line and flush it."""
        self.write(event_record(event))

    def write(self, record: Mapping[str, Any]) -> None:
        """Write one record (a JSON object) as a line and flush it.

        Raises:
            ValueError: the trace is closed, or the record holds a NaN or an infinity.
        """
        if self._stream is None:
            raise ValueError(f"the trace {self.path} is closed")
        line = dict(record)
        if self.timestamps:
            line["time"] = datetime.now(UTC).isoformat(timespec="microseconds")
        self._stream.write(json.dumps(line, ensure_ascii=False, allow_nan=False, separators=(", ", ": ")) + "\n")
        self._stream.flush()
        self.count += 1

    def close(self) -> None:
        """Close the file (again is harmless)."""
        if self._stream is not None:
            self._stream.close()
            self._stream = None

    def __enter__(self) -> TraceWriter:
        return self

    def __exit__(
        self, kind: type[BaseException] | None, error: BaseException | None, traceback: TracebackType | None
    ) -> None:
        self.close()


@contextlib.contextmanager
def trace_file(path: str | os.PathLike[str]) -> Iterator[TraceWriter]:
    """A :class:`TraceWriter` for a trace that appears at ``path`` only when the run is over.

    The events go to a hidden file beside ``path``, renamed into place when the ``with`` block
    ends; if it raises, the partial file is removed and an earlier trace at ``path`` is kept.

    Raises:
        FileNotFoundError: the folder of ``path`` does not exist (named by ``path``).
    """
    target = Path(path)
    if not target.parent.is_dir():
        raise FileNotFoundError(errno.ENOENT, os.strerror(errno.ENOENT), str(target))
    partial = target.with_name(f".{target.name}.partial")
    try:
        with TraceWriter(partial) as writer:
            yield writer
        os.replace(partial, target)
    finally:
        partial.unlink(missing_ok=True)


def _record(line: str, source: str, number: int) -> TraceRecord:
    try:
        record = json.loads(line)
    except json.JSONDecodeError as error:
        raise TraceError([Problem(source, number, error.colno, f"not JSON: {error.msg}")]) from None
    if not isinstance(record, dict):
        raise TraceError([Problem(source, number, 1, "a trace record is a JSON object")])
    step, event = record.get("step"), record.get("event")
    if not isinstance(step, int) or isinstance(step, bool) or step < 0:
        raise TraceError([Problem(source, number, 1, "a trace record needs a step: a non-negative integer")])
    if not isinstance(event, str) or not event:
        raise TraceError([Problem(source, number, 1, "a trace record needs an event: its type's name")])
    return record


def read_trace(path: str | os.PathLike[str]) -> list[TraceRecord]:
    """The records of the trace file ``path``, in order.

    Raises:
        TraceError: a line is not a JSON object with ``step`` and ``event``
            (every such line is reported, each at its line and column).
        OSError: the file cannot be read.
    """
    source = os.fspath(path)
    with open(source, "rb") as stream:
        data = stream.read()
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        row = data.count(b"\n", 0, error.start) + 1
        column = error.start - (data.rfind(b"\n", 0, error.start) + 1) + 1
        raise TraceError([Problem(source, row, column, "not UTF-8 text")]) from None
    records: list[TraceRecord] = []
    problems: list[Problem] = []
    lines = text.split("\n")
    if lines[-1] == "":
        lines.pop()
    for number, line in enumerate(lines, start=1):
        try:
            records.append(_record(line, source, number))
        except TraceError as error:
            problems.extend(error.problems)
    if problems:
        raise TraceError(problems)
    return records
