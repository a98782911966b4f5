"""The learner's whole state saves to every model file format and resumes exactly."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from paper import PAPER_ROBOT

from sbl_engine.learner import Agent
from sbl_engine.settings import Settings
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import Condition, ModelError, WorldModel
from sbl_rules.io import dumps, dumps_yaml, load_model, loads, save_model

ROOT = Path(__file__).resolve().parent.parent
FORMATS = ("yaml", "json", "sbl")
SNAPSHOT = (7, 24, 20)
"""A life (seed, steps, goal after) that ends with a goal, a planning failure and a failed transition."""

PAPER = PAPER_ROBOT
"""The paper's robot: every action drawn alike, no step towards a nearest forecast, a goal reached when seen."""


def fresh(seed: int, pose: tuple[int, int, int] = (1, 3, 0)) -> tuple[SymbolicWorld, Agent]:
    world = SymbolicWorld(pose=pose)
    return world, Agent(world, seed=seed, world="symbolic", settings=PAPER)


def life(seed: int, steps: int, goal_at: int) -> tuple[SymbolicWorld, Agent]:
    """An agent that explores ``goal_at`` steps, then seeks a goal scene, ``steps`` steps in all."""
    world, agent = fresh(seed)
    agent.run(min(steps, goal_at))
    if steps > goal_at:
        agent.set_goal(world.scene_at((0, 4, 4)))
        agent.run(steps - goal_at)
    return world, agent


@pytest.mark.parametrize("extension", [".yaml", ".json", ".sbl"])
@pytest.mark.parametrize(("seed", "goal_at", "before", "after"), [(0, 60, 70, 50), (3, 60, 110, 40), (4, 20, 22, 40)])
def test_a_learner_saved_to_a_file_resumes_exactly(tmp_path, extension, seed, goal_at, before, after):
    _, whole = life(seed, before + after, goal_at=goal_at)
    world, first = life(seed, before, goal_at=goal_at)
    path = tmp_path / f"m{extension}"
    save_model(first.to_model(), path)
    loaded = load_model(path)
    assert loaded == first.to_model() and loaded.learner == first.state()
    resumed = Agent.resume(loaded, environment=SymbolicWorld(pose=world.pose))
    assert resumed.state() == first.state()
    resumed.run(after)
    assert dumps_yaml(resumed.to_model()) == dumps_yaml(whole.to_model())
    assert resumed.counters == whole.counters


def _during_a_plan(goal, longer_than):
    """The life of the first seed (2-11) caught following a plan with more than ``longer_than`` steps to go."""
    for seed in range(2, 12):
        world, agent = fresh(seed, pose=(2, 3, 0))
        agent.run(400)
        agent.set_goal(world.scene_at(goal) if isinstance(goal, tuple) else goal)
        for _ in range(30):
            agent.step()
            if agent.plan is not None and len(agent.plan) > longer_than:
                return world, agent
    raise AssertionError(f"no seed of 2-11 follows a plan to {goal}")


@pytest.mark.parametrize(
    ("goal", "longer_than"), [((1, 0, 0), 0), (Condition("RedWall", ">", 4000), 0)], ids=["scene", "condition"]
)
def test_a_snapshot_during_a_plan_resumes_the_plan_from_every_format(tmp_path, goal, longer_than):
    world, agent = _during_a_plan(goal, longer_than)
    state = agent.state()
    assert state.plan and agent.goal is not None
    assert (state.goal_scene is None) == isinstance(goal, Condition) and (state.goal_condition is None) != (
        state.goal_scene is None
    )
    for extension in (".yaml", ".json", ".sbl"):
        save_model(agent.to_model(), tmp_path / f"m{extension}")
    resumed = [
        Agent.resume(load_model(tmp_path / f"m{extension}"), environment=SymbolicWorld(pose=world.pose))
        for extension in (".yaml", ".json", ".sbl")
    ]
    assert all(other.plan == agent.plan for other in resumed)
    expected = [agent.step() for _ in range(40)]
    assert all([other.step() for _ in range(40)] == expected for other in resumed)
    assert all(dumps_yaml(other.to_model()) == dumps_yaml(agent.to_model()) for other in resumed)


@pytest.mark.parametrize("format", FORMATS)
def test_the_same_seed_saves_the_same_bytes(tmp_path, format):
    texts = []
    for run in ("a", "b"):
        _, agent = life(*SNAPSHOT)
        path = tmp_path / f"{run}.{format}"
        save_model(agent.to_model(), path)
        texts.append(path.read_bytes())
    assert texts[0] == texts[1]
    _, other = life(5, 22, goal_at=20)
    assert dumps(other.to_model(), format).encode() != texts[0]


def test_the_saved_bytes_do_not_depend_on_the_process(tmp_path):
    script = (
        "import sys\n"
        "sys.path.insert(0, 'tests')\n"
        "from test_learner_state_file import SNAPSHOT, life\n"
        "from sbl_rules.io import dumps_yaml\n"
        "sys.stdout.write(dumps_yaml(life(*SNAPSHOT)[1].to_model()))\n"
    )
    environment = {**os.environ, "PYTHONPATH": str(ROOT), "PYTHONHASHSEED": "12345"}
    result = subprocess.run(
        [sys.executable, "-c", script], cwd=ROOT, env=environment, capture_output=True, text=True, check=True
    )
    assert result.stdout == dumps_yaml(life(*SNAPSHOT)[1].to_model())
    assert "plan_failed_model: " in result.stdout and "failed_transitions:" in result.stdout


def test_conversion_between_the_formats_keeps_the_learner():
    _, agent = life(*SNAPSHOT)
    model = agent.to_model()
    assert model.learner == agent.state() and model.learner.actions == SNAPSHOT[1]
    assert model.learner.plan_failed_model is not None and model.learner.failed_transitions
    for first in FORMATS:
        for second in FORMATS:
            converted = loads(dumps(loads(dumps(model, first), first), second), second)
            assert converted == model
            assert dumps(converted, first) == dumps(model, first)


def test_to_model_carries_the_state_and_resume_needs_one():
    world, agent = fresh(0)
    agent.run(30)
    model = agent.to_model()
    assert model.learner == agent.state()
    authored = WorldModel(actions=model.actions, rules=model.rules, provenance=model.provenance)
    assert authored.learner is None and authored != model
    with pytest.raises(ModelError, match="no learner state"):
        Agent.resume(authored, environment=SymbolicWorld(pose=world.pose))
    with pytest.raises(TypeError, match="environment"):
        Agent.resume(model)
    explicit = Agent.resume(authored, agent.state(), SymbolicWorld(pose=world.pose))
    assert explicit.to_model() == model


def test_the_example_learned_model_is_canonical_and_resumes():
    path = ROOT / "tests" / "data" / "models" / "learned.yaml"
    model = load_model(path)
    assert path.read_text(encoding="utf-8") == dumps_yaml(model)
    state = model.learner
    assert state is not None and state.goal_scene is not None and state.failed_transitions
    assert state.plan_failed_model is not None and state.rng_state >= 2**64
    assert Settings.from_data(state.settings) == PAPER
    world = SymbolicWorld(pose=(4, 3, 6))
    assert world.observe() == state.observation
    resumed = Agent.resume(model, environment=world)
    assert resumed.settings == PAPER and resumed.to_model() == model
    resumed.run(10)
    assert resumed.state().actions == state.actions + 10
