"""The event trace, the live lines of Fig. 4, the counters recounted from a trace, and the plot."""

from __future__ import annotations

import io
import itertools
import json
from datetime import datetime

import catalogue
import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_engine.learner import (
    Agent,
    Counters,
    GoalSet,
    PlanAbandoned,
    PlanNotFound,
    PredictionSucceeded,
    RuleAbstracted,
    RuleCreated,
    RuleSplit,
    Surprise,
)
from sbl_engine.reporting import (
    EventPrinter,
    TraceError,
    TraceWriter,
    counters_from_trace,
    event_record,
    format_counters,
    format_event,
    read_trace,
)
from sbl_engine.reporting.plot import (
    CURVES,
    PLOT_SIZE,
    goal_marks,
    nice_ticks,
    plot_points,
    plot_trace,
    render_plot,
    write_plot,
)
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import Observation
from sbl_rules.notation import parse_rule

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def run(tmp_path, seed=1, actions=120, goal_after=80, name="trace.jsonl"):
    """A short life in the symbolic world, traced; its events and counters after each action."""
    world = SymbolicWorld(pose=(1, 3, 0))
    agent = Agent(world, seed=seed)
    events, counters = [], []
    path = tmp_path / name
    with TraceWriter(path) as trace:
        agent.subscribe(trace)
        agent.subscribe(events.append)
        for index in range(actions):
            if index == goal_after:
                agent.set_goal(world.scene_at((0, 4, 4)))
            agent.step()
            counters.append(agent.counters)
    return path, events, counters, agent


@pytest.fixture(scope="module")
def life(tmp_path_factory):
    return run(tmp_path_factory.mktemp("life"))


def test_every_event_is_one_json_line_in_order(life):
    path, events, _, _ = life
    lines = path.read_text(encoding="utf-8").splitlines()
    assert len(lines) == len(events) > 120
    records = [json.loads(line) for line in lines]
    assert records == [event_record(event) for event in events] == read_trace(path)
    for record, event in zip(records, events, strict=True):
        assert list(record)[:2] == ["step", "event"]
        assert record["step"] == event.step and record["event"] == type(event).__name__
    kinds = {record["event"] for record in records}
    assert {
        "ActionChosen",
        "PredictionSucceeded",
        "Surprise",
        "RuleCreated",
        "RuleSplit",
        "GoalSet",
        "PlanFound",
    } <= kinds


def test_rules_are_in_notation_and_observations_are_dicts(life):
    _, events, _, _ = life
    for event in events:
        record = event_record(event)
        if isinstance(event, (RuleCreated, RuleSplit, RuleAbstracted)):
            assert parse_rule(record["rule"]) == catalogue.without_instance(event.rule)
        if isinstance(event, RuleSplit):
            assert parse_rule(record["complement"]) == catalogue.without_instance(event.complement)
            assert record["reason"] == str(event.reason)
        if isinstance(event, Surprise):
            before, after = record["before"], record["after"]
            assert Observation(before["features"], before["sensors"]) == event.before
            assert Observation(after["features"], after["sensors"]) == event.after
        if isinstance(event, GoalSet):
            assert set(record["goal"]) == {"scene"}


def test_the_same_seed_gives_the_same_trace_bytes(tmp_path, life):
    again, _, _, _ = run(tmp_path)
    assert again.read_bytes() == life[0].read_bytes()
    other, _, _, _ = run(tmp_path, seed=5, name="other.jsonl")
    assert other.read_bytes() != again.read_bytes()


def test_each_line_is_on_disk_as_soon_as_it_is_written(tmp_path):
    world = SymbolicWorld(pose=(1, 3, 0))
    agent = Agent(world, seed=1)
    trace = TraceWriter(tmp_path / "live.jsonl")
    agent.subscribe(trace)
    for _ in range(5):
        events = agent.step()
        assert len(read_trace(tmp_path / "live.jsonl")) == trace.count
    assert read_trace(tmp_path / "live.jsonl")[-1] == event_record(events[-1])
    trace.close()
    trace.close()
    with pytest.raises(ValueError, match="closed"):
        trace(events[0])


