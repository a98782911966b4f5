"""The simulated robot's cost: physics, render, range and perception per frame, and a whole cycle per action.

Per frame, the robot of ``box`` takes seeded random actions on one core
(:func:`.timing.one_core`) and each stage is timed: physics (one action's
motion), the camera render with its noise, the range reading, and
perception. Limit: under 30 ms for render plus perception at the camera's
resolution (320x240 in ``box``).

Per action, whole learning runs are timed at the demo's settings
(:data:`DEMO`: set A, the goal scene ``red-blue`` given after 60 actions, at
most 200 actions), the same run as ``sbl demo``: choosing the action (and
planning), acting, rendering, perceiving and learning. The environment's
share is timed by replaying the same actions on a second robot built from
the same seed (the simulator is deterministic), and the engine's share is
the rest. The paper's robot took 13 s of learning and planning for 46
actions, about 283 ms an action.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from sbl_engine.experiments.presets import preset
from sbl_engine.experiments.run import environment_for, run_learning
from sbl_engine.learner import ActionChosen, Event
from sbl_engine.robot import Perceptor, Simulator, load_world

from .timing import percentile

__all__ = ["DEMO", "PAPER_MS_PER_ACTION", "STAGES", "DemoSettings", "measure_frames", "measure_learning"]

STAGES = ("physics", "render", "range", "perception")
"""The stages of one frame, in the order they run."""

PAPER_MS_PER_ACTION = 13_000 / 46
"""The paper's figure: 13 s of learning and planning for 46 actions (section VII)."""


@dataclass(frozen=True, slots=True)
class DemoSettings:
    """The settings of an ``sbl demo`` run (see :mod:`sbl_engine.cli.demo`)."""

    world: str = "box"
    preset: str = "A"
    goal: str = "red-blue"
    goal_after: int = 60
    max_actions: int = 200


DEMO = DemoSettings()
"""The demo's settings; a test holds them equal to :mod:`sbl_engine.cli.demo`'s."""


class _Laps:
    """Wall-clock and processor seconds summed by stage, a lap at a time."""

    def __init__(self) -> None:
        self.wall = dict.fromkeys(STAGES, 0.0)
        self.cpu = dict.fromkeys(STAGES, 0.0)
        self._last = (0.0, 0.0)

    def start(self) -> None:
        """Start the first lap of a frame."""
        self._last = (time.perf_counter(), time.process_time())

    def lap(self, stage: str) -> None:
        """End the lap of ``stage`` and start the next."""
        now = (time.perf_counter(), time.process_time())
        self.wall[stage] += now[0] - self._last[0]
        self.cpu[stage] += now[1] - self._last[1]
        self._last = now


def measure_frames(world_name: str, frames: int, seed: int) -> dict[str, float]:
    """Mean milliseconds per frame of each stage over ``frames`` random actions of the robot of ``world_name``.

    Each stage is timed by the wall clock and by the processor time of this
    process; on a machine shared with other work the two differ.

    Returns:
        ``<stage>_ms`` for each of :data:`STAGES`, ``render_plus_perception_ms``,
        ``frame_ms`` (all four), the processor-time ``render_plus_perception_cpu_ms``
        and ``frame_cpu_ms``, ``frames``, ``width`` and ``height``.
    """
    world = load_world(world_name)
    simulator = Simulator(world, seed=seed)
    perceptor = Perceptor(world.perceptor)
    choices = np.random.default_rng(seed).integers(len(simulator.labels), size=max(1, frames))
    clock = _Laps()
    perceptor.perceive(simulator.camera_image(), {"Range": simulator.range_reading()})
    for choice in choices:
        clock.start()
        simulator.perform(int(choice))
        clock.lap("physics")
        image = simulator.camera_image()
        clock.lap("render")
        reading = simulator.range_reading()
        clock.lap("range")
        perceptor.perceive(image, {"Range": reading})
        clock.lap("perception")
    wall, cpu = clock.wall, clock.cpu
    costs = {f"{stage}_ms": seconds / len(choices) * 1e3 for stage, seconds in wall.items()}
    cpu_ms = {stage: seconds / len(choices) * 1e3 for stage, seconds in cpu.items()}
    width, height = world.camera.resolution
    return {
        **costs,
        "render_plus_perception_ms": costs["render_ms"] + costs["perception_ms"],
        "frame_ms": sum(costs.values()),
        "render_plus_perception_cpu_ms": cpu_ms["render"] + cpu_ms["perception"],
        "frame_cpu_ms": sum(cpu_ms.values()),
        "frames": len(choices),
        "width": width,
        "height": height,
    }


