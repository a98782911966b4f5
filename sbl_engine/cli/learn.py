"""``sbl learn``: one learning life, of the simulated robot, in a symbolic world or in a Gymnasium one.

::

    sbl learn --world box --preset A --seed 3 --goal-scene red-blue --goal-after 60 --max-actions 400
    sbl learn --settings mine.yaml --out box.yaml
    sbl learn --resume box.yaml --max-actions 800
    sbl learn --world minigrid:MiniGrid-Empty-8x8-v0 --goal '(Reward, >, 0)' --max-actions 1500
    sbl learn --world miniworld:MiniWorld-OneRoom-v0 --goal '(Reward, >, 0)' --max-actions 1500

The robot starts at a random pose drawn from ``--seed`` and learns with one of
Table 1's presets (``A``-``H``) and the settings of ``--settings`` (any subset
of ``sbl settings``; the defaults otherwise). A goal, a condition clause
(``--goal``) or one of the world's goal scenes (``--goal-scene``), is assigned
after ``--goal-after`` actions; the run stops when it is reached or after
``--max-actions``. By default (``acting.until: plan``) the goal is reached only by
a plan: seen by chance, it stays the goal and the robot moves on
(``seen_by_chance`` counts such sightings).

Live progress is printed one line an event, in the spirit of the paper's
Fig. 4, then a summary; ``--json`` prints instead one JSON object of the
run's figures, ``seconds`` and the part of them spent in the world,
``environment_seconds``. ``--trace FILE`` writes every event as a JSON line.
``--interactive`` is set E: each recommended action is shown on standard
error and a person presses Enter to confirm it or types another label.

``--out`` saves the learned model, with the learner's state, its settings and
the robot's world, atomically (YAML, JSON or ``.sbl`` by its extension), every
``--checkpoint-every`` actions (25; 0: only at the end) and when SIGINT or
SIGTERM arrives (exit status 130 or 143). ``--resume`` goes on from such a
model exactly where it stopped, with its world, preset, seed, settings and goal:
nothing need be given again but ``--max-actions``, which counts the whole life
(a new ``--goal`` or ``--goal-scene`` may be given). A ``--world``, ``--preset``, ``--seed`` or ``--settings`` that
differs from the model's is refused (exit 2), naming the difference. Bad
arguments exit 2 with a message.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
from collections.abc import Callable, Iterable, Iterator
from typing import TYPE_CHECKING, Any

from sbl_rules import SblError

if TYPE_CHECKING:
    from sbl_engine.learner import Event
    from sbl_rules import WorldModel

from .arguments import add_settings, count, creation_priority, print_creation_priority, read_settings

__all__ = ["learn", "register"]


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add ``learn`` to the ``sbl`` parser."""
    from sbl_engine.experiments.checkpoint import DEFAULT_EVERY
    from sbl_engine.experiments.presets import PRESETS

    parser = subparsers.add_parser(
        "learn",
        help="let the simulated robot learn (and seek a goal)",
        description="One learning life of the simulated robot (or in a symbolic world), with one of Table 1's "
        "presets and the settings of a settings file.",
    )
    world = parser.add_argument_group("what to learn in")
    world.add_argument(
        "--world",
        metavar="W",
        help="world name or file: box, box-quiet, grid, grid-observed, minigrid:ENV_ID, miniworld:ENV_ID, ... "
        "(default: box)",
    )
    world.add_argument(
        "--preset", type=str.upper, choices=tuple(PRESETS), metavar="P", help="Table 1's set A-H (default: A)"
    )
    world.add_argument("--seed", type=count, metavar="N", help="seed of the pose, noise and agent (default: 0)")
    add_settings(world)
    world.add_argument(
        "--max-actions",
        type=count,
        default=400,
        metavar="K",
        help="most actions of the life, resumed ones included (default: 400)",
    )
    goal = parser.add_argument_group("the goal")
    exclusive = goal.add_mutually_exclusive_group()
    exclusive.add_argument("--goal", metavar="CLAUSE", help="a goal condition clause, e.g. '(OBJ1, >, 20000)'")
    exclusive.add_argument("--goal-scene", metavar="NAME", help="one of the world's goal scenes, e.g. red-blue")
    goal.add_argument("--goal-after", type=count, metavar="K", help="assign the goal after K actions (default: 0)")
    files = parser.add_argument_group("files")
    files.add_argument("--out", metavar="MODEL", help="save the learned model (.yaml, .json or .sbl)")
    files.add_argument(
        "--checkpoint-every",
        type=count,
        metavar="N",
        help=f"save --out every N actions (default: {DEFAULT_EVERY}; 0: only at the end and on a signal)",
    )
    files.add_argument("--resume", metavar="MODEL", help="go on from a saved model, exactly where it stopped")
    files.add_argument("--trace", metavar="FILE", help="write every event as a JSON line, as sbl demo's trace.jsonl")
    output = parser.add_argument_group("output")
    output.add_argument("--json", action="store_true", help="print the run's figures as one JSON line")
    output.add_argument("--interactive", action="store_true", help="confirm or override each action (set E)")
    parser.set_defaults(handler=learn)


