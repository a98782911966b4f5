"""A world model as a Graphviz DOT graph: rules as nodes, pairs and abstractions as edges.

The text is plain DOT, written without Graphviz; render it with
``dot -Tsvg model.dot -o model.svg``. The drawing:

* one box a rule, labelled with its notation: the label line (``Rule 1 ~ 3:``,
  ``Abstract Rule 5 from 1, 3:``), the conditions, ``→ ACTION →`` and the
  predictions (a probabilistic rule's branches with their counts);
* an abstract rule drawn dashed and rounded; a rule flagged for exploration
  (section VII.I) drawn with a double border and ``[explore]`` in its label;
* one edge without arrow heads between the rules of a complementary pair,
  labelled ``complement``;
* a dashed arrow from each source of an abstract rule to it, labelled ``abstracted``;
* one cluster an action, in the model's action order.

Every identifier and label is a double-quoted DOT string, so any character a
rule, an action or a provenance can hold is safe. The output is deterministic:
the same model gives the same bytes.

>>> from sbl_rules import Condition, Prediction, Rule, WorldModel
>>> rule = Rule("1", Condition("RedWall", "%"), "FORWARD", Prediction("RedWall", ">"))
>>> print(dumps_dot(WorldModel(actions=("FORWARD",), rules=(rule,))))  # doctest: +NORMALIZE_WHITESPACE
digraph "world model" {
  graph [fontname="Helvetica", rankdir="LR", label="world model", labelloc="t"];
  node [shape="box", fontname="Helvetica", fontsize="10"];
  edge [fontname="Helvetica", fontsize="9"];
  subgraph "cluster_0" {
    label="FORWARD";
    "rule 1" [label="Rule 1:\\n(RedWall, %, 0)\\n→ FORWARD →\\n(RedWall, >)"];
  }
}
"""

from __future__ import annotations

from ..model import Rule, WorldModel
from ..notation.printer import format_branches, format_clause, format_label

__all__ = ["dot_quote", "dumps_dot", "node_id"]

_ESCAPES = {"\\": "\\\\", '"': '\\"', "\n": "\\n", "\r": "\\r"}


def dot_quote(text: str) -> str:
    """``text`` as a double-quoted DOT string that Graphviz shows literally.

    A backslash is doubled (DOT would read ``\\n``, ``\\l``, ``\\N`` as escapes),
    a double quote is escaped and a line break becomes ``\\n``; everything else,
    ``→`` and ``¬`` included, is kept as UTF-8.

    >>> dot_quote('a "b" \\\\ c')
    '"a \\\\"b\\\\" \\\\\\\\ c"'
    """
    return '"' + "".join(_ESCAPES.get(char, char) for char in text) + '"'


def node_id(rule_id: str) -> str:
    """The quoted DOT node id of the rule ``rule_id``: ``"rule 3"``."""
    return dot_quote(f"rule {rule_id}")


def _label(rule: Rule) -> str:
    predictions = format_branches(rule) if rule.branches else format_clause(rule.predictions)
    lines = [format_label(rule), format_clause(rule.conditions), f"→ {rule.action} →", predictions]
    return "\\n".join(dot_quote(line)[1:-1] for line in lines)


def _node(rule: Rule) -> str:
    attributes = [f'label="{_label(rule)}"']
    if rule.abstract:
        attributes.append('style="dashed,rounded"')
    if rule.explore:
        attributes.append('peripheries="2"')
    return f"{node_id(rule.id)} [{', '.join(attributes)}];"


def _title(model: WorldModel) -> str:
    provenance = model.provenance
    parts = ["world model"]
    if provenance.world is not None:
        parts.append(f"world {provenance.world}")
    if provenance.seed is not None:
        parts.append(f"seed {provenance.seed}")
    return ", ".join(parts)


def _clusters(model: WorldModel) -> list[str]:
    actions = list(model.actions)
    actions += [action for action in dict.fromkeys(rule.action for rule in model.rules) if action not in actions]
    lines: list[str] = []
    for index, action in enumerate(actions):
        rules = [rule for rule in model.rules if rule.action == action]
        if not rules:
            continue
        lines.append(f"  subgraph {dot_quote(f'cluster_{index}')} {{")
        lines.append(f"    label={dot_quote(action)};")
        lines.extend(f"    {_node(rule)}" for rule in rules)
        lines.append("  }")
    return lines


def _edges(model: WorldModel) -> list[str]:
    ids = {rule.id for rule in model.rules}
    lines = [
        f'  {node_id(first.id)} -> {node_id(second.id)} [dir="none", label="complement"];'
        for first, second in model.pairs()
    ]
    for rule in model.rules:
        lines.extend(
            f'  {node_id(source)} -> {node_id(rule.id)} [style="dashed", label="abstracted"];'
            for source in rule.sources
            if source in ids
        )
    return lines


def dumps_dot(model: WorldModel) -> str:
    """The DOT text of ``model`` (ends with a line break)."""
    lines = [
        'digraph "world model" {',
        f'  graph [fontname="Helvetica", rankdir="LR", label={dot_quote(_title(model))}, labelloc="t"];',
        '  node [shape="box", fontname="Helvetica", fontsize="10"];',
        '  edge [fontname="Helvetica", fontsize="9"];',
        *_clusters(model),
        *_edges(model),
        "}",
    ]
    return "\n".join(lines) + "\n"