def _environment_ms(settings: DemoSettings, seed: int, actions: Sequence[str]) -> list[float]:
    """Milliseconds of each action's perform and observe, replayed on a second robot from ``seed``."""
    robot = environment_for(settings.world, preset(settings.preset), seed)
    robot.goal_observation(settings.goal)
    robot.observe()
    times = []
    for action in actions:
        start = time.perf_counter()
        robot.perform(action)
        robot.observe()
        times.append((time.perf_counter() - start) * 1e3)
    return times


def _one_run(settings: DemoSettings, seed: int) -> tuple[float, float, int, list[float], list[float]]:
    """One demo run: its seconds and processor seconds, actions, each cycle's ms, each action's environment ms."""
    stamps: list[float] = []
    actions: list[str] = []

    def on_event(event: Event) -> None:
        if isinstance(event, ActionChosen):
            stamps.append(time.perf_counter())
            actions.append(event.action)

    cpu = time.process_time()
    result = run_learning(
        world=settings.world,
        preset=settings.preset,
        seed=seed,
        max_actions=settings.max_actions,
        goal=settings.goal,
        goal_after=settings.goal_after,
        on_event=on_event,
    )
    end, cpu = time.perf_counter(), time.process_time() - cpu
    cycles = [(later - earlier) * 1e3 for earlier, later in zip(stamps, [*stamps[1:], end], strict=True)]
    return result.seconds, cpu, result.actions, cycles, _environment_ms(settings, seed, actions)


def measure_learning(seeds: Sequence[int], settings: DemoSettings = DEMO) -> dict[str, float]:
    """Whole learning cycles per action over one demo run a seed.

    Returns:
        ``runs``, ``actions``, ``seconds`` (all runs); ``ms_per_action`` (the
        runs' seconds over their actions, as the demo reports them),
        ``cpu_ms_per_action`` (processor time, the same way), the
        ``median_ms``, ``p90_ms`` and ``max_ms`` of single cycles;
        ``environment_ms`` and ``engine_ms`` per action (the mean cycle less
        the environment); ``paper_ms_per_action`` and ``paper_over_ours``.
    """
    seconds, cpu, actions, cycles, environment = 0.0, 0.0, 0, [], []
    for seed in seeds:
        run_seconds, run_cpu, run_actions, run_cycles, run_environment = _one_run(settings, seed)
        seconds += run_seconds
        cpu += run_cpu
        actions += run_actions
        cycles += run_cycles
        environment += run_environment
    per_action = seconds / max(1, actions) * 1e3
    mean_environment = statistics.fmean(environment) if environment else 0.0
    return {
        "runs": len(seeds),
        "actions": actions,
        "seconds": seconds,
        "ms_per_action": per_action,
        "cpu_ms_per_action": cpu / max(1, actions) * 1e3,
        "median_ms": statistics.median(cycles),
        "p90_ms": percentile(cycles, 0.9),
        "max_ms": max(cycles),
        "environment_ms": mean_environment,
        "engine_ms": max(0.0, statistics.fmean(cycles) - mean_environment),
        "paper_ms_per_action": PAPER_MS_PER_ACTION,
        "paper_over_ours": PAPER_MS_PER_ACTION / per_action,
    }
