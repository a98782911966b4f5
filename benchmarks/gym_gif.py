"""An animated GIF of one life in a MiniGrid or MiniWorld world, each frame captioned with the action.

The life is the one ``benchmarks/gym_goals.py`` (MiniGrid) or ``benchmarks/miniworld_goals.py``
(MiniWorld) runs for the same world, seed, ``--max-actions`` and ``--budget`` (the goal ``(Reward, >,
0)`` from the start, the default learner otherwise): the same world and agent as
:func:`~sbl_engine.gym.run_gym` makes, stepped here so that every frame can be kept. The GIF shows the
life's last ``--frames`` actions, scaled up, each over a line giving the action, where it came from
(plan or exploration) and the reward. A MiniGrid frame is the grid from above, the agent's view
highlighted; a MiniWorld frame is the camera frame beside its classes (one colour a feature), what the
perceptor makes of it. It is written with OpenCV (:func:`~sbl_engine.robot.show.save_gif`), atomically.

Usage::

    python benchmarks/gym_gif.py --world minigrid:MiniGrid-Empty-8x8-v0 --seed 0 --out docs/minigrid.gif
    python benchmarks/gym_gif.py --world miniworld:MiniWorld-OneRoom-v0 --seed 3 [--max-actions 1500]
        [--budget 600] [--frames 60] [--scale 3] --out docs/miniworld.gif
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sbl_engine.gym import REWARD, GymError, GymWorld, gym_agent, gym_world
from sbl_engine.learner import ActionChosen, GoalReached
from sbl_engine.robot.show import save_gif
from sbl_engine.settings import Settings
from sbl_rules.notation import parse_condition

GOAL = "(Reward, >, 0)"

PALETTE: dict[str, tuple[int, int, int]] = {
    "RedBox": (230, 30, 30),
    "GreenBox": (40, 200, 60),
    "BlueBox": (40, 70, 220),
    "YellowBox": (235, 215, 40),
    "PurpleBox": (140, 50, 200),
    "Floor": (245, 165, 30),
    "Wall": (95, 95, 205),
    "Ceiling": (45, 160, 160),
}
"""The colour each class is drawn in; pixels of no class are black."""

_CAPTION = 22
"""The pixels of one line of a frame's caption."""

_MINIGRID_TILE = 16
"""The pixels of a MiniGrid cell in a frame, before scaling."""


def classes_image(labels: np.ndarray) -> np.ndarray:
    """The MiniWorld perceptor's classes of a frame as an RGB image, one colour a class."""
    from sbl_engine.gym.miniworld_view import CLASSES

    image = np.zeros((*labels.shape, 3), dtype=np.uint8)
    for index, name in enumerate(CLASSES):
        image[labels == index] = PALETTE[name]
    return image


def panel(image: np.ndarray, caption: str, scale: int) -> np.ndarray:
    """``image``, ``scale`` times its size, over ``caption`` (one line of the strip for each line of it)."""
    big = cv2.resize(image, None, fx=scale, fy=scale, interpolation=cv2.INTER_NEAREST)
    lines = caption.splitlines()
    strip = np.full((_CAPTION * len(lines), big.shape[1], 3), 255, dtype=np.uint8)
    for row, line in enumerate(lines):
        position = (6, 16 + row * _CAPTION)
        cv2.putText(strip, line, position, cv2.FONT_HERSHEY_SIMPLEX, 0.4, (0, 0, 0), 1, cv2.LINE_AA)
    return np.concatenate([big, strip], axis=0)


def picture(world: GymWorld) -> np.ndarray:
    """What a frame shows of ``world`` now: a MiniGrid grid from above, or a MiniWorld camera frame and
    its classes side by side."""
    grid = world.env.unwrapped
    if hasattr(grid, "get_frame") and hasattr(grid, "grid"):
        return np.asarray(grid.get_frame(highlight=True, tile_size=_MINIGRID_TILE))
    frame = np.asarray(world.last_observation)
    return np.concatenate([frame, classes_image(world.perceptor.classify(frame))], axis=1)  # type: ignore[attr-defined]


def record(
    spec: str, seed: int, max_actions: int, settings: Settings, frames: int, scale: int
) -> tuple[list[np.ndarray], dict]:
    """The last ``frames`` panels of the life in the world ``spec``, and what became of its goal."""
    world = gym_world(spec, seed)
    agent = gym_agent(world, spec, seed, settings)
    chosen: list[ActionChosen] = []
    reached: list[GoalReached] = []
    agent.subscribe(lambda event: chosen.append(event) if isinstance(event, ActionChosen) else None)
    agent.subscribe(lambda event: reached.append(event) if isinstance(event, GoalReached) else None)
    agent.set_goal(parse_condition(GOAL, source="<goal>"))
    panels: list[np.ndarray] = []
    for step in range(max_actions):
        if reached:
            break
        agent.step()
        reward = world.observe().sensor(REWARD)
        last = chosen[-1]
        caption = f"seed {seed}, action {step + 1}:\n{last.action} ({last.source}), Reward {reward:.2f}"
        panels.append(panel(picture(world), caption, scale))
        del panels[:-frames]
    outcome = {"actions": agent.counters.actions, "reached_by_plan": bool(reached and reached[-1].by_plan)}
    return panels, outcome


def main(argv: Sequence[str] | None = None) -> int:
    """Record the life and write the GIF."""
    parser = argparse.ArgumentParser(prog=Path(__file__).name, description=__doc__.splitlines()[0])
    parser.add_argument("--world", required=True, help="minigrid:ENV_ID or miniworld:ENV_ID")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--max-actions", type=int, default=1500)
    parser.add_argument("--budget", type=int, default=Settings().planner.budget, help="the plan search's budget")
    parser.add_argument("--frames", type=int, default=60, help="the last actions shown (default 60)")
    parser.add_argument("--scale", type=int, default=3, help="how many times the frame is enlarged (default 3)")
    parser.add_argument("--frame-ms", type=int, default=200)
    parser.add_argument("--out", type=Path, required=True, help="the GIF to write")
    args = parser.parse_args(argv)
    if min(args.frames, args.scale, args.max_actions, args.frame_ms) < 1 or args.seed < 0:
        parser.error("--frames, --scale, --max-actions and --frame-ms must be positive, --seed not negative")
    if not args.world.startswith(("minigrid:", "miniworld:")):
        parser.error(f"--world {args.world}: expected minigrid:ENV_ID or miniworld:ENV_ID")
    settings = Settings.of(budget=args.budget)
    try:
        panels, outcome = record(args.world, args.seed, args.max_actions, settings, args.frames, args.scale)
    except GymError as error:
        print(f"gym_gif.py: error: {error}", file=sys.stderr)
        return 2
    save_gif(args.out, panels, args.frame_ms)
    print(
        f"{args.out}: {len(panels)} frames of {outcome['actions']} actions; reached by plan: "
        f"{outcome['reached_by_plan']}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
