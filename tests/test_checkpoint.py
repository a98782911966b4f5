"""Interruptions of ``sbl learn``: checkpoints, signals, SIGKILL, and exact resumption."""

from __future__ import annotations

import contextlib
import io
import os
import signal
import subprocess
import sys
import threading
import time
from dataclasses import replace
from pathlib import Path

import pytest
from hypothesis import given, settings

from sbl_engine.cli import main
from sbl_engine.experiments.checkpoint import EXIT_STATUS, Checkpointer
from sbl_engine.experiments.run import run_learning
from sbl_engine.robot import RobotEnvironment, RobotError
from sbl_rules import LearnerState, ModelError, ModelFileError, WorldModel
from sbl_rules.io.formats import dumps, load_model, loads, loads_yaml
from sbl_rules.learning import EnvironmentState, GeneratorState, RememberedFeature
from sbl_rules.strategies import environment_states, world_models

ROOT = Path(__file__).resolve().parents[1]
FORMATS = ("yaml", "json", "sbl")


def learn(*argv: str) -> int:
    """``sbl learn ARGV --json``, its output swallowed; the exit status."""
    with contextlib.redirect_stdout(io.StringIO()):
        return main(["learn", *argv, "--json"])


def checkpoints(cuts: tuple[int, ...], **arguments: object) -> tuple[dict[int, object], object]:
    """One uninterrupted run: the models its checkpoint hook was offered at ``cuts``, and the final one."""
    taken = {}

    def hook(actions, model):
        if actions in cuts:
            taken[actions] = model()
        return False

    result = run_learning(**arguments, checkpoint=hook)
    return taken, result.model()


def resumed_bytes(path: Path, *argv: str) -> bytes:
    """``sbl learn ARGV --resume PATH --out PATH``: the bytes it leaves in ``path``."""
    assert learn(*argv, "--resume", str(path), "--out", str(path)) == 0
    return path.read_bytes()


# Exact resumption


def test_a_run_resumed_from_its_checkpoints_ends_byte_identical_to_the_uninterrupted_run(tmp_path):
    command = ("--preset", "A", "--seed", "3", "--max-actions", "60")
    whole = tmp_path / "a.yaml"
    assert learn(*command, "--out", str(whole)) == 0
    taken, final = checkpoints((25, 50), preset="A", seed=3, max_actions=60, continue_run=True)
    assert dumps(final, "yaml").encode() == whole.read_bytes()
    for cut, format in ((25, "yaml"), (25, "sbl"), (50, "json")):
        model = taken[cut]
        assert model.learner.actions == cut and model.learner.environment is not None
        path = tmp_path / f"b{cut}.{format}"
        path.write_text(dumps(model, format), encoding="utf-8")
        assert resumed_bytes(path, *command) == dumps(final, format).encode(), (cut, format)


def test_a_run_that_spent_its_budget_goes_on_to_the_same_end_as_one_never_stopped(tmp_path):
    whole, part = tmp_path / "a.json", tmp_path / "b.json"
    assert learn("--seed", "6", "--max-actions", "45", "--out", str(whole)) == 0
    assert learn("--seed", "6", "--max-actions", "17", "--out", str(part)) == 0
    assert load_model(part).learner.actions == 17
    assert resumed_bytes(part, "--seed", "6", "--max-actions", "45") == whole.read_bytes()


@pytest.mark.parametrize(
    ("preset", "seed", "goal", "total", "cuts"),
    [
        ("A", 5, ("--goal-scene", "red-blue", "--goal-after", "6"), 16, (6, 11)),
        ("E", 2, (), 40, (13,)),
        ("G", 4, ("--goal", "(OBJ1, >, 70000)", "--goal-after", "20"), 24, (12, 21)),
    ],
    ids=["goal-scene", "scripted-operator", "vision-only-condition"],
)
def test_goals_the_scripted_operator_and_a_robot_without_range_resume_exactly(
    tmp_path, preset, seed, goal, total, cuts
):
    goal_arguments = dict(zip(("goal", "goal_after"), goal[1::2], strict=False))
    if goal_arguments:
        goal_arguments["goal_after"] = int(goal_arguments["goal_after"])
    taken, final = checkpoints(cuts, preset=preset, seed=seed, max_actions=total, continue_run=True, **goal_arguments)
    assert set(taken) == set(cuts), "the run ended before a checkpoint: pick other cuts"
    command = ("--preset", preset, "--seed", str(seed), *goal, "--max-actions", str(total))
    for cut, model in taken.items():
        path = tmp_path / f"b{cut}.yaml"
        path.write_text(dumps(model, "yaml"), encoding="utf-8")
        assert resumed_bytes(path, *command) == dumps(final, "yaml").encode(), cut
    environment = final.learner.environment
    if preset == "E":
        assert environment.operator is not None
    if goal:
        assert environment.goal == ("red-blue" if preset == "A" else "(OBJ1, >, 70000)")


