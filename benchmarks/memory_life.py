"""Memory over a long life: the process's peak and resident memory, and what the learner holds, as it learns.

A robot that lives on must not grow without bound. The learner keeps a bounded
memory of instances (:class:`~sbl_engine.learner.evidence.Experience`) and its rules
stay few when the model converges (``docs/convergence.md``); this benchmark checks that
the process as a whole stays flat: it runs one life of ``--actions`` actions in the box
(no goal, as the convergence benchmark does) and reports, every ``--every`` actions,
the peak resident memory so far (``VmHWM``), the resident memory now (``VmRSS``), the
rules in memory and the instances remembered, with the seconds spent.

    python benchmarks/memory_life.py --actions 20000 --seed 0 --json

The figures are the operating system's (``/proc/self/status``), so they count
everything the process holds: the interpreter, numpy, the simulator and the learner.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from sbl_engine.experiments.run import run_learning


def _status_kib(field: str) -> int:
    """A ``/proc/self/status`` figure in KiB (``VmHWM``: the peak resident memory; ``VmRSS``: now)."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith(field + ":"):
            return int(line.split()[1])
    raise RuntimeError(f"{field} is not in /proc/self/status: this benchmark needs Linux")


def measure(actions: int, seed: int, every: int, world: str = "box", preset: str = "A") -> dict:
    """One life of ``actions`` actions, measured every ``every`` actions and at its end."""
    rows: list[dict] = []
    start = time.perf_counter()

    def on_step(agent, _events) -> None:
        done = agent.counters.actions
        if done % every and done != actions:
            return
        experience = agent._learner.experience
        rows.append(
            {
                "actions": done,
                "peak_mib": round(_status_kib("VmHWM") / 1024, 1),
                "resident_mib": round(_status_kib("VmRSS") / 1024, 1),
                "rules": agent.counters.rules,
                "instances": len(experience) if experience is not None else 0,
                "seconds": round(time.perf_counter() - start, 1),
            }
        )
        print(json.dumps(rows[-1]), file=sys.stderr, flush=True)

    run_learning(world=world, preset=preset, seed=seed, max_actions=actions, on_step=on_step)
    first = next((row for row in rows if row["actions"] >= min(2000, actions)), rows[0])
    last = rows[-1]
    return {
        "world": world,
        "preset": preset,
        "seed": seed,
        "actions": actions,
        "rows": rows,
        "peak_mib_at_2000": first["peak_mib"],
        "peak_mib_at_end": last["peak_mib"],
        "growth_ratio": round(last["peak_mib"] / first["peak_mib"], 3),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--actions", type=int, default=20000, help="the life's length (default 20000)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--every", type=int, default=1000, help="actions between measurements (default 1000)")
    parser.add_argument("--world", default="box")
    parser.add_argument("--preset", default="A")
    parser.add_argument("--json", action="store_true", help="print the report as one JSON object")
    args = parser.parse_args(argv)
    if args.actions < 1 or args.every < 1:
        parser.error("--actions and --every must be positive")
    report = measure(args.actions, args.seed, args.every, args.world, args.preset)
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        print("| actions | peak MiB | resident MiB | rules | instances | seconds |")
        print("|---:|---:|---:|---:|---:|---:|")
        for row in report["rows"]:
            print(
                f"| {row['actions']:,} | {row['peak_mib']} | {row['resident_mib']} | {row['rules']} "
                f"| {row['instances']} | {row['seconds']} |"
            )
        print(
            f"\npeak at 2,000: {report['peak_mib_at_2000']} MiB; at the end: {report['peak_mib_at_end']} MiB "
            f"(x{report['growth_ratio']})"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
