"""Actions' effects, learned from experience, and exploration that draws each kind of effect equally often.

SBL's robot knows nothing of its actions but their labels ("the meaning or
outcome of each action is unknown", section IV), and exploration draws every
label equally often (line 11 of Algorithm 1). With the paper's set A that is
two drives and four turns in place, so two exploratory actions in three turn
the robot where it stands. While a goal stands, exploration is what carries
the robot to a place from which a plan reaches the goal, and turning in place
does not; the end-to-end goal runs that fail are those that stay far from
the goal while they explore (``docs/algorithm.md``, *Acting*).

So, while a goal stands, the agent draws each *group of actions with alike
effects* equally often, and the actions within a group equally often. What an
action does is learned from the learner's remembered instances
(:class:`~.evidence.Experience`), never from its label:

* :func:`action_effects`: an action's effect is, for every feature seen both
  before and after it, the mean log ratio of the feature's size after to
  before and the mean shift of its centroid ``x``, each scaled by the largest
  magnitude among all actions, so that sizes and positions weigh alike;
* :func:`effect_groups`: two actions are alike when the cosine of their
  effects exceeds :data:`ALIKE`; the groups are the connected components of
  that relation (a drive forward and one back point opposite ways and stay
  apart; two turns the same way, of different sizes, join);
* :func:`by_effect`: the actions, each repeated so that every group is drawn
  equally often by a uniform draw over the result (the exploration of
  :mod:`.acting` draws uniformly over what it is given).

With no instance yet of some action, nothing is known of it, and the actions
come back as they are: exploration is the paper's until every action was tried.

Nor, while a goal stands, does the agent draw an action it has just tried in
vain from the view it has now (:func:`futile`): a drive into the wall the robot
is pressed against changes nothing, and a second or third press changes nothing
either. The paper repeats an exploratory action to test at once the rule it
just learned; where nothing changed, no rule was learned to be tested.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Reversible, Sequence

from sbl_rules import Observation
from sbl_rules.ops import Op

from .surprise import EXACT, Significance, change

__all__ = ["ALIKE", "Effect", "action_effects", "by_effect", "cosine", "effect_groups", "futile"]

ALIKE = 0.5
"""The cosine above which two actions' effects are alike: the middle of "unrelated" (0) and "the same" (1)."""

Effect = tuple[float, ...]
"""An action's effect: per feature in name order, its scaled mean log size ratio and mean ``x`` shift."""


def action_effects(
    actions: Sequence[str], experience: Iterable[tuple[Observation, str, Observation]]
) -> dict[str, Effect] | None:
    """Every action's effect over ``experience`` (before, action, after), or ``None`` when some action has none.

    An action has no effect to learn from when it has no instance, or none with a
    feature present both before and after. Instances of actions not in
    ``actions`` are ignored. Features that an action never saw on both sides
    count as no change for it (zero), so every effect has the same length.
    """
    sums: dict[str, dict[str, list[float]]] = {action: {} for action in actions}
    for before, action, after in experience:
        if action not in sums:
            continue
        for name, was in before.features.items():
            now = after.features.get(name)
            if now is None:
                continue
            total = sums[action].setdefault(name, [0.0, 0.0, 0])
            total[0] += math.log((now.size + 1) / (was.size + 1))
            total[1] += now.x - was.x
            total[2] += 1
    if any(not per_feature for per_feature in sums.values()):
        return None
    means = {
        action: {name: (total[0] / total[2], total[1] / total[2]) for name, total in per_feature.items()}
        for action, per_feature in sums.items()
    }
    size_scale = max(abs(mean[0]) for per_feature in means.values() for mean in per_feature.values()) or 1.0
    x_scale = max(abs(mean[1]) for per_feature in means.values() for mean in per_feature.values()) or 1.0
    names = sorted({name for per_feature in means.values() for name in per_feature})
    unchanged = (0.0, 0.0)
    return {
        action: tuple(
            part
            for name in names
            for part in (
                (per_feature[name][0] / size_scale, per_feature[name][1] / x_scale)
                if name in per_feature
                else unchanged
            )
        )
        for action, per_feature in means.items()
    }


def cosine(p: Effect, q: Effect) -> float:
    """The cosine of the angle between two effects; 0 when either is no change at all."""
    dot = sum(a * b for a, b in zip(p, q, strict=True))
    norms = math.sqrt(sum(a * a for a in p)) * math.sqrt(sum(b * b for b in q))
    return dot / norms if norms else 0.0


def effect_groups(
    actions: Sequence[str], effects: Mapping[str, Effect], alike: float = ALIKE
) -> tuple[tuple[str, ...], ...]:
    """The groups of actions whose effects are alike (cosine above ``alike``), transitively.

    Groups and their members come in the order of ``actions`` (a group where its first member is).
    """
    group = {action: index for index, action in enumerate(actions)}
    for index, first in enumerate(actions):
        for second in actions[index + 1 :]:
            if cosine(effects[first], effects[second]) > alike:
                old, new = group[second], group[first]
                for action in actions:
                    if group[action] == old:
                        group[action] = new
    members: dict[int, list[str]] = {}
    for action in actions:
        members.setdefault(group[action], []).append(action)
    return tuple(tuple(names) for names in members.values())


def by_effect(
    actions: tuple[str, ...],
    experience: Iterable[tuple[Observation, str, Observation]],
    alike: float = ALIKE,
) -> tuple[str, ...]:
    """``actions``, each repeated so that a uniform draw over them draws every group of alike effects equally often.

    A group of ``k`` actions among groups whose sizes have the least common
    multiple ``m`` has each of its actions ``m / k`` times, in the order of
    ``actions``; with every group a single action, or with some action not yet
    tried (:func:`action_effects` is ``None``), ``actions`` itself.
    """
    effects = action_effects(actions, experience)
    if effects is None:
        return actions
    size = {action: len(members) for members in effect_groups(actions, effects, alike) for action in members}
    common = math.lcm(*size.values())
    return tuple(action for action in actions for _ in range(common // size[action]))


def futile(
    experience: Reversible[tuple[Observation, str, Observation]],
    observation: Observation | None,
    priority: Sequence[Op],
    significance: Significance = EXACT,
) -> frozenset[str]:
    """The actions just tried in vain from ``observation``: each changed nothing the learner notices.

    The newest remembered instance (before, action, after) must end in ``observation``. Walking back from
    it, every instance whose before and after do not differ (:func:`~.surprise.change` finds nothing, under
    ``significance``) was one more action tried from this same view; the first instance that changed
    something ends the walk. Empty when the newest instance changed something or does not end in
    ``observation`` (the robot was moved since, or a run was resumed elsewhere).
    """
    found: set[str] = set()
    newest = True
    for before, action, after in reversed(experience):
        if newest and after != observation:
            break
        newest = False
        if change(before, after, priority, significance) is not None:
            break
        found.add(action)
    return frozenset(found)
