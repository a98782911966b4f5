"""The robot's body in the box, simulated with pymunk at a fixed time step.

The robot is a dynamic round body; the four walls are static segments. A
motor command (drive a distance, turn an angle) sets the body's velocity for
as many fixed steps as the command takes at the robot's speed, each step cut
into substeps as pymunk advises. What a wall does is the world's
``physics.walls``:

* ``stop``: when a substep would make the body overlap a wall, that substep is
  undone and the command ends;
* ``slide``: the substep is undone and taken again with the part of the
  velocity that runs into the wall removed, so a robot driving at a slant into
  a wall slides along it, as a round body on a smooth wall does; only when it
  still overlaps (a corner) does the command end.

Either way a robot backed square against a wall stays where it is, as in the
paper.

Nothing here is random: actuation noise is drawn by the caller and folded into
the commanded distance, angle and drift.

>>> from sbl_engine.robot.worldfile import load_world
>>> body = RobotBody(load_world("box"), Pose(24.0, 24.0, 90.0))
>>> round(body.drive(3.0), 6), tuple(round(v, 6) for v in body.pose)
(3.0, (24.0, 27.0, 90.0))
"""

from __future__ import annotations

import math

import pymunk

from .geometry import Pose
from .worldfile import WorldFile

__all__ = ["RobotBody"]

_WALL_THICKNESS = 0.5


class RobotBody:
    """The pymunk space holding the box's walls and the robot's body.

    Args:
        world: the world whose box, robot and physics settings to use.
        pose: where the robot starts.
    """

    def __init__(self, world: WorldFile, pose: Pose) -> None:
        self._radius = world.robot.radius
        self._speed = world.robot.speed
        self._turn_rate = math.radians(world.robot.turn_rate)
        self._dt = world.physics.time_step
        self._substeps = world.physics.substeps
        self._slide = world.physics.walls == "slide"
        self._space = pymunk.Space()
        self._space.gravity = (0.0, 0.0)
        self._walls = self._add_walls(world.box.width, world.box.depth)
        mass = 1.0
        self._body = pymunk.Body(mass, pymunk.moment_for_circle(mass, 0, self._radius))
        self._shape = pymunk.Circle(self._body, self._radius)
        self._space.add(self._body, self._shape)
        self.place(pose)

    def _add_walls(self, width: float, depth: float) -> dict[pymunk.Segment, tuple[float, float]]:
        r = _WALL_THICKNESS
        corners = [(0.0, depth), (width, depth), (width, 0.0), (0.0, 0.0)]
        walls = {}
        for index, start in enumerate(corners):
            end = corners[(index + 1) % 4]
            ax, ay = start
            bx, by = end
            nx, ny = (by - ay, ax - bx)
            length = math.hypot(nx, ny)
            shift = (-nx / length * r, -ny / length * r)
            a = (ax + shift[0], ay + shift[1])
            b = (bx + shift[0], by + shift[1])
            walls[pymunk.Segment(self._space.static_body, a, b, r)] = (nx / length, ny / length)
        self._space.add(*walls)
        return walls

    @property
    def pose(self) -> Pose:
        """The current pose, heading in ``[0, 360)`` degrees."""
        x, y = self._body.position
        return Pose(float(x), float(y), math.degrees(self._body.angle) % 360.0)

    def place(self, pose: Pose) -> None:
        """Put the robot at ``pose`` at rest, without simulating the way there."""
        self._body.position = (pose.x, pose.y)
        self._body.angle = math.radians(pose.heading)
        self._body.velocity = (0.0, 0.0)
        self._body.angular_velocity = 0.0
        self._space.reindex_shapes_for_body(self._body)

    def exact_pose(self) -> tuple[float, float, float]:
        """The centre and the unwrapped angle in radians, exactly as the physics holds them."""
        x, y = self._body.position
        return float(x), float(y), float(self._body.angle)

    def place_exactly(self, x: float, y: float, angle: float) -> None:
        """Put the robot at rest at an :meth:`exact_pose`, bit for bit (no wrapping, no degrees)."""
        self._body.position = (x, y)
        self._body.angle = angle
        self._body.velocity = (0.0, 0.0)
        self._body.angular_velocity = 0.0
        self._space.reindex_shapes_for_body(self._body)

    def touches_wall(self) -> bool:
        """Whether the body overlaps a wall."""
        return bool(self._touched())

    def _touched(self) -> list[tuple[float, float]]:
        """The inward normals of the walls the body overlaps."""
        return [self._walls[hit.shape] for hit in self._space.shape_query(self._shape) if hit.shape in self._walls]

    def drive(self, distance: float, drift: float = 0.0) -> float:
        """Drive ``distance`` inches along the heading (negative: backwards), turning ``drift`` degrees on the way.

        Returns:
            The straight-line distance actually covered: less than ``distance`` when a wall
            stopped the robot or it slid along one.
        """
        steps = max(1, math.ceil(abs(distance) / self._speed / self._dt))
        speed = distance / (steps * self._dt)
        spin = math.radians(drift) / (steps * self._dt)
        start = self._body.position
        self._run(steps, speed, spin)
        moved = self._body.position - start
        return math.copysign(moved.length, distance) if moved.length > 0 else 0.0

    def turn(self, angle: float) -> None:
        """Turn in place by ``angle`` degrees (positive: counter-clockwise, to the left)."""
        steps = max(1, math.ceil(abs(math.radians(angle)) / self._turn_rate / self._dt))
        self._run(steps, 0.0, math.radians(angle) / (steps * self._dt))

    def _run(self, steps: int, speed: float, spin: float) -> None:
        body = self._body
        sub_dt = self._dt / self._substeps
        for _ in range(steps * self._substeps):
            position, angle = body.position, body.angle
            vx, vy = speed * math.cos(angle), speed * math.sin(angle)
            body.velocity = (vx, vy)
            body.angular_velocity = spin
            self._space.step(sub_dt)
            touched = self._touched()
            if touched and self._slide:
                body.position, body.angle = position, angle
                body.velocity = _along(vx, vy, touched)
                body.angular_velocity = spin
                self._space.step(sub_dt)
                touched = self._touched()
            if touched:
                body.position, body.angle = position, angle
                break
        body.velocity = (0.0, 0.0)
        body.angular_velocity = 0.0
        self._space.reindex_shapes_for_body(body)


def _along(vx: float, vy: float, normals: list[tuple[float, float]]) -> tuple[float, float]:
    """The velocity ``(vx, vy)`` without its part into each wall whose inward normal is in ``normals``."""
    for nx, ny in normals:
        into = vx * nx + vy * ny
        if into < 0:
            vx, vy = vx - into * nx, vy - into * ny
    return vx, vy
