"""Noisy and changing worlds: the world variants, the changes at run time, the scenarios."""

import dataclasses
import math

import numpy as np
import pytest

from sbl_engine.experiments.changes import AFTER_LEARNING, Carry, LightingChange, Repaint, apply_event
from sbl_engine.experiments.robustness import (
    LEARNING_ACTIONS,
    SCENARIOS,
    WINDOW,
    Scenario,
    markdown_table,
    run_scenario,
    summarise,
)
from sbl_engine.learner import Agent, RuleForgotten
from sbl_engine.robot import Pose, RobotEnvironment, RobotError, Simulator, load_world
from sbl_engine.settings import Settings
from sbl_rules import ModelError

BOX = load_world("box")
VARIANTS = ("box-noisy-sensors", "box-noisy-motion", "box-swapped", "box-mirrored")
NEAR_NORTH = Pose(24.0, 38.5, 90.0)
"""Facing the north wall, the range sensor 6.5 inches from it: a reading of 65 counts."""


def aliases(env: RobotEnvironment) -> set[str]:
    return {env.perceptor.alias(name) for name in env.observe().features}


@pytest.mark.parametrize("name", VARIANTS)
def test_each_variant_is_the_box_but_for_its_name_description_and_noise(name):
    world = load_world(name)
    same = {"name", "description", "noise"}
    assert world.model_dump(exclude=same) == BOX.model_dump(exclude=same)
    assert world.name == name and world.noise != BOX.noise


def test_noisy_sensors_add_four_times_the_pixel_noise_and_range_noise():
    def grain_and_readings(world_name):
        sim = Simulator(load_world(world_name), seed=4, pose=NEAR_NORTH)
        clean = sim.camera_image(noisy=False).astype(np.float32)
        grain = float(np.mean([np.std(sim.camera_image().astype(np.float32) - clean) for _ in range(3)]))
        return grain, [sim.range_reading() for _ in range(12)], sim.range_reading(noisy=False)

    box_grain, box_readings, truth = grain_and_readings("box")
    grain, readings, noiseless = grain_and_readings("box-noisy-sensors")
    assert truth == noiseless == 65 and set(box_readings) == {65}
    assert 1.5 < box_grain < 2.5 and 6.5 < grain < 8.5
    assert len(set(readings)) > 2 and all(abs(r - 65) <= 12 for r in readings)


def test_with_noisy_sensors_the_observation_differs_from_the_noiseless_one_at_the_same_pose():
    env = RobotEnvironment("box-noisy-sensors", seed=0, pose=NEAR_NORTH)
    sim = env.env.simulator
    clean = env.perceptor.copy().perceive(sim.camera_image(noisy=False), {"Range": sim.range_reading(noisy=False)})
    noisy = [env.perceptor.copy().perceive(sim.camera_image(), {"Range": sim.range_reading()}) for _ in range(5)]
    assert any(observation != clean for observation in noisy)
    assert all(set(observation.features) == set(clean.features) for observation in noisy)


def test_noisy_motion_spreads_where_a_drive_and_a_turn_end():
    def spread(world_name):
        ends = []
        for seed in range(12):
            sim = Simulator(load_world(world_name), action_set="four", seed=seed, pose=Pose(24.0, 24.0, 90.0))
            sim.perform(0)
            sim.perform(2)
            ends.append((sim.pose.y, sim.pose.heading))
        return np.std(ends, axis=0)

    box_y, box_heading = spread("box")
    noisy_y, noisy_heading = spread("box-noisy-motion")
    assert noisy_y > 2 * box_y and noisy_heading > 2 * box_heading


def test_the_swapped_box_wires_every_action_to_its_opposite():
    for action_set, turn in (("six", "LEFTSMALL"), ("four", "LEFT")):
        env = RobotEnvironment("box-swapped", seed=0, action_set=action_set, pose=(24.0, 24.0, 90.0))
        env.perform("FORWARD")
        assert env.pose.y < 21.5
        env.perform(turn)
        assert 50.0 < env.pose.heading < 70.0


def test_the_mirrored_box_flips_the_image_and_keeps_the_actions():
    pose = Pose(30.0, 20.0, 60.0)
    straight = Simulator(BOX, seed=1, pose=pose).camera_image(noisy=False)
    flipped = Simulator(load_world("box-mirrored"), seed=1, pose=pose).camera_image(noisy=False)
    assert np.array_equal(flipped, straight[:, ::-1]) and not np.array_equal(flipped, straight)
    env = RobotEnvironment("box-mirrored", seed=0, pose=(24.0, 24.0, 90.0))
    env.perform("FORWARD")
    assert env.pose.y > 26.5


