"""The identities of splitting, refinement and abstraction, proved on concrete rules."""

from __future__ import annotations

import dataclasses

import pytest
from catalogue import EXAMPLE_MODELS, PAPER_RULE_6_SPLIT, PAPER_RULES
from hypothesis import given, settings
from hypothesis import strategies as st

from sbl_engine import logic
from sbl_engine.prover import (
    IdentityViolation,
    Verdict,
    abstraction_identity,
    check_model,
    model_problems,
    pair_identity,
    refinement_identity,
    split_identity,
)
from sbl_engine.semantics import holds, holds_on_pair
from sbl_rules import And, Condition, Not, Observation, Prediction, Problem, Rule, SblError, WorldModel
from sbl_rules.strategies import condition_clauses, prediction_clauses, rules

C, P = Condition, Prediction
RED, FLOOR = C("RedWall", "%"), C("WhiteFloor", "%")
SEEN = (Observation({"RedWall": (100, 160, 70)}), Observation({"RedWall": (180, 160, 70)}))


def paper(index):
    return PAPER_RULES[index][1]


def rule_1():
    return logic.create_rule("1", RED, "FORWARD", P("RedWall", ">"), SEEN)


def split_1():
    return logic.split(rule_1(), FLOOR, P("WhiteFloor", "~"), "3")


# the paper's rules


def test_the_papers_splits_are_sound():
    assert split_identity(paper(0), paper(2), paper(3)).holds
    assert split_identity(paper(1), paper(4), paper(5)).holds


def test_the_papers_refinement_is_sound():
    verdict = refinement_identity((paper(4), paper(5)), (paper(6), paper(7)))
    assert verdict.holds and verdict.theorem == "refinement_identity" and verdict.rule_ids == ("2", "4")


def test_the_papers_abstractions_are_sound():
    assert abstraction_identity((paper(2), paper(3)), paper(8)).holds
    assert abstraction_identity((paper(3), paper(2)), paper(8)).holds
    assert abstraction_identity((PAPER_RULE_6_SPLIT, paper(11)), paper(12)).holds


def test_the_catalogue_models_hold_but_the_papers_rules_10_and_11():
    for name in ("paper_box", "paper_right", "examples", "empty"):
        assert check_model(EXAMPLE_MODELS[name]) == [], name
    (verdict,) = check_model(EXAMPLE_MODELS["paper_set_c"])
    assert verdict.theorem == "pair_identity" and verdict.rule_ids == ("10", "11")
    assert "not exact complements" in verdict.message
    before, after = verdict.counterexample
    assert holds_on_pair(P("RedWall", ">"), before, after) == holds_on_pair(P("RedWall", ">="), before, after)


def test_logic_builds_rule_5_from_rules_1_and_3():
    first, second = split_1()
    assert split_identity(rule_1(), first, second).raise_if_violated().holds
    five = logic.abstract(first, second, "5")
    verdict = abstraction_identity((first, second), five)
    assert verdict.holds and verdict.rule_ids == ("5", "1", "3")


# random splits, refinements and abstractions built by logic.py


@st.composite
def learning_steps(draw):
    rule = draw(rules(rule_id="1"))
    reason = draw(condition_clauses(max_leaves=3))
    p2 = draw(st.one_of(st.none(), prediction_clauses(max_leaves=2)))
    refinements = draw(st.lists(st.tuples(st.booleans(), condition_clauses(max_leaves=2)), max_size=3))
    return rule, reason, p2, refinements


@settings(max_examples=60, deadline=None)
@given(learning_steps())
def test_every_step_of_learning_proves(steps):
    rule, reason, p2, refinements = steps
    first, second = logic.split(rule, reason, p2, "2", SEEN)
    split_identity(rule, first, second).raise_if_violated()
    pair_identity(first, second).raise_if_violated()
    abstract = logic.abstract(first, second, "A")
    if abstract is not None:
        abstraction_identity((first, second), abstract).raise_if_violated()
    for failed_first, narrowing in refinements:
        failed, other = (first, second) if failed_first else (second, first)
        new_failed, new_other = logic.refine(failed, other, narrowing, SEEN)
        refinement_identity((failed, other), (new_failed, new_other)).raise_if_violated()
        first, second = (new_failed, new_other) if failed_first else (new_other, new_failed)
    extra = () if abstract is None else (abstract,)
    assert check_model(WorldModel(rules=(first, second, *extra))) == []


