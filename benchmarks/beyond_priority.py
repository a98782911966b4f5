"""Learned priority and feature abstraction: measured against the paper's configuration.

Part ``priority``: sets B and C as given (the paper's good and bad operator
order) and set C with the learned priority (``beyond.priority_learning``
``operator`` and ``action``), seeds ``0 .. N-1``, each as a run without a goal
(``--max-actions``, default 200: surprises and rules over actions are the
clearest signal) and with the end-to-end goal run's goal (``--goal-scene red-blue
--goal-after 60 --max-actions 400``), the run ending when the goal is first seen,
by plan or not (``acting.until: seen``, the paper's trial).

Part ``features``: for learned models of sets A and B (400 actions, no goal),
how many rules the feature schemas of :mod:`sbl_engine.learner.schemas` stand
for and how many they save; and the learner with ``beyond.feature_abstraction`` on
against off (actions, surprises, rules).

Usage::

    python benchmarks/beyond_priority.py --seeds 5 [--part priority|features|all] [--no-goal-only] [--json]

Prints Markdown tables (``--json``: one JSON object); progress goes to standard error.
"""

from __future__ import annotations

import os

for _variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sbl_engine.experiments.run import run_learning  # noqa: E402
from sbl_engine.settings import Settings  # noqa: E402

CONFIGS = (("B", None), ("C", None), ("C", "operator"), ("C", "action"))
"""(preset, priority learning) of the priority part."""


def _orders(agent: Any) -> dict[str, str]:
    return {action: " ".join(op.symbol for op in agent.creation_priority(action)) for action in agent.actions}


def _log(text: str) -> None:
    print(text, file=sys.stderr, flush=True)


GOAL_CONFIGS = (("B", None), ("C", None), ("C", "action"))
"""The configs of the (slow) goal runs: B and C as given, C with the priority learned per action."""


def one_run(preset: str, learning: str | None, seed: int, goal: bool, actions: int = 200) -> dict[str, Any]:
    """One run's figures; with ``goal``, the end-to-end goal assignment (red-blue after 60, at most 400 actions),
    the run ending at the goal's first sighting."""
    start = time.perf_counter()
    arguments: dict[str, Any] = {"goal": "red-blue", "goal_after": 60, "max_actions": 400} if goal else {}
    arguments.setdefault("max_actions", actions)
    settings = Settings.of(priority_learning=learning, until="seen")
    result = run_learning(preset=preset, seed=seed, settings=settings, **arguments)
    row = {
        "preset": preset,
        "learning": learning or "off",
        "seed": seed,
        "goal": goal,
        "by_plan": result.reached_by_plan,
        "reached": result.goal_reached,
        "actions": result.actions,
        "surprises": result.surprises,
        "predictions": result.predictions,
        "rules": result.rules,
        "thirds": list(result.surprises_by_third),
        "orders": _orders(result.agent),
        "seconds": round(time.perf_counter() - start, 1),
    }
    _log(f"{preset} {row['learning']} seed {seed} goal={goal}: {json.dumps(row, sort_keys=True)}")
    return row


def priority_runs(seeds: int, actions: int, goal: bool) -> list[dict[str, Any]]:
    """One run a (config, seed), seed by seed (so that runs cut short stay paired across configs)."""
    configs = GOAL_CONFIGS if goal else CONFIGS
    return [one_run(preset, learning, seed, goal, actions) for seed in range(seeds) for preset, learning in configs]


def _mean(values: list[float]) -> str:
    return f"{statistics.fmean(values):.1f}" if values else "-"


def priority_table(runs: list[dict[str, Any]], goal: bool) -> str:
    """A Markdown row a config: goal % (goal runs), mean actions, surprises, rules, surprises by third."""
    head = "| Set | Priority learning | Seeds | Goal % by plan | Actions | Surprises | Rules | Surprises by third |"
    lines = [head, "|---|---|---|---|---|---|---|---|"]
    for preset, learning in CONFIGS:
        rows = [r for r in runs if r["preset"] == preset and r["learning"] == (learning or "off") and r["goal"] == goal]
        if not rows:
            continue
        percent = f"{100 * sum(r['by_plan'] for r in rows) / len(rows):.0f}" if goal else "-"
        thirds = " / ".join(_mean([r["thirds"][i] for r in rows]) for i in range(3))
        lines.append(
            f"| {preset} | {learning or 'off'} | {len(rows)} | {percent} | {_mean([r['actions'] for r in rows])} | "
            f"{_mean([r['surprises'] for r in rows])} | {_mean([r['rules'] for r in rows])} | {thirds} |"
        )
    return "\n".join(lines)