def test_a_lighting_change_shows_from_the_next_frame_on():
    lit, dimmed = (RobotEnvironment("box", seed=3, action_set="six", pose=(30.0, 30.0, 60.0)) for _ in range(2))
    before = dimmed.observe()
    apply_event(LightingChange(0.5, at=0), dimmed)
    assert dimmed.observe() is before and dimmed.env.simulator.lighting == 0.5
    for env in (lit, dimmed):
        env.perform("LEFTSMALL")
    bright, dim = (env.env.last_observation["image"].astype(np.float32) for env in (lit, dimmed))
    assert 0.45 < dim.mean() / bright.mean() < 0.55


def test_the_perceptor_absorbs_a_halved_light_but_a_fifth_turns_the_floor_into_a_new_feature():
    seen = {}
    for factor in (1.0, 0.5, 0.2):
        env = RobotEnvironment("box", seed=3, action_set="six", pose=(30.0, 30.0, 60.0))
        env.observe()
        env.set_lighting(factor)
        env.perform("LEFTSMALL")
        seen[factor] = (aliases(env), len(env.perceptor.memory))
    assert seen[0.5] == seen[1.0] and "white" in seen[1.0][0]
    assert "white" not in seen[0.2][0] and seen[0.2][1] == seen[1.0][1] + 1


def test_a_repainted_wall_is_perceived_as_a_new_feature_and_the_goal_scenes_are_perceived_again():
    env = RobotEnvironment("box", seed=0, pose=(24.0, 30.0, 90.0))
    red_corner = env.goal_observation("red-blue")
    assert "red" in aliases(env)
    apply_event(Repaint("north", (120, 40, 190)), env)
    env.place((24.0, 30.0, 90.0))
    assert "purple" in aliases(env) and "red" not in aliases(env)
    purple_corner = env.goal_observation("red-blue")
    assert set(purple_corner.features) != set(red_corner.features)
    assert env.env.simulator.camera.colour("north") == (120, 40, 190) and env.world.walls.north == (210, 40, 40)


def test_a_carried_robot_is_elsewhere_and_its_agent_sees_the_new_place():
    env = RobotEnvironment("box", seed=0, pose=(37.0, 37.0, 45.0))
    agent = Agent(env, seed=0)
    before = agent.observation
    apply_event(Carry((12.0, 12.0, 225.0)), env, agent)
    assert math.dist(tuple(env.pose)[:2], (12.0, 12.0)) < 1e-6 and abs(env.pose.heading - 225.0) < 1e-6
    assert agent.observation == env.observe() != before
    with pytest.raises(RobotError, match="outside"):
        apply_event(Carry((0.0, 0.0, 0.0)), env, agent)


@pytest.mark.parametrize(
    "make",
    [
        lambda: LightingChange(-0.5),
        lambda: LightingChange(math.nan, at=3),
        lambda: LightingChange(0.5, at=-1),
        lambda: LightingChange(0.5, at=True),
        lambda: Repaint("roof", (1, 2, 3)),
        lambda: Repaint("north", (300, 0, 0)),
        lambda: Carry((1.0, 2.0)),
    ],
)
def test_bad_events_are_refused_with_a_robot_error(make):
    with pytest.raises(RobotError):
        make()


def test_scenarios_refuse_events_past_their_budget_and_unknown_names():
    with pytest.raises(ModelError, match="past the learning budget"):
        Scenario("late", "box", "", (LightingChange(0.5, at=LEARNING_ACTIONS + 1),))
    with pytest.raises(ModelError, match="unknown scenario"):
        run_scenario("nowhere", 0)


def shrunk(spec: Scenario) -> Scenario:
    """``spec`` on a schedule short enough for a test: goal after 3, a timed change at 5, 10 + 8 actions."""
    events = tuple(e if e.at == AFTER_LEARNING else dataclasses.replace(e, at=5) for e in spec.events)
    return dataclasses.replace(spec, events=events, goal_after=3, learning_actions=10, recovery_actions=8)


@pytest.mark.parametrize("name", SCENARIOS)
def test_every_scenario_runs_on_a_short_schedule_and_reports_consistent_numbers(name):
    spec = shrunk(SCENARIOS[name])
    run = run_scenario(spec, 1)
    by_action = run["surprises_by_action"]
    assert run["actions"] == len(by_action) and run["surprises"] == sum(by_action)
    assert run["world"] == spec.world and run["changed"] == bool(spec.events)
    assert run["goal"]["name"] == spec.goal and run["goal"]["assigned_at"] == 3
    change = run["change_at"]
    if not spec.events and not spec.after_learning:
        assert change is None and run["actions"] <= 10
        return
    if spec.after_learning:
        assert change == (run["goal"]["reached_at"] or 10) and run["next_goal"]["assigned_at"] == change
        assert run["actions"] <= change + 8
    else:
        assert change == 5
    assert run["surprises_before"] == sum(by_action[max(0, change - WINDOW) : change])
    assert run["surprises_after"] == sum(by_action[change : change + WINDOW])
    reached = [
        g["reached_at"] for g in (run["goal"], run["next_goal"]) if g and g["by_plan"] and g["reached_at"] > change
    ]
    assert run["recovery"] == (reached[0] - change if reached else None)


