"""``sbl learn``: one learning run of the simulated robot, as in the paper's section VII.

::

    sbl learn --world box --preset A --seed 3 --goal-scene red-blue --goal-after 60 --max-actions 400
    sbl learn --preset E --interactive --out box.yaml
    sbl learn --seed 3 --max-actions 400 --out box.yaml --resume box.yaml
    sbl learn --resume box.yaml --max-actions 800 --goal "(OBJ1, >, 20000)" --json

The robot starts at a random pose drawn from ``--seed`` and learns with one of
Table 1's presets (``A``-``H``). A goal, a condition clause (``--goal``) or
one of the world's goal scenes (``--goal-scene``), is assigned after
``--goal-after`` actions; the run stops when it is reached or after
``--max-actions``. With ``--until plan`` (the default) the goal is reached only
by a plan: seen while exploring, or already in view when it is given, it stays
the goal, the robot moves on, and the run goes on until a plan brings it back
(``summary`` counts such sightings as ``seen_by_chance``); ``--until seen``
stops at the first sighting, by plan or not, which is the paper's trial.
While a goal stands, exploration draws every group of actions with alike
learned effects equally often (``--explore-by effect``, the default;
:mod:`sbl_engine.learner.effects`) or every action (``--explore-by action``,
the paper's robot); a resumed run needs the same again. ``--reasons`` says how
splitting and refinement choose their reason: the shortest clause consistent with
every remembered instance (``evidence``, the default, ``docs/algorithm.md``), or the
paper's first in priority order (``first``); a resumed run needs the same again.
Live progress is printed one line an event (rules created, split and
refined, surprises, plans, the goal), in the spirit of the paper's Fig. 4,
then a summary; ``--json`` prints instead, as the last line, one JSON
object of the run's figures. ``--interactive`` is set E: each recommended
action is shown on standard error and a person presses Enter to confirm it or
types another action's label. ``--out`` saves the learned model (with the
learner's state and the robot's world) atomically, as YAML, JSON or ``.sbl``
by its extension, every ``--checkpoint-every`` actions (25; 0: only at the end)
and when SIGINT (Ctrl-C) or SIGTERM arrives: the action in progress is
finished, the model saved, one line printed (``sbl learn: interrupted at
action N, checkpoint saved to MODEL``) and the exit status is 130 or 143.
``--resume`` goes on from such a model exactly where it stopped: the robot is
restored, and ``--max-actions`` and ``--goal-after`` count the whole life's
actions, so that the same command line with ``--resume`` ends as the run
would have ended without stopping. ``--branching`` turns on probabilistic rules
(section VIII, ``Agent(branching=Branching())``); a resumed run needs it again.
``--combinations N`` lets the planner's forecast of an action take up to N ways its rules' disjunctions
may come true (1, the robot's default: as they last came true). ``--support SHARE`` is the least share
of the remembered instances, where an abstract rule's conditions held, that saw its transition, for the
planner to hope for it (0, the default: every abstract rule, as the paper's planner; measured at 0.5 and
not the default, ``docs/algorithm.md``). ``--budget N`` bounds each plan search at N
expanded nodes (600, the default). ``--size-steps learned`` counts a size's distance from the goal scene's,
in the planner's estimate, in the steps the remembered instances saw one action make at about that size
(``fixed``, the default: steps of 25 %).
``--learn-priority`` (``action``, the default, or ``operator``) lets the learner adapt creation's operator
order from the surprises of each operator's rules (:mod:`sbl_engine.learner.priority`);
the summary then names the order each action ended with (``creation_priority``
in ``--json``). Bad arguments exit 2 with a message.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
from collections.abc import Callable, Iterable, Iterator
from typing import TYPE_CHECKING

from sbl_rules import SblError

if TYPE_CHECKING:
    from sbl_engine.learner import Event

from .arguments import (
    UNTIL,
    add_approach,
    add_beyond,
    add_detour,
    add_explore_by,
    add_planner,
    add_reasons,
    add_step_check,
    beyond,
    count,
    creation_priority,
    print_creation_priority,
    robot_planner,
)

__all__ = ["learn", "register"]


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add ``learn`` to the ``sbl`` parser."""
    from sbl_engine.experiments.checkpoint import DEFAULT_EVERY
    from sbl_engine.experiments.presets import PRESETS

    parser = subparsers.add_parser(
        "learn",
        help="let the simulated robot learn (and seek a goal)",
        description="One learning run of the simulated robot with one of Table 1's presets.",
    )
    parser.add_argument(
        "--world",
        default="box",
        metavar="W",
        help="world name or file: box, box-quiet, grid, grid-observed, ... (default: box)",
    )
    parser.add_argument(
        "--preset",
        default="A",
        type=str.upper,
        choices=tuple(PRESETS),
        metavar="P",
        help="Table 1's set A-H (default: A)",
    )
    parser.add_argument(
        "--seed", type=count, default=0, metavar="N", help="seed of the pose, noise and agent (default: 0)"
    )
    parser.add_argument(
        "--max-actions",
        type=count,
        default=400,
        metavar="K",
        help="most actions of the life, resumed ones included (default: 400)",
    )
    goal = parser.add_mutually_exclusive_group()
    goal.add_argument("--goal", metavar="CLAUSE", help="a goal condition clause, e.g. '(OBJ1, >, 20000)'")
    goal.add_argument("--goal-scene", metavar="NAME", help="one of the world's goal scenes, e.g. red-blue")
    parser.add_argument("--goal-after", type=count, default=0, metavar="K", help="assign the goal after K actions")
    parser.add_argument("--out", metavar="MODEL", help="save the learned model (.yaml, .json or .sbl)")
    parser.add_argument(
        "--checkpoint-every",
        type=count,
        metavar="N",
        help=f"save --out every N actions (default: {DEFAULT_EVERY}; 0: only at the end and on a signal)",
    )
    parser.add_argument("--resume", metavar="MODEL", help="go on from a saved model, exactly where it stopped")
    parser.add_argument("--interactive", action="store_true", help="confirm or override each action (set E)")
    add_planner(parser)
    parser.add_argument(
        "--until",
        choices=UNTIL,
        default="plan",
        help="the goal is reached only by a plan (default; seen by chance it stays the goal) "
        "or when it is first seen, by plan or not (the paper's trial)",
    )
    add_explore_by(parser, " (give it again with --resume)")
    add_reasons(parser, " (give it again with --resume)")
    add_detour(parser, " (give it again with --resume)")
    add_approach(parser, " (give it again with --resume)")
    add_step_check(parser, " (give it again with --resume)")
    parser.add_argument("--json", action="store_true", help="print the run's figures as one JSON line")
    parser.add_argument("--trace", metavar="FILE", help="write every event as a JSON line, as sbl demo's trace.jsonl")
    add_beyond(parser, " (give it again with --resume)")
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
    from sbl_rules.io.formats import save_model

    if args.resume is not None or args.goal_scene is not None or args.goal_after or args.interactive:
        raise SblError(
            f"sbl learn: --world {args.world} takes --seed, --max-actions, --goal, --out, --trace and --json only"
        )
    from sbl_engine.reporting import ProgressPrinter

    printer = None if args.json else ProgressPrinter(sys.stdout)
    run = run_symbolic(args.world, args.seed, args.max_actions, args.goal, _both(trace, printer))
    if args.out is not None:
        save_model(run.agent.to_model(), args.out)
    summary = run.summary()
    if args.json:
        print(json.dumps(summary, sort_keys=True))
    else:
        print(
            f"{summary['world']}, seed {summary['seed']}: {summary['actions']} actions, {summary['predictions']} "
            f"predictions, {summary['surprises']} surprises, {summary['rules']} rules, {summary['seconds']} s"
        )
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
        raise SblError(f"{error}; symbolic: {', '.join(symbolic)}") from None


