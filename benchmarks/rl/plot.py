"""The report's learning curves as a PNG, drawn with OpenCV (the project has no plotting library).

Two panels per environment. The first shows each seed's environment steps to each count (first
success, SBL's first success by plan, 80 % over the window) as a dot on a logarithmic axis, hollow
at the steps performed when the count was not reached. The second shows the learning curves: the
success rate over the last 20 episodes (y) against the steps (x, logarithmic), one thin line per
seed and method (SBL's as dots), from the first full window on, and the rate to reach as a dashed
line. A life whose window never filled has no curve.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from .report import METHODS

__all__ = ["COLOURS", "plot"]

COLOURS = {"sbl": (40, 40, 200), "ppo": (200, 110, 30), "dqn": (40, 150, 40)}
"""Each method's colour (blue, green, red: OpenCV's order)."""

_NAMES = {"sbl": "SBL", "ppo": "PPO", "dqn": "DQN"}
_WIDTH, _HEIGHT = 760, 360
_LEFT, _RIGHT, _TOP, _BOTTOM = 70, 20, 40, 50
_FONT = cv2.FONT_HERSHEY_SIMPLEX


def _x_range(runs: list[dict[str, Any]], budget: int) -> tuple[float, float]:
    steps = [point[0] for run in runs for point in run.get("curve") or [] if point[0] > 0]
    low = min([*steps, 100])
    return math.log10(max(1, 10 ** math.floor(math.log10(low)))), math.log10(max(budget, *steps, 10))


def _panel(env: str, runs: list[dict[str, Any]], settings: dict[str, Any]) -> np.ndarray:
    image = np.full((_HEIGHT, _WIDTH, 3), 255, np.uint8)
    left, right, top, bottom = _LEFT, _WIDTH - _RIGHT, _TOP, _HEIGHT - _BOTTOM
    low, high = _x_range(runs, int(settings["budget"]))

    def at(steps: float, rate: float) -> tuple[int, int]:
        x = left + (math.log10(max(steps, 10**low)) - low) / (high - low) * (right - left)
        return round(x), round(bottom - rate * (bottom - top))

    cv2.rectangle(image, (left, top), (right, bottom), (0, 0, 0), 1)
    for tick in range(math.ceil(low), math.floor(high) + 1):
        x, _ = at(10**tick, 0)
        cv2.line(image, (x, bottom), (x, bottom + 5), (0, 0, 0), 1)
        cv2.putText(image, f"1e{tick}", (x - 14, bottom + 20), _FONT, 0.4, (0, 0, 0), 1, cv2.LINE_AA)
    for rate in (0.0, 0.5, 1.0):
        _, y = at(10**low, rate)
        cv2.putText(image, f"{rate:.1f}", (left - 30, y + 4), _FONT, 0.4, (0, 0, 0), 1, cv2.LINE_AA)
    _, goal = at(10**low, float(settings["rate"]))
    for x in range(left, right, 12):
        cv2.line(image, (x, goal), (min(x + 6, right), goal), (120, 120, 120), 1)
    for run in runs:
        points = [at(steps, rate) for steps, rate in run.get("curve") or []]
        colour = COLOURS[run["method"]]
        if run["method"] == "sbl":
            for point in points:
                cv2.circle(image, point, 3, colour, -1, cv2.LINE_AA)
        elif len(points) > 1:
            cv2.polylines(image, [np.array(points, np.int32)], False, colour, 1, cv2.LINE_AA)
    cv2.putText(image, f"{env}: success over the window", (left, top - 14), _FONT, 0.55, (0, 0, 0), 1, cv2.LINE_AA)
    legend = right - 60 * len(METHODS)
    for index, method in enumerate(METHODS):
        x = legend + 60 * index
        cv2.line(image, (x, top - 18), (x + 16, top - 18), COLOURS[method], 3)
        cv2.putText(image, _NAMES[method], (x + 20, top - 14), _FONT, 0.45, (0, 0, 0), 1, cv2.LINE_AA)
    label = f"environment steps (log); y: success over the last {settings['window']} episodes"
    cv2.putText(image, label, (left, _HEIGHT - 12), _FONT, 0.42, (0, 0, 0), 1, cv2.LINE_AA)
    return image


_COUNTS = (
    ("first_success", "first success", False),
    ("first_by_plan", "first by plan", False),
    ("rate_reached", "80 % reached", True),
)


def _strip(env: str, runs: list[dict[str, Any]], settings: dict[str, Any]) -> np.ndarray:
    """Each seed's steps to each count as a dot on a logarithmic axis, a hollow dot at its steps when not reached."""
    rows = [
        (method, key, label)
        for method in METHODS
        for key, label, _ in _COUNTS
        if any(run["method"] == method and key in run for run in runs)
    ]
    height = _TOP + 26 * max(1, len(rows)) + _BOTTOM
    image = np.full((height, _WIDTH, 3), 255, np.uint8)
    left, right, top, bottom = _LEFT + 90, _WIDTH - _RIGHT, _TOP, height - _BOTTOM
    low, high = 1.0, math.log10(max(int(settings["budget"]), *(int(run["steps"]) for run in runs), 10))

    def x_at(steps: float) -> int:
        return round(left + (math.log10(max(steps, 10)) - low) / (high - low) * (right - left))

    cv2.rectangle(image, (left, top), (right, bottom), (0, 0, 0), 1)
    for tick in range(1, math.floor(high) + 1):
        x = x_at(10**tick)
        cv2.line(image, (x, top), (x, bottom), (225, 225, 225), 1)
        cv2.putText(image, f"1e{tick}", (x - 14, bottom + 20), _FONT, 0.4, (0, 0, 0), 1, cv2.LINE_AA)
    for index, (method, key, label) in enumerate(rows):
        y = top + 13 + 26 * index
        colour = COLOURS[method]
        cv2.putText(image, f"{_NAMES[method]} {label}", (8, y + 4), _FONT, 0.42, (0, 0, 0), 1, cv2.LINE_AA)
        for run in runs:
            if run["method"] != method or key not in run:
                continue
            if key == "rate_reached" and run.get("episodes") is None:
                continue
            reached = run[key] is not None
            point = (x_at(float(run[key] if reached else run["steps"])), y)
            cv2.circle(image, point, 5, colour, -1 if reached else 1, cv2.LINE_AA)
    cv2.putText(
        image,
        f"{env}: steps to each count, one dot a seed (hollow: not reached, at the steps performed)",
        (8, top - 14),
        _FONT,
        0.45,
        (0, 0, 0),
        1,
        cv2.LINE_AA,
    )
    cv2.putText(image, "environment steps (log)", (left, height - 12), _FONT, 0.42, (0, 0, 0), 1, cv2.LINE_AA)
    return image


def plot(report: dict[str, Any], path: str | Path) -> None:
    """Draw ``report`` to the PNG ``path``: for each environment its counts per seed, then its learning curves.

    Raises:
        OSError: the image cannot be written.
    """
    envs = list(dict.fromkeys(run["env"] for run in report["runs"])) or list(report["settings"]["envs"])
    panels = []
    for env in envs:
        runs = [run for run in report["runs"] if run["env"] == env]
        panels += [_strip(env, runs, report["settings"]), _panel(env, runs, report["settings"])]
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(target), np.vstack(panels)):
        raise OSError(f"cannot write the plot {target}")