def learn(args: argparse.Namespace) -> int:
    """Run ``sbl learn``; returns the exit status."""
    with traced(args.trace) as trace:
        return _learn(args, trace)


@contextlib.contextmanager
def traced(path: str | None) -> Iterator[Callable[[Event], None] | None]:
    """The trace of ``--trace`` (:func:`~sbl_engine.reporting.trace_file`), or ``None`` without it."""
    if path is None:
        yield None
        return
    from sbl_engine.reporting import trace_file

    with trace_file(path) as writer:
        yield writer


def _both(*sinks: Callable[[Event], None] | None) -> Callable[[Event], None] | None:
    chosen = [sink for sink in sinks if sink is not None]
    if not chosen:
        return None

    def send(event: Event) -> None:
        for sink in chosen:
            sink(event)

    return send


def _learn_symbolic(args: argparse.Namespace, trace: Callable[[Event], None] | None) -> int:
    """``sbl learn`` in a symbolic grid world: a goal clause, a seed, a life, a model and a trace."""
    from sbl_engine.experiments.symbolic import run_symbolic

    given = (args.resume, args.goal_scene, args.preset, args.checkpoint_every)
    if any(value is not None for value in given) or args.goal_after is not None or args.interactive:
        raise SblError(
            f"sbl learn: --world {args.world} takes --seed, --settings, --max-actions, --goal, --out, --trace "
            "and --json only"
        )
    from sbl_engine.reporting import ProgressPrinter

    printer = None if args.json else ProgressPrinter(sys.stdout)
    seed = 0 if args.seed is None else args.seed
    run = run_symbolic(args.world, seed, args.max_actions, args.goal, _both(trace, printer), read_settings(args))

    def describe(summary: dict[str, Any]) -> list[str]:
        return [
            f"{summary['world']}, seed {summary['seed']}: {summary['actions']} actions, {summary['predictions']} "
            f"predictions, {summary['surprises']} surprises, {summary['rules']} rules, {summary['seconds']} s"
        ]

    return _report(args, run, describe)


