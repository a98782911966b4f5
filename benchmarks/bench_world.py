"""Per-frame cost of the simulated robot (physics, render, range, perception), and per action of learning.

A thin front end over :mod:`sbl_engine.benchmarking.world` (``sbl bench``
runs the whole suite). The robot takes a seeded random walk pinned to one
CPU where the OS allows it, with one OpenCV and one BLAS thread; each
stage's mean milliseconds per frame is reported with its share, against a
budget of 30 ms for render plus perception at the camera's resolution
(320x240 in ``box``). ``--learning`` adds whole learning cycles per action
at the demo's settings, against the paper's 13 s for 46 actions.

Run: ``python benchmarks/bench_world.py [--quick] [--frames N] [--world NAME] [--seed N] [--learning] [--json]``.
``--json`` prints one JSON object instead of the table.
"""

from __future__ import annotations

import os

for _variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import sys  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sbl_engine.benchmarking import measure_frames, measure_learning, one_core  # noqa: E402
from sbl_engine.benchmarking.world import STAGES  # noqa: E402

BUDGET_MS = 30.0
"""The budget for render plus perception of one frame, milliseconds."""


def report(world_name: str, frames: int, seed: int) -> dict[str, Any]:
    """The measurement as plain data: each stage's ms per frame and share, and the budget."""
    with one_core() as cpu:
        costs = measure_frames(world_name, frames, seed)
    total = costs["frame_ms"]
    sensing = costs["render_plus_perception_ms"]
    return {
        "world": world_name,
        "frames": frames,
        "seed": seed,
        "resolution": [costs["width"], costs["height"]],
        "cpu": cpu,
        "stages": {stage: {"ms": costs[f"{stage}_ms"], "share": costs[f"{stage}_ms"] / total} for stage in STAGES},
        "total_ms": total,
        "render_plus_perception_ms": sensing,
        "budget_ms": BUDGET_MS,
        "within_budget": sensing < BUDGET_MS,
    }


def main() -> None:
    """Print the per-frame cost of each stage, as a table or as JSON."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="60 frames (unless --frames), one demo run")
    parser.add_argument("--frames", type=int, default=None, help="frames to time (default 300, 60 with --quick)")
    parser.add_argument("--world", default="box")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--learning", action="store_true", help="also time learning per action at the demo's settings")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args()
    frames = args.frames if args.frames is not None else (60 if args.quick else 300)
    result = report(args.world, frames, args.seed)
    if args.learning:
        result["learning"] = measure_learning((0,) if args.quick else (0, 1, 2))
    if args.json:
        print(json.dumps(result, indent=2))
        return
    width, height = result["resolution"]
    core = "one core" if result["cpu"] is None else f"pinned to CPU {result['cpu']}"
    print(f"world {args.world}, {width}x{height}, {frames} frames, {core}, one OpenCV thread")
    for stage, cost in result["stages"].items():
        print(f"  {stage:<11} {cost['ms']:7.2f} ms/frame  {cost['share']:6.1%}")
    print(f"  {'total':<11} {result['total_ms']:7.2f} ms/frame")
    verdict = "within" if result["within_budget"] else "OVER"
    sensing = result["render_plus_perception_ms"]
    print(f"  render + perception {sensing:.2f} ms/frame ({verdict} the {BUDGET_MS:.0f} ms budget)")
    learning = result.get("learning")
    if learning is not None:
        print(
            f"learning at the demo's settings: {learning['ms_per_action']:.1f} ms/action over {learning['actions']} "
            f"actions (environment {learning['environment_ms']:.1f}, engine {learning['engine_ms']:.1f}); "
            f"the paper {learning['paper_ms_per_action']:.0f} ms/action"
        )


if __name__ == "__main__":
    main()
