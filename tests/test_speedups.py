"""The speed-ups found by profiling ``sbl demo`` change no result.

``Camera.render`` gathers colours with ``np.take`` and builds the surface index
by masked assignment, and ``cast_rays`` divides float32 scalars without a
float64 detour. These are the plain formulas they replaced, kept here as the
reference: every image and every hit must be bit for bit the same, or learned
models and experiment results would shift. ``check_name`` remembers the names
it has found valid; it must still accept and refuse exactly what the plain
check does, the first time and every time after. The planner's forecasts
compile each prediction atom's effect and check once per search and make
observations from parts already checked; they must forecast what the plain
formulas did. The nearest remembered instance is found without re-reading each
instance and skips those whose features differ more than the nearest so far;
it must be the instance a plain scan of every one finds, ties to the most recent,
and its distance the plain sum bit for bit.
"""

import math
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_engine.planning import prediction
from sbl_engine.planning.magnitudes import FEATURE_MISMATCH, NearestInstances, distance, state_distance
from sbl_engine.robot import Camera, Pose, load_world
from sbl_engine.robot.geometry import BoxBounds, RayHits, cast_rays, sensor_origin
from sbl_engine.semantics import attribute, is_present, prediction_holds
from sbl_rules import ModelError, Observation
from sbl_rules.ast import check_name
from sbl_rules.ops import Op
from sbl_rules.strategies import observations, predictions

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


# The planner's forecasts: compiled effects and checks, observations made without re-checking.


def plain_apply(atom, current, features, sensors, instance, appeared) -> None:
    """The forecast of one atom as the planner made it before its effects were compiled."""
    name, op = atom.feature, atom.op
    if op is Op.ABSENT:
        features.pop(name, None)
        sensors.pop(name, None)
        return
    if op is Op.PRESENT:
        if name not in features and name not in sensors:
            prediction._appear(name, features, sensors, instance)
            appeared.add(name)
        return
    if (name not in features and name not in sensors) or (name in sensors and op.family != "size"):
        return
    if atom.value is None:
        base = (
            attribute(name, op.family, current)
            if is_present(name, current)
            else prediction._get(name, op.family, features, sensors)
        )
        value = base + prediction._step(op.relation, prediction._delta(name, op.family, instance))
    else:
        value = prediction._target(op.relation, atom.value, prediction._seen_after(name, op.family, instance))
    if op.family == "size":
        value = max(0, value)
    if name in sensors:
        sensors[name] = value
    else:
        features[name][prediction._INDEX[op.family]] = value


def _parts(observation: Observation) -> tuple[dict, dict]:
    return {name: list(state) for name, state in observation.features.items()}, dict(observation.sensors)


@given(
    st.lists(predictions(), min_size=1, max_size=4),
    observations(),
    observations(),
    st.one_of(st.none(), st.tuples(observations(), observations())),
)
@settings(max_examples=300, deadline=None)
def test_compiled_effects_forecast_what_the_plain_formula_did(atoms, current, start, instance) -> None:
    plain_features, plain_sensors = _parts(start)
    features, sensors = _parts(start)
    plain_appeared: set[str] = set()
    appeared: set[str] = set()
    for atom in atoms:
        plain_apply(atom, current, plain_features, plain_sensors, instance, plain_appeared)
        prediction._effect(atom, instance)(current, features, sensors, appeared)
    assert (features, sensors, appeared) == (plain_features, plain_sensors, plain_appeared)


@given(predictions(), observations(), observations())
@settings(max_examples=300, deadline=None)
def test_compiled_checks_agree_with_prediction_holds(atom, before, after) -> None:
    assert prediction._check(atom)(before, after) == prediction_holds(atom, before, after)


@given(observations())
@settings(max_examples=200, deadline=None)
def test_an_observation_from_checked_parts_is_the_checked_observation(observation) -> None:
    made = Observation.from_checked(dict(reversed(observation.features.items())), dict(observation.sensors))
    assert made == observation
    assert hash(made) == hash(observation)
    assert list(made.features) == list(observation.features)
    assert repr(made) == repr(observation)


def plain_distance(first: Observation, second: Observation) -> float:
    total = 0.0
    for name, state in first.features.items():
        other = second.feature(name)
        total += FEATURE_MISMATCH if other is None else state_distance(state, other)
    total += FEATURE_MISMATCH * sum(1 for name in second.features if name not in first.features)
    for name, reading in first.sensors.items():
        other_reading = second.sensor(name)
        total += FEATURE_MISMATCH if other_reading is None else abs(reading - other_reading) / 50.0
    return total


def plain_nearest(instances: list, observation: Observation):
    best, best_distance = None, math.inf
    for index in range(len(instances) - 1, -1, -1):
        gap = plain_distance(observation, instances[index][0])
        if gap < best_distance:
            best, best_distance = (index, instances[index]), gap
    return best


@given(observations(), observations())
@settings(max_examples=300, deadline=None)
def test_distance_is_the_plain_sum_bit_for_bit(first, second) -> None:
    assert distance(first, second) == plain_distance(first, second)
    assert distance(first, second, bound=0.5) >= min(0.5, plain_distance(first, second))


@given(st.lists(st.tuples(observations(), observations()), min_size=1, max_size=12), observations())
@settings(max_examples=200, deadline=None)
def test_the_nearest_instance_is_the_one_a_plain_scan_finds(instances, state) -> None:
    memory = NearestInstances([(before, "A", after) for before, after in instances])
    assert memory.nearest("A", state) == plain_nearest(instances, state)
    assert memory.nearest("B", state) is None


@given(st.lists(st.integers(1, 4), max_size=5), st.integers(1, 8))
@settings(max_examples=200, deadline=None)
def test_the_cheapest_picks_are_the_smallest_sums_in_order(sizes, count) -> None:
    import itertools

    every = sorted(itertools.product(*(range(size) for size in sizes)), key=lambda pick: (sum(pick), pick))
    assert list(prediction._cheapest_picks(sizes, count)) == every[:count]
    assert prediction._cheapest_picks(sizes, count) == prediction._cheapest_picks(list(sizes), count)
