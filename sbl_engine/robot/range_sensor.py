"""The range sensor: distance to the first wall straight ahead, capped at its maximum.

It sits beside the camera on the robot's front edge and looks along the
heading. The reading is a count of ``resolution`` inches (0.1 in ``box``), an
integer, so equal distances read equal; far from any wall it reads its
maximum (100 counts, 10 inches, in ``box``).

>>> from sbl_engine.robot.worldfile import load_world
>>> sensor = RangeSensor(load_world("box"))
>>> sensor.read(Pose(24.0, 24.0, 90.0)), sensor.read(Pose(24.0, 40.0, 90.0))
(100, 50)
"""

from __future__ import annotations

import math

import numpy as np

from .geometry import BoxBounds, Pose, cast_rays, sensor_origin
from .worldfile import WorldFile

__all__ = ["RangeSensor"]


class RangeSensor:
    """Reads the distance ahead from a pose.

    Args:
        world: the world whose box, robot and range sensor to use.
    """

    def __init__(self, world: WorldFile) -> None:
        self._box = BoxBounds(world.box.width, world.box.depth)
        self._radius = world.robot.radius
        self.max_range = world.range_sensor.max_range
        """The largest distance the sensor reports, inches."""
        self.resolution = world.range_sensor.resolution
        """Inches per count."""
        self.max_reading = round(self.max_range / self.resolution)
        """The reading far from every wall, counts."""

    def distance(self, pose: Pose) -> float:
        """The true distance from the sensor to the wall ahead, inches, uncapped."""
        heading = math.radians(pose.heading)
        direction = np.array([math.cos(heading)]), np.array([math.sin(heading)])
        hits = cast_rays(self._box, sensor_origin(pose, self._radius), *direction)
        return float(hits.distance[0])

    def read(self, pose: Pose, noise: float = 0.0) -> int:
        """The reading at ``pose`` in counts, with ``noise`` inches added to the distance first."""
        distance = min(max(self.distance(pose) + noise, 0.0), self.max_range)
        return round(distance / self.resolution)
