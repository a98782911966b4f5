"""The prover's cost: one split-identity proof, and checking a 1,000-rule world model.

Both are set beside building the same z3 formulas alone (the encoding of
:mod:`sbl_engine.prover.encoding`, no solving), so the ratio shows what
solving, confirming the witness and bookkeeping add. Rules are generated
deterministically from a fixed seed with :func:`sbl_engine.logic.split`,
``refine`` and ``abstract``, as the learner makes them. Limit: a split
identity of 10 atoms in under 5 ms.
"""

from __future__ import annotations

import random
import statistics
from collections.abc import Callable
from functools import partial

from sbl_engine import logic
from sbl_engine.prover.encoding import encode
from sbl_engine.prover.theorems import abstraction_formula, check_model, pair_formula, split_formula, split_identity
from sbl_rules import And, Clause, Condition, ModelError, Not, Or, Prediction, Rule, WorldModel
from sbl_rules.ops import Op

from .timing import median_seconds

__all__ = ["build_model", "measure_model", "measure_split"]

FEATURES = ("RedWall", "BlueWall", "GreenWall", "YellowWall", "WhiteFloor", "Range")
ACTIONS = ("FORWARD", "BACKWARD", "LEFT", "RIGHT")


def _clause(rng: random.Random, atoms: int, make: Callable[[random.Random], Clause]) -> Clause:
    clause = make(rng)
    for _ in range(atoms - 1):
        other = make(rng)
        clause = rng.choice((And, Or))(clause, Not(other) if rng.random() < 0.3 else other)
    return clause


def _condition(rng: random.Random) -> Clause:
    return Condition(rng.choice(FEATURES), rng.choice(list(Op)), rng.randrange(0, 400))


def _prediction(rng: random.Random) -> Clause:
    value = rng.randrange(-50, 400) if rng.random() < 0.2 else None
    return Prediction(rng.choice(FEATURES), rng.choice(list(Op)), value)


def _split(rng: random.Random, index: int) -> tuple[Rule, Rule, Rule]:
    """A rule of 3 condition and 2 prediction atoms, split on 3 more and a P2 of 2: 10 atoms."""
    rule = Rule(str(index), _clause(rng, 3, _condition), rng.choice(ACTIONS), _clause(rng, 2, _prediction))
    first, second = logic.split(rule, _clause(rng, 3, _condition), _clause(rng, 2, _prediction), f"{index}.1")
    return rule, first, second


def _encode_split(split: tuple[Rule, Rule, Rule]) -> None:
    encode(split_formula(*split))


def measure_split(count: int, repeats: int, seed: int = 1) -> dict[str, float]:
    """The median of ``count`` split-identity proofs (each the median of ``repeats``), and of their formulas alone.

    Returns:
        ``proof_ms``, ``formula_ms`` and ``proof_over_formula``.

    Raises:
        ModelError: a generated split fails its identity (the prover or
            :func:`sbl_engine.logic.split` is wrong).
    """
    rng = random.Random(seed)
    splits = [_split(rng, i) for i in range(max(1, count))]
    for split in splits:
        split_identity(*split).raise_if_violated()
    prove = [median_seconds(partial(split_identity, *split), repeats) for split in splits]
    build = [median_seconds(partial(_encode_split, split), repeats) for split in splits]
    proof, formula = statistics.median(prove), statistics.median(build)
    if formula <= 0:
        raise ModelError("the split formulas took no measurable time")
    return {"proof_ms": proof * 1e3, "formula_ms": formula * 1e3, "proof_over_formula": proof / formula}


def build_model(size: int, seed: int = 2) -> WorldModel:
    """A valid model of ``size`` rules: split pairs, some refined, and their abstractions."""
    rng = random.Random(seed)
    rules: list[Rule] = []
    index = 0
    while len(rules) < size:
        rule = Rule(str(index), _clause(rng, 2, _condition), rng.choice(ACTIONS), _clause(rng, 1, _prediction))
        if size - len(rules) == 1:
            rules.append(rule)
            break
        p2 = _clause(rng, 1, _prediction) if rng.random() < 0.6 else None
        first, second = logic.split(rule, _clause(rng, 2, _condition), p2, f"{index}.1")
        for _ in range(rng.randrange(3)):
            if rng.random() < 0.5:
                first, second = logic.refine(first, second, _clause(rng, 1, _condition))
            else:
                second, first = logic.refine(second, first, _clause(rng, 1, _condition))
        rules += [first, second]
        abstract = logic.abstract(first, second, f"A{index}")
        if abstract is not None and len(rules) < size:
            rules.append(abstract)
        index += 1
    return WorldModel(actions=ACTIONS, rules=tuple(rules))


def _encode_model(model: WorldModel) -> None:
    by_id = {r.id: r for r in model.rules}
    for first, second in model.pairs():
        encode(pair_formula(first, second))
    for rule in model.rules:
        if rule.abstract and len(rule.sources) == 2:
            formula = abstraction_formula((by_id[rule.sources[0]], by_id[rule.sources[1]]), rule)
            if formula is not None:
                encode(formula)


def measure_model(size: int, repeats: int) -> dict[str, float]:
    """Seconds to check a ``size``-rule model with :func:`check_model`, and to encode its formulas alone.

    Returns:
        ``rules``, ``pairs``, ``abstract``, ``check_s``, ``formulas_s`` and ``check_over_formulas``.

    Raises:
        ModelError: the generated model fails one of its identities.
    """
    model = build_model(size)
    failed = check_model(model)
    if failed:
        raise ModelError(f"the generated model fails its identities: {failed[0].describe()}")
    check = median_seconds(lambda: check_model(model), repeats)
    formulas = median_seconds(lambda: _encode_model(model), repeats)
    return {
        "rules": len(model.rules),
        "pairs": len(model.pairs()),
        "abstract": sum(1 for r in model.rules if r.abstract),
        "check_s": check,
        "formulas_s": formulas,
        "check_over_formulas": check / formulas,
    }
