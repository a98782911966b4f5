"""Table 2 of a sweep, beside the paper's, as Markdown, JSON and a bar chart.

:func:`table` reduces a sweep's results (:func:`~.sweep.sweep`) to one row a
set: actions, surprises and rules (min, avg, max), predictions (avg), goal %
(the goal reached *by a plan* within the budget), the number of experiments
kept, the reruns and the trials given up. :data:`PAPER_TABLE_2` is the paper's
own Table 2, so that every output shows both. Run seconds are left out, so the
same sweep gives the same bytes.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from sbl_rules.io import atomic_write

__all__ = [
    "COLUMNS",
    "PAPER_TABLE_2",
    "markdown",
    "render_bars",
    "render_chart",
    "table",
    "table_json",
    "write_report",
]

# Ranasinghe & Shen, "Surprise-Based Learning for Developmental Robotics", section VII, Table 2
# ("Results for each set of SBL experiments"): experiments, actions/surprises/rules (min, avg, max),
# predictions (avg) and goal %, as printed.
PAPER_TABLE_2: dict[str, dict[str, Any]] = {
    "A": {"experiments": 6, "actions": [46, 85, 110], "surprises": [4, 37, 50], "rules": [22, 39, 44],
          "predictions": 215, "goal_percent": 84},
    "B": {"experiments": 6, "actions": [70, 92, 120], "surprises": [16, 42, 72], "rules": [15, 28, 47],
          "predictions": 248, "goal_percent": 50},
    "C": {"experiments": 2, "actions": [62, 74, 85], "surprises": [37, 48, 59], "rules": [28, 35, 41],
          "predictions": 115, "goal_percent": 0},
    "D": {"experiments": 6, "actions": [54, 88, 134], "surprises": [28, 51, 62], "rules": [23, 44, 56],
          "predictions": 168, "goal_percent": 33},
    "E": {"experiments": 4, "actions": [46, 64, 102], "surprises": [14, 27, 31], "rules": [14, 32, 42],
          "predictions": 146, "goal_percent": 50},
    "F": {"experiments": 6, "actions": [64, 90, 150], "surprises": [44, 67, 89], "rules": [28, 42, 52],
          "predictions": 212, "goal_percent": 17},
    "G": {"experiments": 3, "actions": [80, 90, 100], "surprises": [52, 60, 72], "rules": [16, 20, 24],
          "predictions": 172, "goal_percent": 0},
    "H": {"experiments": 1, "actions": [20, 20, 20], "surprises": [16, 16, 16], "rules": [4, 4, 4],
          "predictions": 4, "goal_percent": 0},
}  # fmt: skip

COLUMNS: tuple[str, ...] = (
    "Set",
    "Runs",
    "Reruns",
    "Given up",
    "Actions min/avg/max",
    "Surprises min/avg/max",
    "Rules min/avg/max",
    "Preds avg",
    "Goal %",
    "Paper runs",
    "Paper actions",
    "Paper surprises",
    "Paper rules",
    "Paper preds",
    "Paper goal %",
)
"""The Markdown table's columns."""


def _spread(values: Sequence[int]) -> list[float] | None:
    if not values:
        return None
    return [float(min(values)), round(sum(values) / len(values), 1), float(max(values))]


