"""Runs as ``benchmarks/goal_runs.py``'s reports record them, for the tests of the scripts that read those reports."""

from __future__ import annotations

from typing import Any


def run(seed: int, at: int | None = 70, surprises: int = 40, actions: int | None = None) -> dict[str, Any]:
    """A run of ``seed`` that a plan ended at action ``at`` (``None``: the goal was not reached)."""
    reached = at is not None
    return {
        "seed": seed,
        "goal_reached": reached,
        "reached_by_plan": reached,
        "goal_at": at,
        "actions": at if actions is None and reached else (actions or 400),
        "predictions": 10 * surprises,
        "surprises": surprises,
        "rules": 50,
        "seconds": 1.0 + seed,
    }