def test_timestamps_only_when_asked(tmp_path):
    event = PredictionSucceeded(3, "7")
    with (
        TraceWriter(tmp_path / "plain.jsonl") as plain,
        TraceWriter(tmp_path / "timed.jsonl", timestamps=True) as timed,
    ):
        plain(event)
        timed(event)
    assert read_trace(tmp_path / "plain.jsonl") == [{"step": 3, "event": "PredictionSucceeded", "rule_id": "7"}]
    [record] = read_trace(tmp_path / "timed.jsonl")
    assert datetime.fromisoformat(record.pop("time")).utcoffset().total_seconds() == 0
    assert record == {"step": 3, "event": "PredictionSucceeded", "rule_id": "7"}


@pytest.mark.parametrize(
    ("text", "where"),
    [
        ('{"step": 0, "event": "NoChange"}\n{"step": 1, "event": \n', "2:22: not JSON"),
        ('{"step": 0, "event": "NoChange"}\n\n{"step": 1, "event": "NoChange"}\n', "2:1: not JSON"),
        ("[1, 2]\n", "1:1: a trace record is a JSON object"),
        ('{"event": "NoChange"}\n', "1:1: a trace record needs a step"),
        ('{"step": -1, "event": "NoChange"}\n', "1:1: a trace record needs a step"),
        ('{"step": true, "event": "NoChange"}\n', "1:1: a trace record needs a step"),
        ('{"step": 2}\n', "1:1: a trace record needs an event"),
    ],
)
def test_a_bad_trace_line_is_located(tmp_path, text, where):
    path = tmp_path / "bad.jsonl"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(TraceError) as error:
        read_trace(path)
    assert str(error.value.problems[0]).startswith(f"{path}:{where}")


def test_every_bad_line_is_reported_and_bytes_that_are_not_utf8_are_located(tmp_path):
    path = tmp_path / "bad.jsonl"
    path.write_text('{"step": 0, "event": "A"}\nnope\n[]\n', encoding="utf-8")
    with pytest.raises(TraceError) as error:
        read_trace(path)
    assert [(p.line, p.column) for p in error.value.problems] == [(2, 1), (3, 1)]
    path.write_bytes(b'{"step": 0, "event": "A"}\n{"step": 1, "ev\xe9nt": "A"}\n')
    with pytest.raises(TraceError) as error:
        read_trace(path)
    assert str(error.value) == f"{path}:2:16: not UTF-8 text"


def test_the_counters_recounted_from_the_trace_are_the_agent_s(life):
    path, _, counters, _ = life
    assert counters_from_trace(read_trace(path)) == counters
    assert counters[-1].plans >= 1


def test_a_resumed_life_recounts_from_where_it_resumed(tmp_path):
    world = SymbolicWorld(pose=(1, 3, 0))
    first = Agent(world, seed=5)
    first.run(60)
    model, state, start = first.to_model(), first.state(), first.counters
    resumed = Agent.resume(model, state, SymbolicWorld(pose=world.pose))
    counters = []
    with TraceWriter(tmp_path / "resumed.jsonl") as trace:
        resumed.subscribe(trace)
        for _ in range(60):
            resumed.step()
            counters.append(resumed.counters)
    abstract = [rule.id for rule in model.rules if rule.abstract]
    recounted = counters_from_trace(read_trace(tmp_path / "resumed.jsonl"), start, abstract)
    assert recounted == counters
    assert recounted[0].actions == 61


def test_events_after_the_last_action_are_left_out():
    records = [
        {"step": 0, "event": "ActionChosen"},
        {"step": 0, "event": "Surprise"},
        {"step": 1, "event": "GoalSet"},
        {"step": 1, "event": "PlanFound"},
    ]
    assert counters_from_trace(records) == [Counters(actions=1, predictions=1, surprises=1)]
    assert counters_from_trace([]) == []


