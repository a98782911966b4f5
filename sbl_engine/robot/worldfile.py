"""The world file format: a pydantic-validated YAML description of a simulated box world.

A world file says everything the simulator needs and nothing the learner may
know: the box and its wall colours, the lighting, the robot and its sensors,
named action sets (each action a motor command behind a label that tells the
learner nothing), the noise, and named goal scenes as poses. Lengths are in
inches and angles in degrees; headings count counter-clockwise from the
``+x`` (east) axis, and the box spans ``0 <= x <= width``, ``0 <= y <= depth``
with the north wall at ``y = depth``.

The top-level ``kind: world`` tag tells world files from model files by
content (``sbl check`` reads both). Every model is strict (unknown keys, NaN
and infinity are errors) and frozen, and what makes no sense across fields
(an action set of one, a goal outside the box, ...) is refused at the node at
fault. The JSON Schema, ``schemas/world.schema.json``, is generated from these
models (:func:`world_json_schema`, by ``scripts/generate_schemas.py``).

>>> world = load_world("box")
>>> world.kind, world.walls.north, [a.label for a in world.actions()]
('world', (210, 40, 40), ['FORWARD', 'BACKWARD', 'LEFT', 'RIGHT'])
"""

from __future__ import annotations

import json
from importlib import resources
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from sbl_rules.ast import check_name
from sbl_rules.errors import ModelError, ModelFileError
from sbl_rules.io import Locator, custom_error, load_located, read_text, validate_located

from .errors import RobotError

__all__ = [
    "WORLD_FORMAT_VERSION",
    "WORLD_KIND",
    "WORLD_SCHEMA_FILE",
    "Action",
    "ActuationNoise",
    "BoxSize",
    "CameraSpec",
    "GoalTolerance",
    "Lighting",
    "NoiseSettings",
    "PerceptorSettings",
    "PhysicsSettings",
    "PoseSpec",
    "RangeSensorSpec",
    "RobotSpec",
    "WallColours",
    "WorldFile",
    "find_world",
    "load_world",
    "parse_world",
    "world_from_located",
    "world_json_schema",
    "world_names",
    "world_schema_text",
]

WORLD_FORMAT_VERSION = 1
"""The version of the world file format this module reads and writes."""

WORLD_KIND: Literal["world"] = "world"
"""The value of the top-level ``kind`` key that marks a world file."""

WORLD_SCHEMA_FILE = "world.schema.json"
"""The name of the world file's JSON Schema in ``schemas/``."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False, use_attribute_docstrings=True)


Positive = Annotated[float, Field(strict=True, gt=0)]
NonNegative = Annotated[float, Field(strict=True, ge=0)]
Fraction = Annotated[float, Field(strict=True, ge=0, le=1)]
Real = Annotated[float, Field(strict=True)]
Channel = Annotated[int, Field(strict=True, ge=0, le=255)]
RGB = tuple[Channel, Channel, Channel]
PositiveInt = Annotated[int, Field(strict=True, gt=0)]


class BoxSize(_Strict):
    """The inside of the box, in inches."""

    width: Positive
    """Extent along x, from the west wall to the east wall."""
    depth: Positive
    """Extent along y, from the south wall to the north wall."""
    wall_height: Positive
    """Height of every wall; taller than the camera's view keeps the sky out of sight."""


class WallColours(_Strict):
    """The RGB colour of each wall, named by the side of the box it stands on."""

    north: RGB
    east: RGB
    south: RGB
    west: RGB


class Lighting(_Strict):
    """Ambient plus one directional light, dimming with distance from the camera."""

    ambient: Fraction = 0.6
    """Share of a surface's colour lit regardless of its orientation."""
    diffuse: Fraction = 0.4
    """Share lit in proportion to the cosine between surface normal and light."""
    azimuth: Real = 30.0
    """Compass direction the light comes from, degrees counter-clockwise from +x."""
    elevation: Annotated[float, Field(strict=True, ge=0, le=90)] = 55.0
    """Angle of the light above the floor, degrees."""
    falloff: NonNegative = 0.004
    """Brightness is divided by ``1 + falloff * distance`` (inches)."""


class PoseSpec(_Strict):
    """A robot pose: centre position in inches and heading in degrees."""

    x: Real
    y: Real
    heading: Real
    """Degrees counter-clockwise from +x (east); 90 faces the north wall."""


class RobotSpec(_Strict):
    """The robot's round footprint, its speeds and where it starts."""

    radius: Positive = 3.0
    """Radius of the footprint; the camera and range sensor sit on its front edge."""
    speed: Positive = 6.0
    """Driving speed, inches per second."""
    turn_rate: Positive = 90.0
    """Turning speed, degrees per second."""
    start: Literal["random"] | PoseSpec = "random"
    """A fixed start pose, or ``random`` for a seeded uniform pose inside the box."""


