"""MiniWorld environments as worlds: ``miniworld_world("MiniWorld-OneRoom-v0", seed)``.

The world is :class:`~.world.GymWorld` over ``gymnasium.make(env_id)`` with the
:class:`~.miniworld_view.MiniWorldPerceptor` reading its camera frames. MiniWorld
renders with OpenGL through pyglet; the world sets pyglet headless before MiniWorld
is first imported, so that it renders off-screen (EGL) with no display.

The actions are labelled as the MiniGrid world's are (:data:`LABELS`): MiniWorld's
``turn_left``, ``turn_right``, ``move_forward``, ``move_back``, ``pickup``, ``drop``,
``toggle`` and ``done`` are ``LEFT``, ``RIGHT``, ``FORWARD``, ``BACKWARD``, ``PICKUP``,
``DROP``, ``TOGGLE`` and ``DONE``, as many of them as the environment offers
(``OneRoom`` and ``Hallway`` offer the first three).

The camera's features jitter by a pixel or two from frame to frame as the
textures shimmer, so the world asks the learner not to notice centroid shifts of a
pixel or less, nor size changes of at most 5 % (:data:`SIGNIFICANCE`).
"""

from __future__ import annotations

import contextlib
import io
from collections.abc import Sequence

from sbl_engine.learner.surprise import Significance
from sbl_rules.ops import Op

from .errors import GymError
from .making import make
from .miniworld_view import MiniWorldPerceptor, Thresholds
from .world import GymWorld

__all__ = ["INSTALL", "LABELS", "SIGNIFICANCE", "miniworld_world"]

INSTALL = "pip install 'sbl[miniworld]'"
"""How to install MiniWorld with sbl."""

LABELS = ("LEFT", "RIGHT", "FORWARD", "BACKWARD", "PICKUP", "DROP", "TOGGLE", "DONE")
"""The action labels, in the order of MiniWorld's ``Actions``."""

SIGNIFICANCE = Significance(size=0.05, position=1.0)
"""The smallest differences the learner notices in a MiniWorld world: more than 5 % of a size, more than a
pixel of a centroid."""


def miniworld_world(
    env_id: str,
    seed: int | None = 0,
    *,
    actions: Sequence[str] | None = None,
    endings: bool = True,
    priority: Sequence[Op] | None = None,
    thresholds: Thresholds | None = None,
) -> GymWorld:
    """The MiniWorld environment ``env_id`` as a world, its first episode drawn from ``seed``.

    Args:
        env_id: a registered MiniWorld id, e.g. ``"MiniWorld-OneRoom-v0"``.
        seed: the seed of the first reset.
        actions: the action labels to offer (of :data:`LABELS`); all the environment's when ``None``.
        endings: perceive how a step ended the episode (:class:`~.world.GymWorld`).
        priority: the operator priority the world asks of the learner (``None``: the learner's own, the
            paper's for a camera).
        thresholds: where the perceptor's classes divide (MiniWorld's defaults when ``None``).

    Raises:
        GymError: MiniWorld is not installed, ``env_id`` is unknown or not a MiniWorld environment,
            or an action is unknown.
    """
    spec = f"miniworld:{env_id}"
    miniworld = _imported(spec)
    with contextlib.redirect_stdout(io.StringIO()):
        env = make(env_id, spec)
    if not isinstance(env.unwrapped, miniworld.miniworld.MiniWorldEnv):
        raise GymError(f"world {spec}: {env_id} is not a MiniWorld environment")
    count = int(env.action_space.n)  # type: ignore[attr-defined]
    if count > len(LABELS):
        raise GymError(f"world {spec}: {count} actions, but MiniWorld names only {len(LABELS)}")
    return GymWorld(
        env,
        MiniWorldPerceptor(thresholds),
        seed=seed,
        actions=actions,
        labels=LABELS[:count],
        endings=endings,
        priority=priority,
        significance=SIGNIFICANCE,
    )


def _imported(spec: str):  # type: ignore[no-untyped-def]
    """MiniWorld, imported with pyglet set headless first, and the prover's z3 loaded before it.

    MiniWorld's OpenGL context loads Mesa, and with it LLVM's C++ library; z3, loaded after it,
    can bind to LLVM's C++ symbols instead of its own and abort the process in the middle of a
    proof. Loaded first, z3 keeps its own.

    Raises:
        GymError: MiniWorld or pyglet is not installed.
    """
    import z3  # noqa: F401

    try:
        import pyglet

        pyglet.options["headless"] = True
        import miniworld
        import miniworld.miniworld
    except ImportError:
        raise GymError(f"world {spec} needs MiniWorld: {INSTALL}") from None
    return miniworld