# broken pairs give confirmed counterexamples


def test_overlapping_conditions_are_refuted():
    first, second = split_1()
    broken = dataclasses.replace(second, conditions=RED)
    verdict = split_identity(rule_1(), first, broken)
    assert not verdict.holds and "overlap" in verdict.message
    assert holds(first.conditions, verdict.counterexample) and holds(broken.conditions, verdict.counterexample)
    assert not pair_identity(first, broken).holds


def test_a_complement_that_does_not_cover_is_refuted():
    first, second = split_1()
    broken = dataclasses.replace(second, conditions=And(second.conditions, C("Range", "<", 10)))
    verdict = split_identity(rule_1(), first, broken)
    assert not verdict.holds and "together" in verdict.message
    obs = verdict.counterexample
    assert holds(RED, obs) and not holds(first.conditions, obs) and not holds(broken.conditions, obs)


def test_predictions_that_are_not_complements_are_refuted():
    first, second = split_1()
    broken = dataclasses.replace(second, predictions=P("WhiteFloor", "~"))
    verdict = pair_identity(first, broken)
    assert not verdict.holds and "complements" in verdict.message
    before, after = verdict.counterexample
    assert holds_on_pair(first.predictions, before, after) == holds_on_pair(broken.predictions, before, after)


def test_a_split_that_drops_p1_is_refuted():
    first, second = split_1()
    broken_first = dataclasses.replace(first, predictions=Not(P("WhiteFloor", "~")))
    broken_second = dataclasses.replace(second, predictions=P("WhiteFloor", "~"))
    verdict = split_identity(rule_1(), broken_first, broken_second)
    assert not verdict.holds and "do not imply" in verdict.message
    before, after = verdict.counterexample
    assert holds_on_pair(P("RedWall", ">"), before, after)
    assert not holds_on_pair(broken_first.predictions, before, after)


def test_structural_failures_name_the_rules():
    first, second = split_1()
    verdict = pair_identity(first, dataclasses.replace(second, action="BACKWARD"))
    assert not verdict.holds and verdict.counterexample is None and "different actions" in verdict.message
    verdict = split_identity(rule_1(), first, dataclasses.replace(second, complement="9"))
    assert not verdict.holds and "complementary" in verdict.message and verdict.rule_ids == ("1", "3")
    other = dataclasses.replace(rule_1(), action="LEFT")
    verdict = split_identity(other, first, second)
    assert not verdict.holds and "action of rule 1" in verdict.message


def test_a_refinement_that_forgets_to_generalise_is_refuted():
    first, second = split_1()
    specialised, _generalised = logic.refine(first, second, C("Range", "<", 10))
    verdict = refinement_identity((first, second), (specialised, second))
    assert not verdict.holds and "union" in verdict.message
    obs = verdict.counterexample
    assert holds(first.conditions, obs) and not holds(specialised.conditions, obs)
    assert not holds(second.conditions, obs)


def test_a_refinement_that_changes_predictions_is_refuted():
    first, second = split_1()
    specialised, generalised = logic.refine(first, second, C("Range", "<", 10))
    swapped = (
        dataclasses.replace(specialised, predictions=generalised.predictions),
        dataclasses.replace(generalised, predictions=specialised.predictions),
    )
    verdict = refinement_identity((first, second), swapped)
    assert not verdict.holds and "changed the predictions of rule 1" in verdict.message
    assert isinstance(verdict.counterexample, tuple)
    verdict = refinement_identity((first, second), (specialised, dataclasses.replace(generalised, id="7")))
    assert not verdict.holds and "not the rules of the refined pair" in verdict.message