class CameraSpec(_Strict):
    """A forward-facing pinhole camera on the robot's front edge."""

    resolution: tuple[PositiveInt, PositiveInt] = (320, 240)
    """Image width and height, pixels."""
    fov: Annotated[float, Field(strict=True, gt=0, lt=180)] = 60.0
    """Horizontal field of view, degrees; the vertical one follows from the aspect ratio."""
    height: Positive = 4.0
    """Height of the lens above the floor, inches."""
    pitch: Annotated[float, Field(strict=True, ge=-89, le=89)] = 10.4
    """Downward tilt of the optical axis, degrees; with ``height`` it sets where the floor is lost."""


class RangeSensorSpec(_Strict):
    """A range finder looking where the camera looks."""

    max_range: Positive = 10.0
    """Readings are capped here, inches."""
    resolution: Positive = 0.1
    """Inches per count: the reading is the distance divided by this, rounded."""


class PhysicsSettings(_Strict):
    """The fixed time step of the pymunk simulation."""

    time_step: Positive = 1 / 60
    """Seconds per step."""
    substeps: PositiveInt = 4
    """pymunk steps per time step, for stable contacts."""
    walls: Literal["stop", "slide"] = "stop"
    """What a wall does to a drive that runs into it: ``stop`` it, or let the robot ``slide`` along it."""


class PerceptorSettings(_Strict):
    """Mean-shift segmentation and HSV colour matching parameters."""

    spatial_radius: Positive = 6.0
    """``sp`` of ``cv2.pyrMeanShiftFiltering``, pixels."""
    colour_radius: Positive = 14.0
    """``sr`` of ``cv2.pyrMeanShiftFiltering``, colour units."""
    scale: Annotated[int, Field(strict=True, ge=1, le=8)] = 2
    """Segment an image shrunk by this factor; sizes and centroids are scaled back."""
    match_distance: Positive = 0.22
    """Largest HSV-cone distance at which a region matches a remembered feature."""
    value_weight: NonNegative = 0.35
    """Weight of brightness against hue and saturation, so shading does not split a wall."""
    min_area: PositiveInt = 300
    """Smallest pixel area (full resolution) that counts as a feature."""
    size_quantum: PositiveInt = 16
    """Sizes are rounded to a multiple of this many pixels."""
    position_quantum: PositiveInt = 1
    """Centroids are rounded to a multiple of this many pixels."""
    noticed_position: NonNegative | None = None
    """Centroid shifts of at most this many pixels are no change to the learner (default: one ``position_quantum``)."""
    noticed_size: Annotated[float, Field(strict=True, ge=0, lt=1)] = 0.0
    """Size changes of at most this fraction of the larger size are no change to the learner."""


class ActuationNoise(_Strict):
    """Gaussian errors of the motors, drawn from the seeded generator."""

    drive: NonNegative = 0.0
    """Standard deviation of the driven distance, relative to the command."""
    turn: NonNegative = 0.0
    """Standard deviation of the turned angle, relative to the command."""
    drift: NonNegative = 0.0
    """Standard deviation of the heading change while driving, degrees."""


class NoiseSettings(_Strict):
    """Everything that makes the world less clean than its geometry."""

    actuation: ActuationNoise = ActuationNoise()
    image: NonNegative = 0.0
    """Standard deviation of per-pixel camera noise, in 0-255 units."""
    range: NonNegative = 0.0
    """Standard deviation of range noise, inches."""
    lighting: NonNegative = 0.0
    """Standard deviation of a per-frame relative change of the light's brightness."""
    swapped_actions: tuple[tuple[str, str], ...] = ()
    """Pairs of action labels whose motor commands are exchanged (e.g. forward with backward).

    An action set holds both labels of a pair or neither; a set with neither is not affected."""
    mirrored_image: bool = False
    """Flip the camera image left to right, as the paper's inverted sensor."""


class Action(_Strict):
    """One motor command behind a label: exactly one of ``drive`` and ``turn``."""

    label: Annotated[str, Field(json_schema_extra={"pattern": "^[A-Za-z_][A-Za-z0-9_]*$"})]
    """The name the learner sees (an identifier); it tells it nothing about the command."""
    drive: Real | None = None
    """Drive this many inches along the heading (negative: backwards)."""
    turn: Real | None = None
    """Turn in place by this many degrees (positive: to the left)."""

    @model_validator(mode="after")
    def _one_command(self) -> Action:
        try:
            check_name(self.label, "action")
        except ModelError as error:
            raise custom_error(str(error), [(("label",), str(error), None, None)]) from None
        if (self.drive is None) == (self.turn is None):
            raise custom_error(f"action {self.label}: give exactly one of drive and turn")
        command = "drive" if self.drive is not None else "turn"
        if getattr(self, command) == 0:
            message = f"action {self.label}: a {command} of 0 does nothing"
            raise custom_error(message, [((command,), message, None, None)])
        return self


