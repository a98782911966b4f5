"""The oracle: the fewest actions from a pose to a goal scene, by breadth-first search in the simulator.

The learners never see it. It knows what they do not: the robot's pose. It
searches the simulator's own poses without noise:

* the world's actuation noise is switched off (the wiring stays: a world that
  swaps FORWARD and BACKWARD still swaps them);
* a node is a pose; its successors are found by placing the simulator at the
  pose and performing each action, so walls stop the robot as they do in a run;
* poses are merged on a grid, ``position`` inches in ``x`` and ``y`` and
  ``heading`` degrees relative to the start's heading (the turns are multiples
  of 15 degrees, so headings stay on the grid); the first pose to reach a cell
  stands for it, so a path found replays exactly;
* a pose reaches the goal when the robot's own test
  (:func:`~sbl_engine.robot.goals.sees_goal`) passes on its noise-free view,
  perceived by the robot's perceptor. The perceptor first sees the goal
  scenes, in the world's order, and every search starts from that memory, so
  a search's answer depends on its start and goal only.

Perceiving a view is the costly part, so only poses whose heading is within
``heading_window`` of the goal's and whose range reading (when the robot has
one) is within the goal tolerance of the goal's are perceived. In ``box`` no
pose more than 50 degrees off a corner goal's heading sees it (8000 pose-goal
pairs measured, ``docs/baselines.md``), so the window of 60 loses nothing there.

The length found is the shortest on the grid: two poses of one cell may have
different futures, and the one kept came first, so it is an upper bound of the
true shortest path, and exact up to the grid.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from pathlib import Path

from sbl_engine.robot.adapter import RANGE_SENSOR
from sbl_engine.robot.geometry import Pose
from sbl_engine.robot.goals import sees_goal
from sbl_engine.robot.perceptor import Perceptor
from sbl_engine.robot.simulator import Simulator
from sbl_engine.robot.worldfile import ActuationNoise, WorldFile, load_world
from sbl_rules import Observation

__all__ = ["Oracle", "OraclePath", "OracleSettings", "quiet_world"]


def quiet_world(world: WorldFile) -> WorldFile:
    """``world`` without actuation noise; swaps, mirroring and everything else kept."""
    return world.model_copy(update={"noise": world.noise.model_copy(update={"actuation": ActuationNoise()})})


@dataclass(frozen=True, slots=True)
class OracleSettings:
    """The search's grid and bounds.

    Attributes:
        position: grid spacing of ``x`` and ``y``, inches.
        heading: grid spacing of the heading, degrees.
        heading_window: only poses this close to the goal's heading are perceived, degrees.
        max_depth: the longest path searched.
    """

    position: float = 2.0
    heading: float = 15.0
    heading_window: float = 60.0
    max_depth: int = 60


@dataclass(frozen=True, slots=True)
class OraclePath:
    """A shortest path found.

    Attributes:
        actions: the action indices, in order.
        poses: the poses from the start to the end, one more than ``actions``.
        expanded: poses expanded by the search.
        perceived: poses whose view was perceived for the goal test.
    """

    actions: tuple[int, ...]
    poses: tuple[Pose, ...]
    expanded: int
    perceived: int

    @property
    def length(self) -> int:
        """The number of actions."""
        return len(self.actions)


Cell = tuple[int, int, int]


class Oracle:
    """Shortest paths to the goal scenes of one world and action set.

    Args:
        world: a world name, path or loaded :class:`WorldFile`.
        action_set: the robot's action set (the world's default when ``None``).
        has_range: whether the goal test reads the range sensor (as the robot of the preset does).
        settings: grid and bounds.
    """

    def __init__(
        self,
        world: str | Path | WorldFile = "box",
        action_set: str | None = None,
        has_range: bool = True,
        settings: OracleSettings = OracleSettings(),
    ) -> None:
        loaded = world if isinstance(world, WorldFile) else load_world(world)
        self.world = quiet_world(loaded)
        self.simulator = Simulator(self.world, action_set, seed=0)
        self.has_range = has_range
        self.settings = settings
        self._perceptor = Perceptor(self.world.perceptor)
        self._goals = {name: self.view(self.goal_pose(name)) for name in self.world.goals}
        self._primed = self._perceptor.copy()

    @property
    def n_actions(self) -> int:
        """How many actions there are."""
        return len(self.simulator.labels)

    def goal_pose(self, goal: str) -> Pose:
        """The pose of goal scene ``goal``."""
        spec = self.world.goals[goal]
        return Pose(spec.x, spec.y, spec.heading)

    def view(self, pose: Pose) -> Observation:
        """What the robot perceives at ``pose`` without noise."""
        sim = self.simulator
        sensors = {RANGE_SENSOR: sim.range_reading(pose, noisy=False)} if self.has_range else {}
        return self._perceptor.perceive(sim.camera_image(pose, noisy=False), sensors)

    def sees(self, pose: Pose, goal: str) -> bool:
        """Whether the noise-free view at ``pose`` counts as seeing goal scene ``goal``.

        Raises:
            KeyError: the world has no such goal.
        """
        return sees_goal(self.view(pose), self._goals[goal], self.world.goal_tolerance)

    def successor(self, pose: Pose, action: int) -> Pose:
        """Where action ``action`` takes the robot from ``pose``, without noise."""
        self.simulator.place(pose)
        self.simulator.perform(action)
        return self.simulator.pose

    def replay(self, start: Pose, actions: tuple[int, ...] | list[int]) -> list[Pose]:
        """The poses visited performing ``actions`` from ``start`` (the start first)."""
        poses = [Pose(*start)]
        self.simulator.place(poses[0])
        for action in actions:
            self.simulator.perform(action)
            poses.append(self.simulator.pose)
        return poses

    def shortest(self, start: Pose | tuple[float, float, float], goal: str) -> OraclePath | None:
        """A shortest path from ``start`` until goal scene ``goal`` is seen, or ``None`` within ``max_depth``.

        Raises:
            KeyError: the world has no such goal.
        """
        origin = Pose(*start)
        target = self.goal_pose(goal)
        self._perceptor = self._primed.copy()
        root = self._cell(origin, origin)
        parents: dict[Cell, tuple[Cell | None, int, Pose]] = {root: (None, -1, origin)}
        counts = {"expanded": 0, "perceived": 0}
        if self._reached(origin, goal, target, counts):
            return self._path(parents, root, counts)
        frontier: deque[tuple[Cell, Pose, int]] = deque([(root, origin, 0)])
        while frontier:
            cell, pose, depth = frontier.popleft()
            if depth >= self.settings.max_depth:
                continue
            counts["expanded"] += 1
            for action in range(self.n_actions):
                after = self.successor(pose, action)
                key = self._cell(after, origin)
                if key in parents:
                    continue
                parents[key] = (cell, action, after)
                if self._reached(after, goal, target, counts):
                    return self._path(parents, key, counts)
                frontier.append((key, after, depth + 1))
        return None

    def _reached(self, pose: Pose, goal: str, target: Pose, counts: dict[str, int]) -> bool:
        if not self._worth_perceiving(pose, target):
            return False
        counts["perceived"] += 1
        return self.sees(pose, goal)

    def _worth_perceiving(self, pose: Pose, target: Pose) -> bool:
        off = abs((pose.heading - target.heading + 180.0) % 360.0 - 180.0)
        if off > self.settings.heading_window:
            return False
        if not self.has_range:
            return True
        sim = self.simulator
        reading, wanted = sim.range_reading(pose, noisy=False), sim.range_reading(target, noisy=False)
        return abs(reading - wanted) <= self.world.goal_tolerance.sensor

    def _cell(self, pose: Pose, origin: Pose) -> Cell:
        step, turn = self.settings.position, self.settings.heading
        relative = (pose.heading - origin.heading) % 360.0
        bins = round(360.0 / turn)
        return (math.floor(pose.x / step + 0.5), math.floor(pose.y / step + 0.5), round(relative / turn) % bins)

    @staticmethod
    def _path(parents: dict[Cell, tuple[Cell | None, int, Pose]], cell: Cell, counts: dict[str, int]) -> OraclePath:
        actions: list[int] = []
        poses: list[Pose] = []
        current: Cell | None = cell
        while current is not None:
            parent, action, pose = parents[current]
            poses.append(pose)
            if parent is not None:
                actions.append(action)
            current = parent
        return OraclePath(tuple(reversed(actions)), tuple(reversed(poses)), counts["expanded"], counts["perceived"])
