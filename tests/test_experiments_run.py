"""One learning run on the simulated robot: counters, runtime goals, determinism."""

import math
from pathlib import Path

import pytest

from sbl_engine.experiments import PRESETS, robot_significance, run_learning, scripted_operator
from sbl_engine.experiments.run import RANGE_NOISE_NOTICED, environment_for
from sbl_engine.learner import ActionChosen, ActionContext, GoalSet, RuleCreated
from sbl_rules import ModelError, Observation
from sbl_rules.io.formats import dumps


def test_a_short_run_of_set_a_learns_rules_with_consistent_counters():
    events = []
    result = run_learning("box", "A", seed=1, max_actions=80, on_event=events.append)
    assert result.actions == 80 and result.preset == "A" and result.seed == 1
    assert result.rules == len(result.agent.rules) >= 10
    assert 0 < result.surprises <= result.predictions
    assert sum(result.surprises_by_third) == result.surprises
    created = [e for e in events if isinstance(e, RuleCreated)]
    assert created and all(rule.action in result.agent.actions for rule in result.agent.rules)
    assert sum(isinstance(e, ActionChosen) for e in events) == 80
    assert not result.goal_reached and result.plan_length is None and result.goal_at is None
    assert set(result.summary()) >= {
        "preset",
        "seed",
        "actions",
        "predictions",
        "surprises",
        "rules",
        "goal_reached",
        "reached_by_plan",
        "plan_length",
        "seconds",
    }


def test_the_same_seed_gives_the_same_model_and_another_seed_another():
    first = dumps(run_learning("box", "B", seed=3, max_actions=40).agent.to_model(), "yaml")
    second = dumps(run_learning("box", "B", seed=3, max_actions=40).agent.to_model(), "yaml")
    other = dumps(run_learning("box", "B", seed=4, max_actions=40).agent.to_model(), "yaml")
    assert first == second
    assert first != other


def test_a_goal_is_assigned_after_goal_after_actions_and_ends_the_run_when_reached():
    events = []
    result = run_learning("box", "D", seed=0, max_actions=50, goal="(OBJ1, %, 0)", goal_after=7, on_event=events.append)
    goal_set = [e for e in events if isinstance(e, GoalSet)]
    assert [e.step for e in goal_set] == [7]
    assert result.goal_reached and result.goal_at == result.actions
    assert result.actions <= 50


def test_a_goal_scene_is_perceived_when_it_is_assigned_with_the_labels_learned_by_then():
    robot = environment_for("box", PRESETS["A"], seed=0)
    robot.observe()
    scene = robot.goal_observation("red-blue")
    result = run_learning("box", "A", seed=0, max_actions=3, goal="red-blue", goal_after=0)
    assert result.agent.goal is not None and result.agent.goal.scene == scene  # type: ignore[union-attr]
    before = run_learning("box", "A", seed=0, max_actions=10, goal="red-blue", goal_after=20)
    assert before.environment is not None and before.environment.goal_scenes == ()
    after = run_learning("box", "A", seed=0, max_actions=21, goal="red-blue", goal_after=20)
    assert after.environment is not None and [name for name, _ in after.environment.goal_scenes] == ["red-blue"]


def test_bad_goals_and_counts_are_model_errors():
    with pytest.raises(ModelError, match="neither a goal scene"):
        run_learning("box", "A", seed=0, max_actions=1, goal="nowhere")
    with pytest.raises(ModelError, match="must not be negative"):
        run_learning("box", "A", seed=0, max_actions=-1)
    with pytest.raises(ModelError, match="unknown preset"):
        run_learning("box", "Q", seed=0, max_actions=1)


def test_set_e_stands_in_a_scripted_operator_that_repeats_actions_two_or_three_times():
    operator = scripted_operator(5)
    actions = ("FORWARD", "BACKWARD", "LEFT", "RIGHT")
    chosen = [
        operator("FORWARD", ActionContext(step, Observation({}), "FORWARD", "explore", None, actions))
        for step in range(60)
    ]
    runs = []
    for action in chosen:
        if runs and runs[-1][0] == action:
            runs[-1][1] += 1
        else:
            runs.append([action, 1])
    assert len({action for action, _ in runs}) == 4
    assert all(count >= 2 for _, count in runs[:-1])
    result = run_learning("box", "E", seed=2, max_actions=30)
    assert result.actions == 30 and result.rules > 0


def test_the_robots_significance_is_one_rounding_step_of_position():
    robot = environment_for("box", PRESETS["A"], seed=0)
    noticed = robot_significance(robot)
    assert noticed.position == robot.world.perceptor.position_quantum
    assert not noticed.noticeable("x", 150, 151, False) and noticed.noticeable("x", 150, 152, False)


def test_a_world_may_declare_larger_differences_the_learner_does_not_notice():
    declared = Path(__file__).resolve().parent.parent / "docs" / "results" / "box-noticed.yaml"
    noticed = robot_significance(environment_for(str(declared), PRESETS["A"], seed=0))
    assert not noticed.noticeable("x", 150, 158, False) and noticed.noticeable("x", 150, 159, False)
    assert not noticed.noticeable("size", 1000, 1050, False) and noticed.noticeable("size", 1000, 1060, False)
    assert noticed.sensor == 0


def test_a_range_difference_within_the_declared_range_noise_is_not_noticed():
    exact = robot_significance(environment_for("box", PRESETS["A"], seed=0))
    assert exact.sensor == 0 and exact.noticeable("size", 40, 41, True)
    noisy = robot_significance(environment_for("box-noisy-sensors", PRESETS["A"], seed=0))
    spread = noisy.sensor / RANGE_NOISE_NOTICED
    assert math.isclose(spread, 2.5)
    assert not noisy.noticeable("size", 40, 47, True) and noisy.noticeable("size", 40, 48, True)


def test_vision_only_sets_learn_no_rule_about_the_range():
    result = run_learning("box", "H", seed=1, max_actions=30)
    assert result.rules > 0
    assert all("Range" not in rule.conditions.features() | rule.predictions.features() for rule in result.agent.rules)


def test_a_model_taken_elsewhere_calls_the_colours_by_the_names_it_learned():
    model = run_learning("box", "A", seed=0, max_actions=30).model()
    named = [(feature.name, feature.rgb) for feature in model.learner.environment.features]
    assert len(named) >= 3
    fresh = environment_for("box", PRESETS["A"], 104)
    fresh.observe()
    assert [(f.name, f.rgb) for f in fresh.state().features] != named[: len(fresh.state().features)]
    elsewhere = run_learning("box", "A", seed=104, max_actions=2, goal="red-blue", resume=model)
    remembered = [(feature.name, feature.rgb) for feature in elsewhere.environment.features]
    assert remembered[: len(named)] == named
    scene = dict(elsewhere.environment.goal_scenes)["red-blue"]
    assert set(scene.features) <= dict(named).keys()
