"""``sbl demo``: the project's main job in one command — learn, get a goal, plan, reach it.

::

    sbl demo
    sbl demo --out run1 --seed 5

The robot of the default ``box`` world starts at a random pose drawn from
``--seed`` and learns with the paper's set A (six actions, camera and range
sensor, biased exploration). After :data:`GOAL_AFTER` actions it is given the
goal scene ``red-blue`` at run time (section VII.A), plans with the rules it
has learned, and goes there, learning on from every surprise; the run stops
when a plan reaches the goal or after ``--max-actions`` (a sighting while
exploring does not count: the goal stays, as with ``sbl learn``'s default).
It is the same run as
``sbl learn --preset A --goal-scene red-blue --goal-after 60 --seed N``.

While it runs, the terminal shows one line an event worth reading (rules
created, split, refined and abstracted, surprises, plans, the goal), in the
spirit of the paper's Fig. 4, and a progress line every
:data:`PROGRESS_EVERY` actions; then a summary. It writes, each file
atomically, into ``--out`` (default ``./sbl-demo``):

* ``model.yaml`` — the learned world model with the learner's state
  (``sbl plan --model`` and ``sbl learn --resume`` go on from it);
* ``trace.jsonl`` — every learner event, one JSON object a line;
* ``plot.png`` — cumulative predictions, surprises and rules over actions;
* ``run.gif`` — the run as an animation of the top-down view, the camera
  image and its segmentation, one frame every second action (sparser for a
  long run, so that there are at most :data:`MAX_FRAMES`).

The animation is drawn after the run by replaying its actions on a second
robot built from the same seed: the simulator is deterministic, so the replay
passes through the same states (checked: it must end in the observation the
learner last saw), and the learning run is not slowed by drawing.

Exit status 0 when the goal was reached by a plan, 1 when it was not (the
summary says which), 2 on a usage error.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from sbl_rules import SblError

from .arguments import count

if TYPE_CHECKING:
    from sbl_engine.experiments.run import RunResult
    from sbl_engine.learner import Event

__all__ = [
    "DEFAULT_SEED",
    "FILES",
    "GOAL",
    "GOAL_AFTER",
    "MAX_ACTIONS",
    "MAX_FRAMES",
    "PRESET",
    "PROGRESS_EVERY",
    "demo",
    "record_replay",
    "register",
    "wanted_features",
]

PRESET = "A"
"""The paper's set A: six actions, camera and range sensor, biased exploration."""

GOAL = "red-blue"
"""The goal scene of the ``box`` world the robot is sent to."""

GOAL_AFTER = 60
"""Actions of free exploration before the goal is assigned (as ``sbl learn --goal-after 60``)."""

MAX_ACTIONS = 200
"""The most actions of a demo run. A seed that misses the goal runs them all, one to two minutes (80 s
of processor time measured); the default seed reaches the goal in seconds."""

DEFAULT_SEED = 0
"""The start pose's seed. Any seed may be given; the settings are not tuned to this one.

Measured with these settings (the end-to-end goal runs of ``docs/experiments.md``, cut at the demo's
budget): of seeds 0-9, 8 reach the goal by plan within 200 actions (0 at 63, 1, 2, 3,
5, 6, 7, 9), 1 later (8, at 204) and 1 not within 400 (4). Within a budget of 120 actions 5
would (0, 3, 5, 6, 9).
"""

MAX_FRAMES = 200
"""The most frames of the animation."""

PROGRESS_EVERY = 20
"""A progress line every this many actions."""

FILES = {"model": "model.yaml", "trace": "trace.jsonl", "plot": "plot.png", "animation": "run.gif"}
"""The files written into the output folder, by what they hold."""


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add ``demo`` to the ``sbl`` parser."""
    parser = subparsers.add_parser(
        "demo",
        help="learn in the box world, get the goal red-blue, plan and reach it; write model, trace, plot, GIF",
        description=(
            f"The robot learns with set {PRESET} from a random pose, is given the goal scene {GOAL} "
            f"after {GOAL_AFTER} actions, plans and reaches it. Writes the model, the event trace, a plot "
            "and an animated GIF. Exit 0 when the goal was reached by a plan, 1 otherwise."
        ),
    )
    parser.add_argument("--out", default="sbl-demo", metavar="DIR", help="folder of the files (default: ./sbl-demo)")
    parser.add_argument(
        "--seed",
        type=count,
        default=DEFAULT_SEED,
        metavar="N",
        help=f"seed of the start pose (default: {DEFAULT_SEED})",
    )
    parser.add_argument(
        "--max-actions", type=count, default=MAX_ACTIONS, metavar="K", help=f"most actions (default: {MAX_ACTIONS})"
    )
    parser.set_defaults(handler=demo)


def demo(args: argparse.Namespace) -> int:
    """Run ``sbl demo``; returns 0 when the goal was reached by a plan, 1 otherwise."""
    from sbl_engine.reporting import plot_trace
    from sbl_rules.io.formats import save_model

    folder = Path(args.out)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise SblError(f"sbl demo: cannot make the folder {folder}: {error.strerror or error}") from None
    paths = {kind: folder / name for kind, name in FILES.items()}
    start = time.perf_counter()
    print(f"sbl demo: set {PRESET}, seed {args.seed}; the goal {GOAL} is given after {GOAL_AFTER} actions")
    result, actions = _learn(args.seed, args.max_actions, paths["trace"])
    save_model(result.agent.to_model(), paths["model"])
    plot_trace(paths["trace"], paths["plot"], title=f"sbl demo: set {PRESET}, seed {args.seed}")
    record_replay(result, actions, paths["animation"])
    _summary(result, paths.values(), time.perf_counter() - start)
    return 0 if result.reached_by_plan else 1


def _learn(seed: int, max_actions: int, trace_path: Path) -> tuple[RunResult, list[str]]:
    """The demo's run, printed live and traced to ``trace_path`` (renamed into place at the end)."""
    from sbl_engine.experiments.run import run_learning
    from sbl_engine.learner import ActionChosen
    from sbl_engine.reporting import ProgressPrinter, trace_file

    printer = ProgressPrinter(sys.stdout, every=PROGRESS_EVERY)
    actions: list[str] = []

    def on_event(event: Event) -> None:
        trace(event)
        printer(event)
        if isinstance(event, ActionChosen):
            actions.append(event.action)

    with trace_file(trace_path) as trace:
        result = run_learning(
            world="box",
            preset=PRESET,
            seed=seed,
            max_actions=max_actions,
            goal=GOAL,
            goal_after=GOAL_AFTER,
            on_event=on_event,
            on_world=lambda robot: printer.name_features(robot.perceptor.alias),
        )
    return result, actions


