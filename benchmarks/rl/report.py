"""The comparison's report: its JSON, its summary per environment and method, its Markdown, its atomic save.

A report is ``{"settings": {...}, "runs": [...]}``: one run per environment, method and seed, each with
the figures of :func:`.sb3.train` or :func:`.sbl.sbl_run` and its ``env``, ``method`` and ``seed``. The
summary is made again from the runs whenever it is rendered. A count that was not reached within the
budget is taken at the steps the learner performed: a mean over such runs is a lower bound, marked
``≥``. A ratio is the RL learner's mean steps over SBL's, over the seeds both ran: ``≥`` when only the
RL learner has runs not reached, ``≤`` when only SBL has, ``?`` when both have. Seed by seed, the ratio
is also given over the seeds where both reached the rate (:func:`paired`). The first successes compared are by any
means for both (an RL learner's first success comes from its exploration, as SBL's may); SBL's first
success by plan has a column of its own.
"""

from __future__ import annotations

import json
import os
import statistics
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

__all__ = ["METHODS", "Stat", "load", "markdown", "paired", "ratio", "save", "stat", "summarise"]

METHODS = ("sbl", "ppo", "dqn")
"""The methods in the order the table lists them."""

_NAMES = {"sbl": "SBL", "ppo": "PPO", "dqn": "DQN"}


@dataclass(frozen=True)
class Stat:
    """One count over the seeds: how many reached it, the median of those, the mean with the rest at their steps."""

    reached: int
    seeds: int
    median: float | None
    mean: float | None

    @property
    def censored(self) -> bool:
        """Whether some seed did not reach the count (the mean is then a lower bound)."""
        return self.reached < self.seeds

    def cell(self) -> str:
        """``reached/seeds, median m, mean x`` as a table cell (``—`` when nothing was counted)."""
        if self.seeds == 0 or self.mean is None:
            return "—"
        median = "—" if self.median is None else _number(self.median)
        mark = "≥" if self.censored else ""
        return f"{self.reached}/{self.seeds}: median {median}, mean {mark}{_number(self.mean)}"


def stat(runs: list[dict[str, Any]], key: str) -> Stat:
    """The count ``key`` over ``runs``; a run that did not reach it counts at its ``steps``. A run whose ``key``
    is absent (the box world's rate for SBL) is left out, and with it every run when none has it."""
    counted = [run for run in runs if key in run and not (key == "rate_reached" and run.get("episodes") is None)]
    if not counted:
        return Stat(0, 0, None, None)
    hits = [float(run[key]) for run in counted if run[key] is not None]
    values = [float(run[key]) if run[key] is not None else float(run["steps"]) for run in counted]
    return Stat(len(hits), len(counted), statistics.median(hits) if hits else None, statistics.fmean(values))


def ratio(rl: Stat, sbl: Stat) -> str:
    """The RL learner's mean over SBL's, marked for runs not reached (see the module docstring)."""
    if rl.mean is None or sbl.mean is None or sbl.mean == 0:
        return "—"
    mark = {(False, False): "", (True, False): "≥", (False, True): "≤", (True, True): "? "}[(rl.censored, sbl.censored)]
    return f"{mark}{rl.mean / sbl.mean:.3g}"


def paired(rl: list[dict[str, Any]], sbl: list[dict[str, Any]], key: str) -> str:
    """The median over the seeds where both reached ``key`` of the RL learner's steps over SBL's, with how
    many seeds that is (``—`` when none)."""
    steps = {run["seed"]: run.get(key) for run in sbl}
    ratios = [
        float(run[key]) / float(steps[run["seed"]])
        for run in rl
        if run.get(key) is not None and steps.get(run["seed"]) not in (None, 0)
    ]
    if not ratios:
        return "—"
    return f"{statistics.median(ratios):.3g} (median of {len(ratios)})"


def summarise(report: dict[str, Any]) -> list[dict[str, Any]]:
    """One row per environment and method that has runs: its counts, wall time and ratios to SBL."""
    runs = report["runs"]
    rows: list[dict[str, Any]] = []
    for env in dict.fromkeys(run["env"] for run in runs):
        here = [run for run in runs if run["env"] == env]
        sbl = [run for run in here if run["method"] == "sbl"]
        for method in METHODS:
            mine = sorted((run for run in here if run["method"] == method), key=lambda run: run["seed"])
            if not mine:
                continue
            first, rate = stat(mine, "first_success"), stat(mine, "rate_reached")
            both = {run["seed"] for run in mine} & {run["seed"] for run in sbl}
            ours = [run for run in mine if run["seed"] in both]
            theirs = [run for run in sbl if run["seed"] in both]
            rows.append(
                {
                    "env": env,
                    "method": method,
                    "seeds": [run["seed"] for run in mine],
                    "first_success": first,
                    "first_by_plan": stat(mine, "first_by_plan") if method == "sbl" else None,
                    "rate_reached": rate,
                    "won": _won(mine),
                    "seconds": statistics.fmean(float(run["seconds"]) for run in mine),
                    "first_ratio": _ratio(ours, theirs, "first_success") if method != "sbl" and both else "—",
                    "rate_ratio": _ratio(ours, theirs, "rate_reached") if method != "sbl" and both else "—",
                    "paired_ratio": paired(mine, sbl, "rate_reached") if method != "sbl" and both else "—",
                }
            )
    return rows


def _ratio(rl: list[dict[str, Any]], sbl: list[dict[str, Any]], key: str) -> str:
    """:func:`ratio` of the two methods' counts over the same seeds (the callers pass only those)."""
    return ratio(stat(rl, key), stat(sbl, key))


