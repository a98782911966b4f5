"""Recording a run: panels collected frame by frame, written as one animated GIF."""

import cv2
import numpy as np
import pytest

from sbl_engine.environment import Environment
from sbl_engine.robot import PanelRecorder, RecordingEnvironment, RobotEnvironment

ACTIONS = ["LEFT", "FORWARD", "FORWARD", "RIGHT", "BACKWARD"]


def gif_frame_count(data: bytes) -> int:
    """Image descriptors (0x2C after a frame's graphic control extension) in a GIF from OpenCV."""
    return data.count(b"\x21\xf9\x04")


def test_a_recorded_run_writes_a_gif_with_one_frame_a_step(tmp_path):
    env = RecordingEnvironment(RobotEnvironment("box", seed=3), PanelRecorder(frame_ms=120))
    for action in ACTIONS:
        env.perform(action)
    assert len(env.recorder) == len(ACTIONS) + 1
    assert {frame.shape for frame in env.recorder.frames} == {(258, 888, 3)}
    path = tmp_path / "run.gif"
    env.save(path)
    data = path.read_bytes()
    assert data[:6] == b"GIF89a" and data[-1:] == b"\x3b"
    assert gif_frame_count(data) == len(ACTIONS) + 1
    ok, animation = cv2.imreadanimation(str(path))
    assert ok and len(animation.frames) == len(ACTIONS) + 1 and list(animation.durations) == [120] * 6
    assert [p.name for p in tmp_path.iterdir()] == ["run.gif"]


def test_recording_does_not_change_what_the_learner_sees():
    plain, recorded = RobotEnvironment("box", seed=8), RecordingEnvironment(RobotEnvironment("box", seed=8))
    assert isinstance(recorded, Environment) and recorded.actions == plain.actions
    assert len(recorded.recorder) == 1 and recorded.perceptor.memory == ()
    for action in ACTIONS:
        plain.perform(action)
        recorded.perform(action)
        assert recorded.observe() == plain.observe()
    assert recorded.pose == plain.pose and recorded.goal_names == plain.goal_names
    assert [p.name for p in recorded.perceptor.memory] == [p.name for p in plain.perceptor.memory]


def test_frames_follow_the_robot_and_carry_a_caption():
    env = RecordingEnvironment(RobotEnvironment("box", seed=1, pose=(24.0, 24.0, 90.0)))
    env.perform("LEFT")
    start, turned = env.recorder.frames
    assert not np.array_equal(start[:240], turned[:240])
    assert not np.array_equal(start[240:], turned[240:]) and (start[240:] < 128).any()


def test_every_and_max_frames_bound_the_recording():
    recorder = PanelRecorder(every=2, max_frames=2)
    env = RecordingEnvironment(RobotEnvironment("box", seed=0), recorder)
    for action in ACTIONS:
        env.perform(action)
    assert len(recorder) == 2 and recorder.dropped == 1
    with pytest.raises(ValueError):
        PanelRecorder(every=0)


def test_an_empty_recording_cannot_be_saved_and_a_failed_write_leaves_no_file(tmp_path):
    with pytest.raises(ValueError, match="at least one frame"):
        PanelRecorder().save(tmp_path / "empty.gif")
    env = RecordingEnvironment(RobotEnvironment("box", seed=0))
    with pytest.raises(OSError):
        env.save(tmp_path / "missing" / "run.gif")
    assert list(tmp_path.iterdir()) == []
