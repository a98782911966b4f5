"""``sbl world show``: a picture of the simulated robot in its world, and what it perceives.

::

    sbl world show box --goal red-blue --out red-blue.png
    sbl world show box --pose 24,24,90 --out middle.png
    sbl world show worlds/box-inverted.yaml --seed 3 -o start.png

Writes one PNG of three panels (the box from above with the robot, its camera
rays and range beam; the camera image; its segmentation into features) and
prints the observation, one line per feature (``OBJ1 (red): size=28720 x=76
y=90``) and per sensor (``Range: 100``). Without ``--goal`` or ``--pose`` the
robot stands at the world's start pose for ``--seed``. ``--pose X,Y,THETA``
is one argument: inches from the west and south walls and a heading in
degrees counter-clockwise from east. A malformed ``--pose``, a negative
``--seed`` or an ``--out`` not ending in ``.png`` is a usage error
(exit 2); a bad world, goal or pose, or an output that cannot be written, exits 2
with a message (located in the world file when the file is at fault). The
simulator is imported only when the command runs, so other commands stay light.
"""

from __future__ import annotations

import argparse
import math

from sbl_rules import SblError

from .arguments import count

__all__ = ["parse_png", "parse_pose", "register", "show"]


def parse_pose(text: str) -> tuple[float, float, float]:
    """``"10,20,45"`` as ``(10.0, 20.0, 45.0)``: x, y (inches) and heading (degrees).

    Raises:
        argparse.ArgumentTypeError: not three finite numbers separated by commas.
    """
    parts = text.split(",")
    try:
        values = tuple(float(part) for part in parts)
    except ValueError:
        values = ()
    if len(values) != 3 or not all(math.isfinite(v) for v in values):
        raise argparse.ArgumentTypeError(f"expected X,Y,THETA (three numbers, e.g. 10,20,45), not {text!r}")
    return values  # type: ignore[return-value]


def parse_png(text: str) -> str:
    """An output path ending in ``.png``: the picture is a PNG whatever the name says, so the name must say so.

    Raises:
        argparse.ArgumentTypeError: any other extension.
    """
    if not text.lower().endswith(".png"):
        raise argparse.ArgumentTypeError(f"the picture is a PNG: expected a name ending in .png, not {text!r}")
    return text


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add ``world`` and its sub-command ``show`` to the ``sbl`` parser."""
    parser = subparsers.add_parser(
        "world",
        help="look at a simulated world",
        description="Look at a simulated world: the robot, its camera image and what it perceives.",
    )
    commands = parser.add_subparsers(dest="world_command", metavar="COMMAND", required=True)
    show_parser = commands.add_parser(
        "show",
        help="draw the robot in its world to a PNG and print its observation",
        description="Draw the top-down view, the camera image and its segmentation to a PNG, "
        "and print the observation.",
    )
    show_parser.add_argument("world", nargs="?", default="box", help="a world name (default: box) or a world file")
    place = show_parser.add_mutually_exclusive_group()
    place.add_argument("--goal", metavar="NAME", help="stand at this goal scene's pose")
    place.add_argument(
        "--pose", type=parse_pose, metavar="X,Y,THETA", help="stand here: inches from west and south, heading degrees"
    )
    show_parser.add_argument(
        "--seed", type=count, default=0, metavar="N", help="seed of the start pose and the noise (default: 0)"
    )
    show_parser.add_argument(
        "--out", "-o", type=parse_png, required=True, metavar="FILE.png", help="where to write the picture"
    )
    show_parser.set_defaults(handler=show)


def show(args: argparse.Namespace) -> int:
    """Draw the robot at the requested pose to ``args.out`` and print what it perceives."""
    from ..robot import Pose, RobotEnvironment, load_world
    from ..robot.show import render_panels, save_png

    env = RobotEnvironment(load_world(args.world), seed=args.seed)
    if args.goal is not None:
        env.place(env.goal_pose(args.goal))
    elif args.pose is not None:
        env.place(Pose(*args.pose))
    observation = env.observe()
    image = env.env.last_observation["image"]
    try:
        save_png(args.out, render_panels(env.world, env.pose, env.perceptor, image, dict(observation.sensors)))
    except OSError as error:
        raise SblError(f"{args.out}: cannot write the picture: {error.strerror or error}") from None
    pose = env.pose
    print(f"wrote {args.out}: world {env.world.name}, pose x={pose.x:.2f} y={pose.y:.2f} heading={pose.heading:.1f}")
    for name, state in observation.features.items():
        print(f"{name} ({env.perceptor.alias(name)}): size={state.size} x={state.x} y={state.y}")
    for name, reading in observation.sensors.items():
        print(f"{name}: {reading}")
    return 0