def _learn_gym(args: argparse.Namespace, trace: Callable[[Event], None] | None) -> int:
    """``sbl learn`` in a Gymnasium world (``minigrid:ENV_ID``, ``miniworld:ENV_ID``, ``gym:ENV_ID``): a goal
    clause such as ``(Reward, >, 0)``, a seed, a life, a model and a trace."""
    from sbl_engine.gym import run_gym
    from sbl_engine.reporting import ProgressPrinter

    given = (args.resume, args.goal_scene, args.preset, args.checkpoint_every)
    if any(value is not None for value in given) or args.interactive:
        raise SblError(
            f"sbl learn: --world {args.world} takes --seed, --settings, --max-actions, --goal, --goal-after, --out, "
            "--trace and --json only"
        )
    printer = None if args.json else ProgressPrinter(sys.stdout)
    seed = 0 if args.seed is None else args.seed
    goal_after = 0 if args.goal_after is None else args.goal_after
    run = run_gym(
        args.world,
        seed,
        args.max_actions,
        args.goal,
        _both(trace, printer),
        goal_after=goal_after,
        settings=read_settings(args),
    )

    def describe(summary: dict[str, Any]) -> list[str]:
        lines = [
            f"{summary['world']}, seed {summary['seed']}: {summary['actions']} actions in {summary['episodes']} "
            f"episodes, {summary['surprises']} surprises, {summary['rules']} rules, {summary['seconds']} s"
        ]
        if args.goal is not None:
            how = "by a plan" if summary["reached_by_plan"] else "not by a plan"
            done = f"reached after {summary['goal_at']} actions, {how}" if summary["goal_reached"] else "not reached"
            lines.append(f"goal {args.goal} {done}")
        return lines

    return _report(args, run, describe)


def _report(args: argparse.Namespace, run: Any, describe: Callable[[dict[str, Any]], list[str]]) -> int:
    """Save a symbolic or Gymnasium life's model where ``--out`` asks, and print its summary: one JSON object
    with ``--json``, else the lines ``describe`` makes of it and where the model went."""
    from sbl_rules.io.formats import save_model

    if args.out is not None:
        save_model(run.agent.to_model(), args.out)
    summary = run.summary()
    if args.json:
        print(json.dumps(summary, sort_keys=True))
        return 0
    for line in describe(summary):
        print(line)
    if args.out is not None:
        print(f"model saved to {args.out}")
    return 0


def _check_world(world: str, symbolic: Iterable[str]) -> None:
    """A world that is neither a robot's world nor a symbolic one is refused, naming both kinds."""
    from sbl_engine.robot.errors import RobotError
    from sbl_engine.robot.worldfile import find_world

    try:
        find_world(world)
    except RobotError as error:
        gym = "minigrid:ENV_ID, miniworld:ENV_ID, gym:ENV_ID"
        raise SblError(f"{error}; symbolic: {', '.join(symbolic)}; Gymnasium: {gym}") from None


def _learn(args: argparse.Namespace, trace: Callable[[Event], None] | None) -> int:
    from sbl_engine.experiments.checkpoint import DEFAULT_EVERY, EXIT_STATUS, Checkpointer
    from sbl_engine.experiments.run import run_learning
    from sbl_engine.experiments.symbolic import GRID_WORLDS
    from sbl_engine.gym.specs import is_gym_spec
    from sbl_rules.io.formats import load_model

    if args.resume is None and args.world in GRID_WORLDS:
        return _learn_symbolic(args, trace)
    if args.resume is None and args.world is not None and is_gym_spec(args.world):
        return _learn_gym(args, trace)
    if args.checkpoint_every is not None and args.out is None:
        raise SblError("sbl learn: --checkpoint-every needs --out")
    settings = read_settings(args)
    resume = load_model(args.resume) if args.resume is not None else None
    world, preset, seed = _resumed(args, resume) if resume is not None else (args.world, args.preset, args.seed)
    world, preset, seed = world or "box", preset or "A", 0 if seed is None else seed
    _check_world(world, GRID_WORLDS)
    every = DEFAULT_EVERY if args.checkpoint_every is None else args.checkpoint_every
    checkpointer = Checkpointer(args.out, every)
    goal = args.goal if args.goal is not None else args.goal_scene
    if goal is None and args.goal_after is not None and resume is None:
        raise SblError("sbl learn: --goal-after needs --goal or --goal-scene")
    operator = _console() if args.interactive else None
    from sbl_engine.reporting import ProgressPrinter

    printer = None if args.json else ProgressPrinter(sys.stdout)
    on_event = _both(trace, printer)
    with checkpointer.catching_signals():
        result = run_learning(
            world=world,
            preset=preset,
            seed=seed,
            max_actions=args.max_actions,
            goal=goal,
            goal_after=args.goal_after,
            resume=resume,
            operator=operator,
            on_event=on_event,
            settings=settings,
            continue_run=resume is not None,
            checkpoint=checkpointer,
            on_world=None if printer is None else lambda robot: printer.name_features(robot.perceptor.alias),
        )
        checkpointer.save(result.model(), result.actions)
    summary = result.summary()
    if result.agent.settings.beyond.priority_learning is not None:
        summary["creation_priority"] = creation_priority(result.agent)
    if args.json:
        print(json.dumps(summary, sort_keys=True))
    else:
        _print_summary(summary, args.out, result.goal)
    if checkpointer.signal is None:
        return 0
    saved = f"checkpoint saved to {args.out}" if args.out is not None else "nothing saved (no --out)"
    print(f"sbl learn: interrupted at action {result.actions}, {saved}", file=sys.stderr)
    return EXIT_STATUS[checkpointer.signal]