def _learn(args: argparse.Namespace, trace: Callable[[Event], None] | None) -> int:
    from sbl_engine.experiments.checkpoint import DEFAULT_EVERY, EXIT_STATUS, Checkpointer
    from sbl_engine.experiments.run import run_learning
    from sbl_engine.experiments.symbolic import GRID_WORLDS
    from sbl_rules.io.formats import load_model

    if args.world in GRID_WORLDS:
        return _learn_symbolic(args, trace)
    _check_world(args.world, GRID_WORLDS)

    if args.checkpoint_every is not None and args.out is None:
        raise SblError("sbl learn: --checkpoint-every needs --out")
    every = DEFAULT_EVERY if args.checkpoint_every is None else args.checkpoint_every
    checkpointer = Checkpointer(args.out, every)
    resume = load_model(args.resume) if args.resume is not None else None
    goal = args.goal if args.goal is not None else args.goal_scene
    if goal is None and args.goal_after:
        raise SblError("sbl learn: --goal-after needs --goal or --goal-scene")
    operator = _console() if args.interactive else None
    switches = beyond(args, "sbl learn")
    from sbl_engine.reporting import ProgressPrinter

    on_event = _both(trace, None if args.json else ProgressPrinter(sys.stdout))
    with checkpointer.catching_signals():
        result = run_learning(
            world=args.world,
            preset=args.preset,
            seed=args.seed,
            max_actions=args.max_actions,
            goal=goal,
            goal_after=args.goal_after,
            resume=resume,
            operator=operator,
            on_event=on_event,
            continue_run=resume is not None,
            checkpoint=checkpointer,
            planner=robot_planner(args),
            reach_by_plan=args.until == "plan",
            explore_by=args.explore_by,
            reasons=args.reasons,
            detour_ends_in_view=args.detour_ends_in_view,
            approach=args.approach,
            step_check=args.step_check,
            **switches,
        )
        checkpointer.save(result.model(), result.actions)
    summary = result.summary()
    if args.learn_priority is not None:
        summary["creation_priority"] = creation_priority(result.agent)
    if args.json:
        print(json.dumps(summary, sort_keys=True))
    else:
        _print_summary(summary, args.out)
    if checkpointer.signal is None:
        return 0
    saved = f"checkpoint saved to {args.out}" if args.out is not None else "nothing saved (no --out)"
    print(f"sbl learn: interrupted at action {result.actions}, {saved}", file=sys.stderr)
    return EXIT_STATUS[checkpointer.signal]


def _console() -> Callable[..., str]:
    from sbl_engine.learner import console_operator

    def read(prompt: str) -> str:
        sys.stderr.write(prompt)
        sys.stderr.flush()
        return sys.stdin.readline()

    def write(text: str) -> None:
        print(text, file=sys.stderr)

    return console_operator(read, write)


def _print_summary(summary: dict[str, object], out: str | None) -> None:
    print(
        f"set {summary['preset']}, seed {summary['seed']}: {summary['actions']} actions, "
        f"{summary['predictions']} predictions, {summary['surprises']} surprises "
        f"(by third: {', '.join(str(n) for n in summary['surprises_by_third'])}), "  # type: ignore[attr-defined]
        f"{summary['rules']} rules, {summary['seconds']} s"
    )
    print_creation_priority(summary)
    if summary["goal_reached"]:
        how = f"by a plan of {summary['plan_length']} steps" if summary["reached_by_plan"] else "without a plan"
        print(f"goal reached after {summary['goal_at']} actions, {how}")
    if summary["seen_by_chance"]:
        print(f"goal seen without a plan {summary['seen_by_chance']} time(s) before, and pursued on")
    if out is not None:
        print(f"model saved to {out}")
