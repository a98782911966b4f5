"""What the planner's searches cost on goal-seeking runs, in processor time, and whether the runs are the same.

Each run is set A in the box towards one corner scene, assigned after 60 actions (as ``sbl bench``'s
goal-seeking runs). Every search the agent makes is timed in processor time three times over, the
least kept, so that a busy machine inflates the figures little; the nodes it expanded and whether it
found a plan are counted. Each run's saved model is hashed: two codes whose runs hash the same made
the same runs, and the ratio of their search times is what one code's planner gained on the other's.

    python benchmarks/search_costs.py --runs 3:red-blue,100:blue-green,101:yellow-red --json
    PYTHONPATH=/path/to/other/tree python benchmarks/search_costs.py --runs ... --json   # the other code

Run the two codes at the same time, so that both see the same load.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import statistics
import time
from typing import Any

import sbl_engine
import sbl_engine.learner.agent as agent_module
from sbl_engine.experiments.run import run_learning
from sbl_engine.experiments.sweep import GOAL_SCENES
from sbl_engine.planning import planner
from sbl_rules.io.formats import dumps_yaml

REPEATS = 3


def parse_runs(text: str) -> list[tuple[int, str]]:
    """``"3:red-blue,100:blue-green"`` as (seed, scene) pairs.

    Raises:
        argparse.ArgumentTypeError: a part is not ``SEED:SCENE`` with a corner scene.
    """
    runs = []
    for part in text.split(","):
        seed, _, scene = part.partition(":")
        if not seed.isdigit() or scene not in GOAL_SCENES:
            raise argparse.ArgumentTypeError(f"expected SEED:SCENE with a scene of {list(GOAL_SCENES)}, not {part!r}")
        runs.append((int(seed), scene))
    return runs


def measure(runs: list[tuple[int, str]], max_actions: int = 400) -> dict[str, Any]:
    """Each run's figures and model hash, and every search's least processor time of :data:`REPEATS`."""
    searches: list[tuple[float, int, bool]] = []
    original = planner.search

    def timed(*args: Any, **options: Any) -> planner.SearchResult:
        least = float("inf")
        for _ in range(REPEATS):
            began = time.process_time()
            result = original(*args, **options)
            least = min(least, time.process_time() - began)
        searches.append((least, result.expanded, result.plan is None))
        return result

    agent_module.search = timed  # type: ignore[assignment]
    try:
        lives = []
        for seed, scene in runs:
            result = run_learning(preset="A", seed=seed, max_actions=max_actions, goal=scene, goal_after=60)
            model = hashlib.sha256(dumps_yaml(result.model()).encode()).hexdigest()[:16]
            lives.append(
                {
                    "seed": seed,
                    "scene": scene,
                    "actions": result.actions,
                    "by_plan": result.reached_by_plan,
                    "model": model,
                }
            )
    finally:
        agent_module.search = original  # type: ignore[assignment]
    failed = [(cpu, nodes) for cpu, nodes, missed in searches if missed]
    return {
        "code": sbl_engine.__file__,
        "runs": lives,
        "searches": len(searches),
        "search_cpu_s": round(sum(cpu for cpu, _, _ in searches), 3),
        "nodes": sum(nodes for _, nodes, _ in searches),
        "failed": len(failed),
        "failed_cpu_s": round(sum(cpu for cpu, _ in failed), 3),
        "failed_ms_median": round(statistics.median(cpu for cpu, _ in failed) * 1e3, 1) if failed else None,
        "failed_ms_per_node": round(sum(c for c, _ in failed) / max(1, sum(n for _, n in failed)) * 1e3, 3),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=parse_runs, default=parse_runs("3:red-blue,100:blue-green,101:yellow-red"))
    parser.add_argument("--max-actions", type=int, default=400)
    parser.add_argument("--json", action="store_true", help="print the report as one JSON object")
    args = parser.parse_args(argv)
    report = measure(args.runs, args.max_actions)
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        for life in report["runs"]:
            print(
                f"seed {life['seed']} {life['scene']}: {life['actions']} actions, by plan {life['by_plan']}, "
                f"model {life['model']}"
            )
        print(
            f"{report['searches']} searches, {report['search_cpu_s']} s of processor time, {report['nodes']} nodes; "
            f"{report['failed']} found no plan: {report['failed_ms_median']} ms median, "
            f"{report['failed_ms_per_node']} ms a node"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
