"""The shared catalogue of rules and world models, used by every suite.

Each rule comes as ``(text, Rule)``: the text in the paper's notation and
the same rule built with the AST constructors, so that a suite can check
``parse_rule(text) == rule`` or simply use the rules.

* :data:`PAPER_RULES`: every rule printed in the paper's text (sections
  VI.C-VII.C), in the order printed; the symbolic thresholds are
  ``Value2 = 120``, ``Value3 = 100`` and ``Value4 = 5000``. Rules 1, 2 and 4
  are printed more than once (created, then split, then refined), so their
  ids repeat. The texts are the paper's, with the bookkeeping the paper only
  states in prose written into the label: Rules 1/3 and 2/4 are
  complementary pairs; Rule 5 is abstract from 1 and 3; Rules 7 and 8 are
  the complements of Rule 6 after two alternative splits (the paper's "Rule 7
  or Rule 8"), so they never meet in one model; Rule 9 is abstract from Rule 8
  and its pair, the split Rule 6 (``PAPER_RULE_6_SPLIT``, eq. 5 with
  C2 = (GreenWall, ~, 0), not printed in the paper); Rules 10/11 are a pair.
* :data:`EXAMPLE_RULES`: further rules covering every operator family, every
  accepted spelling, predictions with values, the range sensor, deeper
  clauses, OR/NOT mixes, complementary pairs shaped as eqs. 5-10, abstract
  rules, explore flags and recorded instances. A rule's last successful
  instance is not part of its one-line text (``.sbl`` files carry it on an
  ``@instance`` line), so for those rules ``parse_rule(text)`` equals the
  rule :func:`without_instance`.
* :data:`EXAMPLE_MODELS`: valid world models with headers, by name; the
  paper's box model (Rules 1-5) is ``EXAMPLE_MODELS["paper_box"]``.

``tests/data/catalogue/paper.sbl`` and ``examples.sbl`` are ``dumps_sbl`` of
the ``paper_box`` and ``examples`` models; ``test_sbl_file`` checks they are
current (regenerate with ``python tests/catalogue.py``).
"""

from __future__ import annotations

import dataclasses
import os
from pathlib import Path

from sbl_rules.ast import FALSE, TRUE, And, Condition, Not, Or, Prediction
from sbl_rules.model import DEFAULT_PRIORITY, Provenance, Rule, WorldModel
from sbl_rules.observation import Observation
from sbl_rules.ops import Op

__all__ = [
    "ALL_RULES",
    "CATALOGUE_FILES",
    "EXAMPLE_MODELS",
    "EXAMPLE_RULES",
    "PAPER_RULES",
    "PAPER_RULE_6_SPLIT",
    "VALUE2",
    "VALUE3",
    "VALUE4",
    "without_instance",
]

VALUE2 = 120
"""The paper's ``Value2``: a red wall larger than this is far enough to back away from."""
VALUE3 = 100
"""The paper's ``Value3``: an x coordinate of the red wall's centroid."""
VALUE4 = 5000
"""The paper's ``Value4``: a size of the red wall."""

C = Condition
P = Prediction

_RED, _FLOOR, _GREEN = C("RedWall", "%"), C("WhiteFloor", "%"), C("GreenWall", "~")

