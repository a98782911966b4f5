"""How often the end-to-end goal run fails at one code: the rate, its exact bound, and what it says of "9 of any 10".

"At least 9 of any 10 seeds" speaks of every ten seeds, which no finite run can check. What runs measure
is the rate at which seeds fail, and the criterion fails wherever two failures fall in ten consecutive
seeds, which a small rate makes rare but, over enough seeds, sure. This pools the reports of one code
(``benchmarks/goal_runs.py --save``) and prints:

- the seeds, the runs by plan and the seeds that failed;
- the failure rate and its exact (Clopper-Pearson) one-sided upper bound at the confidence asked (95 % by
  default): the largest rate under which as few failures as were seen still had a 5 % chance;
- the chance that ten seeds hold two failures or more (fall short of 9 of 10) at the rate and at its
  bound, since the seeds' runs are independent draws of the robot's start and luck;
- the windows of ten consecutive seeds the reports hold, how many fall short, and the worst.

Usage::

    python benchmarks/rate.py REPORT [REPORT ...] [--confidence 0.95] [--code VERSION] [--json]

The reports must be of one goal run and one code: every report's goal run arguments, its settings and its
``code_version`` must agree (a report that records no code has ``None``, and it pools only with
others that lack it, unless ``--code VERSION`` says which code wrote it), a seed may be in only one report,
and a screened report (``--at-least``) is refused, since a stratum's rate is not the goal run's. A file that
breaks this is named in a one-line error, and the process exits 2.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.compare import ReportError, Side, load, shown
from benchmarks.goal_runs import ROW, WANTED, by_plan, windows

CONFIDENCE = 0.95
"""The default confidence of the upper bound."""


def binomial_cdf(failures: int, seeds: int, rate: float) -> float:
    """The chance of at most ``failures`` failures in ``seeds`` independent seeds failing at ``rate``."""
    if rate <= 0.0:
        return 1.0
    if rate >= 1.0:
        return 1.0 if failures >= seeds else 0.0
    log_rate, log_rest = math.log(rate), math.log1p(-rate)
    total = 0.0
    for count in range(min(failures, seeds) + 1):
        ways = math.lgamma(seeds + 1) - math.lgamma(count + 1) - math.lgamma(seeds - count + 1)
        total += math.exp(ways + count * log_rate + (seeds - count) * log_rest)
    return min(total, 1.0)


def upper_bound(failures: int, seeds: int, confidence: float = CONFIDENCE) -> float:
    """The exact one-sided upper bound on the failure rate after ``failures`` of ``seeds``.

    The rate ``p`` at which seeing at most ``failures`` has chance ``1 - confidence`` (Clopper and Pearson):
    any higher rate would make the runs seen rarer than that. With no failure it is
    ``1 - (1 - confidence) ** (1 / seeds)``; with every seed failed, 1.

    Raises:
        ValueError: ``seeds`` below 1, ``failures`` outside ``0..seeds`` or ``confidence`` outside (0, 1).
    """
    if seeds < 1 or not 0 <= failures <= seeds or not 0.0 < confidence < 1.0:
        told = f"{failures} of {seeds} at {confidence}"
        raise ValueError(f"expected 0 <= failures <= seeds, seeds >= 1 and 0 < confidence < 1, not {told}")
    if failures == seeds:
        return 1.0
    alpha = 1.0 - confidence
    low, high = failures / seeds, 1.0
    for _ in range(64):
        middle = (low + high) / 2
        if binomial_cdf(failures, seeds, middle) > alpha:
            low = middle
        else:
            high = middle
    return high


def short_of(rate: float, width: int = ROW, wanted: int = WANTED) -> float:
    """The chance that ``width`` seeds failing independently at ``rate`` have fewer than ``wanted`` by plan."""
    return 1.0 - binomial_cdf(width - wanted, width, rate)


def pooled(paths: Sequence[Path], code: str | None = None) -> Side:
    """The runs of the reports at ``paths``, which must be of one goal run and one code, and unscreened.

    ``code``, when given, is the ``code_version`` of the reports that record none (older than the field),
    on the word of whoever gives it; a report that records another is still refused.

    Raises:
        ReportError: as :func:`benchmarks.compare.load`, or a report screened, or of other arguments, settings
            or code than the first report's.
    """
    loaded = load(paths)
    side = replace(loaded, codes=tuple(code if recorded is None else recorded for recorded in loaded.codes))
    first = side.arguments[0]
    for path, recorded, version, screen in zip(paths, side.arguments, side.codes, side.screens, strict=True):
        if screen is not None:
            at_least = screen.get("at_least")
            told = f"--at-least {at_least}"
            raise ReportError(f"{path}: a screened report ({told}): a stratum has no rate of the goal run")
        if recorded != first:
            keys = sorted(key for key in {*recorded, *first} if recorded.get(key) != first.get(key))
            told = "; ".join(
                f"{key} {shown(recorded.get(key), key)} against {shown(first.get(key), key)}" for key in keys
            )
            raise ReportError(f"{path}: another goal run than {paths[0]}'s ({told})")
        if version != side.codes[0]:
            told = f"code_version {version} against {side.codes[0]}"
            raise ReportError(f"{path}: another code than {paths[0]}'s ({told})")
    return side


def rate(side: Side, confidence: float = CONFIDENCE) -> dict[str, Any]:
    """The figures of the module docstring, of the pooled runs ``side``."""
    seeds = sorted(side.runs)
    failures = [seed for seed in seeds if not by_plan(side.runs[seed])]
    if not seeds:
        raise ReportError("the reports hold no run")
    estimate = len(failures) / len(seeds)
    bound = upper_bound(len(failures), len(seeds), confidence)
    found = windows(list(side.runs.values()))
    worst = min(found, key=lambda window: (window[1], window[0]), default=None)
    return {
        "code_version": side.codes[0] if side.codes else None,
        "seeds": len(seeds),
        "by_plan": len(seeds) - len(failures),
        "failures": failures,
        "rate": estimate,
        "confidence": confidence,
        "upper_bound": bound,
        "ten_short_at_rate": short_of(estimate),
        "ten_short_at_bound": short_of(bound),
        "windows": len(found),
        "windows_short": sum(count < WANTED for _, count in found),
        "worst_window": None if worst is None else {"first": worst[0], "by_plan": worst[1]},
    }


def markdown(figures: dict[str, Any]) -> str:
    """The figures as a few lines of text."""
    code = figures["code_version"] or "not recorded by the reports"
    worst = figures["worst_window"]
    percent = f"{figures['confidence']:.0%}"
    lines = [
        f"Code {code}: {figures['by_plan']} of {figures['seeds']} seeds by plan; failed: "
        + (", ".join(map(str, figures["failures"])) or "none")
        + ".",
        "",
        "| | at the rate seen | at its upper bound |",
        "|---|---|---|",
        f"| failure rate | {figures['rate']:.2%} | {figures['upper_bound']:.2%} ({percent}, exact) |",
        f"| chance that ten seeds fall short of 9 by plan | {figures['ten_short_at_rate']:.2%} "
        f"| {figures['ten_short_at_bound']:.2%} |",
        "",
        f"Windows of ten consecutive seeds measured: {figures['windows']}; short of 9: {figures['windows_short']}"
        + (f"; worst: {worst['by_plan']} (from seed {worst['first']})." if worst is not None else "."),
    ]
    return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    """Pool the reports and print the figures (or the JSON)."""
    parser = argparse.ArgumentParser(prog=Path(__file__).name, description=__doc__.splitlines()[0])
    parser.add_argument("reports", type=Path, nargs="+", metavar="REPORT", help="goal_runs.py's reports of one code")
    parser.add_argument(
        "--confidence",
        type=float,
        default=CONFIDENCE,
        help=f"the confidence of the upper bound, between 0 and 1 (default {CONFIDENCE})",
    )
    parser.add_argument(
        "--code",
        metavar="VERSION",
        help="the code_version of the reports that record none, on your word",
    )
    parser.add_argument("--json", action="store_true", help="print the figures as JSON instead of the table")
    args = parser.parse_args(argv)
    if not 0.0 < args.confidence < 1.0:
        parser.error(f"--confidence must be between 0 and 1, not {args.confidence}")
    try:
        figures = rate(pooled(args.reports, args.code), args.confidence)
    except ReportError as error:
        parser.exit(2, f"{parser.prog}: error: {error}\n")
    sys.stdout.write(json.dumps(figures, indent=2) + "\n" if args.json else markdown(figures))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