def feature_runs(seeds: int) -> list[dict[str, Any]]:
    """Sets A and B, 400 actions without a goal, feature abstraction off and on: the model's schemas."""
    from sbl_rules.roles import feature_schemas, rules_saved

    runs = []
    for preset in ("A", "B"):
        for on in (False, True):
            for seed in range(seeds):
                start = time.perf_counter()
                settings = Settings.of(feature_abstraction=on)
                result = run_learning(preset=preset, seed=seed, max_actions=400, settings=settings)
                rules = result.agent.rules
                schemas = feature_schemas(rules)
                prediction = [s for s in schemas if not s.abstract]
                row = {
                    "preset": preset,
                    "abstraction": on,
                    "seed": seed,
                    "surprises": result.surprises,
                    "rules": result.rules,
                    "schemas": len(schemas),
                    "saved": rules_saved(schemas),
                    "saved_prediction_rules": rules_saved(prediction),
                    "covered": sum(len(s.rules) for s in schemas),
                    "transferred": result.agent._learner.transferred,
                    "seconds": round(time.perf_counter() - start, 1),
                }
                runs.append(row)
                _log(f"features {row}")
    return runs


def features_report(seeds: int) -> tuple[list[dict[str, Any]], list[str]]:
    """The feature runs and their Markdown table."""
    runs = feature_runs(seeds)
    return runs, feature_table(runs, seeds)


def feature_table(runs: list[dict[str, Any]], seeds: int) -> list[str]:
    """The Markdown lines of the feature part: means a (set, switch)."""
    lines = [
        f"Feature schemas, 400 actions without a goal, seeds 0-{seeds - 1} (means):",
        "",
        "| Set | Feature abstraction | Surprises | Rules | Schemas | Rules in schemas | Rules saved "
        "| of them prediction rules | Rules transferred |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for preset in ("A", "B"):
        for on in (False, True):
            rows = [r for r in runs if r["preset"] == preset and r["abstraction"] == on]
            cells = [_mean([r[k] for r in rows]) for k in ("surprises", "rules", "schemas", "covered", "saved")]
            cells += [_mean([r["saved_prediction_rules"] for r in rows]), _mean([r["transferred"] for r in rows])]
            lines.append(f"| {preset} | {'on' if on else 'off'} | " + " | ".join(cells) + " |")
    return [*lines, ""]


def main(argv: list[str] | None = None) -> int:
    """Run the measurements and print the tables."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--max-actions", type=int, default=200, help="actions of a run without a goal")
    parser.add_argument("--part", choices=("priority", "features", "all"), default="all")
    parser.add_argument("--no-goal-only", action="store_true", help="skip the (slow) goal runs")
    parser.add_argument("--goal-only", action="store_true", help="only the goal runs")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    report: dict[str, Any] = {}
    text: list[str] = []
    if args.part in ("priority", "all"):
        if not args.goal_only:
            free = priority_runs(args.seeds, args.max_actions, goal=False)
            report["priority_no_goal"] = free
            heading = f"Without a goal, {args.max_actions} actions, seeds 0-{args.seeds - 1}:"
            text += [heading, "", priority_table(free, False), ""]
        if not args.no_goal_only:
            goal = priority_runs(args.seeds, 400, goal=True)
            report["priority_goal"] = goal
            text += [f"Goal red-blue after 60 actions, at most 400, seeds 0-{args.seeds - 1}:", ""]
            text += [priority_table(goal, True), ""]
    if args.part in ("features", "all"):
        features, lines = features_report(args.seeds)
        report["features"] = features
        text += lines
    print(json.dumps(report, sort_keys=True) if args.json else "\n".join(text))
    return 0


if __name__ == "__main__":
    sys.exit(main())
