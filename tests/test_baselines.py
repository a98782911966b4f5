"""The baselines: perception, random walk, Q-learning, oracle, the SBL driver and the figures."""

import itertools
import json
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.baselines import compare
from benchmarks.baselines.legs import Leg, goal_order
from benchmarks.baselines.oracle import Oracle, quiet_world
from benchmarks.baselines.perception import Discretiser, PerceivedEnv
from benchmarks.baselines.qlearning import QSettings, QTable, evaluate_greedy, q_learn
from benchmarks.baselines.random_walk import random_walk, walk_rng
from benchmarks.baselines.sbl_learner import SETTINGS, SblRun
from benchmarks.baselines.summary import markdown, stat, summarise
from benchmarks.baselines.transfer import random_walk_legs, with_plan_oracle
from sbl_engine.experiments.run import run_learning
from sbl_engine.experiments.sweep import GOAL_SCENES, schedule
from sbl_engine.robot import Pose, RobotEnvironment, load_world
from sbl_rules import Observation
from sbl_rules.strategies import observations

ONE_TURN_AWAY = Pose(37.0, 37.0, 75.0)
"""Facing 30 degrees left of the red-blue corner goal: one RIGHT turn sees it."""

THREE_AWAY = Pose(30.0, 30.0, 105.0)
"""A pose from which the red-blue corner is three actions away (FORWARD, RIGHT, RIGHT)."""


# --- perception ---------------------------------------------------------------------------------


def test_discretiser_buckets_size_x_and_range():
    state = Discretiser()(Observation({"OBJ3": (45000, 319, 90), "OBJ1": (1999, 0, 5)}, {"Range": 24}))
    assert state == (("OBJ1", 0, 0), ("OBJ3", 4, 3), ("range", 0))
    assert Discretiser()(Observation({"OBJ1": (2000, 80, 5)}, {"Range": 100})) == (("OBJ1", 1, 1), ("range", 4))
    assert Discretiser()(Observation({}, {})) == ()


@settings(max_examples=60, deadline=None)
@given(observations())
def test_discretiser_is_a_function_of_the_observation(observation):
    state = Discretiser()(observation)
    rebuilt = Observation(dict(observation.features), dict(observation.sensors))
    assert Discretiser()(rebuilt) == state and hash(Discretiser()(rebuilt)) == hash(state)
    assert [entry[0] for entry in state if entry[0] != "range"] == sorted(observation.features)


def test_perceived_env_sees_what_the_sbl_robot_sees_from_the_same_start():
    env, robot = PerceivedEnv("box", "six"), RobotEnvironment("box", seed=5, action_set="six")
    robot.place_randomly(5)
    assert env.reset(5) == robot.observe() and env.pose == robot.pose
    for action in (0, 2, 0, 5, 1):
        assert env.step(action) == (robot.perform(robot.actions[action]) or robot.observe())
    assert env.goal_observation("red-blue") == robot.goal_observation("red-blue")
    assert env.sees_goal("red-blue") == robot.sees_goal("red-blue")


def test_a_fork_names_features_alike_and_leaves_the_original_alone():
    env = PerceivedEnv()
    env.reset(1)
    memory = env.perceptor.memory
    twin = env.fork()
    assert twin.reset(1) == env.observation
    twin.reset(2, (24.0, 24.0, 0.0))
    twin.step(0)
    assert env.perceptor.memory == memory


# --- random walk --------------------------------------------------------------------------------


def test_the_random_walks_count_is_the_replayed_number_of_steps_to_the_goal():
    env = PerceivedEnv()
    env.reset(3, ONE_TURN_AWAY)
    walk = random_walk(env, "red-blue", 200, walk_rng(3))
    assert walk.reached and walk.actions == len(walk.path) > 0
    replay = PerceivedEnv()
    replay.reset(3, ONE_TURN_AWAY)
    seen = [replay.sees_goal("red-blue")] + [replay.sees_goal("red-blue", replay.step(a)) for a in walk.path]
    assert seen.index(True) == walk.actions


def test_the_random_walk_stops_at_its_budget_and_is_the_same_for_the_same_seed():
    first = PerceivedEnv()
    first.reset(0)
    walk = random_walk(first, "green-yellow", 5, walk_rng(0))
    again = PerceivedEnv()
    again.reset(0)
    assert random_walk(again, "green-yellow", 5, walk_rng(0)) == walk
    assert (walk.reached, walk.actions, len(walk.path)) == (False, 5, 5)
    assert walk_rng(0, 1).integers(1 << 30) != walk_rng(0, 0).integers(1 << 30)


# --- Q-learning ---------------------------------------------------------------------------------


