"""The learned model converges: surprises recede, rules stay short (section VII's test of success)."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_engine.experiments.symbolic import grid_world
from sbl_engine.learner import ActionChosen, Agent, RuleBranched, Surprise
from sbl_engine.prover import check_model
from sbl_engine.settings import Settings


@settings(max_examples=4, deadline=None, derandomize=True)
@given(st.integers(0, 10_000))
def test_a_life_in_the_observed_grid_has_no_surprise_in_its_last_500_actions(seed):
    agent = Agent(grid_world("grid-observed", seed), seed=seed)
    late = 0
    for step in range(2000):
        events = agent.step()
        if step >= 1500:
            late += any(isinstance(event, Surprise) for event in events)
    assert late == 0
    conditions = [sum(1 for _ in rule.conditions.atoms()) for rule in agent.rules if not rule.abstract]
    assert max(conditions) <= 8


@settings(max_examples=3, deadline=None, derandomize=True)
@given(st.integers(0, 10_000))
def test_without_a_goal_exploration_tries_what_was_never_tried_from_here_first(seed):
    agent = Agent(grid_world("grid-observed", seed), seed=seed, exploration="random")
    tried: dict[object, set[str]] = {}
    fresh = 0
    for _ in range(300):
        before = agent.observation
        (action,) = [event.action for event in agent.step() if isinstance(event, ActionChosen)]
        done = tried.setdefault(before, set())
        assert action not in done or done >= set(agent.actions)
        fresh += action not in done
        done.add(action)
    assert fresh > 100


def test_surprises_recede_in_the_grid_that_hides_the_pose():
    agent = Agent(grid_world("grid", 5), seed=5)
    windows = []
    for _ in range(4):
        windows.append(0)
        for _ in range(300):
            windows[-1] += any(isinstance(event, Surprise) for event in agent.step())
    assert windows[-1] < windows[0] / 2


def test_a_region_no_clause_divides_makes_the_pair_one_probabilistic_rule():
    agent = Agent(grid_world("grid", 1), seed=1, settings=Settings.of(verify=True))
    joined = []
    for _ in range(1500):
        joined.extend(event for event in agent.step() if isinstance(event, RuleBranched))
    assert joined
    for event in joined:
        rule = agent.memory.get(event.rule.id)
        assert rule is not None and rule.complement is None and len(rule.branches) >= 2
        assert all(agent.memory.get(removed) is None for removed in event.removed)
    assert check_model(agent.to_model()) == []
