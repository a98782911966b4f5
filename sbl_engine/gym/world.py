"""A Gymnasium environment as the learner's :class:`~sbl_engine.environment.Environment`.

:class:`GymWorld` offers the labels of the environment's discrete actions
(:func:`~.actions.env_labels`, restricted on request), steps the environment by
label, and shows each observation through a :class:`~.perceptor.Perceptor`,
with what else the step returned as sensors: the last reward as ``Reward``, and
how the step ended the episode as ``Terminated`` and ``Truncated`` (1 or 0; all
three 0 after a reset). A goal such as ``(Reward, >, 0)`` is then an ordinary
condition clause.

The learner's life is one and has no reset (section II), while a Gymnasium
environment's life is cut into episodes. The world resets the environment
itself, as Gymnasium's vector environments do by default (next-step autoreset):

* the step that ends an episode (terminated or truncated) is seen as every
  other: :meth:`GymWorld.observe` returns its observation, its reward included,
  so the learner is surprised by it and may learn what earned the reward;
* the next :meth:`GymWorld.perform` resets the environment instead of stepping
  it: the action is not carried out, and what follows is the first observation
  of the next episode, with ``Reward`` 0.

Resetting at once instead would hide the ending observation, and with it the
reward, from the learner. With next-step resetting the learner sees an episode
end followed by a jump to a new start that any action brings about, which is
what happened. The ending sensors tell the learner where such a jump starts: an
episode that ends without a reward (MiniGrid's lava, a time limit) would
otherwise end in an observation like any other, and the jump that follows would
be a surprise no condition explains, in the rules of whichever action came next.

Everything is drawn from the seed given to the first reset; later resets go on
with the environment's own random stream. The same environment, perceptor and
seed give the same life.

>>> import gymnasium
>>> from sbl_engine.gym import VectorPerceptor
>>> world = GymWorld(gymnasium.make("CartPole-v1"), VectorPerceptor(), seed=0)
>>> world.actions
('A0', 'A1')
>>> sorted(world.observe().sensors)
['Reward', 'S0', 'S1', 'S2', 'S3', 'Terminated', 'Truncated']
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import gymnasium

from sbl_engine.learner.surprise import Significance
from sbl_rules import ModelError, Observation
from sbl_rules.ops import Op

from .actions import checked_labels, chosen_actions, discrete_space, env_labels
from .errors import GymError
from .perceptor import Perceptor

__all__ = ["ENDINGS", "REWARD", "TERMINATED", "TRUNCATED", "GymWorld"]

REWARD = "Reward"
"""The name of the sensor that reads the environment's last reward."""

TERMINATED = "Terminated"
"""The name of the sensor that reads 1 when the last step ended the episode in a terminal state, else 0."""

TRUNCATED = "Truncated"
"""The name of the sensor that reads 1 when the last step ended the episode by a limit (of time), else 0."""

ENDINGS = (TERMINATED, TRUNCATED)
"""The sensors of an episode's end, with ``endings``."""


class GymWorld:
    """A Gymnasium environment with a discrete action space, as the learner meets it.

    Args:
        env: the environment; the world resets it at once with ``seed``.
        perceptor: reads each of its observations as features and sensors.
        seed: the seed of the first reset (``None``: unseeded, so not repeatable).
        actions: the labels of the actions to offer (all the environment's when ``None``),
            kept in the environment's order.
        labels: a label for each of the environment's actions, in index order, instead of
            the environment's own (:func:`~.actions.env_labels`).
        endings: perceive how the last step ended the episode as the sensors :data:`TERMINATED`
            and :data:`TRUNCATED` (1 or 0).
        priority: the comparison operators the perceptor's features call for, highest first, for the
            learner's surprise analysis; ``None``: the learner's own (the paper's, for a camera).
        significance: the smallest differences of the perceptor's readings the learner should notice (a
            camera's jitter is no change); ``None``: every difference.

    Raises:
        GymError: the action space is not discrete, a label is unusable or unknown.
    """

    def __init__(
        self,
        env: gymnasium.Env[Any, Any],
        perceptor: Perceptor,
        *,
        seed: int | None = 0,
        actions: Sequence[str] | None = None,
        labels: Sequence[str] | None = None,
        endings: bool = True,
        priority: Sequence[Op] | None = None,
        significance: Significance | None = None,
    ) -> None:
        space = discrete_space(env)
        every = env_labels(env) if labels is None else checked_labels(labels, int(space.n))
        offered = chosen_actions(every, actions)
        self.env = env
        """The Gymnasium environment underneath."""
        self.perceptor = perceptor
        self.endings = endings
        self.priority = tuple(priority) if priority is not None else None
        """The operator priority the world's features call for, or ``None``."""
        self.significance = significance
        """The smallest differences the world's readings call for the learner to notice, or ``None``."""
        self._labels = tuple(every[i] for i in offered)
        self._index = {every[i]: int(space.start) + i for i in offered}
        self._episodes = 0
        self._steps = 0
        self._ended = False
        raw, _ = env.reset(seed=seed)
        self._set(raw, 0.0, False, False)

    @property
    def actions(self) -> tuple[str, ...]:
        """The labels of the offered actions."""
        return self._labels

    @property
    def episodes(self) -> int:
        """How many episodes have ended so far (terminated or truncated)."""
        return self._episodes

    @property
    def steps(self) -> int:
        """How many times the environment was stepped (a perform that resets does not step it)."""
        return self._steps

    @property
    def ended(self) -> bool:
        """Whether the last step ended an episode, so that the next perform resets."""
        return self._ended

    @property
    def last_observation(self) -> Any:
        """The environment's own last observation, before perception."""
        return self._raw

    def observe(self) -> Observation:
        """What the perceptor makes of the last observation, with the last reward as ``Reward``."""
        return self._observation

    def perform(self, action: str) -> None:
        """Step the environment with ``action``; after an episode's end, reset it instead.

        Raises:
            GymError: ``action`` is not one of :attr:`actions`.
        """
        try:
            index = self._index[action]
        except KeyError:
            raise GymError(f"unknown action {action!r}: the world's actions are {', '.join(self._labels)}") from None
        if self._ended:
            raw, _ = self.env.reset()
            self._ended = False
            self._set(raw, 0.0, False, False)
            return
        raw, reward, terminated, truncated, _ = self.env.step(index)
        self._steps += 1
        if terminated or truncated:
            self._ended = True
            self._episodes += 1
        self._set(raw, float(reward), bool(terminated), bool(truncated))

    def _set(self, raw: Any, reward: float, terminated: bool, truncated: bool) -> None:
        if not math.isfinite(reward):
            raise GymError(f"the environment gave the reward {reward!r}, not a finite number")
        percept = self.perceptor.perceive(raw)
        sensors: dict[str, float | int] = {REWARD: reward}
        if self.endings:
            sensors.update({TERMINATED: int(terminated), TRUNCATED: int(truncated)})
        for name in sensors:
            if name in percept.features or name in percept.sensors:
                raise GymError(f"the perceptor may not name {name!r}: the world reads that sensor itself")
        try:
            self._observation = Observation(percept.features, {**percept.sensors, **sensors})
        except ModelError as error:
            raise GymError(f"the perceptor's percept is not an observation: {error}") from None
        self._raw = raw
