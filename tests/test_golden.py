"""The regression lives: their figures are the committed ``tests/golden/runs.json``.

A change of the learner or the planner that changes what these lives do fails here, with
every figure that moved, and nowhere else; regenerate the file with
``python scripts/regenerate_golden.py`` when the change is meant.
"""

import json
import runpy
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
GOLDEN = runpy.run_path(str(ROOT / "scripts" / "regenerate_golden.py"))
SAVED = json.loads((ROOT / "tests" / "golden" / "runs.json").read_text(encoding="utf-8"))


def test_every_life_has_its_figures():
    assert set(SAVED) == set(GOLDEN["LIVES"])


@pytest.mark.parametrize("name", sorted(GOLDEN["LIVES"]))
def test_a_life_does_what_the_golden_file_says(name):
    now = {name: GOLDEN["figures"](name)}
    moved = GOLDEN["differences"]({name: SAVED[name]}, now)
    assert not moved, "figures moved (regenerate with python scripts/regenerate_golden.py if meant):\n" + "\n".join(
        moved
    )


def test_differences_name_each_moved_figure():
    saved = {"life": {"surprises": 3, "rules": 9}}
    assert GOLDEN["differences"](saved, {"life": {"surprises": 4, "rules": 9}}) == ["life: surprises 3 -> 4"]
    assert GOLDEN["differences"](saved, saved) == []
