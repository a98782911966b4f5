"""Benchmark of the learner's cycle and of the planner, at small and large models.

Measures, on the symbolic box world (:mod:`sbl_engine.symbolic_world`):

* the engine time of one learning cycle — rule selection, validation and
  maintenance (lines 14 and 18-31 of Algorithm 1), the environment excluded —
  over a fixed trajectory, with about 50 and about 1,000 rules;
* indexed rule selection against a naive scan of every rule on the same
  observations, as a ratio;
* the planner's time to a goal scene from a fixed start, over many goals, with
  about 100 and about 1,000 rules.

Large models are made honestly: the box is learned in several copies whose
features are renamed (``RedWall3``...), as if the robot had lived in many
rooms, and the rules of the other rooms are added to the first room's. Only
rules that require one of their room's features to be present are added: a
rule about an absent feature (``BlueWall3 ~ → ... → BlueWall3 %``) would hold
anywhere in the first room, where no other room's feature is ever seen, and
one life in one world never learns such a model. Targets: under 0.5 ms per
cycle at 50 rules, planning under 100 ms at 1,000 rules.

Usage::

    python benchmarks/bench_learner.py [--quick] [--json]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from dataclasses import replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np

from sbl_engine.learner import Agent, Learner, RuleMemory
from sbl_engine.learner.acting import biased_action
from sbl_engine.learner.selection import naive_select
from sbl_engine.planning import GoalScene, search
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import DEFAULT_PRIORITY, Condition, Observation, Op, Rule
from sbl_rules.walkers import conjuncts

START = (2, 3, 0)


class Room:
    """The box world with every feature name suffixed, as one room among many."""

    def __init__(self, world: SymbolicWorld, suffix: str) -> None:
        self.world, self.suffix = world, suffix

    @property
    def actions(self) -> tuple[str, ...]:
        return self.world.actions

    def observe(self) -> Observation:
        seen = self.world.observe()
        rename = {name: f"{name}{self.suffix}" for name in seen.names()}
        return Observation(
            {rename[n]: s for n, s in seen.features.items()}, {rename[n]: v for n, v in seen.sensors.items()}
        )

    def perform(self, action: str) -> None:
        self.world.perform(action)


def learned_rooms(size: int, steps: int, most: int = 150) -> list[tuple[Rule, ...]]:
    """The rules learned in as many rooms as a model of ``size`` rules needs, ``steps`` actions each.

    Room 0 has the plain names.
    """
    rooms: list[tuple[Rule, ...]] = []
    while len(rooms) < most and (not rooms or len(model_of(rooms, size)) < size):
        index = len(rooms)
        world = SymbolicWorld(pose=(index % 5, index % 6, 0))
        agent = Agent(Room(world, str(index) if index else ""), seed=index)
        agent.run(steps)
        rooms.append(agent.rules)
    return rooms


def _in_room(rule: Rule, index: int) -> Rule:
    def name(rule_id: str) -> str:
        return f"{index}.{rule_id}"

    return replace(
        rule,
        id=name(rule.id),
        complement=name(rule.complement) if rule.complement else None,
        sources=tuple(name(s) for s in rule.sources),
    )


def _requires_presence(rule: Rule) -> bool:
    return any(isinstance(c, Condition) and c.op is Op.PRESENT for c in conjuncts(rule.conditions))


def model_of(rooms: list[tuple[Rule, ...]], size: int) -> list[Rule]:
    """Room 0's rules, then other rooms' rules that need a feature present (whole pairs), until
    there are at least ``size`` (room 0 alone may have more)."""
    rules = list(rooms[0])
    for index, room in enumerate(rooms[1:], start=1):
        if len(rules) >= size:
            break
        kept = [_in_room(rule, index) for rule in room if _requires_presence(rule)]
        ids = {rule.id for rule in kept}
        rules.extend(r for r in kept if (r.complement is None or r.complement in ids) and set(r.sources) <= ids)
    return rules


def trajectory(length: int, seed: int = 99) -> list[tuple[Observation, str, Observation]]:
    """A biased random walk in room 0: (before, action, after) triples."""
    world = SymbolicWorld(pose=START)
    rng = np.random.Generator(np.random.PCG64(seed))
    pending: tuple[str | None, int] = (None, 0)
    steps = []
    for _ in range(length):
        before = world.observe()
        action, pending = biased_action(rng, world.actions, pending)
        world.perform(action)
        steps.append((before, action, world.observe()))
    return steps


def _next_number(rules: list[Rule]) -> int:
    return 1 + max((int(r.id) for r in rules if r.id.isdigit()), default=0)


def bench_cycle(rules: list[Rule], steps: list[tuple[Observation, str, Observation]]) -> dict[str, float]:
    """Median and 90th percentile of one cycle's engine time, in milliseconds."""
    memory = RuleMemory(rules)
    learner = Learner(memory, DEFAULT_PRIORITY, next_rule_id=_next_number(rules))
    times = []
    for step, (before, action, after) in enumerate(steps):
        start = time.perf_counter()
        selected = learner.select(action, before)
        learner.learn(step, before, action, after, selected)
        times.append(time.perf_counter() - start)
    times.sort()
    return {
        "rules_before": len(rules),
        "rules_after": len(memory),
        "median_ms": statistics.median(times) * 1e3,
        "p90_ms": times[int(0.9 * len(times))] * 1e3,
    }


