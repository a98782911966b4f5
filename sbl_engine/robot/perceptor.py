"""The perceptor: camera image to features, by mean-shift segmentation and HSV colour matching.

As in the paper (section V), the robot knows no colours in advance. Each frame
is smoothed into flat regions with ``cv2.pyrMeanShiftFiltering``, every pixel
is turned into a point of the HSV colour cylinder (hue and saturation as a
plane, brightness along a down-weighted axis, so that shading does not split a
wall), and pixels are matched to the colours the perceptor remembers. A large
enough patch of pixels that matches nothing is a new feature: it is named
``OBJ1``, ``OBJ2``, ... in order of first sight (largest patch first within a
frame) and matched by colour from then on. The perceptor is stateful: its
memory of labels lasts across frames.

Each present feature has its size (pixel area at full resolution, rounded to
``size_quantum``) and centroid ``x``, ``y`` (pixels from the top left, rounded
to ``position_quantum``); the rounding keeps camera noise from making ``=``
meaningless. Scalar sensors (the range reading, ``Range``) are passed through.
A display alias, the nearest colour name, is kept for people to read; the
learner never sees it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import NamedTuple

import cv2
import numpy as np

from sbl_rules import FeatureState, Observation

from .worldfile import PerceptorSettings

__all__ = ["FEATURE_PREFIX", "RANGE_SENSOR", "Perceptor", "Prototype", "Segmentation", "colour_alias", "perceive_frame"]

FEATURE_PREFIX = "OBJ"
"""Features are named this prefix and their number in order of first sight."""

RANGE_SENSOR = "Range"
"""The name of the range reading among an observation's sensors."""

_NAMED_COLOURS: dict[str, tuple[int, int, int]] = {
    "red": (200, 30, 30),
    "orange": (230, 130, 30),
    "yellow": (230, 210, 40),
    "green": (40, 170, 60),
    "cyan": (40, 200, 200),
    "blue": (40, 60, 210),
    "purple": (120, 40, 190),
    "magenta": (210, 40, 170),
    "white": (240, 240, 240),
    "grey": (128, 128, 128),
    "black": (10, 10, 10),
}
_MAX_NEW_PER_FRAME = 8


class Prototype(NamedTuple):
    """A remembered feature: its label, its colour as a cylinder point and as RGB, and its alias."""

    name: str
    vector: tuple[float, float, float]
    rgb: tuple[int, int, int]
    alias: str


class Segmentation(NamedTuple):
    """One perceived frame: per-pixel label index (``-1``: none) at full resolution, and the features."""

    labels: np.ndarray
    features: dict[str, FeatureState]


def _cylinder(rgb: np.ndarray, value_weight: float) -> np.ndarray:
    """Points of the HSV cylinder for uint8 RGB pixels of shape ``(N, 3)``."""
    hsv = cv2.cvtColor(rgb.reshape(-1, 1, 3), cv2.COLOR_RGB2HSV_FULL).reshape(-1, 3).astype(np.float32)
    hue = hsv[:, 0] * np.float32(2 * math.pi / 256)
    saturation = hsv[:, 1] / np.float32(255)
    value = hsv[:, 2] / np.float32(255)
    return np.stack([saturation * np.cos(hue), saturation * np.sin(hue), value_weight * value], axis=1)


def colour_alias(rgb: tuple[int, int, int]) -> str:
    """The nearest everyday colour name of ``rgb``, for people to read."""
    names = list(_NAMED_COLOURS)
    table = _cylinder(np.array([_NAMED_COLOURS[n] for n in names], dtype=np.uint8), 1.0)
    point = _cylinder(np.array([rgb], dtype=np.uint8), 1.0)
    return names[int(np.argmin(((table - point) ** 2).sum(axis=1)))]


def _quantise(value: float, quantum: int) -> int:
    return int(quantum * math.floor(value / quantum + 0.5))