def test_a_checkpoint_before_the_goal_is_assigned_says_so_and_one_after_names_it():
    taken, _ = checkpoints((5, 8), seed=5, max_actions=9, goal="(Range, <, 2)", goal_after=7, continue_run=True)
    assert set(taken) == {5, 8}, "the run ended before a checkpoint: pick other cuts"
    assert taken[5].learner.environment.goal is None
    assert taken[8].learner.environment.goal == "(Range, <, 2)"


def test_resuming_a_run_that_reached_its_goal_does_nothing_more(tmp_path):
    command = ("--seed", "5", "--goal", "(Range, <, 5)", "--goal-after", "10", "--max-actions", "40")
    path = tmp_path / "m.yaml"
    assert learn(*command, "--out", str(path)) == 0
    done = load_model(path).learner
    assert done.goals_reached == 1 and done.actions < 40, "the goal must be reached for this test"
    before = path.read_bytes()
    assert resumed_bytes(path, *command) == before
    more = tmp_path / "more.yaml"
    assert learn("--seed", "5", "--max-actions", str(done.actions + 3), "--resume", str(path), "--out", str(more)) == 0
    learned_on = load_model(more).learner
    assert learned_on.actions == done.actions + 3 and learned_on.environment.goal is None


def test_without_an_environment_section_the_robot_starts_again_at_the_seeds_pose(tmp_path):
    path = tmp_path / "m.yaml"
    assert learn("--seed", "3", "--max-actions", "20", "--out", str(path)) == 0
    model = load_model(path)
    bare = replace(model, learner=replace(model.learner, environment=None))
    placed = run_learning(seed=3, max_actions=20, resume=bare, continue_run=True).model().learner.environment
    start = RobotEnvironment("box", seed=3)
    start.place_randomly(3)
    assert (placed.x, placed.y) == start.pose[:2] != (model.learner.environment.x, model.learner.environment.y)
    assert run_learning(seed=3, max_actions=20, resume=model, continue_run=True).model() == model


def test_without_continue_run_max_actions_counts_this_call_and_the_robot_is_placed_again(tmp_path):
    model = run_learning(seed=3, max_actions=20).model()
    again = run_learning(seed=3, max_actions=10, resume=model)
    assert again.actions == 30
    assert run_learning(seed=3, max_actions=10, resume=model, continue_run=True).actions == 20


def test_the_robot_state_restores_pose_streams_memory_and_scenes_exactly():
    robot = RobotEnvironment("box", seed=4)
    robot.place_randomly(4)
    robot.goal_observation("red-blue")
    for action in ("LEFT", "FORWARD", "FORWARD", "RIGHT", "BACKWARD", "LEFT") * 4:
        robot.perform(action)
    saved = robot.state()
    twin = RobotEnvironment("box", seed=99)
    twin.restore(saved)
    assert twin.state() == saved and twin.observe() == robot.observe()
    for action in ("FORWARD", "LEFT", "FORWARD", "RIGHT") * 5:
        robot.perform(action)
        twin.perform(action)
        assert twin.observe() == robot.observe() and twin.pose == robot.pose
    twin.place_randomly(1)
    robot.place_randomly(1)
    assert twin.pose == robot.pose


def test_a_saved_pose_outside_the_box_is_refused():
    robot = RobotEnvironment("box", seed=4)
    with pytest.raises(RobotError, match="outside"):
        robot.restore(replace(robot.state(), x=-5.0))


# Checkpoints and signals in process


def test_the_checkpointer_saves_every_n_actions_and_at_once_after_a_signal(tmp_path):
    path = tmp_path / "m.sbl"
    saver = Checkpointer(path, every=4)
    saved = []
    original = saver.save
    saver.save = lambda model, actions=None: (saved.append(actions), original(model, actions))  # type: ignore[method-assign]
    result = run_learning(seed=1, max_actions=10, checkpoint=saver)
    assert saved == [4, 8] and not result.interrupted and load_model(path).learner.actions == 8
    with saver.catching_signals():
        signal.raise_signal(signal.SIGINT)
        stopped = run_learning(seed=1, max_actions=10, checkpoint=saver)
    assert saver.signal == signal.SIGINT and stopped.interrupted and stopped.actions == 1
    assert saved[-1] == 1 and load_model(path).learner.actions == 1


