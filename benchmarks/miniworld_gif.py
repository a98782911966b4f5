"""An animated GIF of one MiniWorld life: the camera frame beside what the perceptor makes of it.

The life is the one ``benchmarks/miniworld_goals.py`` runs for the same world, seed, ``--max-actions``
and ``--budget`` (the goal ``(Reward, >, 0)`` from the start, the default learner otherwise): the same
world and agent as :func:`~sbl_engine.gym.run_gym` makes, stepped here so that every frame can be
kept. The GIF shows the life's last ``--frames`` actions, each as the camera frame and its classes (one
colour a feature) side by side, scaled up, over a line giving the action, where it came from (plan or
exploration) and the reward. It is written with OpenCV (:func:`~sbl_engine.robot.show.save_gif`),
atomically.

Usage::

    python benchmarks/miniworld_gif.py --world OneRoom --seed 3 [--max-actions 1500] [--budget 600]
        [--frames 60] [--scale 3] --out docs/miniworld.gif
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sbl_engine.gym import REWARD, gym_world
from sbl_engine.gym.miniworld_view import CLASSES
from sbl_engine.learner import ActionChosen, Agent, GoalReached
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


def classes_image(labels: np.ndarray) -> np.ndarray:
    """The perceptor's classes of a frame as an RGB image, one colour a class."""
    image = np.zeros((*labels.shape, 3), dtype=np.uint8)
    for index, name in enumerate(CLASSES):
        image[labels == index] = PALETTE[name]
    return image


def panel(frame: np.ndarray, labels: np.ndarray, caption: str, scale: int) -> np.ndarray:
    """The frame and its classes side by side, ``scale`` times their size, over ``caption``."""
    both = np.concatenate([frame, classes_image(labels)], axis=1)
    big = cv2.resize(both, None, fx=scale, fy=scale, interpolation=cv2.INTER_NEAREST)
    strip = np.full((_CAPTION, big.shape[1], 3), 255, dtype=np.uint8)
    cv2.putText(strip, caption, (6, 16), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (0, 0, 0), 1, cv2.LINE_AA)
    return np.concatenate([big, strip], axis=0)


def record(
    env_id: str, seed: int, max_actions: int, settings: Settings, frames: int, scale: int
) -> tuple[list[np.ndarray], dict]:
    """The last ``frames`` panels of the life, and what became of its goal."""
    spec = f"miniworld:{env_id}"
    world = gym_world(spec, seed)
    agent = Agent(world, seed=seed, world=spec, settings=settings, significance=world.significance)
    chosen: list[ActionChosen] = []
    reached: list[GoalReached] = []
    agent.subscribe(lambda event: chosen.append(event) if isinstance(event, ActionChosen) else None)
    agent.subscribe(lambda event: reached.append(event) if isinstance(event, GoalReached) else None)
    agent.set_goal(parse_condition(GOAL, source="<goal>"))
    perceptor = world.perceptor
    panels: list[np.ndarray] = []
    for step in range(max_actions):
        if reached:
            break
        agent.step()
        frame = np.asarray(world.last_observation)
        reward = world.observe().sensor(REWARD)
        last = chosen[-1]
        caption = f"seed {seed}, action {step + 1}: {last.action} ({last.source}), Reward {reward:.2f}"
        panels.append(panel(frame, perceptor.classify(frame), caption, scale))  # type: ignore[attr-defined]
        del panels[:-frames]
    outcome = {"actions": agent.counters.actions, "reached_by_plan": bool(reached and reached[-1].by_plan)}
    return panels, outcome


def main(argv: Sequence[str] | None = None) -> int:
    """Record the life and write the GIF."""
    parser = argparse.ArgumentParser(prog=Path(__file__).name, description=__doc__.splitlines()[0])
    parser.add_argument("--world", default="OneRoom", help="a MiniWorld environment, e.g. OneRoom or Hallway")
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
    name = args.world if args.world.startswith("MiniWorld-") else f"MiniWorld-{args.world}"
    env_id = name if name.endswith("-v0") else f"{name}-v0"
    settings = Settings.of(budget=args.budget)
    panels, outcome = record(env_id, args.seed, args.max_actions, settings, args.frames, args.scale)
    save_gif(args.out, panels, args.frame_ms)
    print(
        f"{args.out}: {len(panels)} frames of {outcome['actions']} actions; reached by plan: "
        f"{outcome['reached_by_plan']}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
