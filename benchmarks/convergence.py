"""Does the learned model converge? Lives with no goal, measured window by window, beside the floor.

Section VII's test of success: "the total number of surprises should reach a
constant ... actions produce little or no surprises as learning progresses."
Each life is ``--actions`` actions (2,000) with no goal, in ``grid-observed``
(deterministic and fully observed), ``box-quiet`` (the robot without noise)
and ``box``, seeds ``0 .. --seeds - 1``, run as ``sbl learn`` runs them. For
each window of 100 actions it reports:

* ``surprised``: the share of actions on which at least one selected rule was surprised;
* ``validated``: the predictions of deterministic rules that held, per action (a model
  that "converges" by predicting nothing scores 0 here);
* ``coverage``: the share of the qualitative changes of visual features that happened
  (appeared, vanished, grew, shrank, moved left, moved right) that a selected deterministic
  rule predicted, as a conjunct of its predictions that held;
* the prediction rules (abstract ones apart), and their longest and mean condition in atoms.

The floor is a tabular predictor: for each exact (observation, action) of the
first half of the life it memorises each visual feature's most frequent
qualitative outcome, and is scored on the second half: an action it knows is
surprised when some feature's outcome is not the memorised one, an action it
has never seen predicts nothing. The criteria are checked on actions 1,500 to
1,999 of every seed.

Usage::

    python benchmarks/convergence.py [--seeds N] [--actions K] [--worlds a,b] [--workers K] [--out DIR]
    python benchmarks/convergence.py --from DIR/results/convergence.json --out DIR

With ``--out DIR`` it writes ``DIR/convergence.md`` (the report), ``DIR/convergence.png`` (the learning
curves) and ``DIR/results/convergence.json`` (every window of every life); ``--from`` writes them again
from a saved ``convergence.json`` without running a life. Progress goes to standard error.
"""

from __future__ import annotations

import os

for _variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from collections import Counter  # noqa: E402
from concurrent.futures import ProcessPoolExecutor  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any  # noqa: E402

import cv2  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sbl_engine.learner import Agent, PredictionSucceeded, Surprise  # noqa: E402
from sbl_engine.learner.surprise import changed  # noqa: E402
from sbl_rules import Observation, Prediction  # noqa: E402
from sbl_rules.io import atomic_write  # noqa: E402
from sbl_rules.ops import Op  # noqa: E402
from sbl_rules.walkers import conjuncts, nnf  # noqa: E402

WORLDS = ("grid-observed", "box-quiet", "box")
WINDOW = 100
CHANGES = (Op.PRESENT, Op.ABSENT, Op.GT, Op.LT, Op.X_LT, Op.X_GT)
"""The qualitative changes of a visual feature: appeared, vanished, grew, shrank, moved left, moved right."""
TAIL = (1500, 2000)
CRITERIA = {"grid-observed": 0.0, "box-quiet": 0.05, "box": 0.10}
"""The criterion of surprise: the most surprised share in the tail, per world (or 1.5 times the floor's where
that is higher)."""
MAX_RULES, MAX_ATOMS = 80, 8


def qualitative(before: Observation, after: Observation, name: str, significance: Any) -> frozenset[Op]:
    """The qualitative changes of the visual feature ``name`` from ``before`` to ``after``."""
    return frozenset(op for op in CHANGES if changed(op, name, before, after, significance))


