"""Cumulative predictions, surprises and rules over actions, drawn as a PNG with OpenCV.

The paper's claim is that surprises recede while predictions keep
succeeding; this plot shows it for one run. The input is the counters after
each action (``Agent.counters`` collected step by step, or
:func:`~.series.counters_from_trace` of a trace); the x axis counts actions,
the y axis the cumulative counts, with ticks at round numbers, a legend and a
title. The x axis ends where the run ended. Marks, vertical lines with a label,
show where a goal was assigned and where it was reached (:func:`goal_marks` reads
them from a trace). The same data give the same bytes, and the file is written
atomically.
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable, Sequence
from typing import Protocol

import cv2
import numpy as np

from sbl_rules.io import atomic_write

from .series import counters_from_trace
from .trace import TraceRecord, read_trace

__all__ = [
    "CURVES",
    "PLOT_SIZE",
    "Mark",
    "Tally",
    "goal_marks",
    "nice_ticks",
    "plot_points",
    "plot_trace",
    "render_plot",
    "write_plot",
]

Mark = tuple[int, str]
"""A vertical line at an action count, with its label."""

_MARK_INK = (120, 120, 120)

PLOT_SIZE: tuple[int, int] = (960, 540)
"""The image's width and height in pixels."""

CURVES: tuple[tuple[str, str, tuple[int, int, int]], ...] = (
    ("predictions", "predictions", (180, 119, 31)),
    ("surprises", "surprises", (40, 39, 214)),
    ("rules", "rules", (44, 160, 44)),
)
"""Each curve's counter, legend text and colour (BGR), in drawing order."""

_MARGIN = {"left": 80, "right": 30, "top": 60, "bottom": 60}
_FONT = cv2.FONT_HERSHEY_SIMPLEX
_INK, _GRID, _PAPER = (40, 40, 40), (225, 225, 225), (255, 255, 255)


class Tally(Protocol):
    """What the plot reads of each point: :class:`~sbl_engine.learner.state.Counters` has it."""

    @property
    def actions(self) -> int: ...
    @property
    def predictions(self) -> int: ...
    @property
    def surprises(self) -> int: ...
    @property
    def rules(self) -> int: ...


def nice_ticks(high: float, count: int = 6) -> list[int]:
    """Round tick values from 0 to at least ``high``: steps of 1, 2 or 5 times a power of ten.

    >>> nice_ticks(46)
    [0, 10, 20, 30, 40, 50]
    """
    high = max(1.0, float(high))
    raw = high / max(1, count - 1)
    power = 10 ** math.floor(math.log10(raw))
    step = next(m * power for m in (1, 2, 5, 10) if m * power >= raw)
    step = max(1, int(step))
    return list(range(0, math.ceil(high / step) * step + 1, step))


def _area(size: tuple[int, int]) -> tuple[int, int, int, int]:
    width, height = size
    return _MARGIN["left"], _MARGIN["top"], width - _MARGIN["right"], height - _MARGIN["bottom"]


def _ranges(series: Sequence[Tally]) -> tuple[list[int], list[int], int]:
    """The x ticks (round numbers up to the last action), the y ticks, and the x axis' end: the last action."""
    top = max((getattr(point, name) for point in series for name, _, _ in CURVES), default=0)
    end = max(1, max((point.actions for point in series), default=0))
    x_ticks = [tick for tick in nice_ticks(end) if tick <= end]
    return x_ticks, nice_ticks(top), end


def _x(actions: float, end: int, size: tuple[int, int]) -> int:
    left, _, right, _ = _area(size)
    return round(left + (right - left) * actions / end)


def plot_points(series: Sequence[Tally], size: tuple[int, int] = PLOT_SIZE) -> dict[str, list[tuple[int, int]]]:
    """The pixel of each point of each curve, by counter name (x right, y down)."""
    _, y_ticks, end = _ranges(series)
    _, top, _, bottom = _area(size)

    def pixel(actions: int, value: int) -> tuple[int, int]:
        y = bottom - (bottom - top) * value / y_ticks[-1]
        return _x(actions, end, size), round(y)

    return {name: [pixel(point.actions, getattr(point, name)) for point in series] for name, _, _ in CURVES}


