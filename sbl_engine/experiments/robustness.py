"""Noisy and changing worlds: does the robot still reach its goal by plan?

The paper claims its robot learned "even under these conditions" (toggled
actions, an inverted image, section VII.A) and that changing lighting did not
stop it "as long as the classification remained consistent" (VII.I); its
framework asks for "continuous learning based on surprises if the environment
changes" (section V). Each :class:`Scenario` is one such condition, as data: a
world file (its ``noise:``), the run-time changes of :mod:`.changes`, the
preset, and the goal schedule. :func:`run_scenario` runs one on one seed:

1. *learning*: the robot learns from a random pose; the goal scene ``goal`` is
   assigned after ``goal_after`` actions, perceived then as the world looks
   then; events timed ``at=K`` happen when the life has performed ``K``
   actions. This phase ends when the goal is reached and a full
   :data:`WINDOW` of actions has followed the latest change, or after
   ``learning_actions``;
2. *after learning* (when the scenario has :data:`~.changes.AFTER_LEARNING`
   events or a ``next_goal``): the events happen, then ``next_goal`` is
   assigned, perceived as the world looks now; the phase ends the same way, or
   after ``recovery_actions`` more.

The same scenario with ``unchanged=True`` is its control: the same run with
the events left out, identical up to the change (same seed, same draws), so the
surprises after the change can be compared with the surprises that the very
same run would have had without it. Nothing is rerun: as with ``sbl learn``, a
goal counts only when a plan reaches it (the default ``acting.until: plan``); seen by
chance, it stays the goal and the sighting is counted (``seen_by_chance``).

>>> SCENARIOS["repaint"].change()
'north wall painted (120, 40, 190) after learning'
"""

from __future__ import annotations

import statistics
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from sbl_engine.learner import Agent, Event, GoalReached, GoalSeen, Surprise
from sbl_engine.planning.goals import GoalScene
from sbl_engine.robot.goals import sees_goal
from sbl_engine.settings import Settings
from sbl_rules import ModelError, Observation, Rule

from .changes import AFTER_LEARNING, Carry, LightingChange, Repaint, WorldEvent, apply_event, robot_of
from .presets import Preset
from .presets import preset as find_preset
from .run import environment_for, robot_significance, scripted_operator

__all__ = [
    "LEARNING_ACTIONS",
    "RECOVERY_ACTIONS",
    "SCENARIOS",
    "WINDOW",
    "Scenario",
    "markdown_table",
    "run_scenario",
    "scenario",
    "summarise",
]

WINDOW = 30
"""Actions counted before and after a change when comparing surprises."""

LEARNING_ACTIONS = 400
"""The budget of the learning phase: the goal is assigned after 60, so 340 actions are left to reach it,
as in the end-to-end goal run, whose command the ``baseline`` scenario is."""

RECOVERY_ACTIONS = 340
"""The budget after learning, from the change to the next goal: the 340 actions the learning phase has
after its goal is assigned, so that the second goal gets what the first got. With 150 the unchanged
controls reached their next goal in only 2 of 5 seeds, which could not show whether a change hurts."""

Robot = Any
"""A :class:`~sbl_engine.robot.RobotEnvironment` or a :class:`~.run.VisionOnly` over one."""