class Recorder:
    """Measures one life action by action (a ``run_learning`` step hook)."""

    def __init__(self) -> None:
        self.rows: list[dict[str, Any]] = []
        self.instances: list[tuple[Observation, str, Observation, dict[str, frozenset[Op]]]] = []
        self._before: Observation | None = None

    def start(self, agent: Agent) -> None:
        self._before = agent.observation

    def __call__(self, agent: Agent, events: tuple[Any, ...]) -> None:
        before, after = self._before, agent.observation
        assert before is not None
        self._before = after
        significance = agent._learner.significance
        action = next(e.action for e in events if type(e).__name__ == "ActionChosen")
        names = sorted(set(before.features) | set(after.features))
        outcome = {name: qualitative(before, after, name, significance) for name in names}
        predicted: set[tuple[str, Op]] = set()
        validated = 0
        for event in events:
            if not isinstance(event, PredictionSucceeded):
                continue
            rule = agent.memory.get(event.rule_id)
            if rule is None or rule.branches:
                continue
            validated += 1
            for part in conjuncts(nnf(rule.predictions)):
                if isinstance(part, Prediction) and part.op in CHANGES and part.value is None:
                    predicted.add((part.feature, part.op))
        happened = [(name, op) for name, ops in outcome.items() for op in ops]
        self.instances.append((before, action, after, outcome))
        self.rows.append(
            {
                "surprised": any(isinstance(e, Surprise) for e in events),
                "validated": validated,
                "changes": len(happened),
                "covered": sum(1 for change in happened if change in predicted),
            }
        )

    def rules(self, agent: Agent) -> dict[str, Any]:
        prediction = [rule for rule in agent.rules if not rule.abstract]
        atoms = [sum(1 for _ in rule.conditions.atoms()) for rule in prediction]
        return {
            "rules": len(prediction),
            "abstract": len(agent.rules) - len(prediction),
            "probabilistic": sum(1 for rule in prediction if rule.branches),
            "longest": max(atoms, default=0),
            "mean": round(statistics.fmean(atoms), 2) if atoms else 0.0,
        }


def floor(instances: list[tuple[Observation, str, Observation, dict[str, frozenset[Op]]]]) -> dict[str, Any]:
    """The tabular predictor trained on the first half of the life and scored on the second."""
    half = len(instances) // 2
    table: dict[tuple[Observation, str], dict[str, Counter[frozenset[Op]]]] = {}
    for before, action, _, outcome in instances[:half]:
        entry = table.setdefault((before, action), {})
        for name, ops in outcome.items():
            entry.setdefault(name, Counter())[ops] += 1
    surprised = known = changes = covered = 0
    for before, action, _, outcome in instances[half:]:
        happened = [(name, op) for name, ops in outcome.items() for op in ops]
        changes += len(happened)
        entry = table.get((before, action))
        if entry is None:
            continue
        known += 1
        guess = {name: counts.most_common(1)[0][0] for name, counts in entry.items()}
        if any(guess.get(name, frozenset()) != ops for name, ops in outcome.items()):
            surprised += 1
        covered += sum(1 for name, op in happened if op in guess.get(name, frozenset()))
    scored = len(instances) - half
    return {
        "surprised": surprised / scored if scored else 0.0,
        "known": known / scored if scored else 0.0,
        "coverage": covered / changes if changes else 0.0,
    }


def life(world: str, seed: int, actions: int) -> dict[str, Any]:
    """One life of ``actions`` actions in ``world``: its windows, its rules at the end and the floor."""
    from sbl_engine.experiments.run import run_learning
    from sbl_engine.experiments.symbolic import GRID_WORLDS, grid_world

    recorder = Recorder()
    start = time.perf_counter()
    if world in GRID_WORLDS:
        agent = Agent(grid_world(world, seed), seed=seed, world=world)
        recorder.start(agent)
        for _ in range(actions):
            recorder(agent, agent.step())
    else:
        result = run_learning(world=world, seed=seed, max_actions=actions, on_step=_starting(recorder))
        agent = result.agent
    windows = []
    for lo in range(0, len(recorder.rows), WINDOW):
        part = recorder.rows[lo : lo + WINDOW]
        changes = sum(row["changes"] for row in part)
        windows.append(
            {
                "start": lo,
                "surprised": sum(row["surprised"] for row in part) / len(part),
                "validated": sum(row["validated"] for row in part) / len(part),
                "coverage": sum(row["covered"] for row in part) / changes if changes else 0.0,
            }
        )
    tail = recorder.rows[TAIL[0] : TAIL[1]]
    tail_changes = sum(row["changes"] for row in tail)
    return {
        "world": world,
        "seed": seed,
        "windows": windows,
        "tail": {
            "surprised": sum(row["surprised"] for row in tail) / len(tail) if tail else 0.0,
            "validated": sum(row["validated"] for row in tail) / len(tail) if tail else 0.0,
            "coverage": sum(row["covered"] for row in tail) / tail_changes if tail_changes else 0.0,
        },
        "model": recorder.rules(agent),
        "floor": floor(recorder.instances),
        "seconds": round(time.perf_counter() - start, 1),
    }