def record_replay(
    result: RunResult,
    actions: Sequence[str],
    path: Path,
    goal: str | None = GOAL,
    max_frames: int = MAX_FRAMES,
    goal_after: int = GOAL_AFTER,
) -> int:
    """Draw the run as an animated GIF at ``path`` by replaying ``actions``; returns the frames drawn.

    A second robot is built as :func:`~sbl_engine.experiments.run.run_learning`
    built the first (same world, preset and seed) and performs the same actions,
    observing after each and perceiving the run's goal scene ``goal`` when the run
    assigned it (after ``goal_after`` actions), so its perceptor labels what it
    sees as the first one did. A frame is kept every
    second action (every ``ceil(len(actions) / (max_frames - 1))``-th when
    that is more), and always the first and the last.

    Raises:
        SblError: the replay did not end where the run did (the simulator was
            not deterministic), so the animation would not show the run.
    """
    from sbl_engine.experiments.presets import preset
    from sbl_engine.experiments.run import VisionOnly, environment_for
    from sbl_engine.robot.recording import PanelRecorder

    chosen = preset(result.preset)
    robot = environment_for(result.world, chosen, result.seed)
    camera = robot.robot if isinstance(robot, VisionOnly) else robot
    robot.observe()
    every = max(2, math.ceil(len(actions) / max(1, max_frames - 1)))
    recorder = PanelRecorder(every=1, max_frames=max_frames)
    recorder.capture(camera, f"seed {result.seed}: start")
    for index, action in enumerate(actions, start=1):
        if goal is not None and index - 1 == goal_after:
            robot.goal_observation(goal)
        robot.perform(action)
        robot.observe()
        if index % every == 0 or index == len(actions):
            recorder.capture(camera, _caption(result, index, action, len(actions)))
    if robot.observe() != result.agent.observation:
        raise SblError("sbl demo: the replay for the animation did not end where the run did")
    recorder.save(path)
    return len(recorder)


def _caption(result: RunResult, index: int, action: str, total: int) -> str:
    goal = f"goal {GOAL} given" if index > GOAL_AFTER else "exploring"
    if index == total and result.goal_reached:
        goal = f"goal {GOAL} reached" + (" by plan" if result.reached_by_plan else "")
    return f"action {index}: {action} ({goal})"


def wanted_features(result: RunResult, goal: str) -> list[str]:
    """What goal scene ``goal`` wants, one line a feature: its label and colour, size and centroid as the robot
    perceived the scene (``OBJ1 (red): 21984 pixels at (168, 205)``); none before the scene was perceived."""
    from sbl_engine.robot.perceptor import colour_alias

    environment = result.environment
    if environment is None:
        return []
    scene = dict(environment.goal_scenes).get(goal)
    if scene is None:
        return []
    colours = {feature.name: colour_alias(feature.rgb) for feature in environment.features}
    return [
        f"{name} ({colours[name]}): {state.size:g} pixels at ({state.x:g}, {state.y:g})"
        if name in colours
        else f"{name}: {state.size:g} pixels at ({state.x:g}, {state.y:g})"
        for name, state in sorted(scene.features.items())
    ]


def _summary(result: RunResult, files: Iterable[Path], seconds: float) -> None:
    if result.reached_by_plan:
        goal = f"reached by a plan of {result.plan_length} action(s), after {result.goal_at} actions"
    elif result.goal_reached:
        goal = f"reached after {result.goal_at} actions, but not by a plan"
    else:
        goal = f"not reached within {result.actions} actions"
    status = 0 if result.reached_by_plan else 1
    lines = [
        "",
        f"Summary (set {result.preset}, seed {result.seed}, world {result.world})",
        f"  actions      {result.actions}",
        f"  predictions  {result.predictions}",
        f"  surprises    {result.surprises} (by third of the run: {', '.join(map(str, result.surprises_by_third))})",
        f"  rules        {result.rules}",
        f"  goal         {GOAL}: {goal}",
        *([f"    seen       without a plan {result.seen_by_chance} time(s) before"] if result.seen_by_chance else []),
        *(f"    wants      {feature}" for feature in wanted_features(result, GOAL)),
        f"  seconds      {seconds:.1f} in all, {result.seconds:.1f} the run, "
        f"{result.environment_seconds:.1f} of it in the world",
        *(f"  {'files' if index == 0 else '':<12} {path}" for index, path in enumerate(files)),
        f"  exit status  {status}" + ("" if status == 0 else " (the goal was not reached by a plan)"),
    ]
    print("\n".join(lines))
