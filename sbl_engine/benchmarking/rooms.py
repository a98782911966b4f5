"""Large world models made honestly: the box learned in many rooms whose features are renamed.

A model of 10,000 rules is not written by hand: the symbolic box world
(:mod:`sbl_engine.symbolic_world`) is learned in many copies whose features
are renamed (``RedWall3``...), as if the robot had lived in many rooms, each
from its own start pose and seed, and the other rooms' rules are added to the
first room's. Only rules that require one of their room's features to be
present are added: a rule about an absent feature (``BlueWall3 ~ → ... →
BlueWall3 %``) would hold anywhere in the first room, where no other room's
feature is ever seen, and one life in one world never learns such a model.
Complementary pairs and abstract rules are kept or dropped whole, so every
model is valid. The benchmarks then run in the first room, where the other
rooms' rules never apply: what a rule index should make nearly free.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import replace

import numpy as np

from sbl_engine.learner import Agent
from sbl_engine.learner.acting import biased_action
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import Condition, Observation, Op, Rule
from sbl_rules.walkers import conjuncts

__all__ = ["START", "Room", "Step", "learned_rooms", "model_of", "next_rule_number", "room_rules", "trajectory"]

START = (2, 3, 0)
"""The pose of the first room the benchmarks start from."""

Step = tuple[Observation, str, Observation]
"""One instance: the observation before, the action, the observation after."""


class Room:
    """The box world with every feature name suffixed, as one room among many."""

    def __init__(self, world: SymbolicWorld, suffix: str) -> None:
        self.world, self.suffix = world, suffix

    @property
    def actions(self) -> tuple[str, ...]:
        """The box world's actions (the same in every room)."""
        return self.world.actions

    def observe(self) -> Observation:
        """What the box world shows, every feature and sensor renamed to this room's."""
        seen = self.world.observe()
        return Observation(
            {f"{name}{self.suffix}": state for name, state in seen.features.items()},
            {f"{name}{self.suffix}": value for name, value in seen.sensors.items()},
        )

    def perform(self, action: str) -> None:
        """Perform ``action`` in the box world."""
        self.world.perform(action)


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


def _whole(candidates: list[Rule]) -> list[Rule]:
    """The rules of ``candidates`` whose complement and sources are kept too, in order."""
    kept = candidates
    while True:
        ids = {rule.id for rule in kept}
        still = [r for r in kept if (r.complement is None or r.complement in ids) and set(r.sources) <= ids]
        if len(still) == len(kept):
            return still
        kept = still


def room_rules(room: Iterable[Rule], index: int) -> list[Rule]:
    """The rules of room ``index`` that a model of many rooms keeps: all of room 0's; of another room's, those
    that require one of its features to be present, their ids prefixed by the room (whole pairs and abstractions)."""
    if index == 0:
        return _whole(list(room))
    return _whole([_in_room(rule, index) for rule in room if _requires_presence(rule)])


def _take(rules: list[Rule], size: int) -> list[Rule]:
    """A prefix of ``rules`` of at least ``size`` rules (all when fewer), whole pairs and abstractions."""
    by_id = {rule.id: rule for rule in rules}
    taken: dict[str, Rule] = {}
    for rule in rules:
        if len(taken) >= size:
            break
        group = [rule]
        while group:
            member = group.pop()
            if member.id in taken:
                continue
            taken[member.id] = member
            linked = (*member.sources, *((member.complement,) if member.complement else ()))
            group.extend(by_id[link] for link in linked if link not in taken)
    return [rule for rule in rules if rule.id in taken]


def model_of(rooms: list[tuple[Rule, ...]], size: int) -> list[Rule]:
    """At least ``size`` rules (fewer only when the rooms run out): room 0's, then the other rooms'.

    Room 0's rules come first and are cut to ``size`` when it alone has more;
    a pair and an abstraction's sources are never separated.
    """
    rules: list[Rule] = []
    for index, room in enumerate(rooms):
        if len(rules) >= size:
            break
        rules.extend(_take(room_rules(room, index), size - len(rules)))
    return rules


def learned_rooms(size: int, steps: int, most: int = 1000) -> list[tuple[Rule, ...]]:
    """The rules learned in as many rooms as a model of ``size`` rules needs, ``steps`` actions each.

    Room 0 has the plain names; room ``i`` starts at pose ``(i % 5, i % 6, 0)``
    with agent seed ``i``. At most ``most`` rooms are learned.
    """
    rooms: list[tuple[Rule, ...]] = []
    total = 0
    while len(rooms) < most and total < size:
        index = len(rooms)
        world = SymbolicWorld(pose=(index % 5, index % 6, 0))
        agent = Agent(Room(world, str(index) if index else ""), seed=index)
        agent.run(steps)
        rooms.append(agent.rules)
        total += len(room_rules(agent.rules, index))
    return rooms


def trajectory(length: int, seed: int = 99) -> list[Step]:
    """A biased random walk of ``length`` actions in room 0 from :data:`START`."""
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


def next_rule_number(rules: Iterable[Rule]) -> int:
    """One more than the largest plain-number rule id, so a learner's new ids never clash."""
    return 1 + max((int(r.id) for r in rules if r.id.isdigit()), default=0)
