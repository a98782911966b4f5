"""Small timing helpers: medians and percentiles of repeated runs, one core for the robot.

Every figure of the suite is a median (or a percentile) of several runs, so a
single stall of a shared machine moves it little.
"""

from __future__ import annotations

import math
import os
import statistics
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager

__all__ = ["Clock", "median_seconds", "one_core", "percentile", "samples"]


Clock = Callable[[], float]


def samples(run: Callable[[], object], repeats: int, clock: Clock = time.perf_counter) -> list[float]:
    """The seconds of each of ``repeats`` calls of ``run`` by ``clock``, in call order.

    The default clock is the wall clock; :func:`time.process_time` counts only
    this process's processor time, which a busy machine inflates far less.
    """
    times = []
    for _ in range(max(1, repeats)):
        start = clock()
        run()
        times.append(clock() - start)
    return times


def median_seconds(run: Callable[[], object], repeats: int, clock: Clock = time.perf_counter) -> float:
    """The median seconds of ``repeats`` calls of ``run`` by ``clock``."""
    return statistics.median(samples(run, repeats, clock))


def percentile(values: Sequence[float], fraction: float) -> float:
    """The nearest-rank ``fraction`` percentile of ``values`` (``0.9`` is the 90th).

    >>> percentile([5.0, 1.0, 3.0, 2.0, 4.0], 0.9)
    5.0
    """
    ordered = sorted(values)
    rank = max(1, math.ceil(fraction * len(ordered)))
    return ordered[rank - 1]


@contextmanager
def one_core() -> Iterator[int | None]:
    """Run the block on one CPU with one OpenCV thread; yields that CPU (``None`` where the OS cannot pin).

    The robot's figures are per frame of a robot that runs on one core; pinning
    keeps OpenCV from spreading a frame over the cores other work is using.
    The affinity and OpenCV's thread count are restored afterwards.
    """
    import cv2

    threads = cv2.getNumThreads()
    allowed = os.sched_getaffinity(0) if hasattr(os, "sched_setaffinity") else None
    cpu = None
    try:
        if allowed is not None:
            cpu = min(allowed)
            os.sched_setaffinity(0, {cpu})
        cv2.setNumThreads(1)
        yield cpu
    finally:
        cv2.setNumThreads(threads)
        if allowed is not None:
            os.sched_setaffinity(0, allowed)