@dataclass(frozen=True, slots=True)
class Scenario:
    """One noisy or changing world, as data.

    Attributes:
        name: the scenario's name (a key of :data:`SCENARIOS`).
        world: the world's name or file.
        summary: one line for people: what is noisy or what changes.
        events: the changes of the world (:mod:`.changes`), timed or after learning.
        preset: the preset's letter (Table 1).
        goal: the goal scene of the learning phase, or ``None`` for none.
        goal_after: the goal is assigned after this many actions.
        learning_actions: the budget of the learning phase.
        next_goal: the goal scene assigned after learning (after the changes), or ``None``.
        recovery_actions: the budget after learning.
    """

    name: str
    world: str
    summary: str
    events: tuple[WorldEvent, ...] = ()
    preset: str = "A"
    goal: str | None = "red-blue"
    goal_after: int = 60
    learning_actions: int = LEARNING_ACTIONS
    next_goal: str | None = None
    recovery_actions: int = RECOVERY_ACTIONS

    def __post_init__(self) -> None:
        if min(self.goal_after, self.learning_actions, self.recovery_actions) < 0:
            raise ModelError(f"scenario {self.name}: goal_after and the budgets must not be negative")
        late = [e for e in self.events if e.at != AFTER_LEARNING and e.at >= self.learning_actions]
        if late:
            raise ModelError(f"scenario {self.name}: {late[0].describe()} is past the learning budget")

    @property
    def after_learning(self) -> bool:
        """Whether the scenario goes on after learning (a change then, or a next goal)."""
        return self.next_goal is not None or any(e.at == AFTER_LEARNING for e in self.events)

    def change(self) -> str:
        """The changes in one line, ``none`` without any."""
        return "; ".join(event.describe() for event in self.events) or "none"


_PURPLE = (120, 40, 190)
_ACROSS = (12.0, 12.0, 225.0)
"""Where the robot is carried: the green-yellow corner, across the box from red-blue, facing it."""

SCENARIOS: dict[str, Scenario] = {
    s.name: s
    for s in (
        Scenario("baseline", "box", "the box as the paper's robot met it (box's own noise)"),
        Scenario("noisy-sensors", "box-noisy-sensors", "pixel noise 8 (box: 2), range noise 0.25 in (box: 0)"),
        Scenario("noisy-motion", "box-noisy-motion", "10 % drive and turn error (box: 3 %), 2 deg drift (box: 0.5)"),
        Scenario("dimmed", "box", "the light halves at action 40, before the goal", (LightingChange(0.5, at=40),)),
        Scenario(
            "dark",
            "box",
            "the light falls to a fifth at action 40: the floor looks grey",
            (LightingChange(0.2, at=40),),
        ),
        Scenario("swapped", "box-swapped", "every action wired to its opposite"),
        Scenario("mirrored", "box-mirrored", "the camera image flipped left to right"),
        Scenario("inverted", "box-inverted", "FORWARD and BACKWARD swapped and the image mirrored"),
        Scenario(
            "repaint",
            "box",
            "after the goal, the red wall is painted purple; next goal its other corner",
            (Repaint("north", _PURPLE),),
            next_goal="yellow-red",
        ),
        Scenario(
            "carried",
            "box",
            "after the goal, the robot is carried across the box; next goal yellow-red",
            (Carry(_ACROSS),),
            next_goal="yellow-red",
        ),
    )
}
"""The scenarios of ``benchmarks/robustness.py`` and ``docs/experiments.md``, by name."""


def scenario(name: str) -> Scenario:
    """The scenario called ``name``.

    Raises:
        ModelError: no such scenario; the message lists the known ones.
    """
    try:
        return SCENARIOS[name]
    except KeyError:
        raise ModelError(f"unknown scenario {name!r}: expected one of {', '.join(SCENARIOS)}") from None