PAPER_RULES: list[tuple[str, Rule]] = [
    # VI.C, rule creation
    ("Rule 1: (RedWall, %, 0) → FORWARD → (RedWall, >)", Rule("1", _RED, "FORWARD", P("RedWall", ">"))),
    ("Rule 2: (RedWall, %, 0) → BACKWARD → (RedWall, <)", Rule("2", _RED, "BACKWARD", P("RedWall", "<"))),
    # VI.E, rule splitting
    (
        "Rule 1 ~ 3: (RedWall, %, 0) AND (WhiteFloor, %, 0) → FORWARD → (RedWall, >) OR NOT (WhiteFloor, ~)",
        Rule("1", And(_RED, _FLOOR), "FORWARD", Or(P("RedWall", ">"), Not(P("WhiteFloor", "~"))), complement="3"),
    ),
    (
        "Rule 3 ~ 1: (RedWall, %, 0) AND NOT (WhiteFloor, %, 0) → FORWARD → (RedWall, <=) AND (WhiteFloor, ~)",
        Rule("3", And(_RED, Not(_FLOOR)), "FORWARD", And(P("RedWall", "<="), P("WhiteFloor", "~")), complement="1"),
    ),
    (
        f"Rule 2 ~ 4: (RedWall, %, 0) AND (RedWall, >, {VALUE2}) → BACKWARD → (RedWall, <)",
        Rule("2", And(_RED, C("RedWall", ">", VALUE2)), "BACKWARD", P("RedWall", "<"), complement="4"),
    ),
    (
        f"Rule 4 ~ 2: (RedWall, %, 0) AND NOT (RedWall, >, {VALUE2}) → BACKWARD → (RedWall, >=)",
        Rule("4", And(_RED, Not(C("RedWall", ">", VALUE2))), "BACKWARD", P("RedWall", ">="), complement="2"),
    ),
    # VI.F, rule refinement
    (
        f"Rule 2 ~ 4: (RedWall, %, 0) AND (RedWall, >, {VALUE2}) AND (WhiteFloor, %, 0) → BACKWARD → (RedWall, <)",
        Rule("2", And(_RED, C("RedWall", ">", VALUE2), _FLOOR), "BACKWARD", P("RedWall", "<"), complement="4"),
    ),
    (
        f"Rule 4 ~ 2: (RedWall, %, 0) AND NOT ((RedWall, >, {VALUE2}) AND (WhiteFloor, %, 0))"
        " → BACKWARD → (RedWall, >=)",
        Rule(
            "4", And(_RED, Not(And(C("RedWall", ">", VALUE2), _FLOOR))), "BACKWARD", P("RedWall", ">="), complement="2"
        ),
    ),
    # VI.G, rule abstraction
    (
        "Abstract Rule 5 from 1, 3: (RedWall, %, 0) → FORWARD → (WhiteFloor, ~)",
        Rule("5", _RED, "FORWARD", P("WhiteFloor", "~"), abstract=True, sources=("1", "3")),
    ),
    # VII.B, turning right
    ("Rule 6: (RedWall, %, 0) → RIGHT → (RedWall, x<)", Rule("6", _RED, "RIGHT", P("RedWall", "x<"))),
    (
        f"Rule 7 ~ 6: (RedWall, %, 0) AND NOT (RedWall, x>, {VALUE3}) → RIGHT → (RedWall, x>=)",
        Rule("7", And(_RED, Not(C("RedWall", "x>", VALUE3))), "RIGHT", P("RedWall", "x>="), complement="6"),
    ),
    (
        "Rule 8 ~ 6: (RedWall, %, 0) AND NOT (GreenWall, ~, 0) → RIGHT → (RedWall, x>=) AND (GreenWall, x<, 0)",
        Rule("8", And(_RED, Not(_GREEN)), "RIGHT", And(P("RedWall", "x>="), P("GreenWall", "x<", 0)), complement="6"),
    ),
    (
        "Abstract Rule 9 from 6, 8: (RedWall, %, 0) → RIGHT → (GreenWall, x<, 0)",
        Rule("9", _RED, "RIGHT", P("GreenWall", "x<", 0), abstract=True, sources=("6", "8")),
    ),
    # VII.C, operator priority
    (
        f"Rule 10 ~ 11: (RedWall, %, 0) AND (RedWall, <, {VALUE4}) → RIGHT → (RedWall, >)",
        Rule("10", And(_RED, C("RedWall", "<", VALUE4)), "RIGHT", P("RedWall", ">"), complement="11"),
    ),
    (
        f"Rule 11 ~ 10: (RedWall, %, 0) AND NOT (RedWall, <, {VALUE4}) → RIGHT → (RedWall, >=)",
        Rule("11", And(_RED, Not(C("RedWall", "<", VALUE4))), "RIGHT", P("RedWall", ">="), complement="10"),
    ),
    ("Rule 12: (RedWall, %, 0) → RIGHT → (RedWall, x<)", Rule("12", _RED, "RIGHT", P("RedWall", "x<"))),
]

PAPER_RULE_6_SPLIT = Rule(
    "6", And(_RED, _GREEN), "RIGHT", Or(P("RedWall", "x<"), Not(P("GreenWall", "x<", 0))), complement="8"
)
"""Rule 6 after the split that created Rule 8 (eq. 5), the pair Rule 9 is abstracted from."""

