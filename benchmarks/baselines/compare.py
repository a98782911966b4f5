"""SBL against the baselines on the same Gymnasium box world, side by side.

For each seed ``0 .. N-1``: the random walk, tabular Q-learning and one SBL
agent go through the four corner goals one after another (:mod:`.legs`), each
from the seed's start pose; the oracle finds the shortest paths from that pose
and from where SBL's successful plans began. The figures are printed as
Markdown tables (the single goal, the transfer, SBL's plans against the
oracle), or with ``--json`` as one JSON object holding every leg of every seed.

Usage::

    python benchmarks/baselines/compare.py [--seeds N] [--budget K] [--sbl-budget K] [--legs L]
        [--preset A] [--world box] [--alpha A] [--gamma G] [--epsilon E] [--q-init Q] [--quick] [--json]
        [--save FILE] [--reuse FILE ...] [--rerun sbl,...] [--skip sbl,...] [--render FILE]

The runners are ``random_walk``, ``q_learning``, ``sbl`` (with the oracle's
shortest path from each of its plans' starts) and ``oracle`` (the shortest
path from the seed's start). ``--save FILE`` writes the JSON report after every
seed (atomically), so a long run can be read while it goes. ``--reuse FILE``
(repeatable) takes a runner's results from an earlier report whenever that
report was made with the same settings for it (a report with more legs serves
one with fewer), except for the runners named by ``--rerun``: after a change to
SBL, ``--reuse old.json --rerun sbl`` reruns SBL only. ``--skip`` leaves runners
out (to run SBL and the baselines in separate processes, then join them with two
``--reuse``). ``--render FILE`` prints the Markdown of a saved report. Progress
goes to standard error; the report's bytes depend only on the arguments and
the reports reused.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from benchmarks.baselines.legs import goal_order
from benchmarks.baselines.oracle import Oracle, OracleSettings
from benchmarks.baselines.perception import Discretiser
from benchmarks.baselines.qlearning import QSettings
from benchmarks.baselines.sbl_learner import sbl_legs
from benchmarks.baselines.summary import markdown, summarise
from benchmarks.baselines.transfer import oracle_start, q_learning_legs, random_walk_legs, with_plan_oracle
from sbl_engine.experiments.presets import preset
from sbl_rules import SblError

__all__ = ["RUNNERS", "compare", "main", "settings_of"]

RUNNERS = ("random_walk", "q_learning", "sbl", "oracle")
"""What runs for each seed, in order; ``sbl`` includes the oracle's paths from its plans' starts."""


def settings_of(args: argparse.Namespace) -> dict[str, Any]:
    """Everything a report's figures depend on, as plain data."""
    chosen = preset(args.preset)
    return {
        "world": args.world,
        "preset": chosen.name,
        "action_set": chosen.action_set,
        "seeds": list(range(args.seeds)),
        "legs": args.legs,
        "budget": args.budget,
        "sbl_budget": args.sbl_budget,
        "q_learning": asdict(QSettings(alpha=args.alpha, gamma=args.gamma, epsilon=args.epsilon, q_init=args.q_init)),
        "discretiser": {k: list(v) for k, v in asdict(Discretiser()).items()},
        "oracle": asdict(OracleSettings()),
    }


def _same(settings: dict[str, Any], old: dict[str, Any], runner: str) -> bool:
    """Whether ``runner``'s results in a report made with ``old`` settings are what ``settings`` would make.

    A learner's leg never depends on the legs after it, so a report with more legs serves one with fewer.
    """
    own = {
        "random_walk": ("budget",),
        "q_learning": ("budget", "q_learning", "discretiser"),
        "sbl": ("sbl_budget", "oracle"),
        "oracle": ("oracle",),
    }[runner]
    enough = int(old.get("legs", 0)) >= settings["legs"]
    return enough and all(settings[key] == old.get(key) for key in ("world", "preset", *own))


def _run(runner: str, seed: int, goals: tuple[str, ...], settings: dict[str, Any], oracle: Oracle) -> Any:
    world, name, budget = settings["world"], settings["preset"], settings["budget"]
    if runner == "random_walk":
        return [leg.to_json() for leg in random_walk_legs(world, name, seed, goals, budget)]
    if runner == "q_learning":
        q = QSettings(**settings["q_learning"])
        return [leg.to_json() for leg in q_learning_legs(world, name, seed, goals, budget, q)]
    if runner == "sbl":
        legs = sbl_legs(world, name, seed, goals, settings["sbl_budget"])
        return [leg.to_json() for leg in with_plan_oracle(oracle, legs)]
    return {"start": oracle_start(oracle, world, name, seed, goals[0])}


def _run_seed(
    seed: int, settings: dict[str, Any], reused: dict[str, Any], oracle: Oracle, skip: frozenset[str]
) -> dict[str, Any]:
    goals = goal_order(settings["preset"], seed)[: settings["legs"]]
    record: dict[str, Any] = {"seed": seed, "goals": list(goals)}
    for runner in RUNNERS:
        if runner in reused:
            record[runner] = reused[runner]
        elif runner not in skip:
            began = time.perf_counter()
            record[runner] = _run(runner, seed, goals, settings, oracle)
            seconds = time.perf_counter() - began
            print(f"seed {seed} {runner}: {_brief(record[runner])} ({seconds:.0f} s)", file=sys.stderr)
    return record


def _brief(result: Any) -> str:
    if isinstance(result, dict):
        return f"shortest path {result['start']}"
    return ", ".join(f"{leg['actions']}{'' if leg['reached'] else '!'}" for leg in result)


