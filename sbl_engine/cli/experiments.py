"""``sbl experiments``: the paper's Tables 1 and 2 in simulation, in parallel or on a Dask cluster.

::

    sbl experiments --seeds 20 --out results/
    sbl experiments --seeds 20 --out results/ --resume
    sbl experiments --sets A,D --seeds 4 --max-actions 200 --workers 2
    sbl experiments --world box-inverted --seeds 10 --out results-inverted/
    sbl experiments --dask tcp://scheduler:8786 --seeds 20 --json

Every set of ``--sets`` (Table 1's ``A``-``H``, all by default) is run for
seeds ``0 .. N-1`` (:mod:`sbl_engine.experiments.sweep`: a random start pose
and goal corner from the seed, the goal assigned on a schedule, runs that reach
the goal without a plan rerun), with the settings of ``--settings FILE`` (the
defaults otherwise; a trial always ends at the goal's first sighting, the
paper's trial). The trials run in ``--workers`` processes (the
machine's cores by default; 1 runs them here, one after the other), or on the
Dask cluster at ``--dask`` (needs the ``cluster`` extra). Table 2, ours beside
the paper's, is printed as Markdown (``--json``: as JSON); ``--out DIR`` also
writes ``table.md``, ``table.json``, ``runs.json`` and ``table.png`` there,
and journals every trial as it finishes in ``trials.jsonl``
(:mod:`sbl_engine.experiments.journal`); ``--resume`` runs only the trials the
journal does not hold, so a sweep stopped at any moment goes on where it
stopped and ends with the same table. The trials run seed by seed, so a
smaller ``--seeds`` with ``--resume`` makes the table of a stopped sweep's
first seeds from its journal. One line a finished trial goes to
standard error. Bad arguments exit 2.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from sbl_rules import ModelError

from .arguments import add_settings, positive, read_settings

__all__ = ["experiments", "parse_sets", "register"]


def parse_sets(text: str) -> tuple[str, ...]:
    """``"A,c"`` as ``("A", "C")``; every letter must be one of Table 1's sets, each once."""
    from sbl_engine.experiments.presets import PRESETS

    names = tuple(part.strip().upper() for part in text.split(",") if part.strip())
    unknown = [name for name in names if name not in PRESETS]
    if not names or unknown:
        raise argparse.ArgumentTypeError(
            f"unknown set {', '.join(unknown) or '(none)'}: expected a comma-separated list of {', '.join(PRESETS)}"
        )
    if len(set(names)) != len(names):
        raise argparse.ArgumentTypeError(f"a set is named twice in {text!r}")
    return names


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add ``experiments`` to the ``sbl`` parser."""
    parser = subparsers.add_parser(
        "experiments",
        help="reproduce the paper's Tables 1 and 2 in simulation",
        description="Run Table 1's sets over seeds and print Table 2 beside the paper's.",
    )
    parser.add_argument("--sets", type=parse_sets, default=None, metavar="A,...,H", help="the sets (default: all)")
    parser.add_argument("--seeds", type=positive, default=20, metavar="N", help="seeds a set (default: 20)")
    parser.add_argument("--world", default="box", metavar="W", help="world name or file (default: box)")
    add_settings(parser)
    parser.add_argument("--max-actions", type=positive, default=400, metavar="K", help="budget a run (default: 400)")
    parser.add_argument("--workers", type=positive, default=None, metavar="K", help="processes (default: cores)")
    parser.add_argument("--dask", metavar="ADDRESS", help="run on the Dask scheduler at ADDRESS instead")
    parser.add_argument("--out", metavar="DIR", help="write table.md, table.json, runs.json and table.png here")
    parser.add_argument(
        "--resume", action="store_true", help="with --out: run only the trials DIR/trials.jsonl does not hold"
    )
    parser.add_argument("--json", action="store_true", help="print the table as JSON instead of Markdown")
    parser.set_defaults(handler=experiments)


def _progress(result: dict[str, Any]) -> None:
    goal = "by plan" if result["reached_by_plan"] else ("by chance" if result["goal_reached"] else "not reached")
    print(
        f"{result['preset']} seed {result['trial_seed']}: {result['actions']} actions, "
        f"{result['surprises']} surprises, {result['rules']} rules, goal {goal}, {result['reruns']} reruns",
        file=sys.stderr,
        flush=True,
    )


def _dask_executor(address: str) -> tuple[Any, Any]:
    try:
        from distributed import Client
    except ImportError:
        raise ModelError("--dask needs the 'cluster' extra: pip install 'sbl[cluster]'") from None
    try:
        client = Client(address, timeout=30)
    except (OSError, TimeoutError, ValueError) as error:
        raise ModelError(f"cannot reach the Dask scheduler at {address!r}: {error}") from None
    return client, client.get_executor()


def _make_folder(path: str) -> None:
    """Make the ``--out`` folder before the sweep, so that a bad one fails in a second, not after the runs."""
    try:
        Path(path).mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise ModelError(f"cannot make the folder {path}: {error.strerror or error}") from None


def _journal(folder: str, resume: bool, settings: Any) -> Any:
    from sbl_engine.experiments.journal import JOURNAL_NAME, Journal

    changes = settings.changes() if settings is not None else {}
    journal = Journal(Path(folder) / JOURNAL_NAME, resume=resume, settings=changes)
    if resume:
        print(f"resuming {journal.path}: {len(journal.finished())} trials finished before", file=sys.stderr)
        if journal.other_versions:
            print(
                f"  {journal.other_versions} trials recorded by other code or settings run again",
                file=sys.stderr,
            )
    return journal


def experiments(args: argparse.Namespace) -> int:
    """Run the sweep and print (and write) its Table 2."""
    from sbl_engine.experiments.presets import PRESETS
    from sbl_engine.experiments.sweep import default_workers, process_executor, sweep
    from sbl_engine.experiments.table import markdown, table, table_json, write_report
    from sbl_engine.robot.worldfile import load_world

    if args.resume and not args.out:
        raise ModelError("--resume needs --out DIR: the journal of the sweep to resume is DIR/trials.jsonl")
    world = load_world(args.world).name
    sets = args.sets or tuple(PRESETS)
    settings = read_settings(args)
    options: dict[str, Any] = {
        "sets": sets,
        "seeds": args.seeds,
        "world": args.world,
        "max_actions": args.max_actions,
        "settings": settings,
    }
    if args.out:
        _make_folder(args.out)
        journal = _journal(args.out, args.resume, settings)
        options.update(finished=journal.finished(), on_trial=journal.record)
    if args.dask:
        client, executor = _dask_executor(args.dask)
        try:
            results = sweep(**options, executor=executor, on_result=_progress)
        finally:
            client.close()
    else:
        workers = args.workers or default_workers()
        if workers == 1:
            results = sweep(**options, on_result=_progress)
        else:
            with process_executor(workers) as pool:
                results = sweep(**options, executor=pool, on_result=_progress)
    report = table(results, world, args.seeds, args.max_actions)
    if args.out:
        write_report(args.out, report, results)
    sys.stdout.write(table_json(report) if args.json else markdown(report))
    return 0
