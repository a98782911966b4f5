"""Success counting shared by every learner: the first success and 80 % over a sliding window of episodes.

An episode is a success when it ended by reaching the goal (a positive return, or ``info["is_success"]``).
A learner reaches the rate when the last :data:`WINDOW` episodes to end hold at least
:data:`RATE` of successes: with a window of 20 and a rate of 0.8, 16 of the last 20; a window is judged
only once full, so the rate is never reached before 20 episodes have ended. Steps are environment
steps, counted when the episode ends.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

__all__ = ["CURVE_POINTS", "RATE", "WINDOW", "SuccessWindow", "thinned"]

WINDOW = 20
"""How many of the latest episodes the success rate is taken over."""

RATE = 0.8
"""The success rate to reach over the window."""

CURVE_POINTS = 200
"""The most points of a learning curve kept in a report."""


@dataclass
class SuccessWindow:
    """Episodes as they end, and the steps at which the first success and the rate were reached.

    Args:
        window: the number of latest episodes the rate is taken over.
        rate: the share of successes to reach, between 0 and 1.

    Raises:
        ValueError: the window is not positive or the rate is not in ``(0, 1]``.
    """

    window: int = WINDOW
    rate: float = RATE
    episodes: int = 0
    successes: int = 0
    first_success: int | None = None
    """The environment steps by the end of the first successful episode."""
    rate_reached: int | None = None
    """The environment steps by the end of the episode that first filled the window with enough successes."""
    best: float | None = None
    """The highest success rate over a full window so far (``None`` before the window is first full)."""
    curve: list[tuple[int, float]] = field(default_factory=list)
    """``(steps, rate)`` at the end of every episode that found the window full: the learning curve."""
    _latest: deque[bool] = field(default_factory=deque, repr=False)

    def __post_init__(self) -> None:
        if self.window < 1:
            raise ValueError(f"the window must hold at least one episode, not {self.window}")
        if not 0 < self.rate <= 1:
            raise ValueError(f"the rate must be in (0, 1], not {self.rate}")
        self._latest = deque(maxlen=self.window)

    @property
    def needed(self) -> int:
        """The successes a full window must hold to reach the rate."""
        return _ceil(self.rate * self.window)

    @property
    def current(self) -> float | None:
        """The success rate over the last full window, or ``None`` before the window is full."""
        if len(self._latest) < self.window:
            return None
        return sum(self._latest) / self.window

    @property
    def reached(self) -> bool:
        """Whether the rate has been reached."""
        return self.rate_reached is not None

    def record(self, success: bool, steps: int) -> bool:
        """Count an episode that ended after ``steps`` environment steps; whether the rate is reached (now or
        before)."""
        self.episodes += 1
        self._latest.append(bool(success))
        if success:
            self.successes += 1
            if self.first_success is None:
                self.first_success = steps
        if len(self._latest) == self.window:
            hits = sum(self._latest)
            self.best = max(self.best or 0.0, hits / self.window)
            self.curve.append((steps, hits / self.window))
            if self.rate_reached is None and hits >= self.needed:
                self.rate_reached = steps
        return self.reached

    def figures(self) -> dict[str, object]:
        """The counts as plain JSON data."""
        return {
            "episodes": self.episodes,
            "successes": self.successes,
            "first_success": self.first_success,
            "rate_reached": self.rate_reached,
            "best_rate": None if self.best is None else round(self.best, 4),
            "curve": [[steps, round(rate, 4)] for steps, rate in thinned(self.curve)],
        }


def thinned(points: list[tuple[int, float]], most: int = CURVE_POINTS) -> list[tuple[int, float]]:
    """At most ``most`` of ``points``, evenly spread, the first and the last always kept."""
    if len(points) <= most:
        return list(points)
    last = len(points) - 1
    picked = sorted({round(i * last / (most - 1)) for i in range(most)})
    return [points[i] for i in picked]


def _ceil(value: float) -> int:
    """``value`` rounded up, robust to a product such as ``0.8 * 20`` landing a hair above 16."""
    rounded = round(value)
    return rounded if abs(value - rounded) < 1e-9 else int(value) + (value > int(value))