@dataclass(slots=True)
class _Life:
    """One robot's life across the phases: its agent, the surprises of each action, the goal it pursues."""

    robot: Robot
    agent: Agent
    surprises: list[int] = field(default_factory=list)
    pursued: dict[str, Any] | None = None
    changes: list[int] = field(default_factory=list)
    known: int | None = None
    """How many features the perceptor knew at the first change."""

    @property
    def actions(self) -> int:
        return len(self.surprises)

    def mark_change(self) -> None:
        """Note that the world changes (or, in a control run, would change) now."""
        if not self.changes:
            self.known = len(robot_of(self.robot).perceptor.memory)
        self.changes.append(self.actions)

    def new_features(self) -> dict[str, str]:
        """The features the perceptor first saw after the first change, with their colour names."""
        memory = robot_of(self.robot).perceptor.memory
        return {} if self.known is None else {p.name: p.alias for p in memory[self.known :]}

    def step(self) -> None:
        events = self.agent.step()
        self.surprises.append(sum(1 for event in events if isinstance(event, Surprise)))

    def assign(self, name: str) -> dict[str, Any]:
        """Give the agent goal scene ``name``, perceived as the world looks now; its record, filled in when reached."""
        self.pursued = {
            "name": name,
            "assigned_at": self.actions,
            "reached_at": None,
            "by_plan": False,
            "seen_by_chance": 0,
        }
        record = self.pursued
        self.agent.set_goal(GoalScene(self.robot.goal_observation(name)))
        return record

    def on_reached(self, event: GoalReached) -> None:
        if self.pursued is not None and self.pursued["reached_at"] is None:
            self.pursued["reached_at"], self.pursued["by_plan"] = self.agent.counters.actions, event.by_plan

    def on_seen(self, event: GoalSeen) -> None:
        if self.pursued is not None and self.pursued["reached_at"] is None:
            self.pursued["seen_by_chance"] += 1


def _agent(robot: Robot, chosen: Preset, seed: int, settings: Settings | None) -> Agent:
    """The agent :func:`~.run.run_learning` would make for ``chosen`` on ``robot`` with ``settings``."""

    def matcher(observation: Observation, scene: Observation) -> bool:
        return sees_goal(observation, scene, robot.world.goal_tolerance)

    return Agent(
        robot,
        seed=seed,
        priority=chosen.priority,
        world=robot.world.name,
        exploration="random" if chosen.selection == "random" else "biased",
        operator=scripted_operator(seed) if chosen.selection == "human" else None,
        significance=robot_significance(robot),
        matcher=matcher,
        settings=settings,
    )


def _preset(spec: Scenario) -> Preset:
    try:
        return find_preset(spec.preset)
    except KeyError as error:
        raise ModelError(f"scenario {spec.name}: {error.args[0]}") from None


def run_scenario(
    which: str | Scenario,
    seed: int,
    *,
    unchanged: bool = False,
    settings: Settings | None = None,
    on_event: Callable[[Event], None] | None = None,
) -> dict[str, Any]:
    """Run scenario ``which`` (a name or a :class:`Scenario`) on ``seed``; plain JSON data.

    Args:
        which: the scenario.
        seed: seeds the start pose, every noise stream and the agent.
        unchanged: leave the events out (the control run), keeping the schedule.
        settings: the learner's and the planner's settings (the defaults when ``None``; section VIII's
            success rates and forgetting among them).
        on_event: called with every event of the agent, as it happens.

    Returns:
        ``scenario``, ``seed``, ``world``, ``preset``, ``changed``; ``goal`` and ``next_goal``
        (``name``, ``assigned_at``, ``reached_at``, ``by_plan``, ``seen_by_chance``; or ``None``); ``change_at`` (the
        life's action count at the first change, or ``None``); ``recovery`` (actions from the
        change until a goal was next reached by plan, or ``None``); ``surprises_before`` and
        ``surprises_after`` (in the :data:`WINDOW` actions either side of the change);
        ``actions``, ``surprises``, ``rules``; ``new_features`` (the labels the perceptor first
        met after the change, each with its colour name) and ``rules_on_new_features`` (the
        rules, at the end, that mention one: how far the model took the change in); and
        ``surprises_by_action``.

    Raises:
        ModelError: an unknown scenario or preset.
        RobotError: an event cannot happen in the scenario's world.
    """
    spec = which if isinstance(which, Scenario) else scenario(which)
    robot = environment_for(spec.world, _preset(spec), seed)
    life = _Life(robot, _agent(robot, _preset(spec), seed, settings))
    life.agent.subscribe(lambda event: life.on_reached(event) if isinstance(event, GoalReached) else None)
    life.agent.subscribe(lambda event: life.on_seen(event) if isinstance(event, GoalSeen) else None)
    if on_event is not None:
        life.agent.subscribe(on_event)
    goal = _learn(life, spec, unchanged)
    next_goal = _after_learning(life, spec, unchanged) if spec.after_learning else None
    return _report(life, spec, seed, unchanged, goal, next_goal)


