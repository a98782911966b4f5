"""The prover's one primitive: is a formula satisfiable, and by which example?

:func:`decide` encodes a :class:`~sbl_engine.prover.formula.Formula` with its
world constraints (:mod:`~sbl_engine.prover.encoding`), asks z3 (linear real
arithmetic) and, when it is satisfiable, turns the model into an observation
or a (before, after) pair that the evaluator of :mod:`sbl_engine.semantics`
*confirms*: an example is only returned when evaluating the formula on it
gives true. Models are read as people like them: integers first (the model
rounded, then a model asked for integer values), exact values as floats only
when no integral example exists. :class:`ProverError` is raised only when no
conversion reproduces, or z3 answers ``unknown``.

One z3 solver is reused under a lock and reset after each query, so that no
answer depends on the queries asked before it: z3 keeps what it learned across
``push``/``pop``, and the example it gives for the same query changed with the
history of the process (a test of ``sbl prove``'s determinism failed now and
then in the full suite). Resetting costs about 0.9 ms a query against ``pop``
(0.8 to 1.6 ms, measured on 300 equivalence queries); a new solver a query
would cost more. z3's context is not thread-safe, so queries from several
threads are serialised.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction

import z3
from z3 import z3core

from sbl_rules import SblError

from .encoding import Encoding, encode, is_integer
from .formula import Formula, evaluate
from .witness import Example, Number, Valuation, exact_number, example_from, rounded_number

__all__ = ["Decision", "ProverError", "decide", "solver_version"]

_INTEGER_TIMEOUT_MS = 2000
_NO_TIMEOUT = 4294967295


class ProverError(SblError, RuntimeError):
    """The solver could not decide a query, or no example it found could be confirmed."""


@dataclass(frozen=True, slots=True)
class Decision:
    """The answer to "is the formula satisfiable?".

    Attributes:
        satisfiable: True when some observation (or pair) satisfies it.
        example: the confirmed witness when satisfiable, else ``None``.
        names: every name the formula reads (to print absent ones too).
        pair: True when the formula reads predictions, so examples are (before, after) pairs.
    """

    satisfiable: bool
    example: Example | None
    names: frozenset[str]
    pair: bool = False


_LOCK = threading.RLock()
_SOLVER = z3.Solver()


def solver_version() -> str:
    """``z3 <version>``: the decision procedure behind every proof."""
    return f"z3 {z3.get_version_string()}"


def decide(formula: Formula, sensors: frozenset[str] = frozenset()) -> Decision:
    """Decide whether ``formula`` is satisfiable; ``sensors`` are the names declared sensors.

    Raises:
        ProverError: z3 answered ``unknown`` or its model could not be confirmed.
    """
    with _LOCK:
        encoding = encode(formula, frozenset(sensors))
        solver = _SOLVER
        try:
            for term in (*encoding.world, encoding.goal):
                z3core.Z3_solver_assert(solver.ctx.ref(), solver.solver, term.as_ast())
            assumptions = [encoding.prefer]
            answer = solver.check(*assumptions)
            if answer == z3.unsat:
                if len(solver.unsat_core()) == 0:
                    return Decision(False, None, encoding.names, encoding.pair)
                assumptions = []
                answer = solver.check()
                if answer == z3.unsat:
                    return Decision(False, None, encoding.names, encoding.pair)
            if answer != z3.sat:
                raise ProverError(f"z3 could not decide the query: {solver.reason_unknown()}")
            example = _confirmed(formula, encoding, _valuation(solver.model(), encoding), solver, assumptions)
            return Decision(True, example, encoding.names, encoding.pair)
        finally:
            solver.reset()


def _valuation(model: z3.ModelRef, encoding: Encoding) -> Valuation:
    presence = {key: z3.is_true(model.eval(ref, model_completion=True)) for key, ref in encoding.presence.items()}
    numbers = {}
    for key, ref in encoding.numbers.items():
        value = model.eval(ref, model_completion=True)
        numbers[key] = Fraction(value.numerator_as_long(), value.denominator_as_long())  # type: ignore[attr-defined]
    return presence, numbers


def _reproduces(formula: Formula, example: Example) -> bool:
    if isinstance(example, tuple):
        return evaluate(formula, *example)
    return evaluate(formula, example)


def _confirmed(
    formula: Formula, encoding: Encoding, valuation: Valuation, solver: z3.Solver, assumptions: list[z3.BoolRef]
) -> Example:
    integral = all(v.denominator == 1 for v in valuation[1].values())
    attempts: list[tuple[Valuation, Callable[[Fraction], Number]]] = [(valuation, rounded_number)]
    if not integral:
        found = _integral_valuation(encoding, solver, assumptions)
        if found is not None:
            attempts.append((found, exact_number))
        attempts.append((valuation, exact_number))
    for values, number in attempts:
        example = example_from(values, encoding, number)
        if _reproduces(formula, example):
            return example
    raise ProverError("internal error: the solver's model is not reproduced by the evaluator")


def _integral_valuation(encoding: Encoding, solver: z3.Solver, assumptions: list[z3.BoolRef]) -> Valuation | None:
    solver.push()
    try:
        for ref in encoding.numbers.values():
            solver.add(is_integer(ref))
        solver.set(timeout=_INTEGER_TIMEOUT_MS)
        if solver.check(*assumptions) != z3.sat:
            return None
        return _valuation(solver.model(), encoding)
    finally:
        solver.set(timeout=_NO_TIMEOUT)
        solver.pop()
