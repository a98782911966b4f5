"""Regenerate the regression figures, ``tests/golden/runs.json``: a few fixed lives and what they did.

Run from anywhere: ``python scripts/regenerate_golden.py``. ``tests/test_golden.py``
runs the same lives and compares their figures with the file, so that a change
of the learner or the planner shows as one readable diff of figures (``box A seed
1: surprises 31 -> 28``) rather than as failing tests about something else.
Regenerate the file, and commit it, when a change of figures is meant.
``--check`` writes nothing and exits 1 when the figures differ.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

GOLDEN = ROOT / "tests" / "golden" / "runs.json"
"""The committed figures."""

FIGURES = ("actions", "predictions", "surprises", "rules", "goal_reached", "reached_by_plan", "goal_at", "plan_length")
"""What is compared of each life."""

LIVES: dict[str, dict[str, Any]] = {
    "box A seed 2, goal blue-green after 60": {
        "world": "box", "preset": "A", "seed": 2, "max_actions": 160, "goal": "blue-green", "goal_after": 60,
    },
    "box D seed 3, no goal": {"world": "box", "preset": "D", "seed": 3, "max_actions": 150},
    "box-quiet A seed 0, no goal": {"world": "box-quiet", "preset": "A", "seed": 0, "max_actions": 200},
    "grid-observed seed 4, no goal": {"world": "grid-observed", "seed": 4, "max_actions": 600},
    "grid-observed seed 5, goal (PoseX, =, 3)": {
        "world": "grid-observed", "seed": 5, "max_actions": 300, "goal": "(PoseX, =, 3)",
    },
}  # fmt: skip
"""The lives, by name: ``run_learning``'s arguments (``run_symbolic``'s for the symbolic worlds)."""


def figures(name: str) -> dict[str, Any]:
    """What the life ``name`` did, as :data:`FIGURES`."""
    from sbl_engine.experiments.run import run_learning
    from sbl_engine.experiments.symbolic import GRID_WORLDS, run_symbolic

    life = LIVES[name]
    if life["world"] in GRID_WORLDS:
        run = run_symbolic(life["world"], life["seed"], life["max_actions"], life.get("goal"))
        summary = run.summary()
        summary["reached_by_plan"] = summary["goal_reached"]
        summary.setdefault("plan_length", None)
    else:
        summary = run_learning(**life).summary()
    return {key: summary.get(key) for key in FIGURES}


def current() -> dict[str, dict[str, Any]]:
    """Every life's figures now."""
    return {name: figures(name) for name in LIVES}


def differences(saved: dict[str, dict[str, Any]], now: dict[str, dict[str, Any]]) -> list[str]:
    """One line for each figure that differs: ``LIFE: FIGURE SAVED -> NOW``."""
    lines = []
    for name in sorted(saved.keys() | now.keys()):
        before, after = saved.get(name, {}), now.get(name, {})
        for key in FIGURES:
            if before.get(key) != after.get(key):
                lines.append(f"{name}: {key} {before.get(key)} -> {after.get(key)}")
    return lines


def text(now: dict[str, dict[str, Any]]) -> str:
    """The file's text: JSON, two-space indents, keys sorted, a final newline."""
    return json.dumps(now, indent=2, sort_keys=True) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    """Write the figures, or with ``--check`` print how they differ; the exit status."""
    parser = argparse.ArgumentParser(prog="python scripts/regenerate_golden.py", description=main.__doc__)
    parser.add_argument("--check", action="store_true", help="write nothing; exit 1 when the figures differ")
    args = parser.parse_args(argv)
    now = current()
    if args.check:
        saved = json.loads(GOLDEN.read_text(encoding="utf-8"))
        lines = differences(saved, now)
        print("\n".join(lines) if lines else f"{GOLDEN}: the figures are the same")
        return 1 if lines else 0
    from sbl_rules.io import atomic_write

    atomic_write(GOLDEN, text(now))
    print(f"{GOLDEN}: written")
    return 0


if __name__ == "__main__":
    sys.exit(main())
