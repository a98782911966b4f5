"""The MiniWorld perceptor: a first-person camera frame as features, one for each class of surface.

MiniWorld's observation is what the robot's camera sees, an RGB frame (60 by 80
by default). Its floor is a black-and-white checkerboard, its walls and ceiling
are concrete textures: segmenting such a frame by colour alone breaks the floor
into dozens of tiles and the walls into speckles. The perceptor instead classes
every pixel by colour and *texture* with OpenCV, and merges each class's
regions into one feature:

* ``RedBox``, ``GreenBox``, ``BlueBox``, ``YellowBox``, ``PurpleBox``: strongly
  saturated pixels, by hue (MiniWorld's coloured entities);
* ``Floor``: the rest where the brightness varies strongly within a few pixels
  (the checkerboard), so that all its tiles, black and white, are one surface;
* ``Wall``: smooth, faintly tinted grey (the warm concrete of the walls);
* ``Ceiling``: smooth, neutral grey.

Each class's mask is closed morphologically (so the gaps between tiles and the
texture's speckles join it), split into connected regions, and the regions
smaller than ``min_area`` pixels are dropped: a lone patch of texture or the edge
between two walls is no feature. What is left of a class is one feature, its
size the number of pixels it covers and its ``x``, ``y`` their mean column and
row (pixels from the top left, rounded to a tenth), so that walking towards the
red box grows ``RedBox`` and turning left moves it right (``x>``). A class with
nothing left is absent.

The perceptor holds no state and draws nothing at random: the same frame gives
the same features. It needs only NumPy and OpenCV, not MiniWorld.

>>> import numpy as np
>>> frame = np.full((60, 80, 3), (130, 127, 122), dtype=np.uint8)
>>> frame[40:50, 30:44] = (220, 0, 0)
>>> MiniWorldPerceptor().perceive(frame).features
{'RedBox': (140, 36.5, 44.5), 'Wall': (4660, 39.6, 29.0)}
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import cv2
import numpy as np

from .errors import GymError
from .perceptor import Number, Percept

__all__ = ["CLASSES", "HUES", "MiniWorldPerceptor", "Thresholds"]

HUES: tuple[tuple[str, int, int], ...] = (
    ("RedBox", 0, 10),
    ("YellowBox", 20, 38),
    ("GreenBox", 38, 85),
    ("BlueBox", 100, 128),
    ("PurpleBox", 128, 160),
    ("RedBox", 160, 180),
)
"""The coloured classes: a name and a range of OpenCV hue (0 to 179, half degrees), lower bound included."""

FLOOR, WALL, CEILING = "Floor", "Wall", "Ceiling"

CLASSES: tuple[str, ...] = (*dict.fromkeys(name for name, _, _ in HUES), FLOOR, WALL, CEILING)
"""Every class the perceptor names, in the order it claims pixels: a coloured pixel is never floor."""

_PLACES = 1


@dataclass(frozen=True, slots=True)
class Thresholds:
    """Where one class ends and the next begins, set for MiniWorld's default textures and lighting.

    Attributes:
        saturation: least saturation (0-255) of a coloured pixel.
        value: least brightness (0-255) of a coloured pixel; darker ones are shadow.
        texture: least standard deviation of brightness in a ``window`` square of a floor pixel; on the
            rim of the floor, where the square takes in smooth pixels beside it, also the least difference
            of the pixel's own brightness from the square's mean, so that the wall beside the floor, whose
            squares take in tiles, is not floor.
        tint: least mean saturation in a ``window`` square of a wall pixel; below it, ceiling.
        window: the side of the square the texture and the tint are measured over, pixels (odd).
        min_area: the smallest region that is part of a feature, pixels.
    """

    saturation: int = 90
    value: int = 40
    texture: float = 16.0
    tint: float = 4.0
    window: int = 5
    min_area: int = 12

    def __post_init__(self) -> None:
        if self.window < 1 or self.window % 2 == 0:
            raise GymError(f"the texture window is an odd number of pixels, not {self.window}")
        if self.min_area < 1:
            raise GymError(f"the smallest region is at least one pixel, not {self.min_area}")


class MiniWorldPerceptor:
    """Reads a MiniWorld camera frame as one feature per class of surface: boxes by colour, floor, wall, ceiling.

    Args:
        thresholds: where the classes divide (:class:`Thresholds`; MiniWorld's defaults when ``None``).
    """

    def __init__(self, thresholds: Thresholds | None = None) -> None:
        self.thresholds = thresholds if thresholds is not None else Thresholds()

    def classify(self, frame: Any) -> np.ndarray:
        """Each pixel's class, as an index into :data:`CLASSES` (``-1``: none), of the same height and width.

        Raises:
            GymError: ``frame`` is not an RGB image of ``uint8``.
        """
        image = _checked(frame)
        limits = self.thresholds
        hsv = cv2.cvtColor(image, cv2.COLOR_RGB2HSV)
        hue, saturation, value = hsv[:, :, 0], hsv[:, :, 1], hsv[:, :, 2]
        box = (limits.window, limits.window)
        coloured = (saturation >= limits.saturation) & (value >= limits.value)
        grey = (~coloured).astype(np.float32)
        brightness = value.astype(np.float32)
        mean = _local(brightness, grey, box)
        spread = np.sqrt(np.maximum(_local(brightness**2, grey, box) - mean**2, 0))
        tint = _local(saturation.astype(np.float32), grey, box)
        textured = _opened((spread >= limits.texture) & ~coloured)
        core = cv2.erode(textured.astype(np.uint8), np.ones(box, np.uint8), borderType=cv2.BORDER_REPLICATE)
        standing_out = np.abs(brightness - mean) >= limits.texture
        floor = core.astype(bool) | (textured & standing_out)
        masks: dict[str, np.ndarray] = {}
        for name, low, high in HUES:
            here = coloured & (hue >= low) & (hue < high)
            masks[name] = masks[name] | here if name in masks else here
        masks[FLOOR] = floor
        smooth = ~coloured
        masks[WALL] = smooth & (tint >= limits.tint)
        masks[CEILING] = smooth & (tint < limits.tint)
        labels = np.full(image.shape[:2], -1, dtype=np.int32)
        for index, name in enumerate(CLASSES):
            claimed = _regions(_closed(masks[name]), limits.min_area) & (labels < 0)
            labels[claimed] = index
        return labels

    def perceive(self, observation: Any) -> Percept:
        """The features of the camera frame ``observation``: each class present, its size and centroid.

        Raises:
            GymError: ``observation`` is not an RGB image of ``uint8``.
        """
        labels = self.classify(observation)
        features: dict[str, tuple[Number, Number, Number]] = {}
        rows, cols = np.indices(labels.shape)
        for index in sorted(range(len(CLASSES)), key=lambda i: CLASSES[i]):
            where = labels == index
            count = int(where.sum())
            if count < self.thresholds.min_area:
                continue
            x = round(float(cols[where].mean()), _PLACES)
            y = round(float(rows[where].mean()), _PLACES)
            features[CLASSES[index]] = (count, x, y)
        return Percept(features, {})


def _checked(frame: Any) -> np.ndarray:
    image = np.asarray(frame)
    if image.ndim != 3 or image.shape[2] != 3 or image.dtype != np.uint8 or min(image.shape[:2]) < 1:
        raise GymError(
            f"a MiniWorld observation is an RGB frame of uint8, shape (height, width, 3), "
            f"not {image.dtype} of shape {image.shape}"
        )
    return np.ascontiguousarray(image)


_KERNEL = np.ones((3, 3), np.uint8)


def _local(values: np.ndarray, weights: np.ndarray, box: tuple[int, int]) -> np.ndarray:
    """The mean of ``values`` over each pixel's ``box`` square, counting only the pixels ``weights`` marks:
    the grey surfaces' texture and tint, undisturbed by the edge of a box beside them."""
    total = cv2.blur(values * weights, box, borderType=cv2.BORDER_REFLECT)
    share = cv2.blur(weights, box, borderType=cv2.BORDER_REFLECT)
    return np.divide(total, share, out=np.zeros_like(total), where=share > 1e-6)


def _opened(mask: np.ndarray) -> np.ndarray:
    """``mask`` without its lines one or two pixels thin: the edges between smooth surfaces, not texture."""
    return cv2.morphologyEx(mask.astype(np.uint8), cv2.MORPH_OPEN, _KERNEL).astype(bool)


def _closed(mask: np.ndarray) -> np.ndarray:
    """``mask`` with its gaps of a pixel or two filled, so that a texture's speckles join their surface."""
    return cv2.morphologyEx(mask.astype(np.uint8), cv2.MORPH_CLOSE, _KERNEL, borderType=cv2.BORDER_REPLICATE).astype(
        bool
    )


def _regions(mask: np.ndarray, min_area: int) -> np.ndarray:
    """The connected regions of ``mask`` of at least ``min_area`` pixels, together."""
    count, labels, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    if count <= 1:
        return np.zeros(mask.shape, dtype=bool)
    keep = np.zeros(count, dtype=bool)
    keep[1:] = stats[1:, cv2.CC_STAT_AREA] >= min_area
    return keep[labels]