_BLUE = C("BlueWall", "%")
_YELLOW = C("YellowWall", "%")

_E1_BEFORE = Observation({"BlueWall": (2000, 100, 60), "WhiteFloor": (9000, 160, 200)}, {"Range": 120})
_E1_AFTER = Observation({"BlueWall": (2000, 140, 60), "WhiteFloor": (9000, 160, 200)}, {"Range": 118})
_E3_BEFORE = Observation({"RedWall": (8000, 160, 90)}, {"Range": 40})
_E3_AFTER = Observation({"RedWall": (6000.5, 160.25, 80)}, {"Range": 70.5})
_E23_BEFORE = Observation({"BlueWall": (1500, 150, 70), "WhiteFloor": (7000, 160, 210)}, {"Range": 90})
_E23_AFTER = Observation({"BlueWall": (2100, 150, 72)}, {"Range": 60})

EXAMPLE_RULES: list[tuple[str, Rule]] = [
    # size, x and y families, the range sensor, presence predictions
    (
        "Rule E1: (BlueWall, %, 0) → LEFT → (BlueWall, x>)",
        Rule("E1", _BLUE, "LEFT", P("BlueWall", "x>"), before_past=_E1_BEFORE, after_past=_E1_AFTER),
    ),
    (
        "Rule E2: (BlueWall, ~, 0) -> RIGHT -> (BlueWall, %)",
        Rule("E2", C("BlueWall", "~"), "RIGHT", P("BlueWall", "%")),
    ),
    (
        "Rule E3: (Range, <, 50) → BACKWARD → (Range, >)",
        Rule("E3", C("Range", "<", 50), "BACKWARD", P("Range", ">"), before_past=_E3_BEFORE, after_past=_E3_AFTER),
    ),
    (
        "Rule E4: (Range, >=, 50.5) AND (RedWall, %, 0) → FORWARD → (Range, <) AND (RedWall, >)",
        Rule("E4", And(C("Range", ">=", 50.5), _RED), "FORWARD", And(P("Range", "<"), P("RedWall", ">"))),
    ),
    (
        "Rule E5: (GreenWall, =, 2400) → FORWARD → (GreenWall, !=)",
        Rule("E5", C("GreenWall", "=", 2400), "FORWARD", P("GreenWall", "!=")),
    ),
    (
        "Rule E6: (GreenWall, !=, 2400) → BACKWARD → (GreenWall, =)",
        Rule("E6", C("GreenWall", "!=", 2400), "BACKWARD", P("GreenWall", "=")),
    ),
    (
        "Rule E7: (YellowWall, y<, 120) → FORWARD → (YellowWall, y>)",
        Rule("E7", C("YellowWall", "y<", 120), "FORWARD", P("YellowWall", "y>")),
    ),
    (
        "Rule E8: (YellowWall, y>=, 120) ∧ (YellowWall, y<=, 200) → BACKWARD → (YellowWall, y<)",
        Rule("E8", And(C("YellowWall", "y>=", 120), C("YellowWall", "y<=", 200)), "BACKWARD", P("YellowWall", "y<")),
    ),
    (
        "Rule E9: (YellowWall, y=, 100) OR (YellowWall, y!=, 150) → LEFT → (YellowWall, y=) OR (YellowWall, y!=)",
        Rule(
            "E9",
            Or(C("YellowWall", "y=", 100), C("YellowWall", "y!=", 150)),
            "LEFT",
            Or(P("YellowWall", "y="), P("YellowWall", "y!=")),
        ),
    ),
    (
        "Rule E10: (RedWall, x<, 80) AND (RedWall, x<=, 100) → RIGHT → (RedWall, x<=)",
        Rule("E10", And(C("RedWall", "x<", 80), C("RedWall", "x<=", 100)), "RIGHT", P("RedWall", "x<=")),
    ),
    (
        "Rule E11: (RedWall, x=, 160) OR (RedWall, x!=, 20) ∧ (RedWall, x>=, 10) → LEFT → (RedWall, x=)",
        Rule(
            "E11",
            Or(C("RedWall", "x=", 160), And(C("RedWall", "x!=", 20), C("RedWall", "x>=", 10))),
            "LEFT",
            P("RedWall", "x="),
        ),
    ),
    # predictions with a value (Rules 8 and 9)
    (
        "Rule E12: (Range, %, 0) → FORWARD → (Range, <, 30) OR (Range, ~)",
        Rule("E12", C("Range", "%"), "FORWARD", Or(P("Range", "<", 30), P("Range", "~"))),
    ),
    (
        "Rule E13: (RedWall, %, 0) → LEFT → (RedWall, x>, 200) AND (RedWall, y=, 70.25)",
        Rule("E13", _RED, "LEFT", And(P("RedWall", "x>", 200), P("RedWall", "y=", 70.25))),
    ),
    # the operator aliases and the other spellings
    (
        "Rule E14: (WhiteFloor, ≥, 1000) ∧ ¬(WhiteFloor, ≠, 0) → FORWARD → (WhiteFloor, ≤)",
        Rule("E14", And(C("WhiteFloor", ">=", 1000), Not(C("WhiteFloor", "!=", 0))), "FORWARD", P("WhiteFloor", "<=")),
    ),
    (
        "Rule E15: (BlueWall, ==, 0) → RIGHT → (BlueWall, x==, 5)",
        Rule("E15", C("BlueWall", "=", 0), "RIGHT", P("BlueWall", "x=", 5)),
    ),
    (
        "Rule E16: [ (RedWall, %, 0) OR (BlueWall, %, 0) ] AND NOT [GreenWall, %, 0]"
        " → LEFT → [ (RedWall, x<) OR (BlueWall, x<=) ]",
        Rule(
            "E16", And(Or(_RED, _BLUE), Not(C("GreenWall", "%"))), "LEFT", Or(P("RedWall", "x<"), P("BlueWall", "x<="))
        ),
    ),
    (
        "rule E17: (RedWall, %, 0) and not (BlueWall, ~, 0) or (Range, <, 20) -> BACKWARD -> not (Range, <)",
        Rule("E17", Or(And(_RED, Not(C("BlueWall", "~"))), C("Range", "<", 20)), "BACKWARD", Not(P("Range", "<"))),
    ),
    ("Rule E18: TRUE → FORWARD → (WhiteFloor, <)", Rule("E18", TRUE, "FORWARD", P("WhiteFloor", "<"))),
    ("Rule E19: (RedWall, %, 0) AND FALSE → LEFT → TRUE", Rule("E19", FALSE, "LEFT", TRUE)),
    # deeper clauses, OR/NOT mixes
    (
        "Rule E20: (RedWall, %, 0) AND NOT ((BlueWall, %, 0) OR NOT ((GreenWall, %, 0)"
        " AND NOT ((YellowWall, %, 0) OR (Range, >, 10))))"
        " → RIGHT → (RedWall, x<) OR NOT ((BlueWall, x>) AND NOT (GreenWall, >))",
        Rule(
            "E20",
            And(_RED, Not(Or(_BLUE, Not(And(C("GreenWall", "%"), Not(Or(_YELLOW, C("Range", ">", 10)))))))),
            "RIGHT",
            Or(P("RedWall", "x<"), Not(And(P("BlueWall", "x>"), Not(P("GreenWall", ">"))))),
        ),
    ),
    (
        "Rule E21: (Range, >, 1e-07) AND (Range, <, 12345678901234567890) → FORWARD → (Range, >, -0.5)",
        Rule(
            "E21", And(C("Range", ">", 1e-07), C("Range", "<", 12345678901234567890)), "FORWARD", P("Range", ">", -0.5)
        ),
    ),
    (
        "Rule E22: NOT ((RedWall, ~, 0) OR (BlueWall, ~, 0)) ^ (WhiteFloor, %, 0)"
        " -> FORWARD -> (RedWall, >) \u2228 (BlueWall, >) \u2228 (Range, <)",
        Rule(
            "E22",
            And(Not(Or(C("RedWall", "~"), C("BlueWall", "~"))), _FLOOR),
            "FORWARD",
            Or(P("RedWall", ">"), P("BlueWall", ">"), P("Range", "<")),
        ),
    ),
    # complementary pairs: a split (eqs. 5, 6) and refinements (eqs. 7, 8 and 9, 10)
    (
        "Rule E23 ~ E24: (BlueWall, %, 0) AND (WhiteFloor, %, 0) → FORWARD → (BlueWall, >) OR NOT (WhiteFloor, ~)",
        Rule(
            "E23",
            And(_BLUE, _FLOOR),
            "FORWARD",
            Or(P("BlueWall", ">"), Not(P("WhiteFloor", "~"))),
            complement="E24",
            before_past=_E23_BEFORE,
            after_past=_E23_AFTER,
        ),
    ),
    (
        "Rule E24 ~ E23: (BlueWall, %, 0) AND NOT (WhiteFloor, %, 0) → FORWARD → (BlueWall, <=) AND (WhiteFloor, ~)",
        Rule(
            "E24", And(_BLUE, Not(_FLOOR)), "FORWARD", And(P("BlueWall", "<="), P("WhiteFloor", "~")), complement="E23"
        ),
    ),
    (
        "Rule E25 ~ E26: (GreenWall, %, 0) AND ((GreenWall, >, 3000) AND (Range, <, 40))"
        " → BACKWARD → (GreenWall, <) OR NOT (Range, >)",
        Rule(
            "E25",
            And(C("GreenWall", "%"), C("GreenWall", ">", 3000), C("Range", "<", 40)),
            "BACKWARD",
            Or(P("GreenWall", "<"), Not(P("Range", ">"))),
            complement="E26",
        ),
    ),
    (
        "Rule E26 ~ E25: (GreenWall, %, 0) AND NOT ((GreenWall, >, 3000) AND (Range, <, 40))"
        " → BACKWARD → (GreenWall, >=) AND (Range, >)",
        Rule(
            "E26",
            And(C("GreenWall", "%"), Not(And(C("GreenWall", ">", 3000), C("Range", "<", 40)))),
            "BACKWARD",
            And(P("GreenWall", ">="), P("Range", ">")),
            complement="E25",
        ),
    ),
    (
        "Rule E27 ~ E28 [explore]: (YellowWall, %, 0) AND (NOT (YellowWall, x>, 100) AND (YellowWall, y<, 90))"
        " → RIGHT → (YellowWall, x<) OR NOT (YellowWall, y>)",
        Rule(
            "E27",
            And(_YELLOW, Not(C("YellowWall", "x>", 100)), C("YellowWall", "y<", 90)),
            "RIGHT",
            Or(P("YellowWall", "x<"), Not(P("YellowWall", "y>"))),
            complement="E28",
            explore=True,
        ),
    ),
    (
        "Rule E28 ~ E27: (YellowWall, %, 0) AND NOT (NOT (YellowWall, x>, 100) AND (YellowWall, y<, 90))"
        " → RIGHT → (YellowWall, x>=) AND (YellowWall, y>)",
        Rule(
            "E28",
            And(_YELLOW, Not(And(Not(C("YellowWall", "x>", 100)), C("YellowWall", "y<", 90)))),
            "RIGHT",
            And(P("YellowWall", "x>="), P("YellowWall", "y>")),
            complement="E27",
        ),
    ),
    # abstract rules and explore flags
    (
        "Abstract Rule E29 from E23, E24: (BlueWall, %, 0) → FORWARD → (WhiteFloor, ~)",
        Rule("E29", _BLUE, "FORWARD", P("WhiteFloor", "~"), abstract=True, sources=("E23", "E24")),
    ),
    (
        "Abstract Rule E30 from E25, E26: (GreenWall, %, 0) → BACKWARD → (Range, >)",
        Rule("E30", C("GreenWall", "%"), "BACKWARD", P("Range", ">"), abstract=True, sources=("E25", "E26")),
    ),
    (
        "Rule E31 [explore]: (WhiteFloor, %, 0) → BACKWARD → (WhiteFloor, >=)",
        Rule("E31", _FLOOR, "BACKWARD", P("WhiteFloor", ">="), explore=True),
    ),
    (
        "abstract rule E32 from E27, E28 [explore]: (YellowWall, %, 0) → RIGHT → (YellowWall, y>)",
        Rule("E32", _YELLOW, "RIGHT", P("YellowWall", "y>"), abstract=True, sources=("E27", "E28"), explore=True),
    ),
    (
        "Abstract Rule E33: (RedWall, %, 0) → LEFT → (BlueWall, %)",
        Rule("E33", _RED, "LEFT", P("BlueWall", "%"), abstract=True),
    ),
    # dotted and named ids, as eqs. 5-10 number them
    (
        "Rule 1.1 ~ 1.2: (Range, %, 0) AND (Range, >, 100) → FORWARD → (Range, <) OR NOT (RedWall, >)",
        Rule(
            "1.1",
            And(C("Range", "%"), C("Range", ">", 100)),
            "FORWARD",
            Or(P("Range", "<"), Not(P("RedWall", ">"))),
            complement="1.2",
        ),
    ),
    (
        "Rule 1.2 ~ 1.1: (Range, %, 0) AND NOT (Range, >, 100) → FORWARD → (Range, >=) AND (RedWall, >)",
        Rule(
            "1.2",
            And(C("Range", "%"), Not(C("Range", ">", 100))),
            "FORWARD",
            And(P("Range", ">="), P("RedWall", ">")),
            complement="1.1",
        ),
    ),
    (
        "Rule R-7: (RedWall, y>, 50) OR (RedWall, y<, 10) OR NOT (WhiteFloor, >=, 20000)"
        " → BACKWARD → (RedWall, y<) AND (WhiteFloor, %)",
        Rule(
            "R-7",
            Or(C("RedWall", "y>", 50), C("RedWall", "y<", 10), Not(C("WhiteFloor", ">=", 20000))),
            "BACKWARD",
            And(P("RedWall", "y<"), P("WhiteFloor", "%")),
        ),
    ),
]

