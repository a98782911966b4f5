"""Tabular Q-learning, online and without resets, rewarded at the goal scene.

The learner acts through the Gymnasium box world (:class:`~.perception.PerceivedEnv`)
and knows the perceived features only, discretised (:class:`~.perception.Discretiser`).
It is epsilon-greedy (ties between equal values broken at random), its values
start at ``q_init`` and it learns with the one-step update

    ``Q(s, a) += alpha * (r + gamma * max Q(s', .) - Q(s, a))``

where ``r`` is 1 when ``s'`` sees the goal scene and 0 otherwise. Reaching the
goal ends a trip (``s'`` is terminal: nothing is bootstrapped from it), but the
robot is never reset: it goes on from the goal, learning all the while.

**Reliably reached.** Q-learning first sees the goal by chance, like the random
walk. It counts as having *learned* the goal once its greedy policy gets there:
every ``check_every`` actions after the first sighting, the greedy policy is
run ``eval_runs`` times from the pose where the robot stood when the goal was
given, on a copy of the environment (its own noise seed a run; the learner's
table, perceptor and robot are left alone, and these actions are not counted).
A run succeeds when it sees the goal within ``eval_limit`` actions, each chosen
greedily from values the learner has actually learned: a run fails as soon as
it meets a state whose values are all equal (the policy does not know what to
do there). The goal is reached *reliably* at the first check where every run
succeeds, and the count is the learning actions performed by then.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sbl_engine.robot.geometry import Pose

from .perception import Discretiser, PerceivedEnv, State

__all__ = ["QResult", "QSettings", "QTable", "epsilon_greedy", "evaluate_greedy", "q_learn", "q_rng"]


@dataclass(frozen=True, slots=True)
class QSettings:
    """The learner's parameters and the test of "reliably reached" (see the module docstring).

    Attributes:
        alpha: the learning rate.
        gamma: the discount.
        epsilon: the probability of a uniformly random action.
        q_init: the value of every state and action not yet updated.
        check_every: learning actions between two evaluations of the greedy policy.
        eval_runs: greedy runs an evaluation makes; all must reach the goal.
        eval_limit: the most actions a greedy run may take.
    """

    alpha: float = 0.5
    gamma: float = 0.9
    epsilon: float = 0.1
    q_init: float = 0.0
    check_every: int = 10
    eval_runs: int = 3
    eval_limit: int = 50


class QTable:
    """Action values by discretised state; a state never updated has ``q_init`` for every action.

    Args:
        n_actions: how many actions there are.
        q_init: the initial value.
    """

    def __init__(self, n_actions: int, q_init: float = 0.0) -> None:
        self.n_actions = n_actions
        self.q_init = q_init
        self._values: dict[State, list[float]] = {}

    def __len__(self) -> int:
        return len(self._values)

    def values(self, state: State) -> tuple[float, ...]:
        """The value of each action in ``state``."""
        row = self._values.get(state)
        return tuple(row) if row is not None else (self.q_init,) * self.n_actions

    def informed(self, state: State) -> bool:
        """Whether the values of ``state`` tell its actions apart (not all equal)."""
        row = self.values(state)
        return max(row) > min(row)

    def best(self, state: State, rng: np.random.Generator | None = None) -> int:
        """A highest-valued action of ``state``: among ties one at random with ``rng``, else the lowest index."""
        row = self.values(state)
        top = max(row)
        ties = [action for action, value in enumerate(row) if value == top]
        return ties[int(rng.integers(len(ties)))] if rng is not None and len(ties) > 1 else ties[0]

    def update(
        self, state: State, action: int, reward: float, after: State, terminal: bool, settings: QSettings
    ) -> float:
        """Move ``Q(state, action)`` towards ``reward`` plus the discounted value of ``after``; the new value."""
        row = self._values.setdefault(state, [self.q_init] * self.n_actions)
        target = reward if terminal else reward + settings.gamma * max(self.values(after))
        row[action] += settings.alpha * (target - row[action])
        return row[action]


def q_rng(seed: int, leg: int = 0) -> np.random.Generator:
    """The learner's random stream (exploration and ties) for ``seed`` and ``leg``."""
    return np.random.Generator(np.random.PCG64([seed, leg, 0x9A1E]))


