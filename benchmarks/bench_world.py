"""Per-frame cost of the simulated robot: physics, render, range sensor and perception.

Runs the robot in ``box`` through a seeded random walk on one core and prints
the mean milliseconds of each stage per frame and its share of the total.
The target is under 30 ms for render plus perception at 320x240.

Run: ``python benchmarks/bench_world.py [--frames N] [--world NAME]``.
"""

from __future__ import annotations

import argparse
import time

import cv2
import numpy as np

from sbl_engine.robot import Perceptor, Simulator, load_world


def measure(world_name: str, frames: int, seed: int) -> dict[str, float]:
    """Mean seconds per frame of each stage over ``frames`` random actions."""
    world = load_world(world_name)
    simulator = Simulator(world, seed=seed)
    perceptor = Perceptor(world.perceptor)
    choices = np.random.default_rng(seed).integers(len(simulator.labels), size=frames)
    totals = {"physics": 0.0, "render": 0.0, "range": 0.0, "perception": 0.0}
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


def main() -> None:
    """Print the per-frame cost of each stage."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=300)
    parser.add_argument("--world", default="box")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    cv2.setNumThreads(1)
    costs = measure(args.world, args.frames, args.seed)
    total = sum(costs.values())
    print(f"world {args.world}, {args.frames} frames, one OpenCV thread")
    for stage, seconds in costs.items():
        print(f"  {stage:<11} {seconds * 1000:7.2f} ms/frame  {seconds / total:6.1%}")
    print(f"  {'total':<11} {total * 1000:7.2f} ms/frame")
    sensing = costs["render"] + costs["perception"]
    print(f"  render + perception {sensing * 1000:.2f} ms/frame (target < 30 ms)")


if __name__ == "__main__":
    main()
