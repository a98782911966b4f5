"""``sbl plan``: reach a goal scene by plan with a saved model, learning on from surprises.

::

    sbl plan --model sbl-demo/model.yaml --world box --goal-scene red-blue --seed 7
    sbl plan --model box.yaml --goal-scene green --json --out box2.yaml

The model (``sbl learn --out`` or ``sbl demo``) is loaded and the robot is put
at a random pose drawn from ``--seed``: by default one more than the seed the
model was learned from (its provenance), so the robot starts somewhere it did
not learn from. The agent goes on from the model's rules, and from its learner
state when it carries one (counters, random stream, settings); the robot has
been moved, so the agent first looks again. It is given the goal scene at once,
plans, follows the plan and, when a prediction fails, learns from the surprise
and plans again, until a plan reaches the goal or after ``--max-actions``. It
plans and learns with the settings the model saved, or with ``--settings FILE``
(any subset of ``sbl settings``, the rest the defaults).

Live lines as ``sbl demo`` prints them, then a summary; ``--json`` prints
instead, as the last line of standard output, one JSON object with the keys
of ``sbl learn --json`` (its counters go on from the model's, as with
``sbl learn --resume``). ``--out`` saves the model learned on, atomically.

Exit status 0 when the goal was reached by a plan, 1 when it was not or the
model file is bad (every problem located, ``FILE:LINE:COL: message``), 2 on
bad arguments (an unknown world or goal scene among them).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from sbl_rules import SblError

from .arguments import add_settings, count, creation_priority, print_creation_priority, read_settings

__all__ = ["MAX_ACTIONS", "plan", "register"]

MAX_ACTIONS = 200
"""The default most actions of one ``sbl plan`` run."""


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add ``plan`` to the ``sbl`` parser."""
    from sbl_engine.experiments.presets import PRESETS

    parser = subparsers.add_parser(
        "plan",
        help="reach a goal scene by plan with a saved model, learning on from surprises",
        description="Load a model, start the robot at a random pose and reach a goal scene by plan, "
        "learning on from surprises. Exit 0 when the goal was reached by a plan, 1 otherwise "
        "or when the model file is bad, 2 on bad arguments.",
    )
    where = parser.add_argument_group("the model and where it plans")
    where.add_argument("--model", required=True, metavar="MODEL", help="the model (.yaml, .json or .sbl)")
    where.add_argument("--world", metavar="W", help="world name or file (default: the model's world, else box)")
    where.add_argument(
        "--seed", type=count, metavar="N", help="seed of the start pose (default: the model's seed plus one, else 0)"
    )
    where.add_argument(
        "--preset",
        default="A",
        type=str.upper,
        choices=tuple(PRESETS),
        metavar="P",
        help="Table 1's set A-H the robot is given (default: A)",
    )
    add_settings(where)
    goal = parser.add_argument_group("the goal")
    goal.add_argument("--goal-scene", required=True, metavar="NAME", help="one of the world's goal scenes")
    goal.add_argument(
        "--max-actions", type=count, default=MAX_ACTIONS, metavar="K", help=f"most actions (default: {MAX_ACTIONS})"
    )
    output = parser.add_argument_group("output")
    output.add_argument("--json", action="store_true", help="print the run's figures as one JSON line")
    output.add_argument("--out", metavar="MODEL", help="save the model learned on (.yaml, .json or .sbl)")
    parser.set_defaults(handler=plan)


def plan(args: argparse.Namespace) -> int:
    """Run ``sbl plan``; returns the exit status."""
    from sbl_engine.experiments.run import run_learning
    from sbl_engine.reporting import ProgressPrinter
    from sbl_rules.io.formats import format_of, load_model, save_model

    if args.out is not None:
        format_of(args.out)
    settings = read_settings(args)
    try:
        model = load_model(args.model)
    except SblError as error:
        print(str(error), file=sys.stderr)
        return 1
    except OSError as error:
        print(f"{args.model}: cannot read the model: {error.strerror or error}", file=sys.stderr)
        return 1
    provenance = model.provenance
    world = args.world or (provenance.world if provenance is not None and provenance.world else "box")
    seed = args.seed
    if seed is None:
        seed = provenance.seed + 1 if provenance is not None and provenance.seed is not None else 0
    before = model.learner.actions if model.learner is not None else 0
    printer = None if args.json else ProgressPrinter(sys.stdout)
    result = run_learning(
        world=world,
        preset=args.preset,
        seed=seed,
        max_actions=args.max_actions,
        goal=args.goal_scene,
        resume=model,
        on_event=printer,
        settings=settings,
        on_world=None if printer is None else lambda robot: printer.name_features(robot.perceptor.alias),
    )
    if args.out is not None:
        save_model(result.agent.to_model(), Path(args.out))
    summary = result.summary()
    if result.agent.settings.beyond.priority_learning is not None:
        summary["creation_priority"] = creation_priority(result.agent)
    if args.json:
        print(json.dumps(summary, sort_keys=True))
    else:
        _print_summary(summary, result.actions - before, args)
    return 0 if result.reached_by_plan else 1


def _print_summary(summary: dict[str, object], actions: int, args: argparse.Namespace) -> None:
    print(
        f"set {summary['preset']}, seed {summary['seed']}: {actions} actions in this run "
        f"({summary['actions']} in all), {summary['predictions']} predictions, {summary['surprises']} surprises, "
        f"{summary['rules']} rules"
    )
    print(f"{summary['seconds']} s, {summary['environment_seconds']} s of them in the world")
    print_creation_priority(summary)
    if summary["reached_by_plan"]:
        print(f"goal {args.goal_scene} reached by a plan of {summary['plan_length']} action(s)")
    elif summary["goal_reached"]:
        print(f"goal {args.goal_scene} reached, but not by a plan: exit status 1")
    else:
        print(f"goal {args.goal_scene} not reached: exit status 1")
    if args.out is not None:
        print(f"model saved to {args.out}")
