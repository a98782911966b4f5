"""The machine a benchmark ran on: cores, load, and the versions of what does the work.

Figures mean little without the machine that made them, so every suite run
carries this block. The load average is part of it because the project's
machines are shared: a run on a loaded machine reads slower than on an idle one.
"""

from __future__ import annotations

import os
import platform
from typing import Any

__all__ = ["machine"]


def _usable_cores() -> int:
    if hasattr(os, "sched_getaffinity"):
        return len(os.sched_getaffinity(0))
    return os.cpu_count() or 1


def _load_average() -> list[float] | None:
    try:
        return [round(value, 2) for value in os.getloadavg()]
    except (AttributeError, OSError):
        return None


def machine() -> dict[str, Any]:
    """The cores, platform, load average and library versions, as plain JSON data.

    >>> sorted(machine())[:4]
    ['cores', 'cores_usable', 'libyaml', 'load_average']
    """
    import cv2
    import numpy
    import pymunk
    import yaml
    import z3

    from sbl_rules import __version__

    return {
        "cores": os.cpu_count() or 1,
        "cores_usable": _usable_cores(),
        "load_average": _load_average(),
        "platform": platform.platform(),
        "processor": platform.machine(),
        "python": platform.python_version(),
        "numpy": numpy.__version__,
        "opencv": cv2.__version__,
        "pymunk": pymunk.version,
        "z3": z3.get_version_string(),
        "pyyaml": yaml.__version__,
        "libyaml": bool(getattr(yaml, "__with_libyaml__", False)),
        "sbl": __version__,
    }
