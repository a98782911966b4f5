"""Rules, world models and their invariants; observations."""

import pytest

from sbl_rules import (
    TRUE,
    And,
    Condition,
    ModelError,
    Not,
    Observation,
    Prediction,
    Provenance,
    Rule,
    WorldModel,
    model_issues,
)

RED = Condition("RedWall", "%")
GROWS = Prediction("RedWall", ">")


def rule(rule_id="1", **fields):
    return Rule(
        rule_id,
        fields.pop("conditions", RED),
        fields.pop("action", "FORWARD"),
        fields.pop("predictions", GROWS),
        **fields,
    )


def test_a_rule_refuses_clauses_of_the_wrong_kind():
    with pytest.raises(ModelError, match="conditions"):
        Rule("1", GROWS, "FORWARD", GROWS)
    with pytest.raises(ModelError, match="predictions"):
        Rule("1", RED, "FORWARD", RED)
    assert Rule("1", TRUE, "FORWARD", TRUE).conditions is TRUE


@pytest.mark.parametrize(
    "fields, message",
    [
        ({"rule_id": "1 2"}, "rule id"),
        ({"action": "GO LEFT"}, "action"),
        ({"complement": "1"}, "own complement"),
        ({"sources": ("2", "3")}, "only an abstract"),
        ({"abstract": True, "complement": "2"}, "no complement"),
        ({"before_past": Observation()}, "go together"),
        ({"before_past": "yesterday", "after_past": Observation()}, "Observation"),
    ],
)
def test_rule_invariants(fields, message):
    with pytest.raises(ModelError, match=message):
        rule(**fields)


def test_model_invariants_are_all_reported():
    rules = (
        rule("1", complement="3"),
        rule("1"),
        rule("2", complement="1"),
        rule("4", action="JUMP"),
        rule("5", abstract=True, sources=("1", "9")),
    )
    model = object.__new__(WorldModel)
    for name, value in dict(
        actions=("FORWARD", "FORWARD"), priority=(), rules=rules, provenance=Provenance(), format_version=2
    ).items():
        object.__setattr__(model, name, value)
    messages = [issue.message for issue in model_issues(model)]
    assert any("format version 2" in m for m in messages)
    assert any("listed twice" in m for m in messages)
    assert any("duplicate rule id 1" in m for m in messages)
    assert any("complement 3 does not exist" in m for m in messages)
    assert any("does not name 2 back" in m for m in messages)
    assert any("JUMP" in m for m in messages)
    assert any("source 9" in m for m in messages)
    with pytest.raises(ModelError):
        WorldModel(actions=("FORWARD",), rules=rules)


def test_pairs_and_lookup():
    first = rule("1", conditions=And(RED, Condition("WhiteFloor", "%")), complement="3")
    second = rule("3", conditions=And(RED, Not(Condition("WhiteFloor", "%"))), complement="1")
    model = WorldModel(actions=("FORWARD",), rules=(first, second, rule("2")))
    assert model.pairs() == [(first, second)]
    assert model.rule("3") is second
    with pytest.raises(KeyError):
        model.rule("7")


def test_observation_views_and_absence():
    obs = Observation({"RedWall": {"size": 10, "x": 1, "y": 2}}, {"Range": 4.5})
    assert obs.feature("RedWall").x == 1
    assert obs.feature("BlueWall") is None
    assert obs.sensor("Range") == 4.5
    assert obs.names() == ("RedWall", "Range")
    assert obs == Observation({"RedWall": (10, 1, 2)}, {"Range": 4.5})
    assert hash(obs) == hash(Observation({"RedWall": (10, 1, 2)}, {"Range": 4.5}))
    with pytest.raises(AttributeError):
        obs.x = 1  # type: ignore[attr-defined]


@pytest.mark.parametrize(
    "features, sensors",
    [
        ({"RedWall": (-1, 0, 0)}, {}),
        ({"RedWall": (1, float("nan"), 0)}, {}),
        ({"RedWall": (1, 0)}, {}),
        ({"RedWall": {"size": 1, "x": 0}}, {}),
        ({"RedWall": {"size": 1, "x": 0, "y": 0, "z": 0}}, {}),
        ({}, {"Range": True}),
        ({"Range": (1, 0, 0)}, {"Range": 1}),
        ({"bad name": (1, 0, 0)}, {}),
    ],
)
def test_bad_observations_are_refused(features, sensors):
    with pytest.raises(ModelError):
        Observation(features, sensors)