def test_q_update_on_a_hand_made_sequence():
    q = QSettings(alpha=0.5, gamma=0.9)
    table = QTable(2)
    s0, s1, goal = (("a",),), (("b",),), (("g",),)
    assert table.update(s0, 1, 0.0, s1, False, q) == 0.0
    assert table.update(s1, 0, 1.0, goal, True, q) == 0.5
    assert table.update(s0, 1, 0.0, s1, False, q) == pytest.approx(0.5 * 0.9 * 0.5)
    assert table.update(s1, 0, 1.0, goal, True, q) == 0.75
    assert table.values(s1) == (0.75, 0.0) and table.values(goal) == (0.0, 0.0)
    assert table.best(s0) == 1 and table.informed(s0) and not table.informed(goal)
    assert len(table) == 2


def test_a_terminal_update_does_not_bootstrap_and_ties_break_by_index_or_at_random():
    q = QSettings(alpha=1.0, gamma=0.9)
    table = QTable(3, q_init=0.0)
    table.update((("x",),), 2, 1.0, (("y",),), False, q)
    table.update((("y",),), 0, 0.0, (("x",),), True, q)
    assert table.values((("x",),)) == (0.0, 0.0, 1.0) and table.values((("y",),)) == (0.0, 0.0, 0.0)
    picks = {table.best((("z",),), rng) for rng in [np.random.default_rng(s) for s in range(20)]}
    assert table.best((("z",),)) == 0 and picks == {0, 1, 2}


def test_q_learning_learns_a_goal_one_turn_away_reliably_and_deterministically():
    runs = []
    for _ in range(2):
        env = PerceivedEnv()
        env.reset(4, ONE_TURN_AWAY)
        assert not env.sees_goal("red-blue")
        runs.append(q_learn(env, "red-blue", 60, seed=4, settings=QSettings(check_every=2)))
    result = runs[0]
    assert runs[1] == result
    assert result.reached and result.first_seen is not None and result.first_seen <= result.actions < 60
    assert result.visits >= 1 and result.evaluations >= 1


def test_the_greedy_evaluation_fails_where_the_table_knows_nothing():
    env = PerceivedEnv()
    env.reset(4, ONE_TURN_AWAY)
    empty = QTable(env.n_actions)
    assert not evaluate_greedy(empty, env.fork(), "red-blue", ONE_TURN_AWAY, [1], 10, Discretiser())
    taught = QTable(env.n_actions)
    start = Discretiser()(env.observation)
    taught.update(start, 3, 1.0, start, True, QSettings(alpha=1.0))
    assert evaluate_greedy(taught, env.fork(), "red-blue", ONE_TURN_AWAY, [1, 2], 10, Discretiser())


# --- oracle -------------------------------------------------------------------------------------


def test_the_oracles_path_replayed_through_gymnasium_ends_seeing_the_goal_and_not_before():
    oracle = Oracle("box", "four")
    path = oracle.shortest(THREE_AWAY, "red-blue")
    assert path is not None and path.length == 3 and len(path.poses) == 4
    replay = PerceivedEnv(quiet_world(load_world("box")), "four")
    seen = [replay.sees_goal("red-blue", replay.reset(0, THREE_AWAY))]
    seen += [replay.sees_goal("red-blue", replay.step(action)) for action in path.actions]
    assert seen == [False, False, False, True]
    assert all(oracle.replay(THREE_AWAY, path.actions)[-1][i] == pytest.approx(path.poses[-1][i]) for i in range(3))


def test_no_shorter_sequence_reaches_the_goal_than_the_oracles():
    oracle = Oracle("box", "four")
    assert oracle.shortest(THREE_AWAY, "red-blue").length == 3
    shorter = [seq for n in (0, 1, 2) for seq in itertools.product(range(4), repeat=n)]
    assert not any(oracle.sees(oracle.replay(THREE_AWAY, seq)[-1], "red-blue") for seq in shorter)


def test_an_oracles_answer_does_not_depend_on_its_earlier_searches():
    fresh, used = Oracle("box", "four"), Oracle("box", "four")
    used.shortest(Pose(10.0, 10.0, 200.0), "green-yellow")
    assert used.shortest(THREE_AWAY, "red-blue") == fresh.shortest(THREE_AWAY, "red-blue")


def test_sbls_plans_are_measured_from_where_they_began():
    reached = Leg("red-blue", (0.0, 0.0, 0.0), True, 9, 9, {"plan_start": list(THREE_AWAY), "plan_actions": 4})
    missed = Leg("red-blue", (0.0, 0.0, 0.0), False, 600, None, {})
    marked = with_plan_oracle(Oracle("box", "four"), [reached, missed])
    assert marked[0].details["oracle_from_plan"] == 3 and marked[1] == missed