class GoalTolerance(_Strict):
    """When an observation counts as seeing a goal scene (see :mod:`sbl_engine.robot.goals`)."""

    size: NonNegative = 0.7
    """Largest difference of a feature's size, relative to its size in the goal."""
    position: NonNegative = 48.0
    """Largest difference of a feature's centroid x or y, pixels."""
    sensor: NonNegative = 20.0
    """Largest difference of a scalar sensor's reading, counts."""


_TOO_FEW_ACTIONS = "an action set needs at least two actions: with one there is nothing to choose"


class WorldFile(_Strict):
    """A whole world file (format version 1)."""

    kind: Literal["world"]
    """Tells world files from model files by content."""
    format_version: Literal[1] = 1
    name: str
    description: str = ""
    box: BoxSize
    walls: WallColours
    floor: RGB
    background: RGB = (0, 0, 0)
    """What the camera sees above the walls."""
    lighting: Lighting = Lighting()
    robot: RobotSpec = RobotSpec()
    camera: CameraSpec = CameraSpec()
    range_sensor: RangeSensorSpec = RangeSensorSpec()
    physics: PhysicsSettings = PhysicsSettings()
    perceptor: PerceptorSettings = PerceptorSettings()
    action_sets: dict[str, Annotated[tuple[Action, ...], Field(json_schema_extra={"minItems": 2})]]
    """Named sets of actions; a learner is given one set."""
    default_action_set: str
    noise: NoiseSettings = NoiseSettings()
    goals: dict[str, PoseSpec] = Field(default_factory=dict)
    """Named goal scenes: the scene is what the robot perceives at the pose."""
    goal_tolerance: GoalTolerance = GoalTolerance()

    @model_validator(mode="after")
    def _consistent(self) -> WorldFile:
        problems = [(path, message, None, None) for path, message in self._inconsistencies()]
        if problems:
            raise custom_error(problems[0][1], problems)
        return self

    def _inconsistencies(self) -> list[tuple[tuple[str | int, ...], str]]:
        """What is wrong across fields, each with the path of the offending node."""
        return [*self._action_problems(), *self._placement_problems()]

    def _action_problems(self) -> list[tuple[tuple[str | int, ...], str]]:
        found: list[tuple[tuple[str | int, ...], str]] = []
        if self.default_action_set not in self.action_sets:
            found.append((("default_action_set",), f"{self.default_action_set!r} is not among the action_sets"))
        labels: set[str] = set()
        for name, actions in self.action_sets.items():
            seen = [a.label for a in actions]
            repeated = [index for index, label in enumerate(seen) if label in seen[:index]]
            if len(actions) < 2:
                found.append((("action_sets", name), _TOO_FEW_ACTIONS))
            elif repeated:
                where = ("action_sets", name, repeated[0], "label")
                found.append((where, f"an action set lists the label {seen[repeated[0]]} twice"))
            labels.update(seen)
        return [*found, *self._swap_problems(labels)]

    def _swap_problems(self, labels: set[str]) -> list[tuple[tuple[str | int, ...], str]]:
        found: list[tuple[tuple[str | int, ...], str]] = []
        for index, (first, second) in enumerate(self.noise.swapped_actions):
            where = ("noise", "swapped_actions", index)
            if first == second or not {first, second} <= labels:
                found.append((where, "needs two different labels of the action_sets"))
                continue
            for name, actions in self.action_sets.items():
                present = [label for label in (first, second) if label in {a.label for a in actions}]
                if len(present) == 1:
                    found.append((where, f"swaps {first} with {second}, but action set {name!r} has only {present[0]}"))
        return found

    def _placement_problems(self) -> list[tuple[tuple[str | int, ...], str]]:
        found: list[tuple[tuple[str | int, ...], str]] = []
        margin, box = self.robot.radius, self.box
        if 2 * margin >= min(box.width, box.depth):
            message = f"a robot of radius {margin} does not fit in the {box.width} x {box.depth} box"
            found.append((("robot", "radius"), message))
        if self.range_sensor.resolution >= self.range_sensor.max_range:
            found.append((("range_sensor", "resolution"), "the resolution must be finer than max_range"))

        def inside(pose: PoseSpec) -> bool:
            return margin <= pose.x <= box.width - margin and margin <= pose.y <= box.depth - margin

        if isinstance(self.robot.start, PoseSpec) and not inside(self.robot.start):
            found.append((("robot", "start"), "the start pose puts the robot outside the box"))
        for name, pose in self.goals.items():
            if not inside(pose):
                found.append((("goals", name), f"goal {name!r} puts the robot outside the box"))
        return found

    def actions(self, action_set: str | None = None) -> tuple[Action, ...]:
        """The actions of ``action_set`` (the default set when ``None``).

        Raises:
            RobotError: there is no such action set.
        """
        name = self.default_action_set if action_set is None else action_set
        try:
            return self.action_sets[name]
        except KeyError:
            known = ", ".join(sorted(self.action_sets))
            raise RobotError(f"world {self.name}: no action set {name!r} (known: {known})") from None


