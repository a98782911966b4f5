"""The MiniWorld perceptor on synthetic camera frames, and the MiniWorld world without MiniWorld installed.

The frames are drawn here as MiniWorld draws a room: a smooth neutral ceiling, a smooth warm-grey wall,
a black-and-white checkerboard floor with noise, and a red box; MiniWorld itself is not needed.
"""

import doctest
import sys

import numpy as np
import pytest

import sbl_engine.gym.miniworld_view
from sbl_engine.gym import GymError, MiniWorldPerceptor, gym_world, is_gym_spec, miniworld_world
from sbl_engine.gym.miniworld_view import CLASSES, Thresholds
from sbl_rules import Observation

HEIGHT, WIDTH = 60, 80
CEILING_ROWS, FLOOR_ROW = 15, 40
CEILING_RGB, WALL_RGB = (108, 108, 108), (131, 128, 121)
PERCEPTOR = MiniWorldPerceptor()


def room(seed=0, tile=3, noise=6):
    """A frame of the room: ceiling above, wall between, a noisy checkerboard floor below ``FLOOR_ROW``."""
    rng = np.random.default_rng(seed)
    frame = np.empty((HEIGHT, WIDTH, 3), dtype=np.int16)
    frame[:CEILING_ROWS] = CEILING_RGB
    frame[CEILING_ROWS:FLOOR_ROW] = WALL_RGB
    rows, cols = np.indices((HEIGHT - FLOOR_ROW, WIDTH))
    checker = ((rows // tile + cols // tile) % 2).astype(bool)
    floor = np.where(checker[:, :, None], 225, 45)
    frame[FLOOR_ROW:] = floor
    frame[CEILING_ROWS:] += rng.integers(-noise, noise + 1, size=(HEIGHT - CEILING_ROWS, WIDTH, 1))
    return np.clip(frame, 0, 255).astype(np.uint8)


def with_box(frame, top, left, height, width, rgb=(220, 8, 8)):
    boxed = frame.copy()
    boxed[top : top + height, left : left + width] = rgb
    boxed[top : top + height // 2, left : left + width] = tuple(int(0.7 * c) for c in rgb)
    return boxed


def test_a_noisy_checkerboard_floor_is_one_feature_covering_it():
    features = PERCEPTOR.perceive(room()).features
    assert set(features) == {"Ceiling", "Wall", "Floor"}
    size, x, y = features["Floor"]
    floor_pixels = (HEIGHT - FLOOR_ROW) * WIDTH
    assert abs(size - floor_pixels) <= 0.05 * floor_pixels
    assert x == pytest.approx((WIDTH - 1) / 2, abs=1.5)
    assert y == pytest.approx((FLOOR_ROW + HEIGHT - 1) / 2, abs=1.5)


@pytest.mark.parametrize("tile", [1, 2, 3, 4, 6])
def test_the_floor_stays_one_feature_whatever_the_size_of_its_tiles(tile):
    labels = PERCEPTOR.classify(room(seed=tile, tile=tile))
    floor = labels[FLOOR_ROW + 2 :] == CLASSES.index("Floor")
    assert floor.mean() > 0.9, "nearly every pixel of the checkerboard, black or white, is floor"


def test_the_wall_and_the_ceiling_are_told_apart_by_their_tint():
    features = PERCEPTOR.perceive(room()).features
    ceiling, wall = features["Ceiling"], features["Wall"]
    assert ceiling[2] < CEILING_ROWS < wall[2] < FLOOR_ROW
    assert abs(ceiling[0] - CEILING_ROWS * WIDTH) <= 0.1 * CEILING_ROWS * WIDTH
    assert abs(wall[0] - (FLOOR_ROW - CEILING_ROWS) * WIDTH) <= 0.1 * (FLOOR_ROW - CEILING_ROWS) * WIDTH


def test_a_red_box_on_the_floor_is_red_box_with_its_size_and_centroid():
    frame = with_box(room(), top=34, left=50, height=14, width=12)
    features = PERCEPTOR.perceive(frame).features
    assert features["RedBox"] == (14 * 12, 50 + 5.5, 34 + 6.5)
    assert set(features) == {"Ceiling", "Wall", "Floor", "RedBox"}
    labels = PERCEPTOR.classify(frame)
    beside = labels[42:48, 62:66]
    assert (beside == CLASSES.index("Floor")).all(), "the floor beside the box is floor, not wall"


def test_a_nearer_box_is_larger_and_a_box_to_the_left_has_the_smaller_x():
    far = PERCEPTOR.perceive(with_box(room(), 36, 40, 6, 6)).features["RedBox"]
    near = PERCEPTOR.perceive(with_box(room(), 34, 36, 16, 14)).features["RedBox"]
    left = PERCEPTOR.perceive(with_box(room(), 36, 5, 6, 6)).features["RedBox"]
    assert near[0] > far[0] and left[1] < far[1] and left[0] == far[0]


@pytest.mark.parametrize(
    ("rgb", "name"),
    [
        ((20, 200, 30), "GreenBox"),
        ((30, 40, 210), "BlueBox"),
        ((230, 220, 20), "YellowBox"),
        ((110, 40, 190), "PurpleBox"),
    ],
)
def test_each_saturated_colour_is_a_box_of_its_own_name(rgb, name):
    features = PERCEPTOR.perceive(with_box(room(), 20, 20, 10, 10, rgb=rgb)).features
    assert name in features and "RedBox" not in features


def test_specks_and_the_edge_between_two_smooth_surfaces_are_no_feature():
    frame = room()
    frame[5:7, 10:12] = (230, 0, 0)
    features = PERCEPTOR.perceive(frame).features
    assert "RedBox" not in features
    edge = PERCEPTOR.classify(frame)[CEILING_ROWS - 3 : CEILING_ROWS + 3]
    assert not (edge == CLASSES.index("Floor")).any(), "the ceiling's edge on the wall is no texture"


def test_the_same_frame_gives_the_same_features_and_every_percept_is_an_observation():
    for seed in range(4):
        frames = [room(seed), with_box(room(seed), 30, 10 + seed, 12, 12)]
        for frame in frames:
            first = PERCEPTOR.perceive(frame)
            assert MiniWorldPerceptor().perceive(frame.copy()) == first
            assert first.sensors == {}
            Observation(first.features, {"Reward": 0})


def test_a_frame_of_one_flat_wall_colour_is_one_wall_covering_it():
    features = PERCEPTOR.perceive(np.full((HEIGHT, WIDTH, 3), WALL_RGB, dtype=np.uint8)).features
    assert features == {"Wall": (HEIGHT * WIDTH, (WIDTH - 1) / 2, (HEIGHT - 1) / 2)}


@pytest.mark.parametrize(
    ("frame", "message"),
    [
        (np.zeros((60, 80)), "RGB frame of uint8"),
        (np.zeros((60, 80, 4), dtype=np.uint8), r"shape \(60, 80, 4\)"),
        (np.zeros((60, 80, 3), dtype=np.float32), "not float32"),
        ({"image": np.zeros((60, 80, 3))}, "RGB frame"),
    ],
)
def test_what_is_no_camera_frame_is_refused(frame, message):
    with pytest.raises(GymError, match=message):
        PERCEPTOR.perceive(frame)


@pytest.mark.parametrize(("kwargs", "message"), [({"window": 4}, "odd number"), ({"min_area": 0}, "at least one")])
def test_bad_thresholds_are_refused(kwargs, message):
    with pytest.raises(GymError, match=message):
        Thresholds(**kwargs)


def test_the_minimum_area_is_the_perceptors_own():
    frame = with_box(room(), 30, 30, 4, 4)
    assert "RedBox" in PERCEPTOR.perceive(frame).features
    assert "RedBox" not in MiniWorldPerceptor(Thresholds(min_area=20)).perceive(frame).features


def test_without_miniworld_the_error_names_the_world_and_the_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "miniworld", None)
    monkeypatch.setitem(sys.modules, "miniworld.miniworld", None)
    assert is_gym_spec("miniworld:MiniWorld-OneRoom-v0")
    expected = r"world miniworld:MiniWorld-OneRoom-v0 needs MiniWorld: pip install 'sbl\[miniworld\]'"
    with pytest.raises(GymError, match=expected):
        gym_world("miniworld:MiniWorld-OneRoom-v0")
    with pytest.raises(GymError, match=r"world miniworld:MiniWorld-Hallway-v0 needs MiniWorld"):
        miniworld_world("MiniWorld-Hallway-v0")


def test_sbl_learn_names_the_missing_extra_in_one_line(monkeypatch, capsys):
    from sbl_engine.cli import main

    monkeypatch.setitem(sys.modules, "miniworld", None)
    argv = ["learn", "--world", "miniworld:MiniWorld-OneRoom-v0", "--goal", "(Reward, >, 0)", "--max-actions", "5"]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err == "sbl learn: world miniworld:MiniWorld-OneRoom-v0 needs MiniWorld: pip install 'sbl[miniworld]'"


def test_the_example_in_the_docstring_holds():
    result = doctest.testmod(sbl_engine.gym.miniworld_view)
    assert result.attempted and not result.failed
