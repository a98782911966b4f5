"""``sbl plan``: reach a goal scene by plan with a saved model, learning on from surprises.

::

    sbl plan --model sbl-demo/model.yaml --world box --goal-scene red-blue --seed 7
    sbl plan --model box.yaml --goal-scene green --json --out box2.yaml

The model (``sbl learn --out`` or ``sbl demo``) is loaded and the robot is put
at a random pose drawn from ``--seed`` — by default one more than the seed the
model was learned from (its provenance), so the robot starts somewhere it did
not learn from. The agent goes on from the model's rules, and from its learner
state when it carries one (counters, random stream); the robot has been moved,
so the agent first looks again. It is given the goal scene at once, plans,
follows the plan and, when a prediction fails, learns from the surprise and
plans again, until a plan reaches the goal or after ``--max-actions``: seen
without a plan, the goal stays (``--until plan``, the default); ``--until seen``
stops at the first sighting, however it came about. ``--explore-by``,
``--reasons``, ``--detour-ends-in-view``, ``--approach`` and ``--step-check`` are ``sbl learn``'s, and so are
the planner's options, ``--magnitudes``, ``--combinations``, ``--support``,
``--budget`` and ``--size-steps`` (each defaulting to the robot's planner, as there), and section
VIII's switches, ``--branching``, ``--learn-priority``, ``--success-rates`` and
``--forget`` (with ``--forget-threshold``, ``--forget-min-trials``): as for a
resumed ``sbl learn``, a model learned with one needs it again here, or it is
planned and learned on without it (its probabilistic rules and records kept as
they are, no longer updated).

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
    parser.add_argument("--model", required=True, metavar="MODEL", help="the model (.yaml, .json or .sbl)")
    parser.add_argument("--world", metavar="W", help="world name or file (default: the model's world, else box)")
    parser.add_argument("--goal-scene", required=True, metavar="NAME", help="one of the world's goal scenes")
    parser.add_argument(
        "--seed", type=count, metavar="N", help="seed of the start pose (default: the model's seed plus one, else 0)"
    )
    parser.add_argument(
        "--preset",
        default="A",
        type=str.upper,
        choices=tuple(PRESETS),
        metavar="P",
        help="Table 1's set A-H the robot is given (default: A)",
    )
    parser.add_argument(
        "--max-actions", type=count, default=MAX_ACTIONS, metavar="K", help=f"most actions (default: {MAX_ACTIONS})"
    )
    parser.add_argument(
        "--until",
        choices=UNTIL,
        default="plan",
        help="the goal is reached only by a plan (default; seen by chance it stays the goal) "
        "or when it is first seen, by plan or not",
    )
    add_planner(parser)
    add_explore_by(parser)
    add_reasons(parser)
    add_detour(parser)
    add_approach(parser)
    add_step_check(parser)
    add_beyond(parser, " (as the model was learned with)")
    parser.add_argument("--json", action="store_true", help="print the run's figures as one JSON line")
    parser.add_argument("--out", metavar="MODEL", help="save the model learned on (.yaml, .json or .sbl)")
    parser.set_defaults(handler=plan)


def plan(args: argparse.Namespace) -> int:
    """Run ``sbl plan``; returns the exit status."""
    from sbl_engine.experiments.run import run_learning
    from sbl_engine.reporting import ProgressPrinter
    from sbl_rules.io.formats import format_of, load_model, save_model

    if args.out is not None:
        format_of(args.out)
    switches = beyond(args, "sbl plan")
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
    result = run_learning(
        world=world,
        preset=args.preset,
        seed=seed,
        max_actions=args.max_actions,
        goal=args.goal_scene,
        resume=model,
        on_event=None if args.json else ProgressPrinter(sys.stdout),
        reach_by_plan=args.until == "plan",
        explore_by=args.explore_by,
        reasons=args.reasons,
        detour_ends_in_view=args.detour_ends_in_view,
        approach=args.approach,
        step_check=args.step_check,
        planner=robot_planner(args),
        **switches,
    )
    if args.out is not None:
        save_model(result.agent.to_model(), Path(args.out))
    summary = result.summary()
    if args.learn_priority is not None:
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
        f"{summary['rules']} rules, {summary['seconds']} s"
    )
    print_creation_priority(summary)
    if summary["reached_by_plan"]:
        print(f"goal {args.goal_scene} reached by a plan of {summary['plan_length']} action(s)")
    elif summary["goal_reached"]:
        print(f"goal {args.goal_scene} reached, but not by a plan: exit status 1")
    else:
        print(f"goal {args.goal_scene} not reached: exit status 1")
    if args.out is not None:
        print(f"model saved to {args.out}")
