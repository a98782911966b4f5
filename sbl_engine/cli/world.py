"""``sbl world show``: a picture of the simulated robot in its world, and what it perceives.

::

    sbl world show box --goal red-blue -o red-blue.png
    sbl world show box --pose 24 24 90 -o middle.png
    sbl world show worlds/box-inverted.yaml --seed 3 -o start.png

Writes one PNG of three panels (the box from above with the robot, its camera
rays and range beam; the camera image; its segmentation into features) and
prints the observation, one line per feature (``OBJ1 (red): size=28720 x=76
y=90``) and per sensor (``Range: 100``). Without ``--goal`` or ``--pose`` the
robot stands at the world's start pose for ``--seed``. A bad world, goal or
pose exits 2 with a located message.
"""

from __future__ import annotations

import argparse

from ..robot import Pose, RobotEnvironment, load_world
from ..robot.show import render_panels, save_png

__all__ = ["register", "show"]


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
        "--pose", nargs=3, type=float, metavar=("X", "Y", "HEADING"), help="stand here (inches, degrees)"
    )
    show_parser.add_argument("--seed", type=int, default=0, help="seed of the start pose and the noise (default: 0)")
    show_parser.add_argument("-o", "--output", required=True, metavar="PNG", help="where to write the picture")
    show_parser.set_defaults(handler=show)


def show(args: argparse.Namespace) -> int:
    """Draw the robot at the requested pose to ``args.output`` and print what it perceives."""
    env = RobotEnvironment(load_world(args.world), seed=args.seed)
    if args.goal is not None:
        env.place(env.goal_pose(args.goal))
    elif args.pose is not None:
        env.place(Pose(*args.pose))
    observation = env.observe()
    image = env.env.last_observation["image"]
    save_png(args.output, render_panels(env.world, env.pose, env.perceptor, image, dict(observation.sensors)))
    pose = env.pose
    print(f"wrote {args.output}: world {env.world.name}, pose x={pose.x:.2f} y={pose.y:.2f} heading={pose.heading:.1f}")
    for name, state in observation.features.items():
        print(f"{name} ({env.perceptor.alias(name)}): size={state.size} x={state.x} y={state.y}")
    for name, reading in observation.sensors.items():
        print(f"{name}: {reading}")
    return 0