def markdown(report: dict[str, Any]) -> str:
    """The report's table in Markdown, with the settings it was made with."""
    settings = report["settings"]
    lines = [
        f"{_seeds_ran(report['runs'])}; RL budget {settings['budget']:,} environment steps, SBL budget "
        f"{settings['sbl_budget']:,} actions; success rate {settings['rate']:.0%} over the last "
        f"{settings['window']} episodes.",
        "",
        "| Environment | Method | First success (steps) | First by plan (steps) | "
        f"{settings['rate']:.0%} over {settings['window']} episodes (steps) | Episodes won | Wall time (s, mean) | "
        "Ratio RL/SBL, first success | Ratio RL/SBL, rate | Ratio RL/SBL, rate, seed by seed |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for row in summarise(report):
        by_plan = row["first_by_plan"].cell() if row["first_by_plan"] is not None else "—"
        lines.append(
            f"| {row['env']} | {_NAMES[row['method']]} | {row['first_success'].cell()} | {by_plan} | "
            f"{row['rate_reached'].cell()} | {row['won']} | {row['seconds']:.1f} | "
            f"{row['first_ratio']} | {row['rate_ratio']} | {row['paired_ratio']} |"
        )
    return "\n".join([*lines, *_per_seed(report)]) + "\n"


def _per_seed(report: dict[str, Any]) -> list[str]:
    """A table per environment: each seed's steps to each count, ``!`` after the steps performed when not reached."""
    lines: list[str] = []
    runs = report["runs"]
    for env in dict.fromkeys(run["env"] for run in runs):
        here = {(run["method"], run["seed"]): run for run in runs if run["env"] == env}
        methods = [method for method in METHODS if any(key[0] == method for key in here)]
        header = [f"{_NAMES[m]} {count}" for m in methods for count in _SEED_COUNTS[m]]
        lines += ["", f"{env}, per seed (`!`: not reached, at the steps performed):", ""]
        lines += ["| Seed | " + " | ".join(header) + " |", "|---" * (len(header) + 1) + "|"]
        for seed in sorted({key[1] for key in here}):
            cells = []
            for method in methods:
                run = here.get((method, seed))
                for count in _SEED_COUNTS[method]:
                    cells.append(_seed_cell(run, _SEED_KEYS[count]))
            lines.append(f"| {seed} | " + " | ".join(cells) + " |")
    return lines


_SEED_COUNTS = {"sbl": ("first", "by plan", "80 %"), "ppo": ("first", "80 %"), "dqn": ("first", "80 %")}
_SEED_KEYS = {"first": "first_success", "by plan": "first_by_plan", "80 %": "rate_reached"}


def _seed_cell(run: dict[str, Any] | None, key: str) -> str:
    if run is None:
        return ""
    if key == "rate_reached" and run.get("episodes") is None:
        return "—"
    return f"{run[key]:,}" if run.get(key) is not None else f"{run['steps']:,}!"


def save(report: dict[str, Any], path: str | Path) -> None:
    """Write ``report`` as JSON to ``path`` atomically: a reader sees the old file or the new, never a part."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as out:
            json.dump(report, out, indent=1)
            out.write("\n")
        os.replace(temporary, target)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def load(path: str | Path) -> dict[str, Any]:
    """A report saved by :func:`save`.

    Raises:
        OSError: the file cannot be read.
        ValueError: it is not JSON, or not a report (no ``settings`` and ``runs``).
    """
    data = json.loads(Path(path).read_text(encoding="utf-8"))
    if not isinstance(data, dict) or "settings" not in data or "runs" not in data:
        raise ValueError(f"{path} is not a report of benchmarks/rl_baselines.py (no settings and runs)")
    return data


def _won(runs: list[dict[str, Any]]) -> str:
    """Episodes won of those ended, over all the runs (``—`` where the life has no episodes)."""
    ended = [run for run in runs if run.get("episodes") is not None]
    if not ended:
        return "—"
    return f"{sum(int(run['successes']) for run in ended):,}/{sum(int(run['episodes']) for run in ended):,}"


def _number(value: float) -> str:
    return f"{value:,.0f}" if value >= 100 else f"{value:.3g}"


def _seeds_ran(runs: list[dict[str, Any]]) -> str:
    """The seeds the runs cover: one range when every environment and method ran the same, else each
    method's (and, with more than one environment, each environment's)."""
    found: dict[str, dict[str, set[int]]] = {}
    for run in runs:
        found.setdefault(run["env"], {}).setdefault(run["method"], set()).add(run["seed"])
    ran = {
        env: {method: _seeds(sorted(by_method[method])) for method in METHODS if method in by_method}
        for env, by_method in found.items()
    }
    if len({seeds for methods in ran.values() for seeds in methods.values()}) <= 1:
        return f"Seeds {_seeds(sorted({run['seed'] for run in runs}))}"
    parts = []
    for env, methods in ran.items():
        listed = (
            next(iter(methods.values()))
            if len(set(methods.values())) == 1
            else ", ".join(f"{_NAMES[method]} {seeds}" for method, seeds in methods.items())
        )
        parts.append(listed if len(ran) == 1 else f"{env}: {listed}")
    return f"Seeds {'; '.join(parts)} (each ratio over the seeds both ran)"


def _seeds(seeds: list[int]) -> str:
    """Sorted seeds as ranges: ``0-8, 12-14``."""
    spans: list[list[int]] = []
    for seed in seeds:
        if spans and seed == spans[-1][1] + 1:
            spans[-1][1] = seed
        else:
            spans.append([seed, seed])
    return ", ".join(f"{first}-{last}" if last > first else str(first) for first, last in spans)
