"""The robot layer's error: a bad world name, action label or goal name."""

from __future__ import annotations

from sbl_rules.errors import SblError

__all__ = ["RobotError"]


class RobotError(SblError, ValueError):
    """A request the simulated robot cannot serve: unknown world, action, goal or pose."""
