"""``benchmarks/convergence.py``: lives measured window by window, the floor, and the report."""

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.convergence import floor, life, main, qualitative, report, verdict
from sbl_engine.learner.surprise import EXACT
from sbl_rules import Observation
from sbl_rules.ops import Op

NEAR = Observation({"RedWall": (7200, 160, 70)})
FAR = Observation({"RedWall": (3600, 160, 70), "WhiteFloor": (3000, 160, 200)})


def test_a_change_is_read_by_kind():
    assert qualitative(FAR, NEAR, "RedWall", EXACT) == {Op.GT}
    assert qualitative(FAR, NEAR, "WhiteFloor", EXACT) == {Op.ABSENT}
    assert qualitative(NEAR, NEAR, "RedWall", EXACT) == frozenset()


def test_the_floor_never_errs_on_a_deterministic_world_it_has_seen_and_knows_nothing_new():
    seen = [(FAR, "F", NEAR, {"RedWall": frozenset({Op.GT}), "WhiteFloor": frozenset({Op.ABSENT})})] * 4
    figures = floor(seen)
    assert (figures["surprised"], figures["known"], figures["coverage"]) == (0.0, 1.0, 1.0)
    unseen = seen[:2] + [(NEAR, "F", NEAR, {"RedWall": frozenset()})] * 2
    assert floor(unseen)["known"] == 0.0 and floor(unseen)["surprised"] == 0.0


def test_a_life_reports_every_window_its_tail_its_model_and_the_floor():
    result = life("grid-observed", 1, 250)
    assert [window["start"] for window in result["windows"]] == [0, 100, 200]
    assert all(0.0 <= window["surprised"] <= 1.0 for window in result["windows"])
    assert result["model"]["rules"] > 0 and result["model"]["longest"] <= 8
    assert set(verdict(result)) == {"surprised", "rules", "atoms"}
    text = report([result], 250)
    assert "## grid-observed" in text and "seeds meet every criterion" in text
    assert "| mean | criteria |" in text and "target" not in text.lower()


def test_the_report_is_written_again_from_saved_results(tmp_path):
    result = life("grid-observed", 2, 120)
    saved = tmp_path / "saved.json"
    saved.write_text(json.dumps({"actions": 120, "results": [result]}))
    assert main(["--from", str(saved), "--out", str(tmp_path / "out")]) == 0
    assert (tmp_path / "out" / "convergence.md").read_text().startswith("# Convergence")
    assert (tmp_path / "out" / "convergence.png").read_bytes()[:4] == b"\x89PNG"
    assert json.loads((tmp_path / "out" / "results" / "convergence.json").read_text())["results"] == [result]