def test_wrong_abstractions_are_refuted():
    first, second = split_1()
    five = logic.abstract(first, second, "5")
    verdict = abstraction_identity((first, second), dataclasses.replace(five, conditions=FLOOR))
    assert not verdict.holds and "intersection" in verdict.message
    assert holds(FLOOR, verdict.counterexample) != holds(RED, verdict.counterexample)
    verdict = abstraction_identity((first, second), dataclasses.replace(five, predictions=P("RedWall", "<=")))
    assert not verdict.holds and "difference" in verdict.message
    before, after = verdict.counterexample
    assert holds_on_pair(P("RedWall", "<="), before, after) != holds_on_pair(P("WhiteFloor", "~"), before, after)
    without_p2 = logic.split(rule_1(), FLOOR, None, "3")
    verdict = abstraction_identity(without_p2, five)
    assert not verdict.holds and "no feature transition" in verdict.message
    plain = Rule("5", RED, "FORWARD", P("WhiteFloor", "~"))
    assert "not marked abstract" in abstraction_identity((first, second), plain).message


def test_declared_sensors_change_what_is_proved():
    first = Rule("1", C("Range", "x>", 1), "FORWARD", P("Range", ">"), complement="2")
    second = Rule("2", C("Range", "%"), "FORWARD", P("Range", "<="), complement="1")
    assert not pair_identity(first, second).holds
    assert pair_identity(first, second, sensors={"Range"}).holds


# verdicts and problems


def test_verdicts_raise_identity_violations():
    first, second = split_1()
    assert isinstance(pair_identity(first, second).raise_if_violated(), Verdict)
    broken = dataclasses.replace(second, conditions=RED)
    with pytest.raises(IdentityViolation) as caught:
        pair_identity(first, broken).raise_if_violated()
    assert isinstance(caught.value, SblError)
    assert caught.value.verdict.rule_ids == ("1", "3")
    assert str(caught.value).startswith("the conditions of rules 1 and 3 overlap\ncounterexample:\n")


def test_model_problems_locate_each_failed_verdict():
    first, second = split_1()
    broken = dataclasses.replace(second, conditions=RED)
    model = WorldModel(rules=(first, broken, dataclasses.replace(paper(8), conditions=FLOOR)))
    located = model_problems(model, "box.sbl", locate={"1": (4, 1), "5": (9, 1)}.get)
    assert [(p.source, p.line, p.column) for p in located] == [("box.sbl", 4, 1), ("box.sbl", 9, 1)]
    assert all(isinstance(p, Problem) for p in located)
    assert str(located[0]).startswith("box.sbl:4:1: the conditions of rules 1 and 3 overlap; counterexample: ")
    assert "\n" not in str(located[0])
    assert [(p.line, p.column) for p in model_problems(model, "box.sbl")] == [(1, 1), (1, 1)]


def test_check_model_reports_abstract_rules_with_bad_sources():
    first, second = split_1()
    odd = Rule("5", RED, "FORWARD", P("WhiteFloor", "~"), abstract=True, sources=("1",))
    (verdict,) = check_model(WorldModel(rules=(first, second, odd)))
    assert verdict.theorem == "abstraction_identity" and "two rules" in verdict.message


def test_refining_a_split_whose_reason_repeats_a_conjunct_of_c1_proves():
    blue, near = C("BlueWall", "%"), C("Range", "<", 5)
    rule = Rule("1", And(RED, blue), "FORWARD", P("RedWall", ">"))
    for reason in (And(blue, near), blue, Not(And(blue, near))):
        first, second = logic.split(rule, reason, None, "2")
        split_identity(rule, first, second).raise_if_violated()
        for failed, other in ((first, second), (second, first)):
            refined = logic.refine(failed, other, C("GreenWall", "%"))
            refinement_identity((failed, other), refined).raise_if_violated()
            again = logic.refine(refined[1], refined[0], C("YellowWall", "~"))
            refinement_identity(refined[::-1], again).raise_if_violated()
