"""The comparison's figures from the per-seed records, and its Markdown tables.

A learner that does not reach a goal within its budget is counted at the
budget, so its mean is a lower bound (printed ``≥``). A ratio to SBL is the
learner's mean over SBL's mean on the same seeds: a lower bound (``≥``) when
only the learner failed somewhere, an upper bound (``≤``) when only SBL did,
and unknown (``?``) when both did.
"""

from __future__ import annotations

import statistics
from dataclasses import dataclass
from typing import Any

__all__ = ["LEARNERS", "Stat", "markdown", "stat", "summarise"]

LEARNERS: dict[str, str] = {
    "sbl": "SBL (by plan)",
    "q_learning": "Q-learning (reliably)",
    "q_first": "Q-learning (first seen)",
    "random_walk": "Random walk (first seen)",
}
"""The rows of the tables: a learner's key in the records and its label."""


@dataclass(frozen=True, slots=True)
class Stat:
    """Actions over seeds, failures counted at the budget.

    Attributes:
        runs: legs counted.
        reached: legs whose goal was reached.
        mean: mean actions.
        median: median actions.
        low: fewest actions.
        high: most actions.
    """

    runs: int
    reached: int
    mean: float
    median: float
    low: int
    high: int

    @property
    def censored(self) -> bool:
        """Whether some leg failed, so that the mean is a lower bound."""
        return self.reached < self.runs

    def to_json(self) -> dict[str, Any]:
        """The figures as plain JSON data."""
        return {
            "runs": self.runs,
            "reached": self.reached,
            "mean": round(self.mean, 2),
            "median": self.median,
            "min": self.low,
            "max": self.high,
        }


def stat(legs: list[dict[str, Any]], key: str = "actions", budget: int | None = None) -> Stat | None:
    """The figures of ``legs`` (JSON legs); ``key`` ``"first_seen"`` counts a leg never seen at ``budget``."""
    if not legs:
        return None
    if key == "actions":
        values = [leg["actions"] for leg in legs]
        reached = sum(1 for leg in legs if leg["reached"])
    else:
        assert budget is not None
        values = [leg[key] if leg[key] is not None else budget for leg in legs]
        reached = sum(1 for leg in legs if leg[key] is not None)
    return Stat(len(values), reached, statistics.fmean(values), statistics.median(values), min(values), max(values))


def _legs(runs: list[dict[str, Any]], learner: str, leg: int | None) -> list[dict[str, Any]]:
    source = "q_learning" if learner == "q_first" else learner
    chosen: list[dict[str, Any]] = []
    for run in runs:
        legs = run.get(source) or []
        chosen.extend(legs if leg is None else legs[leg : leg + 1])
    return chosen


def _stat(runs: list[dict[str, Any]], learner: str, leg: int | None, budget: int) -> Stat | None:
    legs = _legs(runs, learner, leg)
    return stat(legs, "first_seen", budget) if learner == "q_first" else stat(legs)


def _ratio(learner: Stat | None, sbl: Stat | None) -> dict[str, Any] | None:
    if learner is None or sbl is None or sbl.mean == 0:
        return None
    bound = {(False, False): "=", (True, False): ">=", (False, True): "<=", (True, True): "?"}
    return {"value": round(learner.mean / sbl.mean, 2), "bound": bound[(learner.censored, sbl.censored)]}


def _plans(runs: list[dict[str, Any]], legs: int) -> list[dict[str, Any]]:
    rows = []
    for index in range(legs):
        pairs = []
        for run in runs:
            sbl = run.get("sbl") or []
            details = sbl[index]["details"] if index < len(sbl) else {}
            if details.get("oracle_from_plan"):
                pairs.append((details["plan_actions"], details["oracle_from_plan"], details["plan_length"]))
        ratios = [ours / best for ours, best, _ in pairs]
        rows.append(
            {
                "leg": index + 1,
                "plans": len(pairs),
                "planned_mean": round(statistics.fmean(p[2] for p in pairs), 2) if pairs else None,
                "sbl_mean": round(statistics.fmean(p[0] for p in pairs), 2) if pairs else None,
                "oracle_mean": round(statistics.fmean(p[1] for p in pairs), 2) if pairs else None,
                "ratio_mean": round(statistics.fmean(ratios), 2) if ratios else None,
            }
        )
    return rows


