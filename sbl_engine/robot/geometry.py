"""Poses and rays in the box: the plane geometry shared by physics and sensors.

Lengths are inches, headings degrees counter-clockwise from ``+x``. The box is
the rectangle ``0 <= x <= width``, ``0 <= y <= depth``; its walls are indexed
in the order of :data:`WALLS`.

>>> hits = cast_rays(BoxBounds(48, 48), (24, 24), np.array([1.0]), np.array([0.0]))
>>> float(hits.distance[0]), WALLS[int(hits.wall[0])]
(24.0, 'east')
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

__all__ = ["WALLS", "BoxBounds", "Pose", "RayHits", "cast_rays", "sensor_origin"]

WALLS: tuple[str, ...] = ("north", "east", "south", "west")
"""Wall names by index, clockwise seen from above."""

WALL_NORMALS = np.array([(0.0, -1.0), (-1.0, 0.0), (0.0, 1.0), (1.0, 0.0)])
"""Each wall's unit normal, pointing into the box."""


class Pose(NamedTuple):
    """Where the robot is: centre ``x``, ``y`` (inches) and ``heading`` (degrees)."""

    x: float
    y: float
    heading: float

    def normalised(self) -> Pose:
        """The same pose with the heading in ``[0, 360)``."""
        return Pose(self.x, self.y, self.heading % 360.0)


class BoxBounds(NamedTuple):
    """The inside of the box, inches."""

    width: float
    depth: float


class RayHits(NamedTuple):
    """Where rays leave the box: distance along each ray (in units of its length) and wall index."""

    distance: np.ndarray
    wall: np.ndarray


def sensor_origin(pose: Pose, radius: float) -> tuple[float, float]:
    """The point on the robot's front edge where camera and range sensor sit."""
    angle = math.radians(pose.heading)
    return pose.x + radius * math.cos(angle), pose.y + radius * math.sin(angle)


def cast_rays(box: BoxBounds, origin: tuple[float, float], dx: np.ndarray, dy: np.ndarray) -> RayHits:
    """Cast rays from ``origin`` (inside the box) along ``(dx, dy)`` to the walls, vectorised.

    The box is convex, so the first wall a ray meets is where it leaves the
    box: the nearer of its crossings of ``x = 0 or width`` and ``y = 0 or
    depth``. A distance is in units of the ray's own length, so unnormalised
    directions give parameters, normalised ones give inches.
    """
    ox, oy = origin
    dx, dy = np.asarray(dx), np.asarray(dy)
    xs, ys = dx.dtype.type, dy.dtype.type
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        tx = np.where(dx > 0, xs(box.width - ox), xs(-ox)) / dx
        ty = np.where(dy > 0, ys(box.depth - oy), ys(-oy)) / dy
    tx[~(tx >= 0)] = np.inf
    ty[~(ty >= 0)] = np.inf
    vertical = tx < ty
    distance = np.where(vertical, tx, ty)
    east_west = np.where(dx > 0, np.int8(1), np.int8(3))
    wall = np.where(vertical, east_west, np.where(dy > 0, np.int8(0), np.int8(2)))
    return RayHits(distance, wall)