def test_the_oracle_without_noise_keeps_the_worlds_wiring():
    inverted = quiet_world(load_world("box-inverted"))
    assert inverted.noise.actuation.drive == 0.0 and inverted.noise.swapped_actions == (("FORWARD", "BACKWARD"),)
    forward = Oracle(inverted, "four").successor(Pose(24.0, 24.0, 0.0), 0)
    assert forward.x == pytest.approx(21.0) and forward.heading == pytest.approx(0.0)
    assert Oracle("box", "four").shortest(ONE_TURN_AWAY, "red-blue").actions == (3,)


# --- the multi-goal protocol and the SBL driver -------------------------------------------------


def test_goal_order_rotates_the_four_corners_from_the_seeds_experiment_goal():
    for seed in range(6):
        order = goal_order("A", seed)
        assert order[0] == schedule("A", seed).goal and sorted(order) == sorted(GOAL_SCENES)
        first = GOAL_SCENES.index(order[0])
        assert order == tuple(GOAL_SCENES[(first + k) % 4] for k in range(4))


def test_legs_start_where_the_robot_stands_and_round_trip_through_json():
    legs = random_walk_legs("box", "A", 2, goal_order("A", 2)[:2], 3)
    assert legs == random_walk_legs("box", "A", 2, goal_order("A", 2)[:2], 3)
    env = PerceivedEnv("box", "six")
    env.reset(2)
    assert legs[0].start == pytest.approx(tuple(env.pose), abs=1e-6) and legs[1].start != legs[0].start
    assert [Leg.from_json(json.loads(json.dumps(leg.to_json()))) for leg in legs] == legs


def test_the_sbl_driver_acts_as_run_learning_does():
    goal = schedule("A", 1).goal
    run = SblRun("box", "A", 1)
    leg = run.leg(goal, 8)
    reference = run_learning("box", "A", seed=1, max_actions=8, goal=goal, settings=SETTINGS)
    assert not reference.goal_reached and not leg.reached and leg.actions == 8
    counters = run.agent.counters
    assert (counters.actions, counters.predictions, counters.surprises, counters.rules) == (
        reference.actions,
        reference.predictions,
        reference.surprises,
        reference.rules,
    )
    assert run.agent.observation == reference.agent.observation


# --- figures and the command line ---------------------------------------------------------------


def _leg(actions, reached, first_seen=None, **details):
    return {
        "goal": "g",
        "start": [0, 0, 0],
        "reached": reached,
        "actions": actions,
        "first_seen": first_seen,
        "details": details,
    }


RUNS = [
    {
        "seed": 0,
        "sbl": [
            _leg(40, True, 40, plan_actions=4, plan_length=5, plan_start=[1, 1, 0], oracle_from_plan=2),
            _leg(10, True, 10, plan_actions=2, plan_length=2, plan_start=[2, 2, 0], oracle_from_plan=2),
        ],
        "q_learning": [_leg(500, True, 60), _leg(2000, False, None)],
        "random_walk": [_leg(300, True, 300), _leg(100, True, 100)],
        "oracle": {"start": 5},
    },
    {
        "seed": 1,
        "sbl": [
            _leg(60, True, 20, plan_actions=6, plan_length=6, plan_start=[3, 3, 0], oracle_from_plan=3),
            _leg(600, False, None),
        ],
        "q_learning": [_leg(2000, False, 900), _leg(700, True, 30)],
        "random_walk": [_leg(100, True, 100), _leg(2000, False, None)],
        "oracle": {"start": 7},
    },
]


def test_stat_counts_failures_at_the_budget():
    figures = stat(RUNS[0]["q_learning"] + RUNS[1]["q_learning"])
    assert (figures.runs, figures.reached, figures.mean, figures.median) == (4, 2, 1300.0, 1350.0)
    assert figures.censored
    seen = stat(RUNS[1]["sbl"], "first_seen", budget=600)
    assert (seen.reached, seen.mean) == (1, 310.0)


def test_summarise_ratios_bounds_transfer_and_plans():
    summary = summarise(RUNS, {"sbl": 600, "baselines": 2000}, 2)
    single = summary["single"]
    assert single["sbl"]["mean"] == 50.0 and single["sbl"]["ratio_to_sbl"] == {"value": 1.0, "bound": "="}
    assert single["q_learning"]["ratio_to_sbl"] == {"value": 25.0, "bound": ">="}
    assert single["random_walk"]["ratio_to_sbl"] == {"value": 4.0, "bound": "="}
    assert single["q_first"]["mean"] == 480.0
    assert single["oracle"]["mean"] == 6.0 and single["oracle"]["ratio_to_sbl"]["value"] == 0.12
    assert summary["transfer"]["sbl"]["legs"][1]["reached"] == 1 and summary["transfer"]["sbl"]["all"]["runs"] == 4
    assert summary["plans"][0] == {
        "leg": 1,
        "plans": 2,
        "planned_mean": 5.5,
        "sbl_mean": 5.0,
        "oracle_mean": 2.5,
        "ratio_mean": 2.0,
    }
    assert summary["plans"][1]["plans"] == 1
    assert summary["sbl_chance_first"] == [1, 0]
    transfer_all = summarise(RUNS, {"sbl": 600, "baselines": 2000}, 2)["transfer"]["q_learning"]["all"]
    assert transfer_all["mean"] == 1300.0