def test_a_scenario_runs_with_the_settings_it_is_given():
    """Forgetting every rule surprised once is a setting, and only a run given it forgets."""
    spec = shrunk(SCENARIOS["repaint"])
    eager = Settings.of(forget=True, forget_threshold=1.0, forget_min_trials=1)
    counts = []
    for settings in (None, eager):
        forgotten = []
        run_scenario(spec, 1, settings=settings, on_event=lambda event, seen=forgotten: seen.append(event))
        counts.append(sum(isinstance(event, RuleForgotten) for event in forgotten))
    assert counts[0] == 0 < counts[1]


def test_a_run_and_its_control_agree_until_the_change_and_a_seed_gives_the_same_numbers():
    spec = Scenario("carry-40", "box", "", (Carry((12.0, 12.0, 225.0), at=40),), goal=None, learning_actions=70)
    carried, again, control = run_scenario(spec, 0), run_scenario(spec, 0), run_scenario(spec, 0, unchanged=True)
    assert carried == again
    assert carried["surprises_by_action"][:40] == control["surprises_by_action"][:40]
    assert carried["surprises_by_action"][40:] != control["surprises_by_action"][40:]
    assert carried["changed"] and not control["changed"] and carried["actions"] == control["actions"] == 70


def test_after_a_repaint_the_robot_learns_rules_about_the_new_colour():
    spec = Scenario("repaint-30", "box", "", (Repaint("north", (120, 40, 190), at=30),), goal=None, learning_actions=60)
    repainted, control = run_scenario(spec, 0), run_scenario(spec, 0, unchanged=True)
    assert "purple" in repainted["new_features"].values() and "purple" not in control["new_features"].values()
    assert repainted["rules_on_new_features"] > control["rules_on_new_features"]


def test_a_halved_light_leaves_the_whole_run_as_it_was():
    spec = Scenario("dim-10", "box", "", (LightingChange(0.5, at=10),), goal=None, learning_actions=40)
    dimmed, control = run_scenario(spec, 2), run_scenario(spec, 2, unchanged=True)
    assert {k: v for k, v in dimmed.items() if k != "changed"} == {k: v for k, v in control.items() if k != "changed"}


def test_the_table_counts_goals_by_plan_and_compares_with_the_control():
    goal = {"name": "red-blue", "assigned_at": 60, "reached_at": 70, "by_plan": True}
    run = {
        "goal": goal,
        "next_goal": {**goal, "assigned_at": 70, "reached_at": 90},
        "change_at": 70,
        "recovery": 20,
        "surprises_before": 4,
        "surprises_after": 9,
        "rules_on_new_features": 3,
        "surprises_by_action": [0] * 100,
    }
    missed = {**goal, "reached_at": None, "by_plan": False}
    chance = {**run, "goal": {**goal, "by_plan": False}, "next_goal": missed, "recovery": None}
    control = {**run, "recovery": 12, "rules_on_new_features": 0, "surprises_by_action": [0] * 70 + [1] * 30}
    row = summarise(SCENARIOS["repaint"], [run, chance], [control, control])
    assert (row["goal_by_plan"], row["goal_by_chance"], row["next_goal_by_plan"], row["recovered"]) == (1, 1, 1, 1)
    assert row["recovery_median"] == 20 and row["control_recovery_median"] == 12
    assert (row["surprises_before"], row["surprises_after"], row["control_surprises_after"]) == (4, 9, 30)
    line = markdown_table([row]).splitlines()[2]
    assert line.startswith("| repaint | `box` | north wall painted") and "| 1 / 2 | 1 | 70 | 1 / 2 | 20 (12) |" in line


def test_a_goal_seen_by_chance_before_its_plan_counts_both_ways():
    goal = {"name": "red-blue", "assigned_at": 60, "reached_at": 80, "by_plan": True, "seen_by_chance": 2}
    run = {"goal": goal, "next_goal": None, "change_at": None}
    never = {**run, "goal": {**goal, "reached_at": None, "by_plan": False, "seen_by_chance": 0}}
    row = summarise(SCENARIOS["baseline"], [run, never])
    assert (row["goal_by_plan"], row["goal_by_chance"], row["goal_median_actions"]) == (1, 1, 80)


@pytest.mark.parametrize("name", ["sbl_engine.experiments.changes", "sbl_engine.experiments.robustness"])
def test_the_docstring_examples_run(name):
    import doctest
    import importlib

    result = doctest.testmod(importlib.import_module(name))
    assert result.attempted > 0 and result.failed == 0
