"""The learner's cycle and rule selection, against the number of rules.

One learning cycle's engine time is rule selection, validation and rule
maintenance (lines 14 and 18-31 of Algorithm 1) with the environment
excluded, over a fixed walk in the first room of a model from
:mod:`.rooms`. Rule selection is timed twice on the same queries, with the
rule memory's index and with a naive scan of every rule, and the two are
reported side by side with their ratio.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Sequence

from sbl_engine.learner import Learner, RuleMemory
from sbl_engine.learner.selection import naive_select
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import DEFAULT_PRIORITY, Rule

from .rooms import Step, next_rule_number
from .timing import percentile

__all__ = ["measure_cycle", "measure_selection"]


def measure_cycle(rules: Sequence[Rule], steps: Sequence[Step]) -> dict[str, float]:
    """One cycle's engine time over ``steps``, starting from ``rules``.

    Returns:
        ``rules`` and ``rules_after`` (the model grows as it learns on), and
        ``median_ms`` and ``p90_ms`` of the cycles.
    """
    memory = RuleMemory(rules)
    learner = Learner(memory, DEFAULT_PRIORITY, next_rule_id=next_rule_number(rules))
    times = []
    for step, (before, action, after) in enumerate(steps):
        start = time.perf_counter()
        selected = learner.select(action, before)
        learner.learn(step, before, action, after, selected)
        times.append(time.perf_counter() - start)
    return {
        "rules": len(rules),
        "rules_after": len(memory),
        "median_ms": statistics.median(times) * 1e3,
        "p90_ms": percentile(times, 0.9) * 1e3,
    }


def measure_selection(rules: Sequence[Rule], steps: Sequence[Step], queries: int = 800) -> dict[str, float]:
    """Indexed selection against a naive scan on the same ``queries`` (observation, action) pairs.

    Every observation of ``steps`` is asked about every action, up to
    ``queries`` pairs. The two must select the same rules (checked on the
    first 50), or the comparison would mean nothing.

    Returns:
        ``rules``, ``queries``, ``indexed_us`` and ``naive_us`` per query, and
        ``naive_over_indexed``, their ratio.

    Raises:
        AssertionError: the index and the scan disagree.
    """
    memory = RuleMemory(rules)
    actions = SymbolicWorld().actions
    asked = [(before, action) for before, _, _ in steps for action in actions][: max(1, queries)]
    for before, action in asked[:50]:
        if memory.select(action, before) != naive_select(rules, action, before):
            raise AssertionError(f"the index and a naive scan select different rules for {action}")
    start = time.perf_counter()
    for before, action in asked:
        memory.select(action, before)
    indexed = (time.perf_counter() - start) / len(asked)
    start = time.perf_counter()
    for before, action in asked:
        naive_select(rules, action, before)
    naive = (time.perf_counter() - start) / len(asked)
    return {
        "rules": len(rules),
        "queries": len(asked),
        "indexed_us": indexed * 1e6,
        "naive_us": naive * 1e6,
        "naive_over_indexed": naive / indexed,
    }
