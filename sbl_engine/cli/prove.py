"""``sbl prove``: decide a property of clauses written in the paper's notation.

::

    sbl prove equivalent "(RedWall, >, 100) AND (RedWall, >, 50)" "(RedWall, >, 100)"
    sbl prove implies A B
    sbl prove disjoint A B
    sbl prove valid A
    sbl prove satisfiable A

Exit status 0 when the property holds, printing ``proved`` (``satisfiable``
prints ``witness:`` and an observation); 1 when it does not, printing
``counterexample:`` and the observation (or ``before:``/``after:`` pair) that
refutes it, or ``unsatisfiable``; 2 for a syntax error, located as
``<A>:LINE:COL: message``. Examples print one line per name, e.g.
``RedWall: present, size=120, x=0, y=0``. ``--json`` prints the result as
one JSON object instead. This output is a stable contract: scripts read it.
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable

from sbl_rules import Clause
from sbl_rules.notation import parse_clause

from ..prover import queries
from ..prover.queries import Result

__all__ = ["QUERIES", "register", "run"]

QUERIES: dict[str, tuple[int, Callable[..., Result], str]] = {
    "equivalent": (2, queries.equivalent, "A and B hold on exactly the same observations"),
    "implies": (2, queries.implies, "B holds wherever A holds"),
    "disjoint": (2, queries.disjoint, "A and B never hold together"),
    "valid": (1, queries.valid, "A holds on every observation"),
    "satisfiable": (1, queries.satisfiable, "some observation satisfies A (prints a witness)"),
}
"""Each sub-command: the number of clauses it takes, the query and its help."""


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add ``prove`` and its sub-commands to the ``sbl`` parser."""
    parser = subparsers.add_parser(
        "prove",
        help="prove a property of clauses, or print a counterexample",
        description="Decide a property of clauses in the paper's notation: exit 0 when it holds, "
        "1 with a counterexample when it does not, 2 on a syntax error.",
    )
    queries_parser = parser.add_subparsers(dest="query", metavar="QUERY", required=True)
    for name, (arity, _query, summary) in QUERIES.items():
        sub = queries_parser.add_parser(name, help=summary, description=f"Decide whether {summary}.")
        for label in "AB"[:arity]:
            sub.add_argument(label, help=f'clause {label}, e.g. "(RedWall, %%, 0) AND NOT (WhiteFloor, %%, 0)"')
        sub.add_argument("--json", action="store_true", help="print the result as one JSON object")
        sub.add_argument(
            "--sensor",
            action="append",
            default=[],
            metavar="NAME",
            help="declare NAME a scalar sensor (x = y = 0); repeatable",
        )
        sub.add_argument(
            "--kind",
            choices=("condition", "prediction"),
            help="read every clause as this kind (default: a clause with an atom (F, op) is a prediction)",
        )
        sub.set_defaults(handler=run)


def _parse(text: str, label: str, kind: str | None) -> Clause:
    return parse_clause(text, kind=kind, source=f"<{label}>")  # type: ignore[arg-type]


def run(args: argparse.Namespace) -> int:
    """Parse the clauses, run the query and print its result; the exit status."""
    arity, query, _summary = QUERIES[args.query]
    clauses = [_parse(getattr(args, label), label, args.kind) for label in "AB"[:arity]]
    result = query(*clauses, sensors=frozenset(args.sensor))
    if args.json:
        print(json.dumps(result.as_dict(), indent=2))
    else:
        print(result.describe())
    return 0 if result.holds else 1