def _row(results: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    kept = [result for result in results if not result["given_up"]]
    by_plan = sum(1 for result in kept if result["reached_by_plan"])
    mean_predictions = round(sum(r["predictions"] for r in kept) / len(kept), 1) if kept else None
    return {
        "experiments": len(kept),
        "reruns": sum(int(result["reruns"]) for result in results),
        "given_up": len(results) - len(kept),
        "actions": _spread([r["actions"] for r in kept]),
        "surprises": _spread([r["surprises"] for r in kept]),
        "rules": _spread([r["rules"] for r in kept]),
        "predictions": mean_predictions,
        "goal_percent": round(100 * by_plan / len(kept), 1) if kept else None,
    }


def table(results: Sequence[Mapping[str, Any]], world: str, seeds: int, max_actions: int) -> dict[str, Any]:
    """Table 2 of ``results``: one entry a set, in Table 1's order, ours beside the paper's.

    Args:
        results: :func:`~.sweep.sweep`'s results.
        world: the world's name, as the report names it.
        seeds: the seeds a set.
        max_actions: each run's budget.
    """
    sets: dict[str, list[Mapping[str, Any]]] = {}
    for result in results:
        sets.setdefault(str(result["preset"]), []).append(result)
    from .sweep import GOAL_AFTER, MAX_RERUNS

    return {
        "world": world,
        "seeds": seeds,
        "max_actions": max_actions,
        "goal_after": dict(GOAL_AFTER),
        "max_reruns": MAX_RERUNS,
        "sets": {name: {"ours": _row(sets[name]), "paper": PAPER_TABLE_2[name]} for name in sorted(sets)},
    }


def table_json(report: Mapping[str, Any]) -> str:
    """``report`` as indented JSON with sorted keys, ending in a newline."""
    return json.dumps(report, indent=2, sort_keys=True) + "\n"


def _number(value: float | None) -> str:
    if value is None:
        return "-"
    return str(int(value)) if float(value).is_integer() else f"{value:.1f}"


def _triple(values: Sequence[float] | None) -> str:
    return "-" if values is None else " / ".join(_number(v) for v in values)


def _seeds(count: int) -> str:
    return "seed 0" if count == 1 else f"seeds 0-{count - 1}"


def markdown(report: Mapping[str, Any]) -> str:
    """``report`` as a Markdown heading line and table, ending in a newline."""
    lines = [
        f"Table 2 in simulation: world `{report['world']}`, {_seeds(report['seeds'])}, "
        f"at most {report['max_actions']} actions a run, at most {report['max_reruns']} reruns a trial.",
        "",
        "| " + " | ".join(COLUMNS) + " |",
        "|" + "|".join("---" for _ in COLUMNS) + "|",
    ]
    for name, entry in report["sets"].items():
        ours, paper = entry["ours"], entry["paper"]
        cells = [
            name,
            str(ours["experiments"]),
            str(ours["reruns"]),
            str(ours["given_up"]),
            _triple(ours["actions"]),
            _triple(ours["surprises"]),
            _triple(ours["rules"]),
            _number(ours["predictions"]),
            _number(ours["goal_percent"]),
            str(paper["experiments"]),
            _triple(paper["actions"]),
            _triple(paper["surprises"]),
            _triple(paper["rules"]),
            _number(paper["predictions"]),
            _number(paper["goal_percent"]),
        ]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def render_chart(report: Mapping[str, Any]) -> Any:
    """A bar chart of goal % and mean surprises a set, ours beside the paper's, as a BGR image."""
    names = list(report["sets"])
    ours = [report["sets"][n]["ours"] for n in names]
    paper = [report["sets"][n]["paper"] for n in names]
    panels = [
        ("Goal % (by plan)", [o["goal_percent"] or 0.0 for o in ours], [float(p["goal_percent"]) for p in paper]),
        ("Mean surprises", [o["surprises"][1] if o["surprises"] else 0.0 for o in ours],
         [float(p["surprises"][1]) for p in paper]),
    ]  # fmt: skip
    return render_bars(names, panels, f"sbl (world {report['world']}) vs paper, Table 2")


_OURS, _PAPER, _INK, _GRID = (180, 119, 31), (150, 150, 150), (40, 40, 40), (225, 225, 225)
_FONT_FACE = 0  # cv2.FONT_HERSHEY_SIMPLEX


def _label(image: Any, text: str, origin: tuple[int, int], scale: float = 0.45, centre: bool = False) -> None:
    import cv2

    x, y = origin
    if centre:
        (width, _), _ = cv2.getTextSize(text, _FONT_FACE, scale, 1)
        x -= width // 2
    cv2.putText(image, text, (x, y), _FONT_FACE, scale, _INK, 1, cv2.LINE_AA)


def _panel(image: Any, box: tuple[int, int, int, int], names: Sequence[str], panel: Any) -> None:
    import cv2

    from sbl_engine.reporting.plot import nice_ticks

    title, ours, paper = panel
    left, top, right, bottom = box
    ticks = nice_ticks(max([*ours, *paper, 1.0]), 5)
    high = float(ticks[-1])
    for tick in ticks:
        y = bottom - round((bottom - top) * tick / high)
        cv2.line(image, (left, y), (right, y), _GRID, 1)
        _label(image, str(tick), (left - 40, y + 5))
    cv2.line(image, (left, bottom), (right, bottom), _INK, 1)
    slot = (right - left) / max(1, len(names))
    bar = max(2, int(slot * 0.35))
    for index, name in enumerate(names):
        centre = left + int(slot * (index + 0.5))
        for value, colour, x in ((ours[index], _OURS, centre - bar), (paper[index], _PAPER, centre)):
            height = round((bottom - top) * value / high)
            cv2.rectangle(image, (x, bottom - height), (x + bar - 1, bottom), colour, -1)
        _label(image, name, (centre, bottom + 20), 0.5, centre=True)
    _label(image, title, ((left + right) // 2, top - 12), 0.55, centre=True)


def render_bars(names: Sequence[str], panels: Sequence[Any], title: str, size: tuple[int, int] = (960, 540)) -> Any:
    """Side-by-side panels of paired bars (ours, then the paper's) for each name, as a BGR image.

    Each panel is ``(title, ours, paper)`` with one value a name.
    """
    import cv2
    import numpy as np

    width, height = size
    image = np.full((height, width, 3), 255, dtype=np.uint8)
    _label(image, title, (width // 2, 26), 0.65, centre=True)
    share = width // max(1, len(panels))
    for index, panel in enumerate(panels):
        _panel(image, (index * share + 70, 90, (index + 1) * share - 20, height - 70), names, panel)
    for offset, (text, colour) in enumerate((("sbl", _OURS), ("paper", _PAPER))):
        x = width // 2 - 80 + offset * 100
        cv2.rectangle(image, (x, height - 28), (x + 14, height - 16), colour, -1)
        _label(image, text, (x + 20, height - 17))
    return image


def write_report(
    directory: str | os.PathLike[str], report: Mapping[str, Any], runs: Sequence[Mapping[str, Any]]
) -> None:
    """Write ``table.md``, ``table.json``, ``runs.json`` (every run, with its seconds) and ``table.png`` atomically.

    Raises:
        OSError: a file cannot be written.
    """
    import cv2

    folder = Path(directory)
    folder.mkdir(parents=True, exist_ok=True)
    atomic_write(folder / "table.md", markdown(report))
    atomic_write(folder / "table.json", table_json(report))
    atomic_write(folder / "runs.json", json.dumps(list(runs), indent=2, sort_keys=True) + "\n")
    ok, data = cv2.imencode(".png", render_chart(report), [cv2.IMWRITE_PNG_COMPRESSION, 6])
    if not ok:
        raise OSError(f"cannot encode the chart for {folder / 'table.png'}")
    atomic_write(folder / "table.png", data.tobytes())
