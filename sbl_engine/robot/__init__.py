"""The simulated robot of the paper's section V: a box world behind a thin SBL adapter.

Layers, each over the one before: a world file (:mod:`.worldfile`); the
physics of the robot's body (:mod:`.physics`, pymunk); its camera
(:mod:`.camera`) and range sensor (:mod:`.range_sensor`), joined with the
world's noise in :class:`Simulator`; the perceptor (:mod:`.perceptor`,
OpenCV); the goal scenes (:mod:`.goals`); the Gymnasium environment
(:class:`BoxWorldEnv`, id ``sbl/BoxWorld-v0``, registered on import), goal-free
or rewarding one goal scene as the perceptor sees it; and the SBL environment
the learner uses (:class:`RobotEnvironment`), which :class:`RecordingEnvironment` wraps to
record a run as an animated GIF (:mod:`.recording`). The engine core never
imports this package.

Importing it registers :data:`ENV_ID` with Gymnasium (1.x reads no plugin
entry points); ``gymnasium.make("sbl_engine.robot:sbl/BoxWorld-v0")`` imports
it on demand.
"""

from .adapter import RobotEnvironment
from .camera import Camera
from .errors import RobotError
from .geometry import Pose
from .goals import goal_pose, perceive_goal, sees_goal
from .gym_env import ENV_ID, BoxWorldEnv, register_envs
from .perceptor import RANGE_SENSOR, Perceptor, perceive_frame
from .range_sensor import RangeSensor
from .recording import PanelRecorder, RecordingEnvironment
from .simulator import Simulator
from .worldfile import WorldFile, load_world, parse_world, world_json_schema, world_names

__all__ = [
    "ENV_ID",
    "RANGE_SENSOR",
    "BoxWorldEnv",
    "Camera",
    "PanelRecorder",
    "Perceptor",
    "Pose",
    "RangeSensor",
    "RecordingEnvironment",
    "RobotEnvironment",
    "RobotError",
    "Simulator",
    "WorldFile",
    "goal_pose",
    "load_world",
    "parse_world",
    "perceive_frame",
    "perceive_goal",
    "register_envs",
    "sees_goal",
    "world_json_schema",
    "world_names",
]

register_envs()