def _learn(life: _Life, spec: Scenario, unchanged: bool) -> dict[str, Any] | None:
    timed = [e for e in spec.events if e.at != AFTER_LEARNING]
    record: dict[str, Any] | None = None
    while life.actions < spec.learning_actions:
        for event in [e for e in timed if e.at == life.actions]:
            if not unchanged:
                apply_event(event, life.robot, life.agent)
            life.mark_change()
        if spec.goal is not None and record is None and life.actions >= spec.goal_after:
            record = life.assign(spec.goal)
        pending = any(int(e.at) > life.actions for e in timed)
        if not pending and _done(life, record, spec.goal is not None):
            break
        life.step()
    return record


def _after_learning(life: _Life, spec: Scenario, unchanged: bool) -> dict[str, Any] | None:
    life.agent.set_goal(None)
    life.mark_change()
    if not unchanged:
        for event in spec.events:
            if event.at == AFTER_LEARNING:
                apply_event(event, life.robot, life.agent)
    record = None
    if spec.next_goal is not None:
        record = life.assign(spec.next_goal)
    end = life.actions + spec.recovery_actions
    while life.actions < end and not _done(life, record, spec.next_goal is not None):
        life.step()
    return record


def _done(life: _Life, record: dict[str, Any] | None, goal_due: bool) -> bool:
    """Whether a phase may end: its goal reached and a full window after the last change.

    A phase with neither a goal nor a change runs its whole budget.
    """
    if not goal_due and not life.changes:
        return False
    reached = record["reached_at"] is not None if record is not None else not goal_due
    return reached and (not life.changes or life.actions >= life.changes[-1] + WINDOW)


def _report(
    life: _Life,
    spec: Scenario,
    seed: int,
    unchanged: bool,
    goal: dict[str, Any] | None,
    next_goal: dict[str, Any] | None,
) -> dict[str, Any]:
    change_at = life.changes[0] if life.changes else None
    recovery = before = after = None
    if change_at is not None:
        before = sum(life.surprises[max(0, change_at - WINDOW) : change_at])
        after = sum(life.surprises[change_at : change_at + WINDOW])
        later = [r["reached_at"] for r in (goal, next_goal) if r and r["by_plan"] and r["reached_at"] > change_at]
        recovery = later[0] - change_at if later else None
    counters = life.agent.counters
    new = life.new_features()
    return {
        "scenario": spec.name,
        "seed": seed,
        "world": life.robot.world.name,
        "preset": spec.preset,
        "changed": bool(spec.events) and not unchanged,
        "goal": goal,
        "next_goal": next_goal,
        "change_at": change_at,
        "recovery": recovery,
        "surprises_before": before,
        "surprises_after": after,
        "actions": counters.actions,
        "surprises": counters.surprises,
        "rules": counters.rules,
        "new_features": new,
        "rules_on_new_features": sum(1 for rule in life.agent.rules if _features_of(rule) & set(new)),
        "surprises_by_action": list(life.surprises),
    }


def _features_of(rule: Rule) -> set[str]:
    return set(rule.conditions.features()) | set(rule.predictions.features())


def _median(values: Sequence[float]) -> float | None:
    return float(statistics.median(values)) if values else None


def _mean(values: Sequence[float]) -> float | None:
    return round(statistics.fmean(values), 1) if values else None


