"""The perceptor: walls and floor found without names, labels kept, features that move as they should."""

import numpy as np

from sbl_engine.robot import Camera, Perceptor, Pose, RobotEnvironment, load_world
from sbl_engine.robot.perceptor import colour_alias

WORLD = load_world("box")
CAMERA = Camera(WORLD)
QUIET = WORLD.model_copy(
    update={"noise": WORLD.noise.model_copy(update={"actuation": type(WORLD.noise.actuation)(), "image": 0.0})}
)


def sight(perceptor: Perceptor, pose: Pose):
    return perceptor.perceive(CAMERA.render(pose)).features


def test_the_perceptor_finds_four_walls_and_the_floor():
    perceptor = Perceptor(WORLD.perceptor)
    for heading in (90.0, 0.0, 270.0, 180.0, 45.0):
        features = sight(perceptor, Pose(24.0, 24.0, heading))
        assert len(features) == (3 if heading == 45.0 else 2)
    names = [p.name for p in perceptor.memory]
    assert names == ["OBJ1", "OBJ2", "OBJ3", "OBJ4", "OBJ5"]
    assert sorted(p.alias for p in perceptor.memory) == ["blue", "green", "red", "white", "yellow"]


def test_labels_follow_order_of_first_sight_and_are_matched_afterwards():
    perceptor = Perceptor(WORLD.perceptor)
    facing_red = sight(perceptor, Pose(24.0, 24.0, 90.0))
    facing_blue = sight(perceptor, Pose(24.0, 24.0, 0.0))
    again_red = sight(perceptor, Pose(20.0, 30.0, 95.0))
    red = max(facing_red, key=lambda n: facing_red[n].size if facing_red[n].y < 120 else 0)
    assert red == "OBJ1" and perceptor.alias(red) == "red"
    assert set(facing_blue) == {"OBJ2", "OBJ3"} and perceptor.alias("OBJ3") == "blue"
    assert set(again_red) == {"OBJ1", "OBJ2"} and len(perceptor.memory) == 3


def test_a_new_perceptor_names_the_same_wall_by_what_it_saw_first():
    first, second = Perceptor(WORLD.perceptor), Perceptor(WORLD.perceptor)
    sight(first, Pose(24.0, 24.0, 90.0))
    sight(second, Pose(24.0, 24.0, 0.0))
    assert first.alias("OBJ1") == "red" and second.alias("OBJ1") != "red"


def test_sizes_and_centroids_are_quantised_integers():
    perceptor = Perceptor(WORLD.perceptor)
    for state in sight(perceptor, Pose(13.0, 31.0, 77.0)).values():
        assert all(isinstance(v, int) for v in state)
        assert state.size % WORLD.perceptor.size_quantum == 0
        assert 0 <= state.x < 320 and 0 <= state.y < 240


def test_segmentation_labels_every_pixel_of_a_plain_view():
    perceptor = Perceptor(WORLD.perceptor)
    segmentation = perceptor.segment(CAMERA.render(Pose(24.0, 24.0, 90.0)))
    assert segmentation.labels.shape == (240, 320)
    assert (segmentation.labels >= 0).mean() > 0.99
    assert sum(s.size for s in segmentation.features.values()) == 320 * 240


def test_forward_makes_the_wall_ahead_bigger_and_backward_smaller():
    env = RobotEnvironment(QUIET, seed=0, pose=(24.0, 20.0, 90.0))
    before = env.observe()
    wall = next(n for n, s in before.features.items() if s.y < 120)
    env.perform("FORWARD")
    nearer = env.observe()
    assert nearer.feature(wall).size > before.feature(wall).size
    env.perform("BACKWARD")
    env.perform("BACKWARD")
    assert env.observe().feature(wall).size < before.feature(wall).size


def test_turning_moves_the_centroids_sideways():
    env = RobotEnvironment(QUIET, seed=0, pose=(30.0, 30.0, 45.0))
    before = env.observe()
    env.perform("LEFT")
    after_left = env.observe()
    shared = [n for n in before.features if n in after_left.features and before.feature(n).y < 120]
    assert shared and all(after_left.feature(n).x > before.feature(n).x for n in shared)
    env.perform("RIGHT")
    env.perform("RIGHT")
    after_right = env.observe()
    shared = [n for n in before.features if n in after_right.features and before.feature(n).y < 120]
    assert shared and all(after_right.feature(n).x < before.feature(n).x for n in shared)


def test_a_mirrored_image_mirrors_the_centroids():
    mirrored = QUIET.model_copy(update={"noise": QUIET.noise.model_copy(update={"mirrored_image": True})})
    plain_env = RobotEnvironment(QUIET, seed=0, pose=(37.0, 37.0, 45.0))
    mirror_env = RobotEnvironment(mirrored, seed=0, pose=(37.0, 37.0, 45.0))
    plain, flipped = plain_env.observe(), mirror_env.observe()
    by_alias = lambda env, obs: {env.perceptor.alias(n): s for n, s in obs.features.items()}  # noqa: E731
    left, right = by_alias(plain_env, plain), by_alias(mirror_env, flipped)
    assert set(left) == set(right) == {"red", "blue", "white"}
    for alias in left:
        assert abs(left[alias].x - (319 - right[alias].x)) <= 2 and abs(left[alias].size - right[alias].size) <= 64
    assert left["red"].x < 160 < right["red"].x


def test_noise_does_not_change_the_features_found():
    noisy = WORLD.model_copy(update={"noise": WORLD.noise.model_copy(update={"image": 4.0})})
    clean, grainy = Perceptor(WORLD.perceptor), Perceptor(WORLD.perceptor)
    rng = np.random.default_rng(0)
    for pose in (Pose(24.0, 24.0, 90.0), Pose(37.0, 11.0, 315.0), Pose(8.0, 30.0, 200.0)):
        image = CAMERA.render(pose)
        grain = np.clip(image + rng.normal(0, noisy.noise.image, image.shape), 0, 255).astype(np.uint8)
        a, b = clean.perceive(image).features, grainy.perceive(grain).features
        assert set(a) == set(b)
        for name in a:
            assert abs(a[name].size - b[name].size) <= 0.02 * a[name].size + 64


def test_colour_aliases_name_the_usual_colours():
    samples = [(200, 20, 20), (20, 40, 200), (30, 150, 40), (220, 210, 40), (240, 240, 240)]
    assert [colour_alias(c) for c in samples] == ["red", "blue", "green", "yellow", "white"]
