"""The Gymnasium layer's error: an unusable environment, spec, action or observation."""

from __future__ import annotations

from sbl_rules.errors import SblError

__all__ = ["GymError"]


class GymError(SblError, ValueError):
    """A request the Gymnasium adapter cannot serve: unknown spec or action, an unusable space or observation."""
