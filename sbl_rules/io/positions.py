"""Where each rule of a model file was written, to place problems found later.

Loading a model keeps no positions; checks that run on the loaded model (the
prover's, in ``sbl check``) ask this module where a rule stands so that their
problems are located like any syntax error.
"""

from __future__ import annotations

import re

from .formats import Format
from .located import load_located

__all__ = ["rule_positions"]

_LABEL = re.compile(r"\s*(?:abstract\s+)?rule\s+([A-Za-z0-9_][A-Za-z0-9_.\-]*)", re.IGNORECASE)


def rule_positions(text: str, format: Format, source: str = "<string>") -> dict[str, tuple[int, int]]:
    """``rule id -> (line, column)`` of each rule in ``text``, a model file that loads.

    For YAML and JSON the position is that of the rule's mapping; for ``.sbl``
    that of its ``Rule`` label (rules without a label are not found).
    """
    positions: dict[str, tuple[int, int]] = {}
    if format == "sbl":
        for number, line in enumerate(text.splitlines(), start=1):
            match = _LABEL.match(line)
            if match:
                positions.setdefault(match.group(1), (number, len(line) - len(line.lstrip()) + 1))
        return positions
    data, locator = load_located(text, source, syntax=format)
    rules = data.get("rules", ()) if isinstance(data, dict) else ()
    for index, rule in enumerate(rules if isinstance(rules, tuple) else ()):
        if isinstance(rule, dict) and isinstance(rule.get("id"), str):
            _, span, _ = locator.walk(("rules", index))
            positions.setdefault(rule["id"], (span.line, span.column))
    return positions