def summarise(runs: list[dict[str, Any]], budgets: dict[str, int], legs: int) -> dict[str, Any]:
    """The single-goal, transfer and plan figures of ``runs`` (per-seed records)."""
    sbl_first = _stat(runs, "sbl", 0, budgets["sbl"])
    single: dict[str, Any] = {}
    for learner in LEARNERS:
        figures = _stat(runs, learner, 0, budgets.get(learner, budgets["baselines"]))
        ratio = {"value": 1.0, "bound": "="} if learner == "sbl" else _ratio(figures, sbl_first)
        single[learner] = None if figures is None else {**figures.to_json(), "ratio_to_sbl": ratio}
    starts = [run["oracle"]["start"] for run in runs if (run.get("oracle") or {}).get("start") is not None]
    single["oracle"] = {
        "runs": len(starts),
        "mean": round(statistics.fmean(starts), 2) if starts else None,
        "median": statistics.median(starts) if starts else None,
        "min": min(starts, default=None),
        "max": max(starts, default=None),
        "ratio_to_sbl": _ratio(Stat(len(starts), len(starts), statistics.fmean(starts), 0, 0, 0), sbl_first)
        if starts
        else None,
    }
    transfer: dict[str, Any] = {}
    for learner in LEARNERS:
        per_leg = [_stat(runs, learner, index, budgets.get(learner, budgets["baselines"])) for index in range(legs)]
        total = _stat(runs, learner, None, budgets.get(learner, budgets["baselines"]))
        transfer[learner] = {
            "legs": [None if s is None else s.to_json() for s in per_leg],
            "all": None if total is None else total.to_json(),
        }
    chance = [_chance_first(_legs(runs, "sbl", index)) for index in range(legs)]
    return {"single": single, "transfer": transfer, "plans": _plans(runs, legs), "sbl_chance_first": chance}


def _chance_first(legs: list[dict[str, Any]]) -> int:
    """How many legs SBL reached by plan after it had already seen the goal by chance."""
    return sum(
        1 for leg in legs if leg["reached"] and leg["first_seen"] is not None and leg["first_seen"] < leg["actions"]
    )


def _mean(figures: dict[str, Any] | None) -> str:
    if figures is None or figures.get("mean") is None:
        return "-"
    prefix = "≥" if figures.get("reached", figures["runs"]) < figures["runs"] else ""
    return f"{prefix}{figures['mean']:g}"


def _number(value: float | None) -> str:
    return "-" if value is None else f"{value:g}"


def _ratio_text(ratio: dict[str, Any] | None) -> str:
    if ratio is None:
        return "-"
    marks = {"=": "", ">=": "≥", "<=": "≤", "?": "? "}
    return f"{marks[ratio['bound']]}{ratio['value']:g}"


def markdown(report: dict[str, Any]) -> str:
    """The report's tables as Markdown (the transfer table only with more than one leg)."""
    settings, summary = report["settings"], report["summary"]
    seeds = settings["seeds"]
    lines = [
        f"Baselines on world `{settings['world']}`, preset {settings['preset']}, seeds {seeds[0]}-{seeds[-1]} "
        f"({len(seeds)}), budget {settings['budget']} actions a leg ({settings['sbl_budget']} for SBL).",
        *_single_table(summary),
        *(_transfer_table(summary, settings["legs"]) if settings["legs"] > 1 else []),
        *_plans_table(summary),
    ]
    return "\n".join(lines) + "\n"


def _single_table(summary: dict[str, Any]) -> list[str]:
    lines = [
        "",
        "**Single goal** (the first leg, from the seed's start pose):",
        "",
        "| Learner | Reached | Actions mean | median | min-max | Ratio to SBL |",
        "|---|---|---|---|---|---|",
    ]
    for key, label in {**LEARNERS, "oracle": "Oracle (shortest path)"}.items():
        row = summary["single"].get(key)
        if row is None:
            continue
        reached = f"{row.get('reached', row['runs'])}/{row['runs']}"
        span = f"{row['min']}-{row['max']}" if row["min"] is not None else "-"
        lines.append(
            f"| {label} | {reached} | {_mean(row)} | {_number(row['median'])} | {span} "
            f"| {_ratio_text(row['ratio_to_sbl'])} |"
        )
    chance = summary.get("sbl_chance_first")
    if chance and summary["single"].get("sbl"):
        lines += [
            "",
            f"SBL had seen the goal by chance before its plan reached it in {chance[0]} of its "
            f"{summary['single']['sbl']['reached']} first legs reached by plan.",
        ]
    return lines


def _transfer_table(summary: dict[str, Any], legs: int) -> list[str]:
    lines = [
        "",
        "**Multi-goal transfer** (the corners one after another; mean actions a leg, reached/runs):",
        "",
        "| Learner | " + " | ".join(f"Leg {i + 1}" for i in range(legs)) + " | All legs |",
        "|---|" + "---|" * (legs + 1),
    ]
    for key, label in LEARNERS.items():
        row = summary["transfer"][key]
        cells = [f"{_mean(s)} ({s['reached']}/{s['runs']})" if s else "-" for s in [*row["legs"], row["all"]]]
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return lines


def _plans_table(summary: dict[str, Any]) -> list[str]:
    lines = [
        "",
        "**SBL's plans against the oracle** (actions from a plan's start to the goal; the oracle from the same pose):",
        "",
        "| Leg | Plans | Planned length mean | SBL actions mean | Oracle mean | Ratio (mean) |",
        "|---|---|---|---|---|---|",
    ]
    for row in summary["plans"]:
        values = " | ".join(_number(row.get(k)) for k in ("planned_mean", "sbl_mean", "oracle_mean", "ratio_mean"))
        lines.append(f"| {row['leg']} | {row['plans']} | {values} |")
    return lines