def summarise(
    plan: Scenario, runs: Sequence[Mapping[str, Any]], controls: Sequence[Mapping[str, Any]] = ()
) -> dict[str, Any]:
    """One row of the table: ``runs`` of ``plan`` over seeds, beside their ``controls`` (unchanged, same seeds).

    Goals are counted *by plan* over all runs, and *by chance* when the goal was seen without a plan
    first (or reached without one, by an agent that does not insist on a plan); medians are over the
    runs that reached the goal by plan; surprise windows are means over the runs that had a change.
    """
    goals = [r["goal"] for r in runs if r["goal"] is not None]
    nexts = [r["next_goal"] for r in runs if r["next_goal"] is not None]
    windows = [r for r in runs if r["change_at"] is not None]

    def by_plan(records: Sequence[Mapping[str, Any]]) -> list[int]:
        return [int(g["reached_at"]) for g in records if g["by_plan"]]

    return {
        "scenario": plan.name,
        "world": plan.world,
        "change": plan.change(),
        "seeds": len(runs),
        "goal_by_plan": len(by_plan(goals)),
        "goal_by_chance": sum(
            1 for g in goals if g.get("seen_by_chance") or (g["reached_at"] is not None and not g["by_plan"])
        ),
        "goal_median_actions": _median(by_plan(goals)),
        "next_goal_by_plan": len(by_plan(nexts)) if nexts else None,
        "recovered": sum(1 for r in windows if r["recovery"] is not None) if windows else None,
        "recovery_median": _median([r["recovery"] for r in windows if r["recovery"] is not None]),
        "control_recovery_median": _median([r["recovery"] for r in controls if r["recovery"] is not None]),
        "surprises_before": _mean([r["surprises_before"] for r in windows]),
        "surprises_after": _mean([r["surprises_after"] for r in windows]),
        "control_surprises_after": _mean([_after(c, r) for c, r in zip(controls, windows, strict=False)]),
        "rules_on_new_features": _mean([r["rules_on_new_features"] for r in windows]),
        "control_rules_on_new_features": _mean([c["rules_on_new_features"] for c in controls]),
    }


def _after(control: Mapping[str, Any], run: Mapping[str, Any]) -> int:
    """The control's surprises in the window after the run's change (the two are identical before it)."""
    start = int(run["change_at"])
    return sum(control["surprises_by_action"][start : start + WINDOW])


def _cell(value: object, empty: str = "—") -> str:
    if value is None:
        return empty
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)


def markdown_table(rows: Sequence[Mapping[str, Any]]) -> str:
    """The rows of :func:`summarise` as a Markdown table."""
    header = (
        "| Scenario | World | Change | Goal by plan | Seen by chance | Median actions | Next goal by plan "
        f"| Median recovery (unchanged) | Surprises {WINDOW} before / after change (unchanged) "
        "| Rules on new features (unchanged) |"
    )
    lines = [header, "|---|---|---|---|---|---|---|---|---|---|"]
    for row in rows:
        seeds = row["seeds"]
        nexts = "—" if row["next_goal_by_plan"] is None else f"{row['next_goal_by_plan']} / {seeds}"
        recovery = "—"
        if row["recovered"] is not None:
            recovery = f"{_cell(row['recovery_median'])} ({_cell(row['control_recovery_median'])})"
        surprises = "—"
        if row["surprises_before"] is not None:
            surprises = (
                f"{_cell(row['surprises_before'])} / {_cell(row['surprises_after'])}"
                f" ({_cell(row['control_surprises_after'])})"
            )
        learned = "—"
        if row["rules_on_new_features"] is not None:
            learned = f"{_cell(row['rules_on_new_features'])} ({_cell(row['control_rules_on_new_features'])})"
        lines.append(
            f"| {row['scenario']} | `{row['world']}` | {row['change']} | {row['goal_by_plan']} / {seeds} "
            f"| {row['goal_by_chance']} | {_cell(row['goal_median_actions'])} | {nexts} | {recovery} | {surprises} "
            f"| {learned} |"
        )
    return "\n".join(lines) + "\n"
