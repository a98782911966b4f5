"""Per-frame cost of the simulated robot: physics, render, range sensor and perception.

Runs the robot through a seeded random walk on one core (the process is pinned
to one CPU where the OS allows it, with one OpenCV and one BLAS thread) and
reports the mean milliseconds of each stage per frame and its share of the
total, against the target: under 30 ms for render plus perception at the
camera's resolution (320x240 in ``box``).

Run: ``python benchmarks/bench_world.py [--frames N] [--world NAME] [--seed N] [--json]``.
``--json`` prints one JSON object instead of the table.
"""

from __future__ import annotations

import os

for _variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import time  # noqa: E402
from typing import Any  # noqa: E402

import cv2  # noqa: E402
import numpy as np  # noqa: E402

from sbl_engine.robot import Perceptor, Simulator, load_world  # noqa: E402

TARGET_MS = 30.0
"""The budget for render plus perception of one frame, milliseconds."""

STAGES = ("physics", "render", "range", "perception")


def measure(world_name: str, frames: int, seed: int) -> dict[str, float]:
    """Mean seconds per frame of each stage over ``frames`` random actions."""
    world = load_world(world_name)
    simulator = Simulator(world, seed=seed)
    perceptor = Perceptor(world.perceptor)
    choices = np.random.default_rng(seed).integers(len(simulator.labels), size=frames)
    totals = dict.fromkeys(STAGES, 0.0)
    perceptor.perceive(simulator.camera_image(), {"Range": simulator.range_reading()})
    for choice in choices:
        start = time.perf_counter()
        simulator.perform(int(choice))
        moved = time.perf_counter()
        image = simulator.camera_image()
        rendered = time.perf_counter()
        reading = simulator.range_reading()
        ranged = time.perf_counter()
        perceptor.perceive(image, {"Range": reading})
        perceived = time.perf_counter()
        totals["physics"] += moved - start
        totals["render"] += rendered - moved
        totals["range"] += ranged - rendered
        totals["perception"] += perceived - ranged
    return {stage: seconds / frames for stage, seconds in totals.items()}


def pin_to_one_core() -> int | None:
    """Restrict the process to its lowest allowed CPU; that CPU, or None where the OS cannot."""
    if not hasattr(os, "sched_setaffinity"):
        return None
    cpu = min(os.sched_getaffinity(0))
    os.sched_setaffinity(0, {cpu})
    return cpu


def report(world_name: str, frames: int, seed: int) -> dict[str, Any]:
    """The measurement as plain data: each stage's ms per frame and share, and the target."""
    cpu = pin_to_one_core()
    cv2.setNumThreads(1)
    costs = measure(world_name, frames, seed)
    total = sum(costs.values())
    sensing = costs["render"] + costs["perception"]
    width, height = load_world(world_name).camera.resolution
    return {
        "world": world_name,
        "frames": frames,
        "seed": seed,
        "resolution": [width, height],
        "cpu": cpu,
        "stages": {stage: {"ms": costs[stage] * 1000, "share": costs[stage] / total} for stage in STAGES},
        "total_ms": total * 1000,
        "render_plus_perception_ms": sensing * 1000,
        "target_ms": TARGET_MS,
        "meets_target": sensing * 1000 < TARGET_MS,
    }


def main() -> None:
    """Print the per-frame cost of each stage, as a table or as JSON."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=300)
    parser.add_argument("--world", default="box")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args()
    result = report(args.world, args.frames, args.seed)
    if args.json:
        print(json.dumps(result, indent=2))
        return
    width, height = result["resolution"]
    core = "one core" if result["cpu"] is None else f"pinned to CPU {result['cpu']}"
    print(f"world {args.world}, {width}x{height}, {args.frames} frames, {core}, one OpenCV thread")
    for stage, cost in result["stages"].items():
        print(f"  {stage:<11} {cost['ms']:7.2f} ms/frame  {cost['share']:6.1%}")
    print(f"  {'total':<11} {result['total_ms']:7.2f} ms/frame")
    verdict = "meets" if result["meets_target"] else "MISSES"
    sensing = result["render_plus_perception_ms"]
    print(f"  render + perception {sensing:.2f} ms/frame ({verdict} the {TARGET_MS:.0f} ms target)")


if __name__ == "__main__":
    main()
