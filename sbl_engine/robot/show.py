"""Pictures of the robot for people: a top-down view, the camera image and its segmentation.

:func:`render_panels` puts side by side the box seen from above (walls in
their colours, the robot, the camera's field of view as rays and the range
sensor's beam), the camera image, and the perceptor's segmentation of it
(each feature filled with its mean colour, its centroid marked and labelled
``OBJn (alias)``). Images are ``uint8`` RGB arrays; :func:`save_png` and
:func:`save_gif` write them atomically with OpenCV (no PIL needed).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path

import cv2
import numpy as np

from sbl_rules import Observation
from sbl_rules.io import atomic_write

from .camera import Camera
from .geometry import BoxBounds, Pose, cast_rays, sensor_origin
from .perceptor import Perceptor
from .range_sensor import RangeSensor
from .worldfile import WorldFile

__all__ = ["render_panels", "render_scene", "save_gif", "save_png", "segmentation_image", "top_down"]

_FONT = cv2.FONT_HERSHEY_SIMPLEX
_INK = (20, 20, 20)
_RAYS = 9


def _to_pixel(world: WorldFile, size: int, margin: int, x: float, y: float) -> tuple[int, int]:
    scale = (size - 2 * margin) / max(world.box.width, world.box.depth)
    return round(margin + x * scale), round(size - margin - y * scale)


def top_down(world: WorldFile, pose: Pose, size: int = 240) -> np.ndarray:
    """The box from above, north up: walls, the robot, its camera rays and its range beam."""
    margin = 14
    canvas = np.full((size, size, 3), 250, np.uint8)
    px = lambda x, y: _to_pixel(world, size, margin, x, y)  # noqa: E731
    w, d = world.box.width, world.box.depth
    cv2.rectangle(canvas, px(0, d), px(w, 0), tuple(int(c) for c in world.floor), -1)
    corners = [(0.0, d), (w, d), (w, 0.0), (0.0, 0.0)]
    colours = [world.walls.north, world.walls.east, world.walls.south, world.walls.west]
    for index, colour in enumerate(colours):
        cv2.line(canvas, px(*corners[index]), px(*corners[(index + 1) % 4]), tuple(int(c) for c in colour), 5)
    origin = sensor_origin(pose, world.robot.radius)
    half_fov = math.radians(world.camera.fov) / 2
    offsets = np.linspace(-math.tan(half_fov), math.tan(half_fov), _RAYS)
    angles = math.radians(pose.heading) - np.arctan(offsets)
    hits = cast_rays(BoxBounds(w, d), origin, np.cos(angles), np.sin(angles))
    for angle, reach in zip(angles, hits.distance, strict=True):
        end = (origin[0] + reach * math.cos(angle), origin[1] + reach * math.sin(angle))
        cv2.line(canvas, px(*origin), px(*end), (150, 150, 150), 1, cv2.LINE_AA)
    sensor = RangeSensor(world)
    beam = min(sensor.distance(pose), sensor.max_range)
    heading = math.radians(pose.heading)
    beam_end = (origin[0] + beam * math.cos(heading), origin[1] + beam * math.sin(heading))
    cv2.line(canvas, px(*origin), px(*beam_end), (230, 120, 0), 2, cv2.LINE_AA)
    radius = round(world.robot.radius * (size - 2 * margin) / max(w, d))
    cv2.circle(canvas, px(pose.x, pose.y), radius, (90, 90, 90), -1, cv2.LINE_AA)
    cv2.line(canvas, px(pose.x, pose.y), px(*origin), (255, 255, 255), 2, cv2.LINE_AA)
    label = f"x {pose.x:.1f} y {pose.y:.1f} h {pose.heading % 360:.0f}"
    cv2.putText(canvas, label, (margin, size - 3), _FONT, 0.33, _INK, 1, cv2.LINE_AA)
    return canvas


def segmentation_image(
    perceptor: Perceptor, image: np.ndarray, sensors: Mapping[str, float] | None = None
) -> np.ndarray:
    """The perceptor's segmentation of ``image``: features in their mean colours, centroids labelled.

    The frame is perceived, so the perceptor's memory learns any new feature in it.
    """
    segmentation = perceptor.segment(image)
    palette = np.array([p.rgb for p in perceptor.memory] + [(0, 0, 0)], dtype=np.uint8)
    picture = palette[segmentation.labels].copy()
    observation = Observation(segmentation.features, sensors or {})
    for name, state in observation.features.items():
        centre = (int(state.x), int(state.y))
        cv2.circle(picture, centre, 4, (255, 255, 255), -1, cv2.LINE_AA)
        cv2.circle(picture, centre, 4, _INK, 1, cv2.LINE_AA)
        _label(picture, [f"{name} ({perceptor.alias(name)})", f"{int(state.size)} px"], centre)
    for row, (name, reading) in enumerate(observation.sensors.items()):
        _label(picture, [f"{name} {reading}"], (0, 10 + 16 * row))
    return picture


def _label(picture: np.ndarray, lines: list[str], anchor: tuple[int, int]) -> None:
    """Write ``lines`` beside ``anchor`` in white on a dark box, all of it kept inside the picture."""
    sizes = [cv2.getTextSize(line, _FONT, 0.4, 1)[0] for line in lines]
    width = max(w for w, _ in sizes)
    step = max(h for _, h in sizes) + 6
    x = anchor[0] + 7 if anchor[0] + 7 + width + 2 < picture.shape[1] else anchor[0] - 7 - width
    x = max(2, x)
    top = min(max(anchor[1] - step // 2, 2), picture.shape[0] - step * len(lines) - 2)
    cv2.rectangle(picture, (x - 2, top), (x + width + 2, top + step * len(lines)), (30, 30, 30), -1)
    for row, line in enumerate(lines):
        cv2.putText(picture, line, (x, top + step * (row + 1) - 4), _FONT, 0.4, (255, 255, 255), 1, cv2.LINE_AA)


def _fit(image: np.ndarray, height: int) -> np.ndarray:
    if image.shape[0] == height:
        return image
    width = round(image.shape[1] * height / image.shape[0])
    return cv2.resize(image, (width, height), interpolation=cv2.INTER_AREA)


def _strip(panels: Sequence[np.ndarray]) -> np.ndarray:
    height = max(p.shape[0] for p in panels)
    gap = np.full((height, 4, 3), 255, np.uint8)
    parts: list[np.ndarray] = []
    for panel in panels:
        parts.extend([_fit(panel, height), gap])
    return np.concatenate(parts[:-1], axis=1)


def render_scene(world: WorldFile, pose: Pose, image: np.ndarray | None = None) -> np.ndarray:
    """The top-down view beside the camera image (rendered clean from ``pose`` when not given)."""
    camera_image = Camera(world).render(pose) if image is None else image
    return _strip([top_down(world, pose, camera_image.shape[0]), camera_image])


def render_panels(
    world: WorldFile,
    pose: Pose,
    perceptor: Perceptor | None = None,
    image: np.ndarray | None = None,
    sensors: Mapping[str, float] | None = None,
) -> np.ndarray:
    """Top-down view, camera image and segmentation, side by side, as one RGB image.

    Args:
        world: the world to draw.
        pose: the robot's pose.
        perceptor: the perceptor whose labels to show (a fresh one when ``None``).
        image: the camera image (rendered clean from ``pose`` when ``None``).
        sensors: scalar readings to print on the segmentation (the range reading when ``None``).
    """
    camera_image = Camera(world).render(pose) if image is None else image
    readings = {"Range": RangeSensor(world).read(pose)} if sensors is None else sensors
    seen = segmentation_image(perceptor or Perceptor(world.perceptor), camera_image, readings)
    return _strip([top_down(world, pose, camera_image.shape[0]), camera_image, seen])


def save_png(path: str | Path, image: np.ndarray) -> None:
    """Write an RGB ``uint8`` image to ``path`` as PNG, atomically."""
    ok, encoded = cv2.imencode(".png", cv2.cvtColor(np.ascontiguousarray(image), cv2.COLOR_RGB2BGR))
    if not ok:
        raise OSError(f"{path}: OpenCV could not encode the PNG")
    atomic_write(path, encoded.tobytes())


def save_gif(path: str | Path, frames: Sequence[np.ndarray], frame_ms: int = 250) -> None:
    """Write RGB ``uint8`` frames of one size to ``path`` as a looping animated GIF, atomically."""
    if not frames:
        raise ValueError("an animation needs at least one frame")
    if not hasattr(cv2, "imencodeanimation"):
        raise OSError(f"{path}: writing a GIF needs OpenCV 4.11 or later (cv2.imencodeanimation)")
    animation = cv2.Animation()
    animation.frames = [cv2.cvtColor(np.ascontiguousarray(f), cv2.COLOR_RGB2BGR) for f in frames]
    animation.durations = [int(frame_ms)] * len(frames)
    animation.loop_count = 0
    ok, encoded = cv2.imencodeanimation(".gif", animation)
    if not ok:
        raise OSError(f"{path}: OpenCV could not encode the GIF")
    atomic_write(path, encoded.tobytes())
