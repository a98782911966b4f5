"""Recording a run as an animated GIF of the panels ``sbl world show`` draws.

A :class:`PanelRecorder` collects, frame by frame, the top-down view, the
camera image and its segmentation (:func:`~sbl_engine.robot.show.render_panels`)
of a :class:`~sbl_engine.robot.adapter.RobotEnvironment`, each with a caption
line (step and action), and writes them as one looping GIF, atomically. A
:class:`RecordingEnvironment` wraps the environment so that a learning run
records itself: hand it to the learner in place of the robot, and every
action adds a frame. Recording never changes what the learner sees: a frame
segments the latest camera image with a copy of the robot's perceptor, so it
shows the robot's own labels without teaching the robot anything.

>>> env = RecordingEnvironment(RobotEnvironment("box", seed=0), PanelRecorder(every=1))
>>> env.perform("LEFT"); env.perform("FORWARD")
>>> len(env.recorder), env.recorder.frames[0].shape
(3, (258, 888, 3))
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import cv2
import numpy as np

from sbl_rules import Observation

from .adapter import RANGE_SENSOR, RobotEnvironment
from .show import render_panels, save_gif

__all__ = ["PanelRecorder", "RecordingEnvironment"]

_CAPTION = 18


class PanelRecorder:
    """Frames of panels, collected one :meth:`capture` at a time, saved as a GIF.

    Args:
        frame_ms: how long each frame shows in the GIF, milliseconds.
        every: keep one capture in ``every`` (the first always), to shorten long runs.
        max_frames: the most frames kept; later captures are counted in
            :attr:`dropped` but not kept, so memory stays bounded (a frame is
            about 0.7 MB at 320x240).
    """

    def __init__(self, *, frame_ms: int = 250, every: int = 1, max_frames: int = 300) -> None:
        if frame_ms <= 0 or every <= 0 or max_frames <= 0:
            raise ValueError("frame_ms, every and max_frames must be positive")
        self.frame_ms = frame_ms
        self.every = every
        self.max_frames = max_frames
        self.dropped = 0
        """Captures not kept because :attr:`max_frames` was reached."""
        self._frames: list[np.ndarray] = []
        self._captures = 0

    @property
    def frames(self) -> tuple[np.ndarray, ...]:
        """The frames kept so far, RGB ``uint8``, all of one size."""
        return tuple(self._frames)

    def __len__(self) -> int:
        return len(self._frames)

    def capture(self, env: RobotEnvironment, caption: str = "") -> bool:
        """Draw the panels of ``env``'s latest frame (with ``caption`` below); whether a frame was kept."""
        index, self._captures = self._captures, self._captures + 1
        if index % self.every:
            return False
        if len(self._frames) >= self.max_frames:
            self.dropped += 1
            return False
        image, sensors = env.env.last_observation["image"], {RANGE_SENSOR: env.env.last_reading}
        panels = render_panels(env.world, env.pose, env.perceptor.copy(), image, sensors)
        self._frames.append(_captioned(panels, caption))
        return True

    def save(self, path: str | Path) -> None:
        """Write the frames to ``path`` as a looping animated GIF, atomically.

        Raises:
            ValueError: no frame was captured.
            OSError: the file could not be written; an old file is unchanged.
        """
        save_gif(path, self._frames, self.frame_ms)


def _captioned(panels: np.ndarray, caption: str) -> np.ndarray:
    strip = np.full((_CAPTION, panels.shape[1], 3), 255, np.uint8)
    cv2.putText(strip, caption, (4, _CAPTION - 5), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (20, 20, 20), 1, cv2.LINE_AA)
    return np.concatenate([panels, strip], axis=0)


class RecordingEnvironment:
    """A :class:`RobotEnvironment` that records a frame at the start and after every action.

    It offers the learner the same ``actions``, ``observe()`` and
    ``perform(action)``; every other attribute (``pose``, the goal helpers,
    ...) is the wrapped environment's.

    Args:
        env: the robot to record.
        recorder: where the frames go (a new :class:`PanelRecorder` when ``None``).
    """

    def __init__(self, env: RobotEnvironment, recorder: PanelRecorder | None = None) -> None:
        self.inner = env
        self.recorder = recorder if recorder is not None else PanelRecorder()
        self._steps = 0
        self.recorder.capture(env, "start")

    def __getattr__(self, name: str) -> Any:
        return getattr(self.inner, name)

    @property
    def actions(self) -> tuple[str, ...]:
        """The wrapped robot's action labels."""
        return self.inner.actions

    def observe(self) -> Observation:
        """The wrapped robot's current observation."""
        return self.inner.observe()

    def perform(self, action: str) -> None:
        """Perform ``action`` on the wrapped robot, then capture a frame."""
        self.inner.perform(action)
        self._steps += 1
        self.recorder.capture(self.inner, f"step {self._steps}: {action}")

    def save(self, path: str | Path) -> None:
        """Write the recording to ``path`` as an animated GIF, atomically."""
        self.recorder.save(path)
