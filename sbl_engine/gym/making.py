"""Making a registered Gymnasium environment for a world, with an error that names the world."""

from __future__ import annotations

from typing import Any

import gymnasium

from .errors import GymError

__all__ = ["make"]


def make(env_id: str, spec: str) -> gymnasium.Env[Any, Any]:
    """``gymnasium.make(env_id)`` for the world ``spec``.

    Raises:
        GymError: no environment is registered as ``env_id``, or the module it names cannot be imported.
    """
    try:
        return gymnasium.make(env_id)
    except (gymnasium.error.Error, ImportError) as error:
        raise GymError(f"world {spec}: no environment {env_id!r} ({error})") from None
