"""Diagnosis of learning on the simulated robot: where do the surprises come from?

Runs the agent on ``box`` with the paper's set A settings (six actions, vision
and range, priority ``% ~ x> x< > < =``, biased selection) for a few seeds and
prints, per seed, the surprises in each window of actions and each third (with the
share of validations that failed), the rule count, and
the rules surprised most often with the atoms of their predictions that failed
(feature, operator, the attribute before and after).

Usage::

    python benchmarks/diagnose_robot.py [--seeds 0 1 2] [--actions 450] [--window 50]
        [--exact] [--top 8]

``--exact`` runs the learner without the robot's noise thresholds
(:data:`sbl_engine.learner.surprise.EXACT`), to compare.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sbl_engine.experiments.presets import PRESETS
from sbl_engine.experiments.run import environment_for, robot_significance
from sbl_engine.learner import Agent, PredictionSucceeded, Surprise
from sbl_engine.learner.surprise import EXACT
from sbl_engine.semantics import attribute, prediction_holds
from sbl_rules import Observation, Prediction


def failed_atoms(predictions: object, before: Observation, after: Observation) -> list[str]:
    """The prediction atoms of a rule that failed, with the attribute before and after."""
    out = []
    for atom in predictions.atoms():  # type: ignore[attr-defined]
        if not isinstance(atom, Prediction) or prediction_holds(atom, before, after):
            continue
        family = atom.op.family
        if atom.op.is_presence:
            out.append(f"{atom} ({'present' if atom.feature in after.names() else 'absent'} after)")
            continue
        first, second = attribute(atom.feature, family, before), attribute(atom.feature, family, after)
        out.append(f"{atom} ({family} {first} -> {second})")
    return out


def diagnose(seed: int, actions: int, window: int, exact: bool, top: int) -> None:
    preset = PRESETS["A"]
    env = environment_for("box", preset, seed)
    significance = EXACT if exact else robot_significance(env)
    agent = Agent(env, seed=seed, priority=preset.priority, exploration="biased", significance=significance)
    surprises: Counter[str] = Counter()
    reasons: dict[str, Counter[str]] = {}
    per_window: list[int] = []
    per_step: list[int] = []
    validated: list[int] = []
    start = time.perf_counter()
    for step in range(actions):
        if step % window == 0:
            per_window.append(0)
        per_step.append(0)
        validated.append(0)
        for event in agent.step():
            if isinstance(event, (Surprise, PredictionSucceeded)):
                validated[-1] += 1
            if isinstance(event, Surprise):
                per_window[-1] += 1
                per_step[-1] += 1
                surprises[event.rule_id] += 1
                rule = agent.memory.get(event.rule_id)
                before, after = event.before, event.after
                for text in failed_atoms(rule.predictions, before, after) if rule is not None else ["gone"]:
                    reasons.setdefault(event.rule_id, Counter())[text.split(" (")[0]] += 1
    seconds = time.perf_counter() - start
    counters = agent.counters
    cuts = [(j * actions // 3, (j + 1) * actions // 3) for j in range(3)]
    thirds = [sum(per_step[a:b]) for a, b in cuts]
    rates = [f"{sum(per_step[a:b]) / max(1, sum(validated[a:b])):.0%}" for a, b in cuts]
    print(
        f"seed {seed}: {counters.actions} actions, {counters.predictions} predictions, "
        f"{counters.surprises} surprises, {counters.rules} rules ({counters.abstract_rules} abstract), "
        f"{counters.created} created, {counters.splits} splits, {counters.refinements} refinements, "
        f"{counters.unexplained} unexplained, {seconds:.1f} s"
    )
    print(f"  surprises per {window}: {per_window}  thirds: {thirds}  share of validations by third: {rates}")
    for rule_id, count in surprises.most_common(top):
        rule = agent.memory.get(rule_id)
        text = f"{rule.conditions} -> {rule.action} -> {rule.predictions}" if rule else "?"
        print(f"  rule {rule_id} x{count}: {text[:200]}")
        for atom, n in reasons.get(rule_id, Counter()).most_common(3):
            print(f"      failed {atom} x{n}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--actions", type=int, default=450)
    parser.add_argument("--window", type=int, default=50)
    parser.add_argument("--exact", action="store_true")
    parser.add_argument("--top", type=int, default=8)
    args = parser.parse_args()
    for seed in args.seeds:
        diagnose(seed, args.actions, args.window, args.exact, args.top)


if __name__ == "__main__":
    main()
