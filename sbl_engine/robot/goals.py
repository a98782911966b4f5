"""Goal scenes: when does what the robot sees count as the scene it was asked to seek?

A goal scene is the observation perceived at the scene's pose (section V:
"the robot will move itself ... so that it will end at the position where its
camera will see the goal scene"). The current observation *sees* a goal when

* the same visual features are present, no more and no fewer;
* each feature's size is within ``size`` (a fraction) of its size in the goal,
  and its centroid within ``position`` pixels of the goal's, in x and in y;
* each scalar sensor of the goal reads within ``sensor`` counts of the goal's reading.

The scene itself is perceived by :func:`perceive_goal`, noise-free at the
pose :func:`goal_pose` looks up, through the perceptor that perceives the
current observations, so that both name the same colours alike. The SBL
robot (:meth:`~sbl_engine.robot.adapter.RobotEnvironment.goal_observation`)
and the Gymnasium environment's goal mode
(:class:`~sbl_engine.robot.gym_env.BoxWorldEnv`) both go through these.

The tolerances trade the size of the region that sees a goal against the
chance that a random pose does. With ``box``'s (70 %, 48 px, 20 counts, i.e.
2 inches), every heading within 15 degrees of a corner goal's still sees it,
as do two thirds of the poses within 15 degrees and 3 inches either way,
while 1.1-1.7 % of random poses see a given corner (1000 poses measured;
``tests/test_robot_goals.py`` asserts under 5 % over 200). The size
tolerance is loose because it is the joint test of every feature's size and
place that makes a scene specific.

>>> from sbl_rules import Observation
>>> goal = Observation({"OBJ1": (28720, 76, 90), "OBJ3": (28704, 243, 90)}, {"Range": 100})
>>> sees_goal(Observation({"OBJ1": (36000, 110, 92), "OBJ3": (20000, 270, 90)}, {"Range": 90}), goal, GoalTolerance())
True
>>> sees_goal(Observation({"OBJ1": (28720, 76, 90)}, {"Range": 100}), goal, GoalTolerance())
False
"""

from __future__ import annotations

from sbl_rules import Observation

from .errors import RobotError
from .geometry import Pose
from .perceptor import Perceptor, perceive_frame
from .simulator import Simulator
from .worldfile import GoalTolerance, WorldFile

__all__ = ["GoalTolerance", "goal_pose", "perceive_goal", "sees_goal"]


def sees_goal(current: Observation, goal: Observation, tolerance: GoalTolerance) -> bool:
    """Whether ``current`` counts as seeing the goal scene ``goal`` (see the module docstring)."""
    if set(current.features) != set(goal.features):
        return False
    for name, wanted in goal.features.items():
        seen = current.features[name]
        if abs(seen.size - wanted.size) > tolerance.size * wanted.size:
            return False
        if abs(seen.x - wanted.x) > tolerance.position or abs(seen.y - wanted.y) > tolerance.position:
            return False
    for name, reading in goal.sensors.items():
        seen_reading = current.sensor(name)
        if seen_reading is None or abs(seen_reading - reading) > tolerance.sensor:
            return False
    return True


def goal_pose(world: WorldFile, name: str) -> Pose:
    """The pose of ``world``'s goal scene ``name``.

    Raises:
        RobotError: the world has no such goal; the message names the ones it has.
    """
    try:
        spec = world.goals[name]
    except KeyError:
        known = ", ".join(world.goals) or "none"
        raise RobotError(f"world {world.name}: no goal scene {name!r} (known: {known})") from None
    return Pose(spec.x, spec.y, spec.heading)


def perceive_goal(simulator: Simulator, perceptor: Perceptor, pose: Pose) -> Observation:
    """The goal scene at ``pose``: the clean image and range reading there, perceived through ``perceptor``.

    Nothing is drawn from the simulator's random streams, so perceiving a
    goal never changes what the robot goes on to see; the perceptor may
    learn labels from an unfamiliar scene.
    """
    image = simulator.camera_image(pose, noisy=False)
    return perceive_frame(perceptor, image, simulator.range_reading(pose, noisy=False))