def test_the_live_lines_read_like_the_paper_s_trace(life):
    _, events, counters, agent = life
    stream = io.StringIO()
    printer = EventPrinter(stream)
    for event in events:
        printer(event)
    lines = stream.getvalue().splitlines()
    assert len(lines) == len(events)
    assert lines[0].startswith("Action 1: ")
    succeeded = next(e for e in events if isinstance(e, PredictionSucceeded))
    line = f"Prediction Rule = {succeeded.rule_id} was successful, update last successful instance"
    assert line in lines
    assert any(line.startswith("Split on (") for line in lines)
    assert format_counters(counters[-1]).splitlines() == [
        f"Total Rules Learned = {len(agent.rules)}",
        f"Total Actions = 120, Total Predictions = {counters[-1].predictions}, "
        f"Total Surprises = {counters[-1].surprises}",
    ]


def test_a_surprise_names_what_the_rule_predicted_before_it_changed(life):
    _, events, _, _ = life
    stream = io.StringIO()
    printer = EventPrinter(stream)
    for event in events:
        known = dict(printer.rules)
        printer(event)
        if isinstance(event, Surprise):
            line = stream.getvalue().splitlines()[-1]
            predicted = str(known[event.rule_id].predictions)
            assert line.startswith(f"Surprise: rule {event.rule_id} predicted {predicted} on {{")
    bare = format_event(Surprise(0, "9", Observation(), Observation({"RedWall": (1, 2, 3)})))
    assert bare == "Surprise: rule 9 failed on {} → {RedWall: 1 2 3}"


def test_every_kind_of_event_has_a_line():
    assert format_event(GoalSet(2, None)) == "Goal cleared"
    assert format_event(PlanNotFound(4, 600)) == "No plan found (600 nodes expanded): exploring"
    assert format_event(PlanAbandoned(5, "surprise")) == "Plan abandoned: surprise"
    with pytest.raises(TypeError):
        format_event("not an event")  # type: ignore[arg-type]


# --- the plot ----------------------------------------------------------------


def cumulative(steps):
    """Counters after each action for per-action increments (predictions, surprises, new rules)."""
    series, totals = [], [0, 0, 0]
    for index, step in enumerate(steps, start=1):
        totals = [total + add for total, add in zip(totals, step, strict=True)]
        series.append(Counters(actions=index, predictions=totals[0], surprises=totals[1], rules=totals[2]))
    return series


def test_the_plot_is_a_png_of_the_expected_size_with_the_same_bytes_each_time(tmp_path, life):
    _, _, counters, _ = life
    first, second = tmp_path / "a.png", tmp_path / "b.png"
    write_plot(first, counters)
    write_plot(second, counters)
    data = first.read_bytes()
    assert data.startswith(PNG_SIGNATURE) and data == second.read_bytes()
    image = cv2.imread(str(first))
    assert image.shape == (PLOT_SIZE[1], PLOT_SIZE[0], 3)
    assert np.array_equal(image, render_plot(counters))
    write_plot(second, counters[:-10])
    assert second.read_bytes() != data
    write_plot(second, counters, size=(400, 300), title="small")
    assert cv2.imread(str(second)).shape == (300, 400, 3)
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


def test_plotting_a_trace_is_plotting_its_counters_with_the_goals_marks(tmp_path, life):
    path, _, counters, _ = life
    plot_trace(path, tmp_path / "trace.png")
    marks = goal_marks(read_trace(path))
    assert marks and marks[0] == (80, "goal assigned")
    write_plot(tmp_path / "counters.png", counters, marks=marks)
    assert (tmp_path / "trace.png").read_bytes() == (tmp_path / "counters.png").read_bytes()
    write_plot(tmp_path / "unmarked.png", counters)
    assert (tmp_path / "unmarked.png").read_bytes() != (tmp_path / "trace.png").read_bytes()