def test_markdown_marks_lower_bounds():
    settings = {"world": "box", "preset": "A", "seeds": [0, 1], "budget": 2000, "sbl_budget": 600, "legs": 2}
    text = markdown({"settings": settings, "summary": summarise(RUNS, {"sbl": 600, "baselines": 2000}, 2)})
    assert "| Q-learning (reliably) | 1/2 | ≥1250 | 1250 | 500-2000 | ≥25 |" in text
    assert "| SBL (by plan) | 50 (2/2) | ≥305 (1/2) | ≥177.5 (3/4) |" in text
    assert "| 1 | 2 | 5.5 | 5 | 2.5 | 2 |" in text
    assert "by chance before its plan reached it in 1 of its 2 first legs" in text
    one = markdown(
        {"settings": {**settings, "legs": 1}, "summary": summarise(RUNS, {"sbl": 600, "baselines": 2000}, 1)}
    )
    assert "Multi-goal transfer" in text and "Multi-goal transfer" not in one and "Single goal" in one


def test_compare_renders_a_saved_report_and_rejects_bad_arguments(tmp_path, capsys):
    settings = {"world": "box", "preset": "A", "seeds": [0, 1], "budget": 2000, "sbl_budget": 600, "legs": 2}
    saved = tmp_path / "report.json"
    saved.write_text(json.dumps({"settings": settings, "runs": RUNS, "summary": {"stale": True}}))
    assert compare.main(["--render", str(saved)]) == 0
    assert "Multi-goal transfer" in capsys.readouterr().out
    with pytest.raises(SystemExit) as raised:
        compare.main(["--rerun", "dqn"])
    assert raised.value.code == 2
    assert compare.main(["--world", str(tmp_path / "nowhere.yaml"), "--seeds", "1"]) == 2
    assert "nowhere.yaml" in capsys.readouterr().err
    with pytest.raises(SystemExit) as raised:
        compare.main(["--epsilon", "1.5"])
    assert raised.value.code == 2
    with pytest.raises(SystemExit, match="cannot read report"):
        compare.main(["--render", str(tmp_path / "missing.json")])


def test_a_report_with_more_legs_serves_one_with_fewer():
    settings = compare.settings_of(compare._parser().parse_args(["--seeds", "2", "--legs", "1"]))
    reused = compare._reusable([{"settings": {**settings, "legs": 2}, "runs": RUNS}], settings, set())
    assert reused[1]["sbl"] == RUNS[1]["sbl"][:1] and reused[1]["oracle"] == {"start": 7}
    assert compare._reusable([{"settings": settings, "runs": RUNS}], {**settings, "legs": 2}, set()) == {0: {}, 1: {}}


def test_reuse_takes_each_runner_from_the_first_report_made_with_its_settings():
    settings = compare.settings_of(compare._parser().parse_args(["--seeds", "2", "--legs", "2"]))
    other_sbl = {"settings": {**settings, "sbl_budget": 999}, "runs": RUNS}
    assert set(compare._reusable([other_sbl], settings, set())[0]) == {"random_walk", "q_learning", "oracle"}
    only_sbl = {"settings": settings, "runs": [{"seed": 0, "sbl": RUNS[1]["sbl"]}]}
    reused = compare._reusable([only_sbl, {"settings": settings, "runs": RUNS}], settings, set())
    assert reused[0]["sbl"] == RUNS[1]["sbl"] and reused[0]["q_learning"] == RUNS[0]["q_learning"]
    assert set(compare._reusable([only_sbl], settings, {"sbl"})[0]) == set()


def test_compare_joins_reports_without_running_anything(tmp_path):
    settings = compare.settings_of(compare._parser().parse_args(["--seeds", "2", "--legs", "2"]))
    report = compare.compare(settings, [{"settings": settings, "runs": RUNS}], skip=frozenset(compare.RUNNERS))
    assert report["runs"] == [{"goals": list(goal_order("A", s)[:2]), **run} for s, run in enumerate(RUNS)]
    assert report["summary"]["single"]["sbl"]["mean"] == 50.0
