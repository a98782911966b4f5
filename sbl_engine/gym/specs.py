"""Worlds named by a spec string ``FAMILY:ENV_ID``: ``minigrid:MiniGrid-Empty-8x8-v0``, ``gym:CartPole-v1``,
``miniworld:MiniWorld-OneRoom-v0``.

The family says how the environment's observations are perceived:

* ``minigrid``: a MiniGrid environment through the grid view's perceptor (:func:`~.minigrid_world.minigrid_world`);
* ``miniworld``: a MiniWorld environment through the camera frame's perceptor
  (:func:`~.miniworld_world.miniworld_world`);
* ``gym``: any registered environment whose observations are flat numeric vectors (a one-dimensional
  ``Box`` space) or numbers (a ``Discrete`` space), one sensor per component
  (:class:`~.perceptor.VectorPerceptor`).
"""

from __future__ import annotations

from collections.abc import Sequence

from gymnasium import spaces

from .errors import GymError
from .making import make
from .minigrid_world import minigrid_world
from .miniworld_world import miniworld_world
from .perceptor import VectorPerceptor
from .world import GymWorld

__all__ = ["FAMILIES", "gym_world", "is_gym_spec"]

FAMILIES = ("minigrid", "miniworld", "gym")
"""The families of spec strings."""


def is_gym_spec(spec: str) -> bool:
    """Whether ``spec`` names a world of one of the :data:`FAMILIES` (``FAMILY:...``)."""
    family, colon, _ = spec.partition(":")
    return bool(colon) and family in FAMILIES


def gym_world(spec: str, seed: int | None = 0, *, actions: Sequence[str] | None = None) -> GymWorld:
    """The world named by ``spec``, its first episode drawn from ``seed``, offering ``actions`` (the family's
    default when ``None``).

    Raises:
        GymError: the spec is malformed or of no known family, the family's package is missing, the
            environment is unknown, or it cannot be perceived.
    """
    family, colon, env_id = spec.partition(":")
    if not colon or not env_id or family not in FAMILIES:
        raise GymError(f"world {spec!r}: expected FAMILY:ENV_ID with a family among {', '.join(FAMILIES)}")
    if family == "minigrid":
        return minigrid_world(env_id, seed, actions=actions)
    if family == "miniworld":
        return miniworld_world(env_id, seed, actions=actions)
    env = make(env_id, spec)
    space = env.observation_space
    if not isinstance(space, spaces.Discrete) and not (isinstance(space, spaces.Box) and len(space.shape) == 1):
        raise GymError(f"world {spec}: observations of {space} are neither a flat vector nor a number")
    return GymWorld(env, VectorPerceptor(), seed=seed, actions=actions)