def test_a_checkpoint_is_not_rewritten_when_its_bytes_are_the_same(tmp_path):
    path = tmp_path / "m.yaml"
    saver = Checkpointer(path, every=0)
    model = run_learning(seed=1, max_actions=3).model()
    saver.save(model)
    inode = path.stat().st_ino
    saver.save(model)
    assert path.stat().st_ino == inode
    saver.save(run_learning(seed=1, max_actions=4).model())
    assert path.stat().st_ino != inode


def test_signal_handlers_are_installed_only_inside_the_block_and_a_second_signal_stops_at_once():
    def sentinel(number, frame):
        raise AssertionError("the old handler ran")

    previous = signal.signal(signal.SIGTERM, sentinel)
    try:
        saver = Checkpointer(None, every=0)
        with saver.catching_signals():
            assert signal.getsignal(signal.SIGTERM) == saver._caught
            signal.raise_signal(signal.SIGTERM)
            assert saver.signal == signal.SIGTERM
            with pytest.raises(SystemExit) as stopped:
                signal.raise_signal(signal.SIGINT)
        assert stopped.value.code == EXIT_STATUS[signal.SIGINT] == 130
        assert signal.getsignal(signal.SIGTERM) is sentinel
    finally:
        signal.signal(signal.SIGTERM, previous)


def test_checkpoint_every_needs_out_and_a_negative_interval_is_refused(capsys):
    assert main(["learn", "--max-actions", "1", "--checkpoint-every", "5"]) == 2
    assert "--checkpoint-every needs --out" in capsys.readouterr().err
    with pytest.raises(ValueError):
        Checkpointer(None, every=-1)


# Signals and SIGKILL in a real process


