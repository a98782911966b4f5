"""Two codes' runs of the end-to-end goal run compared seed by seed: what one gained and lost against the other.

A change to the learner or the planner is judged on the end-to-end goal run (``benchmarks/goal_runs.py``) by
running the same seeds both ways. Counting runs by plan says little on its own: a change often reaches the
goal in about as many runs as the code before it, but in other runs. This puts the
two side by side on the seeds both reports hold: the runs by plan, the failures, the worst ten
consecutive seeds, the seeds the second report *gained* (reached by plan where the first did not) and
*lost*, how many runs had the same figures (the same run, for any practical purpose), how many reached
the goal sooner or later, and the medians of the actions to the goal (over the seeds both reached) and
of the surprises, and the arguments and settings the two sides' reports recorded where they differ.

Usage::

    python benchmarks/compare.py --base A.json [A2.json ...] --other B.json [B2.json ...] [--json]

Each side may be several reports (each ``goal_runs.py --save`` writes one, usually of a range of seeds); a
seed twice on one side is an error, and so is a file that is not such a report (the message names the
file, and the process exits 2).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.goal_runs import by_plan, worst_window

SAME = ("goal_reached", "reached_by_plan", "goal_at", "actions", "predictions", "surprises", "rules")
"""The figures two runs of a seed must share to count as the same run (the seconds never are)."""


class ReportError(Exception):
    """A file that cannot be read as ``benchmarks/goal_runs.py``'s report, or two reports that overlap."""


@dataclass(frozen=True, slots=True)
class Side:
    """The runs of one side, by seed, and what each of its reports recorded: the goal run's arguments with
    the settings that differ from the defaults (:func:`arguments`), the code's ``code_version`` (``None`` in
    reports that record none) and the screen (``None`` unscreened)."""

    runs: dict[int, dict[str, Any]]
    arguments: tuple[dict[str, Any], ...]
    codes: tuple[str | None, ...] = ()
    screens: tuple[dict[str, Any] | None, ...] = ()


def load(paths: Sequence[Path]) -> Side:
    """The runs of the reports at ``paths``, by seed.

    Raises:
        ReportError: a file is unreadable, not JSON, not a report, or holds a seed another file holds.
    """
    found: dict[int, dict[str, Any]] = {}
    recorded, codes, screens = [], [], []
    for path in paths:
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except OSError as error:
            raise ReportError(f"{path}: cannot read the file: {error.strerror}") from None
        except (UnicodeDecodeError, json.JSONDecodeError) as error:
            where = f":{error.lineno}:{error.colno}" if isinstance(error, json.JSONDecodeError) else ""
            raise ReportError(f"{path}{where}: not a JSON report of benchmarks/goal_runs.py") from None
        runs = data.get("runs") if isinstance(data, dict) else None
        if not isinstance(runs, list) or not all(isinstance(run, dict) and _is_run(run) for run in runs):
            raise ReportError(f"{path}: not a report of benchmarks/goal_runs.py (no list of runs with their figures)")
        for run in runs:
            if run["seed"] in found:
                raise ReportError(f"{path}: seed {run['seed']} is in another report of the same side")
            found[run["seed"]] = run
        recorded.append(arguments(data))
        codes.append(data.get("code_version"))
        screens.append(data.get("screen"))
    return Side(found, tuple(recorded), tuple(codes), tuple(screens))


def arguments(data: dict[str, Any]) -> dict[str, Any]:
    """What a report says its runs were asked to do: the goal run's arguments (``goal_run``) and each setting
    that differs from the defaults (``settings``) as ``section.field``; a setting not named is the default."""
    settings = data.get("settings")
    changed = {
        f"{section}.{name}": value
        for section, fields in (settings.items() if isinstance(settings, dict) else ())
        if isinstance(fields, dict)
        for name, value in fields.items()
    }
    goal_run = data.get("goal_run")
    return {**(goal_run if isinstance(goal_run, dict) else {}), **changed}


def _is_run(run: dict[str, Any]) -> bool:
    return isinstance(run.get("seed"), int) and all(key in run for key in SAME)


def compare(base: Side, other: Side) -> dict[str, Any]:
    """The comparison on the seeds both sides hold (see the module docstring)."""
    seeds = sorted(set(base.runs) & set(other.runs))
    pairs = [(base.runs[seed], other.runs[seed]) for seed in seeds]
    both = [(a, b) for a, b in pairs if by_plan(a) and by_plan(b)]
    return {
        "seeds": len(seeds),
        "first_seed": seeds[0] if seeds else None,
        "last_seed": seeds[-1] if seeds else None,
        "base": _figures([a for a, _ in pairs], [a for a, _ in both]),
        "other": _figures([b for _, b in pairs], [b for _, b in both]),
        "gained": [b["seed"] for a, b in pairs if by_plan(b) and not by_plan(a)],
        "lost": [a["seed"] for a, b in pairs if by_plan(a) and not by_plan(b)],
        "same": sum(all(a[key] == b[key] for key in SAME) for a, b in pairs),
        "sooner": sum(b["goal_at"] < a["goal_at"] for a, b in both),
        "later": sum(b["goal_at"] > a["goal_at"] for a, b in both),
        "differences": _differences(base.arguments, other.arguments),
    }