def test_goal_marks_name_the_scene_and_say_when_a_plan_reached_it():
    records = [
        {"step": 59, "event": "GoalSet", "goal": {"scene": {}, "name": "red-blue"}},
        {"step": 70, "event": "GoalReached", "goal": {"scene": {}, "name": "red-blue"}, "by_plan": True},
        {"step": 80, "event": "GoalSet", "goal": None},
        {"step": 90, "event": "GoalSet", "goal": {"condition": "(OBJ1, >, 5)"}},
    ]
    assert goal_marks(records) == [
        (59, "goal red-blue assigned"),
        (71, "goal red-blue reached by plan"),
        (90, "goal assigned"),
    ]


def test_a_mark_is_drawn_where_its_action_is_and_the_axis_ends_with_the_run():
    series = cumulative([(2, 0, 0)] * 137)
    plain, marked = render_plot(series), render_plot(series, marks=[(100, "goal assigned")])
    changed = np.flatnonzero((plain != marked).any(axis=2).any(axis=0))
    x = plot_points(series)["predictions"][99][0]
    assert changed.size and min(abs(column - x) for column in changed) <= 1
    assert plot_points(series)["predictions"][-1][0] == PLOT_SIZE[0] - 30, "the last action is at the axis' end"


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.integers(0, 4), st.integers(0, 2), st.integers(0, 1)), min_size=1, max_size=300))
def test_the_curves_are_monotone_in_cumulative_data(steps):
    series = cumulative(steps)
    points = plot_points(series)
    left, top, right, bottom = 80, 60, PLOT_SIZE[0] - 30, PLOT_SIZE[1] - 60
    for name, _, _ in CURVES:
        xs, ys = zip(*points[name], strict=True)
        assert list(xs) == sorted(xs) and list(ys) == sorted(ys, reverse=True)
        assert all(left <= x <= right and top <= y <= bottom for x, y in points[name])
    assert points["predictions"][-1][1] >= top


def test_the_drawn_prediction_curve_rises_from_left_to_right():
    series = cumulative([(3, 1 if index < 20 else 0, 1 if index < 10 else 0) for index in range(200)])
    image = render_plot(series)
    colour = np.array(dict((name, c) for name, _, c in CURVES)["predictions"], dtype=int)
    close = np.abs(image.astype(int) - colour).sum(axis=2) < 60
    rows = [np.flatnonzero(close[:, x]).min() for x in range(400, PLOT_SIZE[0] - 40) if close[:, x].any()]
    assert len(rows) > 300
    assert all(later <= earlier + 1 for earlier, later in itertools.pairwise(rows))
    assert rows[0] - rows[-1] > 150
    for x, y in plot_points(series)["predictions"][100::20]:
        assert close[y - 1 : y + 2, x - 1 : x + 2].any()


def test_an_empty_series_still_draws_axes_and_a_tiny_image_is_refused():
    image = render_plot([])
    assert image.shape == (PLOT_SIZE[1], PLOT_SIZE[0], 3) and (image < 128).any()
    with pytest.raises(ValueError, match="320 x 240"):
        render_plot([], size=(100, 100))


@settings(max_examples=200, deadline=None)
@given(st.floats(0, 1e7))
def test_ticks_are_round_evenly_spaced_and_cover_the_data(high):
    ticks = nice_ticks(high)
    assert ticks[0] == 0 and ticks[-1] >= high and 2 <= len(ticks) <= 12
    steps = {b - a for a, b in itertools.pairwise(ticks)}
    assert len(steps) == 1
    step = steps.pop()
    assert str(step).rstrip("0") in ("1", "2", "5")


def test_the_reporting_modules_examples_run_and_tracing_does_not_load_opencv():
    import doctest
    import subprocess
    import sys

    from sbl_engine.reporting import plot

    result = doctest.testmod(plot)
    assert result.attempted >= 1 and result.failed == 0
    code = (
        "import sys, sbl_engine.reporting as r; r.TraceWriter; print('cv2' in sys.modules);"
        " r.write_plot; print('cv2' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["False", "True"]