def start_learning(path: Path, *argv: str) -> subprocess.Popen[str]:
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(filter(None, (str(ROOT), os.environ.get("PYTHONPATH"))))}
    return subprocess.Popen(
        [sys.executable, "-m", "sbl_engine.cli", "learn", *argv, "--out", str(path), "--json"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )


def wait_for(path: Path, process: subprocess.Popen[str], timeout: float = 60.0) -> None:
    deadline = time.monotonic() + timeout
    while not path.exists():
        assert process.poll() is None, process.communicate()
        assert time.monotonic() < deadline, "no checkpoint appeared"
        time.sleep(0.005)


@pytest.fixture(scope="module")
def uninterrupted_seed_8(tmp_path_factory) -> bytes:
    """The bytes of ``sbl learn --seed 8 --max-actions 60 --out a.yaml``."""
    path = tmp_path_factory.mktemp("whole") / "a.yaml"
    assert learn("--seed", "8", "--max-actions", "60", "--out", str(path)) == 0
    return path.read_bytes()


@pytest.mark.parametrize("number", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_a_signal_saves_a_checkpoint_the_same_command_resumes_to_the_uninterrupted_end(
    tmp_path, number, uninterrupted_seed_8
):
    command = ("--seed", "8", "--max-actions", "60")
    path = tmp_path / "b.yaml"
    process = start_learning(path, *command, "--checkpoint-every", "1")
    wait_for(path, process)
    process.send_signal(number)
    _, err = process.communicate(timeout=60)
    assert process.returncode == EXIT_STATUS[number] == 128 + number
    stopped = load_model(path).learner.actions
    assert err.splitlines() == [f"sbl learn: interrupted at action {stopped}, checkpoint saved to {path}"]
    assert 0 < stopped < 60
    assert resumed_bytes(path, *command) == uninterrupted_seed_8


DELAYS = (0.0, 0.03, 0.08, 0.15, 0.3, 0.6)
"""Seconds after the first checkpoint appears at which each process is killed."""


def test_sigkill_at_any_moment_leaves_a_checkpoint_that_loads_and_passes_check(tmp_path):
    runs = []
    for index, delay in enumerate(DELAYS):
        folder = tmp_path / f"run{index}"
        folder.mkdir()
        path = folder / ("m.yaml", "m.json", "m.sbl")[index % 3]
        runs.append((path, delay, start_learning(path, "--seed", str(index), "--checkpoint-every", "1")))

    def kill(path: Path, delay: float, process: subprocess.Popen[str]) -> None:
        wait_for(path, process)
        time.sleep(delay)
        process.kill()

    killers = [threading.Thread(target=kill, args=run) for run in runs]
    for killer in killers:
        killer.start()
    for killer in killers:
        killer.join()
    for path, _, process in runs:
        process.communicate(timeout=60)
        assert process.returncode == -signal.SIGKILL
        model = load_model(path)
        assert model.learner is not None and model.learner.environment is not None
        with contextlib.redirect_stdout(io.StringIO()):
            assert main(["check", str(path)]) == 0
        assert {p.name for p in path.parent.iterdir()} - {path.name} <= {
            p.name for p in path.parent.glob(f".{path.name}.*.tmp")
        }


# The environment section in files


@settings(max_examples=60, deadline=None)
@given(environment_states())
def test_an_environment_state_round_trips_exactly_through_every_format(environment):
    model = loads(dumps(_with(environment), "yaml"), "yaml")
    for format in FORMATS:
        text = dumps(_with(environment), format)
        back = loads(text, format)
        assert back.learner.environment == environment
        assert dumps(back, format) == text
    assert model.learner.environment == environment


@settings(max_examples=30, deadline=None)
@given(world_models(max_rules=2))
def test_generated_models_with_any_learner_state_save_and_load_in_every_format(model):
    for format in FORMATS:
        assert loads(dumps(model, format), format) == model


def _with(environment: EnvironmentState) -> WorldModel:
    learner = LearnerState(seed=1, rng_state=5, rng_inc=7, environment=environment)
    return WorldModel(actions=("FORWARD", "BACKWARD", "LEFT", "RIGHT"), learner=learner)


ENVIRONMENT = """learner:
  seed: 1
  rng_state: 5
  rng_inc: 7
  environment:
    x: 24.0
    y: 20.5
    angle: 7.25
    actuation: {state: 1, inc: 3}
    sensing: {state: 1, inc: 3}
    placing: {state: 1, inc: 3}
    reseeding: {state: 1, inc: 3}
    observation: {sensors: {Range: 100}}
"""
HEADER = "sbl: world-model\nversion: 1\nactions: [FORWARD, BACKWARD]\nrules: []\n"


def test_a_written_environment_section_reads_back_as_its_record():
    state = loads_yaml(HEADER + ENVIRONMENT).learner.environment
    assert (state.x, state.y, state.angle) == (24.0, 20.5, 7.25)
    assert state.actuation == GeneratorState(1, 3) and state.features == () and state.goal is None


@pytest.mark.parametrize(
    ("change", "expected"),
    [
        (("x: 24.0", "x: .nan"), "m.yaml:10:8: learner.environment.x: must be a finite number"),
        (("angle: 7.25", "angle: right"), "m.yaml:12:12: learner.environment.angle: expected a number"),
        (
            ("sensing: {state: 1, inc: 3}", "sensing: {state: -1, inc: 3}"),
            "m.yaml:14:22: learner.environment.sensing.state: must be at least 0",
        ),
        (("    observation: {sensors: {Range: 100}}\n", ""), "m.yaml:10:5: learner.environment: missing"),
        (
            ("observation:", "features: [{name: OBJ1, colour: [0, 0, 1], rgb: [1, 2, 300]}]\n    observation:"),
            "m.yaml:17:60: learner.environment.features[0].rgb[2]: must be at least 0 and below 256",
        ),
        (
            ("observation:", "goal: ''\n    observation:"),
            "m.yaml:17:11: learner.environment.goal: expected a non-empty",
        ),
    ],
)
def test_a_bad_environment_section_is_refused_with_located_problems(change, expected):
    with pytest.raises(ModelFileError) as caught:
        loads_yaml(HEADER + ENVIRONMENT.replace(*change), source="m.yaml")
    found = [str(problem) for problem in caught.value.problems]
    assert found[0].startswith(expected), found


def test_the_record_refuses_what_the_file_refuses():
    with pytest.raises(ModelError, match="finite"):
        replace(_environment(), angle=float("inf"))
    with pytest.raises(ModelError, match="named twice"):
        replace(_environment(), features=(RememberedFeature("OBJ1", (0, 0, 1), (1, 2, 3)),) * 2)
    with pytest.raises(ModelError, match="below"):
        GeneratorState(2**128, 1)
    assert replace(_environment(), x=3).x == 3.0 and isinstance(replace(_environment(), x=3).x, float)


def _environment() -> EnvironmentState:
    return loads_yaml(HEADER + ENVIRONMENT).learner.environment