def epsilon_greedy(table: QTable, state: State, epsilon: float, rng: np.random.Generator) -> int:
    """A uniformly random action with probability ``epsilon``, else a best one (ties at random)."""
    if rng.random() < epsilon:
        return int(rng.integers(table.n_actions))
    return table.best(state, rng)


@dataclass(frozen=True, slots=True)
class QResult:
    """One Q-learning run on one goal.

    Attributes:
        reached: whether the goal was reached reliably within the budget.
        actions: learning actions until it was (the budget when it was not).
        first_seen: actions until the goal scene was first seen, or ``None``.
        visits: how often the goal scene was seen while learning.
        states: states in the table at the end.
        evaluations: greedy evaluations made.
    """

    reached: bool
    actions: int
    first_seen: int | None
    visits: int
    states: int
    evaluations: int


def evaluate_greedy(
    table: QTable, probe: PerceivedEnv, goal: str, start: Pose, seeds: list[int], limit: int, discretiser: Discretiser
) -> bool:
    """Whether the greedy policy of ``table`` reaches ``goal`` from ``start`` in every run (one run a seed).

    Each run resets ``probe`` at ``start`` with its seed and takes at most
    ``limit`` greedy actions; a state whose values are all equal fails the run.
    """
    for seed in seeds:
        observation, steps = probe.reset(seed, start), 0
        while not probe.sees_goal(goal, observation):
            state = discretiser(observation)
            if steps == limit or not table.informed(state):
                return False
            observation, steps = probe.step(table.best(state)), steps + 1
    return True


def q_learn(
    env: PerceivedEnv,
    goal: str,
    budget: int,
    seed: int,
    leg: int = 0,
    settings: QSettings = QSettings(),
    discretiser: Discretiser = Discretiser(),  # noqa: B008 (frozen)
) -> QResult:
    """Learn goal ``goal`` from scratch, from where ``env`` stands, for at most ``budget`` actions.

    Args:
        env: the environment, already reset; the robot goes on from where it stands.
        goal: the goal scene's name.
        budget: the most learning actions.
        seed: seeds the learner's stream (with ``leg``) and the evaluation runs.
        leg: which goal of a sequence this is (a fresh stream and table a leg).
        settings: the learner's parameters.
        discretiser: the state abstraction.
    """
    rng = q_rng(seed, leg)
    table = QTable(env.n_actions, settings.q_init)
    start, state = env.pose, discretiser(env.observation)
    if env.sees_goal(goal):
        return QResult(True, 0, 0, 0, 0, 0)
    probe: PerceivedEnv | None = None
    first_seen: int | None = None
    visits = evaluations = 0
    for done in range(1, budget + 1):
        action = epsilon_greedy(table, state, settings.epsilon, rng)
        observation = env.step(action)
        seen = env.sees_goal(goal, observation)
        after = discretiser(observation)
        table.update(state, action, 1.0 if seen else 0.0, after, seen, settings)
        state = after
        if seen:
            visits += 1
            first_seen = done if first_seen is None else first_seen
        if first_seen is None or done % settings.check_every:
            continue
        probe = env.fork() if probe is None else probe
        probe.adopt(env)
        evaluations += 1
        seeds = [_eval_seed(seed, leg, done, run) for run in range(settings.eval_runs)]
        if evaluate_greedy(table, probe, goal, start, seeds, settings.eval_limit, discretiser):
            return QResult(True, done, first_seen, visits, len(table), evaluations)
    return QResult(False, budget, first_seen, visits, len(table), evaluations)


def _eval_seed(seed: int, leg: int, done: int, run: int) -> int:
    return int(np.random.SeedSequence([seed, leg, done, run, 0xE7A1]).generate_state(1)[0])