def _starting(recorder: Recorder) -> Any:
    """A step hook that takes the observation the life started from before its first action is measured."""
    state = {"started": False}

    def hook(agent: Agent, events: tuple[Any, ...]) -> None:
        if not state["started"]:
            state["started"] = True
            recorder._before = _first_before(agent, events)
        recorder(agent, events)

    return hook


def _first_before(agent: Agent, events: tuple[Any, ...]) -> Observation:
    """The observation before the first action: that of the one instance the experience holds after it."""
    experience = agent._learner.experience
    assert experience is not None
    return next(iter(experience))[0]


def verdict(result: dict[str, Any]) -> dict[str, bool]:
    """Each criterion's verdict for one life."""
    world, tail, model, base = result["world"], result["tail"], result["model"], result["floor"]
    limit = max(CRITERIA[world], 1.5 * base["surprised"]) if world != "grid-observed" else 0.0
    checks = {
        "surprised": tail["surprised"] <= limit,
        "rules": model["rules"] <= MAX_RULES,
        "atoms": model["longest"] <= MAX_ATOMS,
    }
    if world == "box-quiet":
        checks["validated"] = tail["validated"] >= 1.0
        checks["coverage"] = tail["coverage"] >= 0.9 * base["coverage"]
    return checks


def report(results: list[dict[str, Any]], actions: int) -> str:
    """The Markdown report: per world a table of seeds, then the curves' means window by window."""
    lines = [
        "# Convergence",
        "",
        "Does the learned model settle? Every life below is "
        f"{actions:,} actions with no goal, learned as `sbl learn` learns, and measured by "
        "`python benchmarks/convergence.py --out docs` (what each column means is in the script's docstring). "
        "The tail is actions 1,500-1,999; the floor is a lookup table of exact (observation, action) "
        "trained on the first half of the same life and scored on the second.",
        "",
        "![learning curves](convergence.png)",
        "",
        "Criteria in the tail: `grid-observed` no surprise at all; `box-quiet` at most 5 % of actions surprised "
        "(or 1.5 times the floor where that is higher), at least one validated prediction an action and coverage at "
        "least 90 % of the floor's; `box` at most 10 % (or 1.5 times the floor). Every world: at most "
        f"{MAX_RULES} prediction rules and no condition longer than {MAX_ATOMS} atoms at the end.",
        "",
        "What limits it:",
        "",
        "- *Surprises recede* because a pair's dividing clause is consistent with every remembered instance of its "
        "region, a region no short clause divides becomes one probabilistic rule, never surprised again "
        "(`docs/algorithm.md`, VI.E and VI.F), and exploration without a goal tries first the actions never tried "
        "from the view, so the cases that could surprise come early (*Acting*).",
        "- *The rule count.* Creation makes a rule for each action, feature and its presence or absence whose "
        "change is new to the model (six actions and six names in the box, 72 such experiments). Most of the "
        "box's regions cannot be divided by six atoms of the camera's sizes and centroids; the probabilistic "
        "rules of one experiment become one rule of their joint outcomes where those fit in four branches, so "
        "most experiments end as one probabilistic rule. Each region the camera can divide adds a pair, and "
        "without noise it can divide more: `box-quiet` holds more rules than `box`.",
        "- *Validated predictions and coverage* count deterministic rules only: a probabilistic rule states "
        "frequencies, and a rule of a pair predicts `P1 OR NOT P2`, which asserts no single change; coverage "
        "counts a change only where a rule's predictions have it as a conjunct. The floor predicts little in the "
        "box because exact observations seldom recur there.",
        "- *What an experiment predicts is what its first instance showed.* Creation records the change the "
        "priority puts first, a centroid's shift before a change of size, and while that rule is selected no "
        "other rule of its action and feature is made (`docs/algorithm.md`, VI.C and VII.I). In the box a step "
        "forward moves the floor's centroid by a pixel or two either way, and that shift is what the rule of "
        "the floor and `FORWARD` first records; no feature of the view says which way it goes, and the "
        "experiment ends as a probabilistic rule of the shift, while the floor shrinks on nearly every step "
        "forward (in 92 % of the 152 that `box-quiet`'s seed 2 remembers at the end).",
        "",
    ]
    for world in WORLDS:
        rows = [r for r in results if r["world"] == world]
        if not rows:
            continue
        held = sum(all(verdict(r).values()) for r in rows)
        missed = Counter(name for r in rows for name, ok in verdict(r).items() if not ok)
        tail = {key: statistics.fmean(r["tail"][key] for r in rows) for key in ("surprised", "validated", "coverage")}
        model = {key: statistics.fmean(r["model"][key] for r in rows) for key in ("rules", "probabilistic")}
        lines += [
            f"## {world}",
            "",
            f"{held} of {len(rows)} seeds meet every criterion"
            + (f" (missed: {', '.join(f'{name} in {n}' for name, n in sorted(missed.items()))})." if missed else ".")
            + f" In the tail, on average: {tail['surprised']:.1%} of actions surprised against the floor's "
            f"{statistics.fmean(r['floor']['surprised'] for r in rows):.1%}, {tail['validated']:.2f} predictions "
            f"validated an action, coverage {tail['coverage']:.1%} against the floor's "
            f"{statistics.fmean(r['floor']['coverage'] for r in rows):.1%}; {model['rules']:.0f} prediction rules, "
            f"{model['probabilistic']:.0f} of them probabilistic.",
            "",
            "| seed | surprised | floor | validated / action | coverage | floor coverage | rules | probabilistic "
            "| abstract | longest | mean | criteria |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|",
        ]
        for r in rows:
            t, m, f = r["tail"], r["model"], r["floor"]
            failed = [name for name, ok in verdict(r).items() if not ok]
            lines.append(
                f"| {r['seed']} | {t['surprised']:.1%} | {f['surprised']:.1%} | {t['validated']:.2f} | "
                f"{t['coverage']:.1%} | {f['coverage']:.1%} | {m['rules']} | {m['probabilistic']} | {m['abstract']} "
                f"| {m['longest']} | {m['mean']} | {'met' if not failed else 'missed: ' + ', '.join(failed)} |"
            )
        lines += ["", "Mean over seeds, window by window:", ""]
        lines += ["| actions | surprised | validated / action | coverage |", "|---|---|---|---|"]
        for index, window in enumerate(rows[0]["windows"]):
            values = [r["windows"][index] for r in rows if index < len(r["windows"])]
            lines.append(
                f"| {window['start']}-{window['start'] + WINDOW - 1} | "
                f"{statistics.fmean(v['surprised'] for v in values):.1%} | "
                f"{statistics.fmean(v['validated'] for v in values):.2f} | "
                f"{statistics.fmean(v['coverage'] for v in values):.1%} |"
            )
        lines.append("")
    return "\n".join(lines)


