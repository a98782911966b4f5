"""SBL against PPO and DQN (stable-baselines3) on MiniGrid and the box world, on the same seeds.

For each environment and seed ``0 .. N-1``, SBL lives one life in the environment (:mod:`benchmarks.rl.sbl`)
and PPO and DQN train (:mod:`benchmarks.rl.sb3`); every learner's episodes are counted alike
(:mod:`benchmarks.rl.window`): the environment steps to the first success, the steps until 80 % of the
last 20 episodes were successes, and the wall time. The RL learners stop once they reach the rate, or
after the budget. The table (:mod:`benchmarks.rl.report`) gives the ratio of their steps to SBL's.

Usage::

    python benchmarks/rl_baselines.py [--seeds N] [--budget K] [--sbl-budget K] [--envs E,...]
        [--algos sbl,ppo,dqn] [--quick] [--json] [--save FILE] [--render FILE] [--plot FILE.png]

PPO and DQN need ``pip install '.[rl]'``; without it the command says so and exits 2. ``--save FILE``
writes the JSON report after every run, atomically; a run already in FILE, made with the same
settings, is kept and not run again, so an interrupted measurement goes on where it stopped.
``--render FILE`` prints the Markdown of a saved report and runs nothing; ``--plot FILE.png`` draws
the report's learning curves (of the run made now, or of the report given to ``--render``). Progress
goes to standard error.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.rl.envs import DEFAULT_ENVS, ENVS, env_spec
from benchmarks.rl.plot import plot
from benchmarks.rl.report import METHODS, load, markdown, save
from benchmarks.rl.sb3 import INSTALL, missing_rl, train
from benchmarks.rl.sbl import sbl_run
from benchmarks.rl.window import RATE, WINDOW

__all__ = ["QUICK", "main", "measure"]

QUICK = {"seeds": 1, "budget": 2048, "sbl_budget": 40, "envs": "MiniGrid-Empty-8x8-v0"}
"""``--quick``: one seed, tiny budgets, one environment: a smoke test of every part."""

_COMPARED = ("budget", "sbl_budget", "window", "rate")


def _names(text: str, known: Sequence[str], what: str) -> list[str]:
    names = [name.strip() for name in text.split(",") if name.strip()]
    unknown = [name for name in names if name not in known]
    if unknown or not names:
        raise argparse.ArgumentTypeError(
            f"unknown {what} {', '.join(unknown) or repr(text)}: expected among {', '.join(known)}"
        )
    return names


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0], formatter_class=argparse.RawTextHelpFormatter
    )
    parser.add_argument("--seeds", type=int, default=20, help="seeds 0 .. N-1 (default 20)")
    parser.add_argument(
        "--budget", type=int, default=100_000, help="the RL learners' environment steps (default 100000)"
    )
    parser.add_argument("--sbl-budget", type=int, default=1500, help="SBL's actions (default 1500)")
    parser.add_argument(
        "--envs", default=",".join(spec.name for spec in DEFAULT_ENVS), help="environments, comma-separated"
    )
    parser.add_argument("--algos", default=",".join(METHODS), help="methods among sbl, ppo, dqn (default all)")
    parser.add_argument("--quick", action="store_true", help="one seed, tiny budgets, Empty-8x8: a smoke test")
    parser.add_argument("--json", action="store_true", help="print the report as JSON instead of Markdown")
    parser.add_argument("--save", metavar="FILE", help="write the JSON report after every run (and resume from it)")
    parser.add_argument("--render", metavar="FILE", help="print the Markdown of a saved report; run nothing")
    parser.add_argument("--plot", metavar="PNG", help="draw the report's learning curves to PNG")
    return parser


def _fail(message: str) -> int:
    print(f"rl_baselines: error: {message}", file=sys.stderr)
    return 2


def _kept(path: str | None, settings: dict[str, Any]) -> list[dict[str, Any]]:
    """The runs of the report at ``path`` when it was made with the same settings, else none."""
    if path is None or not Path(path).exists():
        return []
    earlier = load(path)
    if any(earlier["settings"].get(key) != settings[key] for key in _COMPARED):
        return []
    return list(earlier["runs"])


def _versions() -> dict[str, str | None]:
    """The versions of the packages the figures depend on (``None``: not installed)."""
    from importlib.metadata import PackageNotFoundError, version

    found: dict[str, str | None] = {}
    for package in ("sbl", "stable-baselines3", "torch", "minigrid", "gymnasium"):
        try:
            found[package] = version(package)
        except PackageNotFoundError:
            found[package] = None
    return found


def measure(settings: dict[str, Any], runs: list[dict[str, Any]], save_to: str | None) -> dict[str, Any]:
    """Run every environment, seed and method of ``settings`` not already in ``runs``; the report.

    The report is saved to ``save_to`` (when given) after every run.
    """
    done = {(run["env"], run["method"], run["seed"]) for run in runs}
    report = {"settings": settings, "runs": runs}
    for name in settings["envs"]:
        spec = env_spec(name)
        for seed in settings["seeds"]:
            for method in settings["algos"]:
                if (name, method, seed) in done:
                    continue
                start = time.perf_counter()
                if method == "sbl":
                    figures = sbl_run(
                        spec, seed, settings["sbl_budget"], window=settings["window"], rate=settings["rate"]
                    )
                else:
                    figures = train(
                        method, spec, seed, settings["budget"], window=settings["window"], rate=settings["rate"]
                    )
                runs.append({"env": name, "method": method, "seed": seed, **figures})
                print(
                    f"{name} {method} seed {seed}: first success {figures['first_success']}, "
                    f"rate at {figures['rate_reached']}, {time.perf_counter() - start:.0f} s",
                    file=sys.stderr,
                    flush=True,
                )
                if save_to is not None:
                    save(report, save_to)
    return report


def main(argv: Sequence[str] | None = None) -> int:
    """Run the comparison (or render a saved report); the exit status."""
    args = _parser().parse_args(argv)
    if args.quick:
        for key, value in QUICK.items():
            setattr(args, key, value)
    try:
        envs = _names(args.envs, [spec.name for spec in ENVS], "environment")
        algos = _names(args.algos, METHODS, "method")
    except argparse.ArgumentTypeError as error:
        return _fail(str(error))
    if args.render is not None:
        try:
            report = load(args.render)
        except (OSError, ValueError) as error:
            return _fail(str(error))
        print(markdown(report), end="")
        if args.plot:
            plot(report, args.plot)
        return 0
    if args.seeds < 1 or args.budget < 1 or args.sbl_budget < 1:
        return _fail("--seeds, --budget and --sbl-budget must be positive")
    if any(algo != "sbl" for algo in algos) and (missing := missing_rl()) is not None:
        return _fail(f"PPO and DQN need the rl extra ({missing} is not installed): {INSTALL}")
    settings = {
        "seeds": list(range(args.seeds)),
        "budget": args.budget,
        "sbl_budget": args.sbl_budget,
        "window": WINDOW,
        "rate": RATE,
        "envs": envs,
        "algos": algos,
        "versions": _versions(),
    }
    try:
        report = measure(settings, _kept(args.save, settings), args.save)
    except ImportError as error:
        return _fail(f"{error.name or error} is not installed: pip install '.[minigrid]' or '.[rl]'")
    print(json.dumps(report, indent=1) if args.json else markdown(report), end="\n" if args.json else "")
    if args.plot:
        plot(report, args.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
