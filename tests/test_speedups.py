"""The speed-ups found by profiling ``sbl demo`` change no result.

``Camera.render`` gathers colours with ``np.take`` and builds the surface index
by masked assignment, and ``cast_rays`` divides float32 scalars without a
float64 detour. These are the plain formulas they replaced, kept here as the
reference: every image and every hit must be bit for bit the same, or learned
models and experiment results would shift. ``check_name`` remembers the names
it has found valid; it must still accept and refuse exactly what the plain
check does, the first time and every time after.
"""

import math
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_engine.robot import Camera, Pose, load_world
from sbl_engine.robot.geometry import BoxBounds, RayHits, cast_rays, sensor_origin
from sbl_rules import ModelError
from sbl_rules.ast import check_name

WORLD = load_world("box")
CAMERA = Camera(WORLD)


def plain_cast_rays(box: BoxBounds, origin: tuple[float, float], dx: np.ndarray, dy: np.ndarray) -> RayHits:
    ox, oy = origin
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        tx = np.where(dx > 0, box.width - ox, -ox).astype(dx.dtype) / dx
        ty = np.where(dy > 0, box.depth - oy, -oy).astype(dy.dtype) / dy
    tx[~(tx >= 0)] = np.inf
    ty[~(ty >= 0)] = np.inf
    vertical = tx < ty
    distance = np.where(vertical, tx, ty)
    wall = np.where(vertical, np.where(dx > 0, 1, 3), np.where(dy > 0, 0, 2)).astype(np.int8)
    return RayHits(distance, wall)


def plain_render(camera: Camera, pose: Pose, brightness: float) -> np.ndarray:
    heading = math.radians(pose.heading)
    cos_h, sin_h = np.float32(math.cos(heading)), np.float32(math.sin(heading))
    dx = camera._forward * cos_h + camera._right * sin_h
    dy = camera._forward * sin_h - camera._right * cos_h
    hits = plain_cast_rays(camera._box, sensor_origin(pose, camera._radius), dx, dy)
    on_floor = camera._to_floor < hits.distance
    above = camera._lens_height + hits.distance * camera._up > camera._wall_height
    surface = np.where(on_floor, 4, np.where(above, 5, hits.wall)).astype(np.intp)
    reach = np.where(on_floor, camera._to_floor, hits.distance) * camera._ground
    light = camera._shade[surface] * (np.float32(brightness) / (np.float32(1.0) + np.float32(camera._falloff) * reach))
    light[surface == 5] = 1.0
    pixels = camera._palette[surface] * light[:, None]
    return np.clip(pixels, 0, 255).astype(np.uint8).reshape(camera.height, camera.width, 3)


poses = st.builds(
    Pose,
    st.floats(WORLD.robot.radius, WORLD.box.width - WORLD.robot.radius),
    st.floats(WORLD.robot.radius, WORLD.box.depth - WORLD.robot.radius),
    st.floats(0.0, 360.0),
)


@settings(max_examples=25, deadline=None)
@given(poses, st.floats(0.5, 1.5))
def test_render_is_the_plain_formula_bit_for_bit(pose, brightness):
    assert np.array_equal(CAMERA.render(pose, brightness), plain_render(CAMERA, pose, brightness))


def test_render_at_axis_headings_and_corners_is_the_plain_formula():
    r = WORLD.robot.radius
    for x, y in ((r, r), (WORLD.box.width - r, WORLD.box.depth - r), (WORLD.box.width / 2, WORLD.box.depth / 2)):
        for heading in (0.0, 45.0, 90.0, 180.0, 270.0):
            pose = Pose(x, y, heading)
            assert np.array_equal(CAMERA.render(pose), plain_render(CAMERA, pose, 1.0))


@settings(max_examples=60, deadline=None)
@given(
    st.floats(0.0, 48.0),
    st.floats(0.0, 48.0),
    st.lists(st.floats(-1.0, 1.0), min_size=1, max_size=20),
    st.lists(st.floats(-1.0, 1.0), min_size=1, max_size=20),
    st.sampled_from((np.float32, np.float64)),
)
def test_cast_rays_is_the_plain_formula_bit_for_bit(ox, oy, xs, ys, dtype):
    n = min(len(xs), len(ys))
    dx, dy = np.array(xs[:n], dtype=dtype), np.array(ys[:n], dtype=dtype)
    box = BoxBounds(48.0, 48.0)
    fast, plain = cast_rays(box, (ox, oy), dx, dy), plain_cast_rays(box, (ox, oy), dx, dy)
    assert fast.distance.dtype == plain.distance.dtype and fast.wall.dtype == plain.wall.dtype == np.int8
    assert np.array_equal(fast.distance, plain.distance) and np.array_equal(fast.wall, plain.wall)


def plain_name_is_valid(name: object) -> bool:
    return (
        isinstance(name, str)
        and re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", name) is not None
        and name.upper() not in {"AND", "OR", "NOT", "TRUE", "FALSE", "RULE", "ABSTRACT"}
    )


names = st.one_of(
    st.from_regex(r"[A-Za-z_][A-Za-z0-9_]{0,8}", fullmatch=True),
    st.sampled_from(["and", "Not", "TRUE", "rule", "Abstract", "9lives", "", "Red Wall", "x\n"]),
    st.text(max_size=6),
)


@settings(max_examples=300, deadline=None)
@given(names)
def test_check_name_accepts_and_refuses_as_the_plain_check_every_time(name):
    for _ in range(2):
        if plain_name_is_valid(name):
            assert check_name(name) is name
        else:
            with pytest.raises(ModelError):
                check_name(name)


@pytest.mark.parametrize("name", [None, 3, b"RedWall", ["RedWall"], ("RedWall",)])
def test_check_name_refuses_what_is_not_text_even_after_the_text_is_known(name):
    check_name("RedWall")
    with pytest.raises(ModelError):
        check_name(name)
