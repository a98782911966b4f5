"""MiniGrid environments as worlds: ``minigrid_world("MiniGrid-Empty-8x8-v0", seed)``.

The world is :class:`~.world.GymWorld` over ``gymnasium.make(env_id)`` with the
:class:`~.minigrid_view.MiniGridPerceptor`. Unless the actions are given, the
agent is offered those that can change something in the layout of its first
episode (:func:`minigrid_actions`): MiniGrid's ``DONE`` never does (it only ends
nothing and costs a step), and in a layout without objects to carry or doors
to open ``PICKUP``, ``DROP`` and ``TOGGLE`` do nothing either, so they would
only dilute exploration: Empty, LavaGap and the crossings offer ``LEFT``,
``RIGHT`` and ``FORWARD``; DoorKey also ``PICKUP``, ``DROP`` and ``TOGGLE``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import gymnasium

from sbl_rules.ops import Op

from .errors import GymError
from .making import make
from .minigrid_view import INSTALL, VIEW_PRIORITY, MiniGridPerceptor
from .world import GymWorld

__all__ = ["NAVIGATION", "minigrid_actions", "minigrid_world"]

NAVIGATION = ("LEFT", "RIGHT", "FORWARD")
"""The actions that move the agent: offered in every MiniGrid world by default."""

_CARRYING = ("PICKUP", "DROP")
_TOGGLING = ("TOGGLE",)
_TOGGLED = frozenset({"door", "box"})


def minigrid_actions(env: gymnasium.Env[Any, Any]) -> tuple[str, ...]:
    """The actions that can change something in ``env``'s current layout (it must have been reset).

    :data:`NAVIGATION`, with ``PICKUP`` and ``DROP`` when the layout holds an object the
    agent can pick up, and ``TOGGLE`` when it holds a door or a box.
    """
    grid = getattr(env.unwrapped, "grid", None)
    objects = [obj for obj in getattr(grid, "grid", ()) if obj is not None]
    actions = list(NAVIGATION)
    if any(obj.can_pickup() for obj in objects):
        actions.extend(_CARRYING)
    if any(obj.type in _TOGGLED for obj in objects):
        actions.extend(_TOGGLING)
    return tuple(actions)


def minigrid_world(
    env_id: str,
    seed: int | None = 0,
    *,
    actions: Sequence[str] | None = None,
    heading: bool = False,
    endings: bool = True,
    priority: Sequence[Op] | None = VIEW_PRIORITY,
) -> GymWorld:
    """The MiniGrid environment ``env_id`` as a world, its first episode drawn from ``seed``.

    Args:
        env_id: a registered MiniGrid id, e.g. ``"MiniGrid-Empty-8x8-v0"``.
        seed: the seed of the first reset.
        actions: the action labels to offer (``LEFT``, ``RIGHT``, ``FORWARD``, ``PICKUP``, ``DROP``,
            ``TOGGLE``, ``DONE``); :func:`minigrid_actions` when ``None``.
        heading: perceive the agent's compass direction as the sensor ``Heading``.
        endings: perceive how a step ended the episode (:class:`~.world.GymWorld`).
        priority: the operator priority the world asks of the learner (``None``: the learner's own).

    Raises:
        GymError: MiniGrid is not installed, ``env_id`` is unknown or not a MiniGrid environment,
            or an action is unknown.
    """
    spec = f"minigrid:{env_id}"
    try:
        import minigrid
    except ImportError:
        raise GymError(f"world {spec} needs MiniGrid: {INSTALL}") from None
    env = make(env_id, spec)
    if not isinstance(env.unwrapped, minigrid.minigrid_env.MiniGridEnv):
        raise GymError(f"world {spec}: {env_id} is not a MiniGrid environment")
    if actions is None:
        env.reset(seed=seed)
        actions = minigrid_actions(env)
    perceptor = MiniGridPerceptor(heading=heading)
    return GymWorld(env, perceptor, seed=seed, actions=actions, endings=endings, priority=priority)
