"""The robot's camera: a first-person RGB image of the box, ray cast with numpy.

The camera is a pinhole on the robot's front edge, ``height`` inches above
the floor, tilted down by ``pitch`` degrees. Because it is tilted, a column of
pixels is not one vertical plane of the world, so one ray is cast per pixel
(all at once, vectorised): each ray leaves the camera, and whichever it meets
first, the floor or a wall (below the wall's top), gives the pixel its colour;
above the walls is the background. The lowest row of pixels meets the floor
at a fixed distance ahead, ``height / tan(pitch + half the vertical field of
view)``: nearer a wall than that, the camera sees no floor (about 6 inches in
``box``, as in the paper).

Surfaces are lit by an ambient term plus a directional light (Lambert's
cosine law) and dim with distance, so walls show gentle shading for the
perceptor to look past.

>>> from sbl_engine.robot.worldfile import load_world
>>> camera = Camera(load_world("box"))
>>> camera.render(Pose(24.0, 24.0, 90.0)).shape, round(camera.floor_lost_at, 1)
((240, 320, 3), 6.0)
"""

from __future__ import annotations

import math

import numpy as np

from .errors import RobotError
from .geometry import WALL_NORMALS, WALLS, BoxBounds, Pose, cast_rays, sensor_origin
from .worldfile import WorldFile

__all__ = ["SURFACES", "Camera"]

SURFACES: tuple[str, ...] = (*WALLS, "floor")
"""The surfaces :meth:`Camera.repaint` can repaint: the four walls by side, and the floor."""


class Camera:
    """Renders what the robot's camera sees from a pose.

    Args:
        world: the world whose box, colours, lighting and camera to use.
    """

    def __init__(self, world: WorldFile) -> None:
        spec = world.camera
        self.width, self.height = spec.resolution
        self._box = BoxBounds(world.box.width, world.box.depth)
        self._wall_height = world.box.wall_height
        self._lens_height = spec.height
        self._radius = world.robot.radius
        focal = (self.width / 2) / math.tan(math.radians(spec.fov) / 2)
        xn = (np.arange(self.width) + 0.5 - self.width / 2) / focal
        yn = (np.arange(self.height) + 0.5 - self.height / 2) / focal
        pitch = math.radians(spec.pitch)
        grid = (self.height, self.width)
        forward = np.broadcast_to((math.cos(pitch) - yn * math.sin(pitch))[:, None], grid).ravel()
        right = np.broadcast_to(xn[None, :], grid).ravel()
        up = np.broadcast_to((-math.sin(pitch) - yn * math.cos(pitch))[:, None], grid).ravel()
        self._forward = forward.astype(np.float32)
        self._right = right.astype(np.float32)
        self._up = up.astype(np.float32)
        self._ground = np.hypot(forward, right).astype(np.float32)
        with np.errstate(divide="ignore"):
            self._to_floor = np.where(up < 0, self._lens_height / -up, np.inf).astype(np.float32)
        lowest = -math.sin(pitch) - yn[-1] * math.cos(pitch)
        self.floor_lost_at = self._lens_height / math.tan(pitch + math.atan(yn[-1])) if lowest < 0 else math.inf
        """Distance ahead of the lens below which the floor leaves the picture, inches."""
        self._palette, self._shade = self._lighting(world)
        self._falloff = world.lighting.falloff

    @staticmethod
    def _lighting(world: WorldFile) -> tuple[np.ndarray, np.ndarray]:
        light = world.lighting
        azimuth, elevation = math.radians(light.azimuth), math.radians(light.elevation)
        towards = np.array([math.cos(elevation) * math.cos(azimuth), math.cos(elevation) * math.sin(azimuth)])
        walls = world.walls
        colours = [walls.north, walls.east, walls.south, walls.west, world.floor, world.background]
        palette = np.array(colours, dtype=np.float32)
        lambert = np.clip(WALL_NORMALS @ towards, 0.0, None)
        floor = light.ambient + light.diffuse * math.sin(elevation)
        shade = np.concatenate([light.ambient + light.diffuse * lambert, [floor, 1.0]])
        return palette, shade.astype(np.float32)

    def repaint(self, surface: str, rgb: tuple[int, int, int]) -> None:
        """Give ``surface`` (a wall's side or ``"floor"``) the colour ``rgb`` from the next frame on.

        For the experiments in which the world changes (:mod:`sbl_engine.experiments.changes`); the
        world file keeps the colours it gave.

        Raises:
            RobotError: no such surface, or a channel outside 0-255.
        """
        if surface not in SURFACES:
            raise RobotError(f"cannot repaint {surface!r}: the surfaces are {', '.join(SURFACES)}")
        if len(rgb) != 3 or not all(isinstance(c, int) and 0 <= c <= 255 for c in rgb):
            raise RobotError(f"a colour is three integers from 0 to 255, not {rgb!r}")
        self._palette[SURFACES.index(surface)] = np.asarray(rgb, dtype=np.float32)

    def colour(self, surface: str) -> tuple[int, int, int]:
        """The colour ``surface`` is painted now (the world file's unless :meth:`repaint` changed it)."""
        if surface not in SURFACES:
            raise RobotError(f"no surface {surface!r}: the surfaces are {', '.join(SURFACES)}")
        red, green, blue = (int(c) for c in self._palette[SURFACES.index(surface)])
        return red, green, blue

    def render(self, pose: Pose, brightness: float = 1.0) -> np.ndarray:
        """The ``(height, width, 3)`` uint8 RGB image seen from ``pose``, lit at ``brightness`` times the usual."""
        heading = math.radians(pose.heading)
        cos_h, sin_h = np.float32(math.cos(heading)), np.float32(math.sin(heading))
        dx = self._forward * cos_h + self._right * sin_h
        dy = self._forward * sin_h - self._right * cos_h
        hits = cast_rays(self._box, sensor_origin(pose, self._radius), dx, dy)
        on_floor = self._to_floor < hits.distance
        above = self._lens_height + hits.distance * self._up > self._wall_height
        surface = hits.wall.astype(np.intp)
        surface[above] = 5
        surface[on_floor] = 4
        reach = np.where(on_floor, self._to_floor, hits.distance) * self._ground
        light = self._shade[surface] * (np.float32(brightness) / (np.float32(1.0) + np.float32(self._falloff) * reach))
        light[surface == 5] = 1.0
        pixels = np.take(self._palette, surface, axis=0) * light[:, None]
        return np.clip(pixels, 0, 255).astype(np.uint8).reshape(self.height, self.width, 3)