def _figures(runs: Sequence[dict[str, Any]], reached_by_both: Sequence[dict[str, Any]]) -> dict[str, Any]:
    window = worst_window(runs)
    return {
        "by_plan": sum(by_plan(run) for run in runs),
        "failures": [run["seed"] for run in runs if not by_plan(run)],
        "worst_window": None if window is None else {"first": window[0], "by_plan": window[1]},
        "median_actions_both_reached": statistics.median(run["goal_at"] for run in reached_by_both)
        if reached_by_both
        else None,
        "median_surprises": statistics.median(run["surprises"] for run in runs) if runs else None,
    }


def _differences(base: Sequence[dict[str, Any]], other: Sequence[dict[str, Any]]) -> dict[str, list[list[Any]]]:
    """The arguments and settings whose values differ between the sides: each side's distinct values, in its
    reports' order, ``None`` where a report did not record the argument (it predates it) or left the setting
    at its default."""
    keys = sorted({key for recorded in (*base, *other) for key in recorded})
    differ = {}
    for key in keys:
        sides = [_distinct([recorded.get(key) for recorded in side]) for side in (base, other)]
        if sides[0] != sides[1]:
            differ[key] = sides
    return differ


def _distinct(values: Sequence[Any]) -> list[Any]:
    seen: list[Any] = []
    for value in values:
        if value not in seen:
            seen.append(value)
    return seen


def markdown(figures: dict[str, Any]) -> str:
    """The comparison as a table, base beside other, and the seeds gained and lost below it."""
    if not figures["seeds"]:
        return "No seed is in both reports.\n"
    base, other = figures["base"], figures["other"]

    def window(side: dict[str, Any]) -> str:
        worst = side["worst_window"]
        return "fewer than ten seeds" if worst is None else f"{worst['by_plan']} (from {worst['first']})"

    def seeds(listed: Sequence[int]) -> str:
        return ", ".join(map(str, listed)) or "none"

    lines = [
        f"{figures['seeds']} seeds in both ({figures['first_seed']}-{figures['last_seed']}).",
        "",
        "| | base | other |",
        "|---|---|---|",
        f"| by plan | {base['by_plan']} | {other['by_plan']} |",
        f"| failures | {seeds(base['failures'])} | {seeds(other['failures'])} |",
        f"| worst ten consecutive seeds | {window(base)} | {window(other)} |",
        f"| median actions to the goal, seeds both reached | {base['median_actions_both_reached']} "
        f"| {other['median_actions_both_reached']} |",
        f"| median surprises | {base['median_surprises']} | {other['median_surprises']} |",
        "",
        f"Other against base: gained {seeds(figures['gained'])}; lost {seeds(figures['lost'])}; "
        f"{figures['same']} the same run; of the seeds both reached by plan otherwise, "
        f"{figures['sooner']} sooner and {figures['later']} later.",
    ]
    if figures["differences"]:
        told = "; ".join(
            f"{key} {_told(a, key)} against {_told(b, key)}" for key, (a, b) in figures["differences"].items()
        )
        lines += ["", f"Arguments and settings that differ (base against other; — not recorded): {told}."]
    return "\n".join(lines) + "\n"


def _told(values: Sequence[Any], key: str) -> str:
    return ", ".join(shown(value, key) for value in values)


def shown(value: Any, key: str) -> str:
    """A recorded value of ``key`` as the reports' readers print it: ``None``, a value not recorded, is ``—``
    for an argument and ``default`` for a setting (``section.field``), which a report leaves out at its default."""
    if value is None:
        return "default" if "." in key else "—"
    return str(value)


def main(argv: Sequence[str] | None = None) -> int:
    """Compare the reports and print the table (or the JSON)."""
    parser = argparse.ArgumentParser(prog=Path(__file__).name, description=__doc__.splitlines()[0])
    parser.add_argument(
        "--base", type=Path, nargs="+", required=True, metavar="REPORT", help="the first code's reports"
    )
    parser.add_argument(
        "--other", type=Path, nargs="+", required=True, metavar="REPORT", help="the second code's reports"
    )
    parser.add_argument("--json", action="store_true", help="print the comparison as JSON instead of the table")
    args = parser.parse_args(argv)
    try:
        figures = compare(load(args.base), load(args.other))
    except ReportError as error:
        parser.exit(2, f"{parser.prog}: error: {error}\n")
    sys.stdout.write(json.dumps(figures, indent=2) + "\n" if args.json else markdown(figures))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
