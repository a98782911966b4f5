"""Console lines people read: features with their colour, goals by name, at most 100 columns."""

import io

from hypothesis import given
from hypothesis import strategies as st

from sbl_engine.learner.events import GoalReached, GoalSet
from sbl_engine.planning.goals import GoalScene
from sbl_engine.reporting import ProgressPrinter
from sbl_engine.reporting.console import WIDTH, described, fitted, format_event
from sbl_rules import Observation

COLOURS = {"OBJ1": "red", "OBJ2": "blue"}


def colour(name: str) -> str:
    return COLOURS.get(name, name)


def test_a_feature_is_named_with_its_colour_and_other_words_are_left_alone():
    line = "Surprise: rule 3 predicted (OBJ1, >) on {OBJ1: [3600, 160, 70], OBJ12: [1, 2, 3]}"
    assert described(line, colour) == (
        "Surprise: rule 3 predicted (OBJ1 (red), >) on {OBJ1 (red): [3600, 160, 70], OBJ12: [1, 2, 3]}"
    )
    assert described(line, None) == line


@given(st.lists(st.text(alphabet="abc(),: 0123456789", min_size=1, max_size=30), min_size=1, max_size=40))
def test_a_long_line_is_wrapped_to_the_width_keeping_every_word(words):
    line = " ".join(words)
    wrapped = fitted(line)
    pieces = wrapped.split("\n")
    assert all(len(piece) <= WIDTH for piece in pieces if " " in piece.strip())
    assert wrapped.split() == line.split()


def test_a_goal_scene_is_printed_by_name_and_as_the_features_it_wants():
    goal = GoalScene(Observation({"OBJ1": (21984, 168, 205)}), "red-blue")
    assert format_event(GoalSet(59, goal)) == "Goal set: red-blue, the scene {OBJ1: 21984 168 205}"
    assert format_event(GoalReached(70, goal, True)) == "Goal red-blue reached by the plan"
    assert format_event(GoalSet(0, GoalScene(goal.scene))).startswith("Goal set: the scene")
    assert GoalScene(goal.scene) == goal, "the name is for people; the scene is the goal"


def test_the_progress_printer_names_features_and_fits_its_lines():
    stream = io.StringIO()
    printer = ProgressPrinter(stream)
    printer.name_features(colour)
    scene = Observation({f"OBJ{k}": (1000 * k, 10 * k, 20 * k) for k in range(1, 12)})
    printer(GoalSet(4, GoalScene(scene, "red-blue")))
    text = stream.getvalue()
    assert "OBJ1 (red): 1000 10 20" in text and "OBJ2 (blue)" in text and "OBJ3:" in text
    assert all(len(line) <= WIDTH for line in text.splitlines())
    assert text.splitlines()[1].startswith(" " * 7)
