"""Model files: load and dump of a large model against PyYAML's own C parser and emitters, and its memory.

A model file is read by libyaml's C parser and composed, validated and
turned into rules in Python (:mod:`sbl_rules.io`); the parser is the limit,
so the figure that matters is the ratio of our load to a bare
``yaml.load(text, Loader=yaml.CSafeLoader)`` of the same text. Our writer is
built on PyYAML's pure-Python emitter (for its canonical layout), so a dump
is set beside both the C emitter (``CSafeDumper``) and the Python one
(``SafeDumper``) writing the same plain data. Memory is measured with
:mod:`tracemalloc`: what a loaded model holds, the peak while loading it,
and what the learner's indexed rule memory adds over it.

Every file figure is processor time (:func:`time.process_time`), not wall
time: a large model takes seconds to read, long enough for the load of a
shared machine to change in the middle of one sample; the work is all on
one thread, so processor time is what it costs.
"""

from __future__ import annotations

import gc
import time
import tracemalloc
from collections.abc import Callable, Sequence
from typing import Any

import yaml

from sbl_engine.learner import RuleMemory
from sbl_engine.symbolic_world import SymbolicWorld
from sbl_rules import ModelError, Rule, WorldModel
from sbl_rules.io.formats import dumps_yaml, loads_yaml

from .timing import median_seconds

__all__ = ["measure_files", "measure_memory", "model_for"]

MIB = 2**20

CPU = time.process_time


def model_for(rules: Sequence[Rule]) -> WorldModel:
    """The world model of ``rules`` in the box world's actions."""
    return WorldModel(actions=SymbolicWorld().actions, rules=tuple(rules))


def _emit(data: Any, dumper: type) -> str:
    return yaml.dump(data, Dumper=dumper, sort_keys=False, allow_unicode=True, default_flow_style=False, width=2**30)


def _warm_up(model: WorldModel) -> None:
    """Write and read a one-rule model like ``model``'s, so that no figure pays for building the parsers."""
    first = model.rules[0]
    warm = Rule("warm-up", first.conditions, first.action, first.predictions)
    loads_yaml(dumps_yaml(WorldModel(actions=model.actions, rules=(warm,))))


def measure_files(model: WorldModel, repeats: int) -> dict[str, float]:
    """Load and dump ``model`` as YAML, each against PyYAML alone on the same text and data.

    Returns:
        ``rules``, ``bytes``; ``load_cpu_s`` against ``cloader_cpu_s`` and
        ``load_over_cloader``; ``dump_cpu_s`` against ``cdumper_cpu_s``
        (``dump_over_cdumper``) and ``pydumper_cpu_s`` (``dump_over_pydumper``).

    Raises:
        ModelError: the model does not survive the round trip.
    """
    _warm_up(model)
    texts: list[str] = []
    dump = median_seconds(lambda: texts.append(dumps_yaml(model)), repeats, CPU)
    text = texts[-1]
    loaded: list[WorldModel] = []
    load = median_seconds(lambda: loaded.append(loads_yaml(text)), repeats, CPU)
    if loaded[-1] != model:
        raise ModelError("the model read back differs from the model written")
    parsed: list[Any] = []
    cloader = median_seconds(lambda: parsed.append(yaml.load(text, Loader=yaml.CSafeLoader)), repeats, CPU)
    data = parsed[-1]
    cdumper = median_seconds(lambda: _emit(data, yaml.CSafeDumper), repeats, CPU)
    pydumper = median_seconds(lambda: _emit(data, yaml.SafeDumper), repeats, CPU)
    return {
        "rules": len(model.rules),
        "bytes": len(text.encode("utf-8")),
        "load_cpu_s": load,
        "cloader_cpu_s": cloader,
        "load_over_cloader": load / cloader,
        "dump_cpu_s": dump,
        "cdumper_cpu_s": cdumper,
        "dump_over_cdumper": dump / cdumper,
        "pydumper_cpu_s": pydumper,
        "dump_over_pydumper": dump / pydumper,
    }


def _traced(make: Callable[[], object]) -> tuple[object, int, int]:
    """What ``make`` returns, the bytes it still holds afterwards and its peak, by tracemalloc."""
    gc.collect()
    tracemalloc.start()
    try:
        made = make()
        gc.collect()
        held, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    return made, held, peak


def measure_memory(model: WorldModel, text: str | None = None) -> dict[str, float]:
    """The memory of ``model`` loaded from its YAML ``text``, and of a rule memory indexing its rules.

    ``text`` is ``model``'s canonical YAML, written here when not given.

    Returns:
        ``rules``; ``model_mib`` (held by the loaded model), ``load_peak_mib``
        (the peak while loading), ``per_rule_bytes``; ``rule_memory_mib``
        (what :class:`~sbl_engine.learner.RuleMemory` adds over the rules).
    """
    text = dumps_yaml(model) if text is None else text
    _warm_up(model)
    loaded, held, peak = _traced(lambda: loads_yaml(text))
    assert isinstance(loaded, WorldModel)
    _memory, indexed, _ = _traced(lambda: RuleMemory(loaded.rules))
    rules = max(1, len(loaded.rules))
    return {
        "rules": len(loaded.rules),
        "model_mib": held / MIB,
        "load_peak_mib": peak / MIB,
        "per_rule_bytes": held / rules,
        "rule_memory_mib": indexed / MIB,
    }