class Perceptor:
    """Turns camera images into observations, remembering the features it has seen.

    Args:
        settings: segmentation, matching and rounding parameters (from the world file).
    """

    def __init__(self, settings: PerceptorSettings) -> None:
        self.settings = settings
        self._memory: list[Prototype] = []

    def copy(self) -> Perceptor:
        """A perceptor with the same settings and memory; what it learns is its own."""
        twin = Perceptor(self.settings)
        twin._memory = list(self._memory)
        return twin

    @property
    def memory(self) -> tuple[Prototype, ...]:
        """The features seen so far, in order of first sight."""
        return tuple(self._memory)

    def restore(self, memory: tuple[Prototype, ...]) -> None:
        """Remember exactly ``memory`` (as :attr:`memory` gave it), forgetting the rest: to resume a saved robot."""
        self._memory = list(memory)

    def alias(self, name: str) -> str:
        """The display alias (nearest colour name) of feature ``name``, or ``name`` if unknown."""
        return next((p.alias for p in self._memory if p.name == name), name)

    def perceive(self, image: np.ndarray, sensors: Mapping[str, int | float] | None = None) -> Observation:
        """The observation of one RGB frame plus scalar ``sensors`` (e.g. ``{"Range": 100}``)."""
        return Observation(self.segment(image).features, sensors or {})

    def segment(self, image: np.ndarray) -> Segmentation:
        """Segment one ``(height, width, 3)`` uint8 RGB frame, learning any new features in it."""
        settings = self.settings
        scale = settings.scale
        height, width = image.shape[:2]
        small = (
            image if scale == 1 else cv2.resize(image, (width // scale, height // scale), interpolation=cv2.INTER_AREA)
        )
        smooth = cv2.pyrMeanShiftFiltering(np.ascontiguousarray(small), settings.spatial_radius, settings.colour_radius)
        points = _cylinder(smooth.reshape(-1, 3), settings.value_weight)
        nearest, distance = self._learn(points, smooth, small.shape[:2])
        labels = np.where(distance <= (2 * settings.match_distance) ** 2, nearest, -1)
        features = self._features(labels, small.shape[:2], scale)
        full = labels.reshape(small.shape[:2])
        if scale > 1:
            full = np.repeat(np.repeat(full, scale, axis=0), scale, axis=1)
            full = np.pad(full, ((0, height - full.shape[0]), (0, width - full.shape[1])), mode="edge")
        return Segmentation(full, features)

    def _nearest(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Each point's nearest remembered feature and the squared distance to it (inf with no memory)."""
        if not self._memory:
            return np.full(len(points), -1, dtype=np.int32), np.full(len(points), np.inf, dtype=np.float32)
        protos = np.array([p.vector for p in self._memory], dtype=np.float32)
        dist = (points * points).sum(axis=1)[:, None] - 2 * (points @ protos.T) + (protos * protos).sum(axis=1)[None, :]
        nearest = np.argmin(dist, axis=1).astype(np.int32)
        return nearest, np.maximum(dist[np.arange(len(points)), nearest], 0.0)

    def _learn(self, points: np.ndarray, smooth: np.ndarray, shape: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
        """Add a prototype for each large, solid patch of unmatched colour, largest first.

        Returns:
            What :meth:`_nearest` says of ``points`` with the memory as it ends.
        """
        radius = self.settings.match_distance
        min_count = max(1, self.settings.min_area // self.settings.scale**2)
        kernel = np.ones((3, 3), np.uint8)
        for _ in range(_MAX_NEW_PER_FRAME):
            nearest, distance = self._nearest(points)
            unmatched = (distance > radius * radius).reshape(shape).astype(np.uint8)
            solid = cv2.erode(unmatched, kernel).ravel().astype(bool)
            if solid.sum() < min_count:
                return nearest, distance
            bins = np.floor(points[solid] / radius).astype(np.int32)
            _, inverse, counts = np.unique(bins, axis=0, return_inverse=True, return_counts=True)
            centre = points[solid][inverse.ravel() == int(np.argmax(counts))].mean(axis=0)
            members = solid & (((points - centre) ** 2).sum(axis=1) <= radius * radius)
            if members.sum() < min_count:
                return nearest, distance
            a, b, c = (float(v) for v in points[members].mean(axis=0))
            red, green, blue = (int(v) for v in np.round(smooth.reshape(-1, 3)[members].mean(axis=0)))
            name = f"{FEATURE_PREFIX}{len(self._memory) + 1}"
            rgb = (red, green, blue)
            self._memory.append(Prototype(name, (a, b, c), rgb, colour_alias(rgb)))
        return self._nearest(points)

    def _features(self, labels: np.ndarray, shape: tuple[int, int], scale: int) -> dict[str, FeatureState]:
        settings = self.settings
        count = len(self._memory)
        rows, cols = np.divmod(np.arange(labels.size), shape[1])
        valid = labels >= 0
        area = np.bincount(labels[valid], minlength=count) * scale**2
        sum_x = np.bincount(labels[valid], weights=(cols[valid] + 0.5) * scale - 0.5, minlength=count)
        sum_y = np.bincount(labels[valid], weights=(rows[valid] + 0.5) * scale - 0.5, minlength=count)
        features = {}
        for index, proto in enumerate(self._memory):
            if area[index] < settings.min_area:
                continue
            pixels = area[index] / scale**2
            features[proto.name] = FeatureState(
                _quantise(area[index], settings.size_quantum),
                _quantise(sum_x[index] / pixels, settings.position_quantum),
                _quantise(sum_y[index] / pixels, settings.position_quantum),
            )
        return features


def perceive_frame(perceptor: Perceptor, image: np.ndarray, reading: int) -> Observation:
    """What the robot perceives of one camera ``image`` and range ``reading`` (counts), as the learner sees it.

    The image's features through ``perceptor`` (which may learn new labels)
    and the reading as the sensor :data:`RANGE_SENSOR`.
    """
    return perceptor.perceive(image, {RANGE_SENSOR: reading})