def _text(image: np.ndarray, text: str, origin: tuple[int, int], scale: float = 0.5, anchor: str = "left") -> None:
    (width, height), _ = cv2.getTextSize(text, _FONT, scale, 1)
    x, y = origin
    if anchor == "center":
        x -= width // 2
    elif anchor == "right":
        x -= width
    cv2.putText(image, text, (x, y + height // 2), _FONT, scale, _INK, 1, cv2.LINE_AA)


def _axes(image: np.ndarray, series: Sequence[Tally], size: tuple[int, int]) -> None:
    x_ticks, y_ticks, end = _ranges(series)
    left, top, right, bottom = _area(size)
    for value in y_ticks:
        y = round(bottom - (bottom - top) * value / y_ticks[-1])
        cv2.line(image, (left, y), (right, y), _GRID, 1)
        cv2.line(image, (left - 5, y), (left, y), _INK, 1)
        _text(image, str(value), (left - 9, y), 0.45, "right")
    for value in x_ticks:
        x = _x(value, end, size)
        cv2.line(image, (x, bottom), (x, bottom + 5), _INK, 1)
        _text(image, str(value), (x, bottom + 16), 0.45, "center")
    if end not in x_ticks:
        cv2.line(image, (right, bottom), (right, bottom + 5), _INK, 1)
        _text(image, str(end), (right, bottom + 28), 0.45, "center")
    cv2.line(image, (left, top), (left, bottom), _INK, 1)
    cv2.line(image, (left, bottom), (right, bottom), _INK, 1)
    _text(image, "actions", ((left + right) // 2, bottom + 40), 0.5, "center")
    _text(image, "cumulative count", (left - 60, top - 18), 0.45)


def _legend(image: np.ndarray, series: Sequence[Tally], size: tuple[int, int]) -> None:
    left, top, _, _ = _area(size)
    last = series[-1] if series else None
    labels = [label + (f" ({getattr(last, name)})" if last is not None else "") for name, label, _ in CURVES]
    widest = max(cv2.getTextSize(label, _FONT, 0.45, 1)[0][0] for label in labels)
    corner = (left + 72 + widest, top + 18 + 22 * len(CURVES))
    cv2.rectangle(image, (left + 12, top + 10), corner, _PAPER, -1)
    cv2.rectangle(image, (left + 12, top + 10), corner, _GRID, 1)
    for row, ((_, _, colour), label) in enumerate(zip(CURVES, labels, strict=True)):
        y = top + 25 + 22 * row
        cv2.line(image, (left + 22, y), (left + 52, y), colour, 2, cv2.LINE_AA)
        _text(image, label, (left + 60, y), 0.45)


def _marks(image: np.ndarray, series: Sequence[Tally], marks: Sequence[Mark], size: tuple[int, int]) -> None:
    _, _, end = _ranges(series)
    _, top, _, bottom = _area(size)
    for row, (actions, label) in enumerate(sorted(marks)):
        x = _x(min(max(actions, 0), end), end, size)
        for y in range(top, bottom, 8):
            cv2.line(image, (x, y), (x, min(y + 4, bottom)), _MARK_INK, 1)
        _text(image, label, (x - 4, top + 100 + 18 * (row % 2)), 0.42, "right")


def render_plot(
    series: Sequence[Tally],
    *,
    title: str = "Predictions and surprises over actions",
    size: tuple[int, int] = PLOT_SIZE,
    marks: Sequence[Mark] = (),
) -> np.ndarray:
    """The plot as a BGR image (``height x width x 3``, ``uint8``).

    Args:
        series: the cumulative counters after each action, in order.
        title: the line at the top.
        size: width and height in pixels (at least 320 x 240).
        marks: vertical lines at action counts with their labels (``goal assigned``, ``goal reached``).

    Raises:
        ValueError: the size is too small for the axes and the legend.
    """
    width, height = size
    if width < 320 or height < 240:
        raise ValueError(f"a plot needs at least 320 x 240 pixels, not {width} x {height}")
    image = np.full((height, width, 3), _PAPER, dtype=np.uint8)
    _axes(image, series, size)
    _marks(image, series, marks, size)
    for (_, _, colour), points in zip(CURVES, plot_points(series, size).values(), strict=True):
        if len(points) == 1:
            cv2.circle(image, points[0], 2, colour, -1, cv2.LINE_AA)
        elif points:
            cv2.polylines(image, [np.array(points, dtype=np.int32)], False, colour, 2, cv2.LINE_AA)
    _legend(image, series, size)
    _text(image, title, (width // 2, 24), 0.65, "center")
    return image


def write_plot(path: str | os.PathLike[str], series: Sequence[Tally], **options: object) -> None:
    """Draw :func:`render_plot` of ``series`` and write it atomically to ``path`` as a PNG.

    Raises:
        OSError: the file cannot be written.
    """
    image = render_plot(series, **options)  # type: ignore[arg-type]
    ok, data = cv2.imencode(".png", image, [cv2.IMWRITE_PNG_COMPRESSION, 6])
    if not ok:
        raise OSError(f"cannot encode the plot for {os.fspath(path)}")
    atomic_write(path, data.tobytes())


def plot_trace(trace: str | os.PathLike[str], path: str | os.PathLike[str], **options: object) -> None:
    """Plot the trace file ``trace`` (:func:`~.trace.read_trace`) as a PNG at ``path``.

    Raises:
        TraceError: the trace has a line that is not a record.
        OSError: a file cannot be read or written.
    """
    records = read_trace(trace)
    write_plot(path, counters_from_trace(records), marks=goal_marks(records), **options)


def goal_marks(records: Iterable[TraceRecord]) -> list[Mark]:
    """Where each goal was assigned and where it was reached, from a trace: the action count before the
    ``GoalSet`` and after the ``GoalReached``, labelled with the goal scene's name when it has one."""
    marks: list[Mark] = []
    for record in records:
        event, step = record.get("event"), record.get("step")
        if not isinstance(step, int):
            continue
        goal = record.get("goal")
        name = goal.get("name") if isinstance(goal, dict) else None
        named = f" {name}" if isinstance(name, str) else ""
        if event == "GoalSet" and goal is not None:
            marks.append((step, f"goal{named} assigned"))
        elif event == "GoalReached":
            marks.append((step + 1, f"goal{named} reached" + (" by plan" if record.get("by_plan") else "")))
    return marks