def _resumed(args: argparse.Namespace, model: WorldModel) -> tuple[str | None, str | None, int | None]:
    """The world, preset and seed of the run that saved ``model``; a different one given is refused.

    Raises:
        SblError: ``--world``, ``--preset``, ``--seed`` or ``--settings`` differs from the model's, or the
            model carries no learner state.
    """
    from sbl_engine.learner.agent import resumed_settings

    state = model.learner
    if state is None:
        raise SblError(f"sbl learn: {args.resume} carries no learner state to resume (it was not saved by sbl learn)")
    provenance = model.provenance
    saved_world = provenance.world if provenance is not None else None
    saved_preset = state.environment.preset if state.environment is not None else None
    for option, given, saved in (
        ("--world", args.world, saved_world),
        ("--preset", args.preset, saved_preset),
        ("--seed", args.seed, state.seed),
    ):
        if given is not None and saved is not None and given != saved:
            raise SblError(f"sbl learn: {option} {given} conflicts with {args.resume}, learned with {saved}")
    settings = read_settings(args)
    if settings is not None:
        try:
            resumed_settings(state, settings)
        except SblError as error:
            raise SblError(f"sbl learn: --settings {args.settings} conflicts with {args.resume}: {error}") from None
    return args.world or saved_world, args.preset or saved_preset, state.seed


def _console() -> Callable[..., str]:
    from sbl_engine.learner import console_operator

    def read(prompt: str) -> str:
        sys.stderr.write(prompt)
        sys.stderr.flush()
        return sys.stdin.readline()

    def write(text: str) -> None:
        print(text, file=sys.stderr)

    return console_operator(read, write)


def _print_summary(summary: dict[str, object], out: str | None, goal: str | None) -> None:
    thirds = ", ".join(str(n) for n in summary["surprises_by_third"])  # type: ignore[attr-defined]
    print(
        f"set {summary['preset']}, seed {summary['seed']}: {summary['actions']} actions, "
        f"{summary['predictions']} predictions, {summary['surprises']} surprises (by third: {thirds}), "
        f"{summary['rules']} rules"
    )
    print(f"{summary['seconds']} s, {summary['environment_seconds']} s of them in the world")
    print_creation_priority(summary)
    named = f"goal {goal}" if goal is not None else "goal"
    if summary["goal_reached"]:
        how = f"by a plan of {summary['plan_length']} steps" if summary["reached_by_plan"] else "without a plan"
        print(f"{named} reached after {summary['goal_at']} actions, {how}")
    elif goal is not None:
        print(f"{named} not reached")
    if summary["seen_by_chance"]:
        print(f"{named} seen without a plan {summary['seen_by_chance']} time(s) before, and pursued on")
    if out is not None:
        print(f"model saved to {out}")
