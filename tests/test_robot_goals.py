"""Goal scenes: the goal pose sees its scene, random poses almost never do."""

from hypothesis import given, settings

from sbl_engine.robot import RobotEnvironment, sees_goal
from sbl_engine.robot.worldfile import GoalTolerance
from sbl_rules import Observation
from sbl_rules.strategies import observations

TOLERANCE = GoalTolerance()
RANDOM_POSES = 200


@settings(max_examples=60, deadline=None)
@given(observations())
def test_every_scene_sees_itself(observation):
    assert sees_goal(observation, observation, TOLERANCE)


@settings(max_examples=60, deadline=None)
@given(observations(), observations())
def test_seeing_a_goal_needs_the_same_features(current, goal):
    if set(current.features) != set(goal.features):
        assert not sees_goal(current, goal, TOLERANCE)


def test_tolerances_bound_size_position_and_sensors():
    goal = Observation({"OBJ1": (10000, 100, 60)}, {"Range": 100})
    assert (TOLERANCE.size, TOLERANCE.position, TOLERANCE.sensor) == (0.7, 48.0, 20.0)
    assert sees_goal(Observation({"OBJ1": (16900, 148, 12)}, {"Range": 80}), goal, TOLERANCE)
    assert sees_goal(Observation({"OBJ1": (3000, 52, 108)}, {"Range": 100}), goal, TOLERANCE)
    assert not sees_goal(Observation({"OBJ1": (17100, 100, 60)}, {"Range": 100}), goal, TOLERANCE)
    assert not sees_goal(Observation({"OBJ1": (2900, 100, 60)}, {"Range": 100}), goal, TOLERANCE)
    assert not sees_goal(Observation({"OBJ1": (10000, 149, 60)}, {"Range": 100}), goal, TOLERANCE)
    assert not sees_goal(Observation({"OBJ1": (10000, 100, 11)}, {"Range": 100}), goal, TOLERANCE)
    assert not sees_goal(Observation({"OBJ1": (10000, 100, 60)}, {"Range": 79}), goal, TOLERANCE)
    assert not sees_goal(Observation({"OBJ1": (10000, 100, 60)}), goal, TOLERANCE)


def test_goal_scenes_show_their_two_walls_left_and_right():
    env = RobotEnvironment("box", seed=0)
    for name in env.goal_names:
        scene = env.goal_observation(name)
        walls = sorted((s.x, env.perceptor.alias(n)) for n, s in scene.features.items() if s.y < 120)
        assert [alias for _, alias in walls] == name.split("-")
        assert env.goal_observation(name) is scene


def test_the_goal_pose_sees_its_goal_and_random_poses_rarely_do():
    env = RobotEnvironment("box", seed=0)
    goals = {name: env.goal_observation(name) for name in env.goal_names}
    for name in goals:
        env.place(env.goal_pose(name))
        assert env.sees_goal(name)
        assert [other for other in goals if env.sees_goal(other)] == [name]
    hits = dict.fromkeys(goals, 0)
    for index in range(RANDOM_POSES):
        env.place_randomly(1000 + index)
        seen = env.observe()
        for name in goals:
            hits[name] += env.sees_goal(name, seen)
    assert all(count / RANDOM_POSES < 0.05 for count in hits.values()), hits


def test_headings_near_a_goal_still_see_it():
    env = RobotEnvironment("box", seed=0)
    for name in env.goal_names:
        goal = env.goal_pose(name)
        for turn in (-15.0, -10.0, -5.0, 5.0, 10.0, 15.0):
            env.place((goal.x, goal.y, goal.heading + turn))
            assert env.sees_goal(name), (name, turn)
        env.place((goal.x, goal.y, goal.heading + 40.0))
        assert not env.sees_goal(name)