def bench_selection(rules: list[Rule], steps: list[tuple[Observation, str, Observation]]) -> dict[str, float]:
    """Indexed selection against a naive scan, per call, in microseconds."""
    memory = RuleMemory(rules)
    queries = [(before, action) for before, _, _ in steps for action in SymbolicWorld().actions]
    for before, action in queries[:50]:
        assert memory.select(action, before) == naive_select(rules, action, before)
    start = time.perf_counter()
    for before, action in queries:
        memory.select(action, before)
    indexed = (time.perf_counter() - start) / len(queries)
    start = time.perf_counter()
    for before, action in queries:
        naive_select(rules, action, before)
    naive = (time.perf_counter() - start) / len(queries)
    return {"rules": len(rules), "indexed_us": indexed * 1e6, "naive_us": naive * 1e6, "speedup": naive / indexed}


def bench_planner(rules: list[Rule], goals: int) -> dict[str, float]:
    """Planning time from the start pose to each of ``goals`` goal scenes, in milliseconds."""
    world = SymbolicWorld(pose=START)
    memory = RuleMemory(rules)
    poses = world.poses()
    chosen = poses[:: max(1, len(poses) // goals)][:goals]
    times, found, expanded = [], 0, []
    for pose in chosen:
        start = time.perf_counter()
        result = search(memory, world.observe(), GoalScene(world.scene_at(pose)), world.actions)
        times.append(time.perf_counter() - start)
        found += result.plan is not None
        expanded.append(result.expanded)
    return {
        "rules": len(rules),
        "goals": len(chosen),
        "found": found,
        "median_ms": statistics.median(times) * 1e3,
        "max_ms": max(times) * 1e3,
        "median_expanded": statistics.median(expanded),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="a large model of 300 rules, fewer steps and goals")
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    args = parser.parse_args(argv)
    size, steps, cycles, goals = (300, 300, 200, 12) if args.quick else (1000, 500, 600, 40)
    began = time.perf_counter()
    rooms = learned_rooms(size, steps)
    walk = trajectory(cycles)
    large = model_of(rooms, size)
    results = {
        "cycle_small": bench_cycle(model_of(rooms, 50), walk),
        "cycle_large": bench_cycle(large, walk),
        "selection_small": bench_selection(model_of(rooms, 50), walk),
        "selection_large": bench_selection(large, walk),
        "planner_100": bench_planner(model_of(rooms, 100), goals),
        "planner_large": bench_planner(large, goals),
        "seconds": time.perf_counter() - began,
    }
    if args.json:
        print(json.dumps(results, indent=2, sort_keys=True))
    else:
        for name, values in results.items():
            if isinstance(values, dict):
                shown = ", ".join(f"{k} {v:.3g}" if isinstance(v, float) else f"{k} {v}" for k, v in values.items())
                print(f"{name:15} {shown}")
        print(f"{'total':15} {results['seconds']:.1f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
