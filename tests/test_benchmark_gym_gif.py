"""``benchmarks/gym_gif.py``: an animated GIF of a MiniGrid life, the life ``gym_goals.py`` runs."""

import sys
from pathlib import Path

import cv2
import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.gym_gif import main, panel, record
from sbl_engine.gym import run_gym
from sbl_engine.settings import Settings

WORLD = "minigrid:MiniGrid-Empty-5x5-v0"


def frames_of(path: Path) -> list:
    capture = cv2.VideoCapture(str(path))
    frames = []
    while True:
        ok, frame = capture.read()
        if not ok:
            return frames
        frames.append(frame)


def test_the_gif_keeps_the_last_frames_of_the_life_run_gym_lives(tmp_path):
    out = tmp_path / "life.gif"
    assert main(["--world", WORLD, "--seed", "1", "--max-actions", "60", "--frames", "5", "--out", str(out)]) == 0
    frames = frames_of(out)
    assert len(frames) == 5 and len({frame.shape for frame in frames}) == 1
    _, outcome = record(WORLD, 1, 60, Settings(), 5, 1)
    assert outcome["actions"] == run_gym(WORLD, seed=1, max_actions=60, goal="(Reward, >, 0)").agent.counters.actions


def test_a_caption_of_two_lines_gets_a_strip_of_two_lines():
    image = np.zeros((10, 40, 3), dtype=np.uint8)
    assert panel(image, "one", 2).shape[0] + 22 == panel(image, "one\ntwo", 2).shape[0]


def test_a_world_that_is_not_minigrid_or_miniworld_is_refused(tmp_path, capsys):
    out = tmp_path / "life.gif"
    with pytest.raises(SystemExit) as stop:
        main(["--world", "box", "--out", str(out)])
    assert stop.value.code == 2
    assert "minigrid:ENV_ID or miniworld:ENV_ID" in capsys.readouterr().err and not out.exists()