def _reusable(
    previous: Sequence[dict[str, Any]], settings: dict[str, Any], rerun: set[str]
) -> dict[int, dict[str, Any]]:
    """Per seed, the results to take from ``previous`` reports: each runner's from the first that has it."""
    reused: dict[int, dict[str, Any]] = {}
    legs = settings["legs"]
    for report in previous:
        keep = [r for r in RUNNERS if r not in rerun and _same(settings, report["settings"], r)]
        for run in report["runs"]:
            taken = reused.setdefault(run["seed"], {})
            for runner in keep:
                if runner in run and runner not in taken:
                    taken[runner] = {"start": run[runner]["start"]} if runner == "oracle" else run[runner][:legs]
    return reused


def compare(
    settings: dict[str, Any],
    previous: Sequence[dict[str, Any]] = (),
    rerun: frozenset[str] = frozenset(),
    save: Path | None = None,
    skip: frozenset[str] = frozenset(),
) -> dict[str, Any]:
    """Run every seed of ``settings`` and summarise.

    Args:
        settings: what to run (:func:`settings_of`).
        previous: earlier reports; a runner's results are taken from the first that has them with the same settings.
        rerun: runners never taken from ``previous``.
        save: where to write the report after every seed.
        skip: runners not run at all (unless taken from ``previous``).
    """
    chosen = preset(settings["preset"])
    oracle = Oracle(settings["world"], chosen.action_set, chosen.has_range, OracleSettings(**settings["oracle"]))
    reusable = _reusable(previous, settings, set(rerun))
    runs: list[dict[str, Any]] = []
    report: dict[str, Any] = {}
    for seed in settings["seeds"]:
        runs.append(_run_seed(seed, settings, reusable.get(seed, {}), oracle, skip))
        report = _summarised({"settings": settings, "runs": runs})
        if save is not None:
            _write(save, _dumps(report))
    return report


def _summarised(report: dict[str, Any]) -> dict[str, Any]:
    """``report`` with its summary made again from its runs (by this version of the summary)."""
    settings = report["settings"]
    budgets = {"sbl": settings["sbl_budget"], "baselines": settings["budget"]}
    return {**report, "summary": summarise(report["runs"], budgets, settings["legs"])}


def _dumps(report: dict[str, Any]) -> str:
    return json.dumps(report, indent=1, sort_keys=True, ensure_ascii=False) + "\n"


def _write(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as out:
            out.write(text)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seeds", type=int, default=10, help="seeds 0 .. N-1 (default 10)")
    parser.add_argument("--budget", type=int, default=2000, help="actions a leg for the baselines (default 2000)")
    parser.add_argument("--sbl-budget", type=int, default=600, help="actions a leg for SBL (default 600)")
    parser.add_argument("--legs", type=int, default=4, choices=range(1, 5), help="goals one after another (1-4)")
    parser.add_argument("--preset", default="A", help="the SBL preset, Table 1's letter (default A)")
    parser.add_argument("--world", default="box", help="world name or file (default box)")
    defaults = QSettings()
    parser.add_argument("--alpha", type=float, default=defaults.alpha, help="Q-learning's learning rate")
    parser.add_argument("--gamma", type=float, default=defaults.gamma, help="Q-learning's discount")
    parser.add_argument("--epsilon", type=float, default=defaults.epsilon, help="Q-learning's exploration rate")
    parser.add_argument("--q-init", type=float, default=defaults.q_init, help="Q-learning's initial values")
    parser.add_argument("--quick", action="store_true", help="2 seeds, 2 legs, budgets 300 and 150")
    parser.add_argument("--json", action="store_true", help="print one JSON object instead of Markdown")
    parser.add_argument("--save", type=Path, help="write the JSON report here after every seed")
    parser.add_argument(
        "--reuse", type=Path, action="append", default=[], help="take results from this earlier report (repeatable)"
    )
    parser.add_argument("--rerun", default="", help="runners not to take from --reuse, comma-separated")
    parser.add_argument("--skip", default="", help="runners not to run, comma-separated")
    parser.add_argument("--render", type=Path, help="print the Markdown of a saved JSON report and stop")
    return parser


def _load(path: Path) -> dict[str, Any]:
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as error:
        raise SystemExit(f"compare.py: cannot read report {path}: {error}") from None


def main(argv: list[str] | None = None) -> int:
    """The command line; returns the exit status."""
    parser = _parser()
    args = parser.parse_args(argv)
    if args.render is not None:
        sys.stdout.write(markdown(_summarised(_load(args.render))))
        return 0
    if args.quick:
        args.seeds, args.legs, args.budget, args.sbl_budget = 2, 2, 300, 150
    if args.seeds < 1 or args.budget < 1 or args.sbl_budget < 1:
        parser.error("--seeds, --budget and --sbl-budget must be positive")
    if not (0 < args.alpha <= 1 and 0 <= args.gamma <= 1 and 0 <= args.epsilon <= 1):
        parser.error("--alpha must be in (0, 1], --gamma and --epsilon in [0, 1]")
    rerun = frozenset(name for name in args.rerun.split(",") if name)
    skip = frozenset(name for name in args.skip.split(",") if name)
    if (rerun | skip) - set(RUNNERS):
        parser.error(f"--rerun and --skip name runners among {', '.join(RUNNERS)}")
    try:
        settings = settings_of(args)
    except KeyError as error:
        parser.error(str(error.args[0]))
    import cv2

    cv2.setNumThreads(1)
    previous = [_load(path) for path in args.reuse]
    try:
        report = compare(settings, previous, rerun, args.save, skip)
    except SblError as error:
        print(f"compare.py: {error}", file=sys.stderr)
        return 2
    sys.stdout.write(_dumps(report) if args.json else markdown(report))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
