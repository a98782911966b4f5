"""PPO and DQN from stable-baselines3, trained with a callback that counts episodes and stops at the rate.

PPO takes the RL Zoo's MiniGrid settings (8 environments in one process, 128 steps each a rollout,
minibatches of 64, 10 epochs, learning rate 2.5e-4, clip 0.2, GAE 0.95, no entropy bonus, observations
and rewards normalised by ``VecNormalize``); DQN takes stable-baselines3's defaults with one environment,
its replay buffer no larger than the budget (it then holds every transition, as the default 1,000,000
would). Both use an MLP on MiniGrid's flat observation and ``MultiInputPolicy`` (a CNN on the image) in
the box world. Every episode is counted by :class:`~.window.SuccessWindow` as it ends, from the
``Monitor``'s undiscounted return (or ``info["is_success"]`` when the environment gives it), at the
total environment steps of the vector step that ended it; training stops once the rate is reached or
after the budget.

stable-baselines3 and torch are imported only by :func:`train`: ``pip install '.[rl]'``.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

from .envs import EnvSpec, rl_env
from .window import RATE, WINDOW, SuccessWindow

__all__ = ["ALGOS", "INSTALL", "PPO_SETTINGS", "missing_rl", "train"]

ALGOS = ("ppo", "dqn")
"""The reinforcement learners, in the order they run."""

INSTALL = "pip install '.[rl]'"
"""How to install what :func:`train` needs."""

PPO_SETTINGS: dict[str, Any] = {
    "n_steps": 128,
    "batch_size": 64,
    "gae_lambda": 0.95,
    "gamma": 0.99,
    "n_epochs": 10,
    "ent_coef": 0.0,
    "learning_rate": 2.5e-4,
    "clip_range": 0.2,
}
"""PPO's settings beside its defaults (the RL Zoo's for MiniGrid)."""

PPO_ENVS = 8
"""PPO's parallel environments (stepped one after another in one process)."""


def missing_rl() -> str | None:
    """The first package of the ``rl`` extra that cannot be imported, or ``None`` when all can."""
    import importlib.util

    for module in ("stable_baselines3", "torch"):
        if importlib.util.find_spec(module) is None:
            return module.replace("_", "-")
    return None


def train(
    algo: str,
    spec: EnvSpec,
    seed: int,
    budget: int,
    *,
    window: int = WINDOW,
    rate: float = RATE,
    on_episode: Callable[[SuccessWindow], None] | None = None,
) -> dict[str, object]:
    """Train ``algo`` on ``spec`` from ``seed`` for at most ``budget`` environment steps, stopping at the rate.

    Returns the run's figures: the counts of :meth:`SuccessWindow.figures`, the steps trained, the wall time
    of training and the settings.

    Raises:
        ValueError: an unknown algorithm.
        ImportError: stable-baselines3 or torch is missing.
    """
    if algo not in ALGOS:
        raise ValueError(f"unknown algorithm {algo!r}: expected one of {', '.join(ALGOS)}")
    import torch
    from stable_baselines3 import DQN, PPO
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import VecNormalize

    torch.set_num_threads(1)
    counting = SuccessWindow(window, rate)

    class Counting(BaseCallback):
        """Counts each episode as it ends; stops training once the rate is reached."""

        def _on_step(self) -> bool:
            for done, info in zip(self.locals["dones"], self.locals["infos"], strict=True):
                if done:
                    counting.record(_succeeded(info), self.num_timesteps)
                    if on_episode is not None:
                        on_episode(counting)
            return not counting.reached

    policy = "MlpPolicy" if spec.family == "minigrid" else "MultiInputPolicy"
    settings: dict[str, Any]
    if algo == "ppo":
        venv = make_vec_env(lambda: rl_env(spec), n_envs=PPO_ENVS, seed=seed)
        if spec.family == "minigrid":
            venv = VecNormalize(venv)
        settings = dict(PPO_SETTINGS)
        model: Any = PPO(policy, venv, seed=seed, device="cpu", verbose=0, **settings)
        settings.update(n_envs=PPO_ENVS, normalize=spec.family == "minigrid")
    else:
        venv = make_vec_env(lambda: rl_env(spec), n_envs=1, seed=seed)
        settings = {"buffer_size": min(1_000_000, budget)}
        model = DQN(policy, venv, seed=seed, device="cpu", verbose=0, **settings)
        settings.update(n_envs=1)
    start = time.perf_counter()
    model.learn(total_timesteps=budget, callback=Counting())
    seconds = time.perf_counter() - start
    venv.close()
    return {
        **counting.figures(),
        "steps": int(model.num_timesteps),
        "seconds": round(seconds, 3),
        "settings": {**settings, "policy": policy},
    }


def _succeeded(info: dict[str, Any]) -> bool:
    """Whether the episode whose last step gave ``info`` ended by reaching the goal."""
    if "is_success" in info:
        return bool(info["is_success"])
    return float(info["episode"]["r"]) > 0
