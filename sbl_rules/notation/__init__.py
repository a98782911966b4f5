"""The paper's notation: parse and print clauses, rules and ``.sbl`` world models.

The notation is the one the paper prints in sections VI and VII::

    Rule 3: (RedWall, %, 0) AND NOT (WhiteFloor, %, 0) → FORWARD → (RedWall, <=) AND (WhiteFloor, ~)

extended, in the rule label only, with the bookkeeping a world model needs
(``Rule 1 ~ 3 [explore]:``, ``Abstract Rule 5 from 1, 3:``), and with
``.sbl`` files of one rule a line plus ``@`` directives. Printing is
canonical: ``parse_rule(format_rule(r)) == r`` for every rule and
``format_rule(parse_rule(s))`` is stable. ``docs/language.md`` is the full
reference.

>>> rule = parse_rule("Rule 1: (RedWall, %, 0) -> FORWARD -> (RedWall, >)")
>>> format_rule(rule)
'Rule 1: (RedWall, %, 0) → FORWARD → (RedWall, >)'
"""

from .parser import parse_clause, parse_condition, parse_observation, parse_prediction, parse_rule
from .printer import format_clause, format_observation, format_rule, format_value
from .sblfile import dumps_sbl, loads_sbl

__all__ = [
    "dumps_sbl",
    "format_clause",
    "format_observation",
    "format_rule",
    "format_value",
    "loads_sbl",
    "parse_clause",
    "parse_condition",
    "parse_observation",
    "parse_prediction",
    "parse_rule",
]