def plot(results: list[dict[str, Any]], path: Path) -> None:
    """The mean surprised share per window, one curve a world, and each world's floor as a dashed line."""
    width, height, margin = 960, 540, 70
    image = np.full((height, width, 3), 255, np.uint8)
    colours = {"grid-observed": (44, 160, 44), "box-quiet": (180, 119, 31), "box": (40, 39, 214)}
    longest = max(len(r["windows"]) for r in results)
    x_of = lambda i: margin + int(i * (width - 2 * margin) / max(longest - 1, 1))  # noqa: E731
    y_of = lambda v: height - margin - int(v * (height - 2 * margin))  # noqa: E731
    for tick in range(0, 101, 20):
        y = y_of(tick / 100)
        cv2.line(image, (margin, y), (width - margin, y), (225, 225, 225), 1)
        cv2.putText(image, f"{tick}%", (10, y + 5), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (40, 40, 40), 1, cv2.LINE_AA)
    for i in range(0, longest, 5):
        label = f"{i * WINDOW}"
        cv2.putText(image, label, (x_of(i) - 12, height - margin + 20), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (40, 40, 40))
    cv2.putText(image, "actions", (width // 2 - 30, height - 20), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (40, 40, 40))
    cv2.putText(
        image,
        "share of actions surprised (mean over seeds; dashed: the floor)",
        (margin, 35),
        cv2.FONT_HERSHEY_SIMPLEX,
        0.6,
        (40, 40, 40),
        1,
        cv2.LINE_AA,
    )
    for k, world in enumerate(WORLDS):
        rows = [r for r in results if r["world"] == world]
        if not rows:
            continue
        colour = colours[world]
        means = [statistics.fmean(r["windows"][i]["surprised"] for r in rows) for i in range(len(rows[0]["windows"]))]
        points = np.array([(x_of(i), y_of(v)) for i, v in enumerate(means)], np.int32)
        cv2.polylines(image, [points], False, colour, 2, cv2.LINE_AA)
        level = y_of(statistics.fmean(r["floor"]["surprised"] for r in rows))
        for x in range(x_of(longest // 2), width - margin, 14):
            cv2.line(image, (x, level), (min(x + 7, width - margin), level), colour, 1)
        cv2.putText(image, world, (width - margin - 150, 70 + 20 * k), cv2.FONT_HERSHEY_SIMPLEX, 0.5, colour, 1)
    ok, data = cv2.imencode(".png", image)
    assert ok
    atomic_write(path, data.tobytes())


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--first", type=int, default=0, help="the first seed (default 0)")
    parser.add_argument("--actions", type=int, default=2000)
    parser.add_argument("--worlds", default=",".join(WORLDS))
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", type=Path)
    parser.add_argument("--from", dest="saved", type=Path, help="write the report of a saved convergence.json")
    args = parser.parse_args(argv)
    if args.saved is not None:
        saved = json.loads(args.saved.read_text())
        results, args.actions = saved["results"], saved["actions"]
        return _write(results, args.actions, args.out)
    worlds = [w for w in args.worlds.split(",") if w]
    jobs = [(world, seed) for world in worlds for seed in range(args.first, args.first + args.seeds)]
    results: list[dict[str, Any]] = []
    with ProcessPoolExecutor(args.workers) as pool:
        futures = [pool.submit(life, world, seed, args.actions) for world, seed in jobs]
        for (world, seed), future in zip(jobs, futures, strict=True):
            results.append(future.result())
            print(f"{world} seed {seed}: {results[-1]['tail']} {results[-1]['model']}", file=sys.stderr)
    return _write(results, args.actions, args.out)


def _write(results: list[dict[str, Any]], actions: int, out: Path | None) -> int:
    """Print the report, or write it, the plot and the results under ``out``."""
    text = report(results, actions)
    if out is None:
        print(text)
        return 0
    (out / "results").mkdir(parents=True, exist_ok=True)
    atomic_write(out / "convergence.md", (text + "\n").encode())
    plot(results, out / "convergence.png")
    data = json.dumps({"actions": actions, "results": results}, indent=1, sort_keys=True) + "\n"
    atomic_write(out / "results" / "convergence.json", data.encode())
    return 0


if __name__ == "__main__":
    sys.exit(main())
