"""Arguments shared by the sub-commands, so that each takes them, and refuses bad input, the same way."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from sbl_engine.planning.planner import PlannerSettings

__all__ = [
    "APPROACH",
    "EXPLORE_BY",
    "REASONS",
    "STEP_CHECK",
    "UNTIL",
    "add_approach",
    "add_beyond",
    "add_detour",
    "add_explore_by",
    "add_planner",
    "add_reasons",
    "add_step_check",
    "beyond",
    "count",
    "creation_priority",
    "positive",
    "print_creation_priority",
    "robot_planner",
    "share",
]

UNTIL = ("plan", "seen")
"""``--until``'s choices (``sbl learn``, ``sbl plan``): the goal is reached only by a plan, or when first seen."""

EXPLORE_BY = ("effect", "action")
"""``--explore-by``'s choices, the default first: ``Agent(explore_by=...)`` (:mod:`sbl_engine.learner.effects`)."""


def add_explore_by(parser: argparse.ArgumentParser, resumed: str = "") -> None:
    """Add ``--explore-by`` (``sbl learn``, ``sbl plan``); ``resumed`` ends its help."""
    parser.add_argument(
        "--explore-by",
        choices=EXPLORE_BY,
        default=EXPLORE_BY[0],
        help="what exploration draws equally often while a goal stands: every group of actions with alike "
        "learned effects, leaving out any action just tried in vain from the same view (default), or every "
        "action, as the paper's robot" + resumed,
    )


def add_detour(parser: argparse.ArgumentParser, resumed: str = "") -> None:
    """Add ``--detour-ends-in-view`` (``sbl learn``, ``sbl plan``); ``resumed`` ends its help."""
    parser.add_argument(
        "--detour-ends-in-view",
        action="store_true",
        help="end the exploration after failed plans as soon as a plan is found with every feature of the goal "
        "scene in view (default: the detour of 3 actions is taken whole)" + resumed,
    )


APPROACH = ("in-view", "off", "any")
"""``--approach``' choices, the default first: ``Agent(approach=...)``; ``--approach`` alone is ``any``."""


def add_approach(parser: argparse.ArgumentParser, resumed: str = "") -> None:
    """Add ``--approach [in-view|off|any]`` (``sbl learn``, ``sbl plan``); ``resumed`` ends its help."""
    parser.add_argument(
        "--approach",
        nargs="?",
        choices=APPROACH,
        default=APPROACH[0],
        const="any",
        help="after a search that finds no plan, take the first step of the way to the forecast it estimated "
        "nearest the goal among those that keep the goal scene's features all in view (in-view, the default), "
        "or among all (any, the same as --approach alone), or draw every exploratory action at random, as the "
        "paper's robot (off)" + resumed,
    )


STEP_CHECK = ("rules", "forecast")
"""``--step-check``' choices, the default first: ``Agent(step_check=...)``."""


def add_step_check(parser: argparse.ArgumentParser, resumed: str = "") -> None:
    """Add ``--step-check rules|forecast`` (``sbl learn``, ``sbl plan``); ``resumed`` ends its help."""
    parser.add_argument(
        "--step-check",
        choices=STEP_CHECK,
        default=STEP_CHECK[0],
        help="a plan step came out as expected when none of the prediction rules it relied on was surprised, "
        "or, for a step that hoped for an abstract rule, when its outcome matches its forecast (rules, the "
        "default); or only when its outcome matches its forecast (forecast)" + resumed,
    )


REASONS = ("evidence", "first")
"""``--reasons``' choices, the default first: ``Agent(reasons=...)`` (:mod:`sbl_engine.learner.division`)."""


def add_reasons(parser: argparse.ArgumentParser, resumed: str = "") -> None:
    """Add ``--reasons`` (``sbl learn``, ``sbl plan``); ``resumed`` ends its help."""
    parser.add_argument(
        "--reasons",
        choices=REASONS,
        default=REASONS[0],
        help="how splitting and refinement choose their reason: the shortest clause consistent with every "
        "remembered instance, a region none divides becoming probabilistic (evidence, the default); or the first "
        "in priority order, as the paper's learner (first)" + resumed,
    )


def add_planner(parser: argparse.ArgumentParser) -> None:
    """Add the planner's options (``sbl learn``, ``sbl plan``): ``--magnitudes``, ``--combinations``,
    ``--support``, ``--budget`` and ``--size-steps``; :func:`robot_planner` reads them. Each defaults to the
    robot's planner."""
    from sbl_engine.planning.planner import DEFAULT_SETTINGS, MAGNITUDES, SIZE_STEPS
    from sbl_engine.planning.prediction import MAX_COMBINATIONS

    parser.add_argument(
        "--magnitudes",
        choices=MAGNITUDES,
        default="feature",
        help="where the planner's forecasts take magnitudes from: for each feature, the remembered instance "
        "in which it looked most like it does now (feature, the default); the remembered instance most like "
        "the whole state (nearest); or each rule's last success (last, the paper's record)",
    )
    parser.add_argument(
        "--combinations",
        type=positive,
        default=None,
        metavar="N",
        help="how many ways the matching rules of an action may come true together in the planner's "
        f"forecasts (default: the robot planner's 1, as they last came true; the engine's is {MAX_COMBINATIONS})",
    )
    parser.add_argument(
        "--support",
        type=share,
        default=None,
        metavar="SHARE",
        help="the least share of the remembered instances, where an abstract rule's conditions held, that saw "
        "its transition, for the planner to hope for it (default: 0, every abstract rule, as the paper's planner)",
    )
    parser.add_argument(
        "--budget",
        type=positive,
        default=None,
        metavar="N",
        help=f"the most nodes one plan search expands before it gives up (default: {DEFAULT_SETTINGS.budget})",
    )
    parser.add_argument(
        "--size-steps",
        choices=SIZE_STEPS,
        default=None,
        help="what the planner's estimate of the goal scene counts a size's distance in: steps of 25 %% "
        "(fixed, the default) or the steps the remembered instances saw one action make at about that size "
        "(learned)",
    )


