"""The camera and the range sensor: deterministic pictures, the floor lost near a wall, ranges."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_engine.robot import Camera, Pose, RangeSensor, Simulator, load_world

WORLD = load_world("box")
CAMERA = Camera(WORLD)
FLOOR = np.array(WORLD.floor)


def floor_rows(image: np.ndarray) -> int:
    """How many bottom rows of the centre column look like the white floor."""
    column = image[:, 160].astype(int)
    whitish = (column.min(axis=1) > 120) & (column.max(axis=1) - column.min(axis=1) < 20)
    return int(whitish.sum())


def test_rendering_is_deterministic_and_sized_by_the_world():
    pose = Pose(17.0, 29.0, 123.0)
    first, second = CAMERA.render(pose), CAMERA.render(pose)
    assert first.shape == (240, 320, 3) and first.dtype == np.uint8
    assert np.array_equal(first, second)
    noisy_a, noisy_b = Simulator(WORLD, seed=4, pose=pose), Simulator(WORLD, seed=4, pose=pose)
    assert np.array_equal(noisy_a.camera_image(), noisy_b.camera_image())
    assert not np.array_equal(noisy_a.camera_image(), first)


def test_the_camera_sees_the_wall_it_faces_above_the_floor():
    image = CAMERA.render(Pose(24.0, 24.0, 90.0))
    top, bottom = image[5, 160].astype(int), image[235, 160].astype(int)
    assert top[0] > 2 * top[1] and top[0] > 2 * top[2]
    assert bottom.min() > 150


def test_the_floor_is_lost_about_six_inches_from_the_wall():
    assert 5.5 < CAMERA.floor_lost_at < 6.5
    lens_to_wall = lambda d: Pose(24.0, 48.0 - 3.0 - d, 90.0)  # noqa: E731
    assert floor_rows(CAMERA.render(lens_to_wall(6.5))) > 0
    assert floor_rows(CAMERA.render(lens_to_wall(5.5))) == 0
    assert floor_rows(CAMERA.render(lens_to_wall(20.0))) > floor_rows(CAMERA.render(lens_to_wall(8.0)))


def test_walls_are_shaded_but_keep_their_hue():
    image = CAMERA.render(Pose(24.0, 24.0, 90.0)).astype(int)
    row = image[40]
    assert row.std(axis=0).max() < 10
    assert (row[:, 0] > row[:, 1] + 50).all()


def test_the_range_sensor_reads_its_maximum_far_from_walls_and_little_near_one():
    sensor = RangeSensor(WORLD)
    assert sensor.max_reading == 100
    assert sensor.read(Pose(24.0, 24.0, 0.0)) == 100
    assert sensor.read(Pose(24.0, 40.0, 90.0)) == 50
    assert sensor.read(Pose(24.0, 44.9, 90.0)) <= 1
    assert sensor.read(Pose(24.0, 40.0, 270.0)) == 100


@settings(max_examples=40, deadline=None)
@given(st.floats(3.01, 44.99), st.floats(3.01, 44.99), st.floats(0, 360))
def test_range_readings_are_capped_counts_of_the_true_distance(x, y, heading):
    sensor = RangeSensor(WORLD)
    pose = Pose(x, y, heading)
    reading = sensor.read(pose)
    assert isinstance(reading, int) and 0 <= reading <= 100
    assert abs(reading * 0.1 - min(sensor.distance(pose), 10.0)) <= 0.05 + 1e-9


def test_mirrored_image_is_the_image_flipped_left_to_right():
    mirrored = WORLD.model_copy(update={"noise": WORLD.noise.model_copy(update={"mirrored_image": True, "image": 0.0})})
    plain = WORLD.model_copy(update={"noise": WORLD.noise.model_copy(update={"image": 0.0})})
    pose = Pose(30.0, 20.0, 60.0)
    straight = Simulator(plain, seed=1, pose=pose).camera_image()
    flipped = Simulator(mirrored, seed=1, pose=pose).camera_image()
    assert np.array_equal(flipped, straight[:, ::-1])
    assert not np.array_equal(flipped, straight)


def test_lighting_change_scales_brightness():
    lit = WORLD.model_copy(update={"noise": WORLD.noise.model_copy(update={"lighting": 0.3, "image": 0.0})})
    sim = Simulator(lit, seed=2, pose=Pose(24.0, 24.0, 90.0))
    means = {round(float(sim.camera_image().mean()), 1) for _ in range(5)}
    assert len(means) > 1