def world_json_schema() -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of :class:`WorldFile`, as ``schemas/world.schema.json`` holds it.

    Editors use it for completion (a world file may name it on its first line,
    ``# yaml-language-server: $schema=../schemas/world.schema.json``); ``sbl
    check`` remains the reference, since NaN, cross-field rules (goals inside
    the box, swapped labels that exist) and duplicate keys are beyond a schema.
    """
    body = WorldFile.model_json_schema()
    header = {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "sbl world file",
        "description": "A simulated box world for the SBL robot (docs/robot.md).",
        "$comment": "Generated by python scripts/generate_schemas.py from sbl_engine.robot.worldfile; do not edit.",
    }
    body.pop("title", None)
    body.pop("description", None)
    return {**header, **body}


def world_schema_text() -> str:
    """The world schema as the committed file holds it: two-space indents, a final newline."""
    return json.dumps(world_json_schema(), indent=2, ensure_ascii=False) + "\n"


def _worlds_dir() -> Path | None:
    try:
        root = resources.files("sbl_engine.worlds")
    except ModuleNotFoundError:
        root = None
    if root is not None and root.is_dir():
        return Path(str(root))
    source_tree = Path(__file__).resolve().parents[2] / "worlds"
    return source_tree if source_tree.is_dir() else None


def world_names() -> tuple[str, ...]:
    """Names of the world files shipped with sbl (``box`` among them), sorted."""
    folder = _worlds_dir()
    return tuple(sorted(p.stem for p in folder.glob("*.yaml"))) if folder else ()


def find_world(name_or_path: str | Path) -> Path:
    """The file of a shipped world named ``name_or_path``, or that path itself.

    Raises:
        RobotError: neither a shipped world nor an existing file.
    """
    path = Path(name_or_path)
    if path.suffix in (".yaml", ".yml") or path.parent != Path("."):
        if path.is_file():
            return path
        raise RobotError(f"{path}: no such world file")
    folder = _worlds_dir()
    if folder is not None and (folder / f"{name_or_path}.yaml").is_file():
        return folder / f"{name_or_path}.yaml"
    raise RobotError(f"no world named {name_or_path!r} (shipped: {', '.join(world_names()) or 'none'})")


def load_world(name_or_path: str | Path) -> WorldFile:
    """Load a world by shipped name (``"box"``) or by path, validated.

    The file is read as model files are (:func:`sbl_rules.io.read_text`): at
    most ``MAX_FILE_SIZE`` bytes of UTF-8, a bad byte located; a ``.json``
    file is read as JSON, any other as YAML.

    Raises:
        RobotError: no such world.
        sbl_rules.ModelFileError: the file cannot be read, is not UTF-8 text,
            is too large, is not valid YAML (JSON) or not a valid world.
    """
    path = find_world(name_or_path)
    syntax: Literal["yaml", "json"] = "json" if path.suffix.lower() == ".json" else "yaml"
    return parse_world(read_text(path), str(path), syntax=syntax)


def parse_world(text: str, source: str = "<world>", *, syntax: Literal["yaml", "json"] = "yaml") -> WorldFile:
    """Parse and validate the text of a world file; errors name ``source:line:col``.

    Raises:
        sbl_rules.ModelFileError: the text is not valid YAML (or JSON) or not a valid world.
    """
    return world_from_located(*load_located(text, source, syntax=syntax))


def world_from_located(data: object, locator: Locator) -> WorldFile:
    """The world in located ``data`` (from :func:`sbl_rules.io.load_located`), validated.

    A ``kind`` other than ``world`` and a ``format_version`` this sbl cannot
    read are reported alone, since the rest of such a file means something else.

    Raises:
        sbl_rules.ModelFileError: every problem, ``FILE:LINE:COL: message``.
    """
    if isinstance(data, dict):
        kind, version = data.get("kind"), data.get("format_version")
        if isinstance(kind, str) and kind != WORLD_KIND:
            message = f"not a world file: kind is {kind!r}, a world file has kind: {WORLD_KIND}"
            raise ModelFileError([*locator.problems, locator.problem(("kind",), message)])
        if type(version) is int and version != WORLD_FORMAT_VERSION:
            message = f"unsupported world format version {version}: this sbl reads version {WORLD_FORMAT_VERSION}"
            raise ModelFileError([*locator.problems, locator.problem(("format_version",), message)])
    return validate_located(WorldFile, data, locator)