def robot_planner(args: argparse.Namespace) -> PlannerSettings:
    """The robot's planner (:data:`~sbl_engine.experiments.run.ROBOT_PLANNER`) with the options of
    :func:`add_planner` applied."""
    from dataclasses import replace

    from sbl_engine.experiments.run import ROBOT_PLANNER

    combinations = ROBOT_PLANNER.combinations if args.combinations is None else args.combinations
    support = ROBOT_PLANNER.support if args.support is None else args.support
    budget = ROBOT_PLANNER.budget if args.budget is None else args.budget
    size_steps = ROBOT_PLANNER.size_steps if args.size_steps is None else args.size_steps
    return replace(
        ROBOT_PLANNER,
        magnitudes=args.magnitudes,
        combinations=combinations,
        support=support,
        budget=budget,
        size_steps=size_steps,
    )


def add_beyond(parser: argparse.ArgumentParser, resumed: str = "") -> None:
    """Add section VIII's switches (``sbl learn``, ``sbl plan``): ``--branching``, ``--learn-priority``,
    ``--success-rates``, ``--forget`` and its tuning; :func:`beyond` reads them. ``resumed`` ends the help of
    those a resumed run must be given again."""
    from sbl_engine.learner.forgetting import Forgetting

    default = Forgetting()
    parser.add_argument(
        "--branching",
        action="store_true",
        help="probabilistic rules where no reason explains a surprise" + resumed,
    )
    parser.add_argument(
        "--learn-priority",
        nargs="?",
        const="action",
        choices=("action", "operator"),
        metavar="MODE",
        help="learn creation's operator order from the surprises of each operator's rules (section VIII): "
        "one order an action (MODE action, the default) or one for all (operator)",
    )
    parser.add_argument(
        "--success-rates",
        action="store_true",
        help="count each rule's trials and successes (saved) and plan preferring reliable rules" + resumed,
    )
    parser.add_argument(
        "--forget",
        action="store_true",
        help="forget rules whose success rate falls below --forget-threshold after --forget-min-trials trials"
        + resumed,
    )
    parser.add_argument(
        "--forget-threshold",
        type=float,
        metavar="R",
        help=f"success rate below which a rule is forgotten (default: {default.threshold:g}; needs --forget)",
    )
    parser.add_argument(
        "--forget-min-trials",
        type=count,
        metavar="N",
        help=f"trials before a rule may be forgotten (default: {default.min_trials}; needs --forget)",
    )


def beyond(args: argparse.Namespace, command: str) -> dict[str, Any]:
    """The keyword arguments of ``run_learning`` that the switches of :func:`add_beyond` give.

    Raises:
        SblError: tuning without ``--forget``, or a forgetting setting out of range, named for ``command``
            (``sbl learn``); the command line exits 2.
    """
    from sbl_engine.learner.branching import Branching
    from sbl_engine.learner.forgetting import Forgetting
    from sbl_rules import SblError

    tuned = args.forget_threshold is not None or args.forget_min_trials is not None
    forgetting = None
    if args.forget:
        default = Forgetting()
        threshold = default.threshold if args.forget_threshold is None else args.forget_threshold
        min_trials = default.min_trials if args.forget_min_trials is None else args.forget_min_trials
        forgetting = Forgetting(threshold=threshold, min_trials=min_trials)
    elif tuned:
        raise SblError(f"{command}: --forget-threshold and --forget-min-trials need --forget")
    return {
        "branching": Branching() if args.branching else None,
        "priority_learning": args.learn_priority,
        "success_rates": args.success_rates,
        "forgetting": forgetting,
    }


def creation_priority(agent: Any) -> dict[str, str]:
    """Each action's creation order of operators as the agent ended with it (``--learn-priority``'s summary)."""
    return {action: " ".join(op.symbol for op in agent.creation_priority(action)) for action in agent.actions}


def print_creation_priority(summary: dict[str, Any]) -> None:
    """Print the summary's ``creation_priority`` (when ``--learn-priority`` put it there) as one line."""
    if "creation_priority" in summary:
        orders = summary["creation_priority"].items()
        print("creation priority learned: " + "; ".join(f"{action} {order}" for action, order in orders))


def count(text: str) -> int:
    """A whole number, 0 or more (``--seed``, ``--max-actions``, ``--goal-after``).

    Raises:
        argparse.ArgumentTypeError: anything else; argparse turns it into exit 2.
    """
    return _at_least(text, 0)


def positive(text: str) -> int:
    """A whole number, 1 or more (``sbl learn --combinations``; ``sbl experiments --seeds``, ``--workers``, ...).

    Raises:
        argparse.ArgumentTypeError: anything else; argparse turns it into exit 2.
    """
    return _at_least(text, 1)


def share(text: str) -> float:
    """A number from 0 to 1 (``sbl learn --support``).

    Raises:
        argparse.ArgumentTypeError: anything else; argparse turns it into exit 2.
    """
    try:
        value = float(text)
    except ValueError:
        value = -1.0
    if not 0.0 <= value <= 1.0:
        raise argparse.ArgumentTypeError(f"expected a number from 0 to 1, not {text!r}")
    return value


def _at_least(text: str, lowest: int) -> int:
    try:
        value = int(text)
    except ValueError:
        value = lowest - 1
    if value < lowest:
        raise argparse.ArgumentTypeError(f"expected a whole number {lowest} or more, not {text!r}")
    return value