ALL_RULES: list[tuple[str, Rule]] = PAPER_RULES + EXAMPLE_RULES
"""The paper's rules followed by the examples."""


def without_instance(rule: Rule) -> Rule:
    """``rule`` without its last successful instance: what its one-line text says."""
    return dataclasses.replace(rule, before_past=None, after_past=None)


def _paper(index: int) -> Rule:
    return PAPER_RULES[index][1]


_BOX = ("FORWARD", "BACKWARD", "LEFT", "RIGHT")
_SET_C_PRIORITY = (Op.PRESENT, Op.ABSENT, Op.GT, Op.LT, Op.EQ, Op.X_GT, Op.X_LT)

EXAMPLE_MODELS: dict[str, WorldModel] = {
    "paper_box": WorldModel(
        actions=_BOX,
        priority=DEFAULT_PRIORITY,
        rules=(_paper(2), _paper(6), _paper(3), _paper(7), _paper(8)),
        provenance=Provenance(world="box", seed=None, sbl_version="0.1.0"),
    ),
    "paper_right": WorldModel(
        actions=_BOX,
        rules=(PAPER_RULE_6_SPLIT, _paper(11), _paper(12)),
        provenance=Provenance(world="box", seed=7, sbl_version="0.1.0"),
    ),
    "paper_set_c": WorldModel(
        actions=_BOX,
        priority=_SET_C_PRIORITY,
        rules=(_paper(13), _paper(14)),
        provenance=Provenance(world="box", seed=3, sbl_version="0.1.0"),
    ),
    "examples": WorldModel(
        actions=_BOX,
        priority=(Op.PRESENT, Op.ABSENT, Op.GT, Op.LT, Op.EQ),
        rules=tuple(rule for _text, rule in EXAMPLE_RULES),
        provenance=Provenance(world="catalogue world #2", seed=42, sbl_version="0.1.0"),
    ),
    "empty": WorldModel(priority=(), provenance=Provenance(None, None, None)),
}
"""Valid world models built from the catalogue, by name."""

CATALOGUE_FILES: dict[str, str] = {"paper.sbl": "paper_box", "examples.sbl": "examples"}
"""The files under ``tests/data/catalogue/`` and the model each holds."""


def _write_files() -> None:
    from sbl_rules.notation import dumps_sbl

    folder = Path(__file__).with_name("data") / "catalogue"
    folder.mkdir(parents=True, exist_ok=True)
    for name, model in CATALOGUE_FILES.items():
        temporary = folder / f".{name}.tmp"
        temporary.write_text(dumps_sbl(EXAMPLE_MODELS[model]), encoding="utf-8")
        os.replace(temporary, folder / name)


if __name__ == "__main__":
    _write_files()
