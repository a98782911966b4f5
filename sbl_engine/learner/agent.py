"""The loop of Algorithm 1: act, observe, learn, plan — one continuous life.

Each :meth:`Agent.step` performs one action:

1. if there is a goal and no plan (or the plan's next rules no longer match),
   plan (lines 4-7); the next action comes from the plan (line 9), else from
   exploration (line 11); an operator may confirm or override it;
2. select the prediction rules of that action that match now (line 14);
3. perform it and observe (lines 16-17);
4. learn from the instance (lines 18-31, :class:`~.cycle.Learner`);
5. keep or drop the plan: it is dropped when the outcome is not the step's
   expected observation (by the scene matcher, uncertain features aside) and
   when it runs out; a surprise of a rule the step relied on does not drop it
   while the outcome is the expected one (the next step's rules are checked
   again before it is taken); a new plan is sought at the next step while the
   goal stands. A step that diverged is remembered with the observation it was
   taken from, and the planner avoids it until the goal changes: abstract rules
   are never validated, so nothing else would stop the same hope being planned
   again. So is a step whose outcome was the expected one but leaves the next step's
   rules, which matched the forecast, unmatched: the plan is dropped there and then
   (the search from the same observation would find it again). After ``patience``
   plans in a row were dropped or not found, the agent explores
   for ``detour`` actions before it plans again, so that learning can mend the
   rules the plans relied on; with ``approach`` ``"in-view"`` (the default), the action after a
   search that found no plan is the first step of the way to the forecast the search estimated
   nearest the goal, among those that keep the goal scene's features all in view, when there is
   one nearer than now;
6. when the goal is seen, it is reached and cleared.

Goals may be given before, during or after learning and changed at any time
(:meth:`Agent.set_goal`). Everything is deterministic for a seed; the whole
state saves and resumes exactly (:meth:`Agent.to_model`, :meth:`Agent.state`,
:meth:`Agent.resume`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from sbl_engine.environment import Environment, check_actions
from sbl_engine.semantics import holds
from sbl_rules import DEFAULT_PRIORITY, Clause, ModelError, Observation, Provenance, Rule, WorldModel
from sbl_rules.ops import Op

from ..planning.goals import Goal, GoalCondition, GoalScene, SceneMatcher, ToleranceMatcher, as_goal
from ..planning.planner import Plan, PlannerSettings, PlanStep, Transition, search, settled
from ..settings import Settings
from .acting import EXPLORATION, ActionContext, Operator, Pending, consult, explore
from .branching import Branching
from .cycle import Learner
from .effects import by_effect, futile
from .events import (
    ActionChosen,
    Event,
    GoalReached,
    GoalSeen,
    GoalSet,
    PlanAbandoned,
    PlanFound,
    PlanNotFound,
    RuleBranched,
    RuleForgotten,
    Source,
    Surprise,
)
from .evidence import Experience
from .forgetting import Forgetting, counted
from .memory import RuleMemory
from .priority import OperatorRecord
from .state import COUNTED, Counters, LearnerState, generator, generator_fields
from .surprise import EXACT, Significance

__all__ = ["FAILED_TRANSITIONS", "Agent", "Subscriber", "planner_settings", "resumed_settings"]

FAILED_TRANSITIONS = 64
"""How many plan steps that diverged the agent remembers, to plan around them (the oldest go first)."""

Subscriber = Callable[[Event], None]
"""Receives every event as it happens."""


class Agent:
    """A surprise-based learner acting in an environment.

    Args:
        environment: the world, seen only through observations and action labels.
        seed: the seed of the random generator (PCG64).
        priority: the surprise-analysis operator priority (the model's, when one is given).
        model: rules to start from (with their instances).
        state: a saved :class:`LearnerState` to resume from (see :meth:`resume`).
        settings: every setting of the learner and the planner (:class:`~sbl_engine.settings.Settings`; the
            defaults when ``None``). Saved in the learner state, and restored by :meth:`resume`.
        exploration: ``"biased"`` (default) or ``"random"``: how Table 1's preset selects actions.
        operator: confirms or overrides each action (section VII.E).
        goal: a goal scene (:class:`~sbl_rules.Observation`), a condition clause, or a goal.
        matcher: decides when a goal scene counts as seen (default :class:`ToleranceMatcher`).
        world: the world's name, for the model's provenance.
        significance: the smallest differences surprise analysis notices (none by default): the
            environment's sensing, not a setting.

    What each setting does is in :mod:`sbl_engine.settings` and ``docs/algorithm.md``. In brief:
    ``learner.reasons`` says how splitting and refinement choose their reason (``"evidence"``, the shortest
    clause that divides the last :data:`~.evidence.CAPACITY` distinct instances of the rule's region by
    outcome, a region no clause divides becoming probabilistic, :mod:`.division`; or the paper's ``"first"``).
    ``acting.explore_by`` says what exploration draws equally often (while a goal stands every group of
    actions with alike remembered effects, :mod:`.effects`, and without one the actions never tried from the
    view, or every action); ``acting.approach`` whether a
    search that finds no plan is followed by the first step towards its nearest forecast that keeps the goal
    scene in view; ``acting.step_check`` whether a plan step is judged by the rules it relied on or by its
    forecast; ``acting.until`` whether a goal is reached only at the end of an action its plan chose (the
    paper's criterion of success, "a feasible plan ... without any random actions", section VII.A: a goal
    seen otherwise stays the goal, :class:`~.events.GoalSeen`) or whenever it is seen. ``beyond`` holds
    section VIII's extensions: branching (with the paper's reasons), learned operator priority
    (:mod:`.priority`), feature abstraction (:mod:`.transfer`), success rates and forgetting
    (:mod:`.forgetting`).

    Raises:
        ModelError: the environment's actions are unusable, or the model's rules
            use actions the environment does not offer.
    """

    def __init__(
        self,
        environment: Environment,
        *,
        seed: int = 0,
        priority: tuple[Op, ...] = DEFAULT_PRIORITY,
        model: WorldModel | None = None,
        state: LearnerState | None = None,
        settings: Settings | None = None,
        exploration: str = "biased",
        operator: Operator | None = None,
        goal: Goal | Observation | Clause | None = None,
        matcher: SceneMatcher | None = None,
        world: str | None = None,
        significance: Significance = EXACT,
    ) -> None:
        if exploration not in EXPLORATION:
            raise ModelError(f"unknown exploration {exploration!r}: expected one of {list(EXPLORATION)}")
        chosen = settings if settings is not None else Settings()
        self.settings = chosen
        """The settings this agent learns and plans with."""
        learner, acting, beyond = chosen.learner, chosen.acting, chosen.beyond
        self._env = environment
        self._actions = check_actions(environment)
        rules = model.rules if model is not None else ()
        _check_rule_actions(rules, self._actions)
        self._memory = RuleMemory(rules)
        self._provenance = model.provenance if model is not None else Provenance(world=world, seed=seed)
        learning = beyond.priority_learning
        self._learner = Learner(
            self._memory,
            model.priority if model is not None else priority,
            next_rule_id=_next_number(rules),
            verify=learner.verify,
            semantic_duplicates=learner.semantic_duplicates,
            significance=significance,
            experience=Experience() if learner.reasons != "first" else None,
            branching=Branching(beyond.max_branches) if beyond.branching else None,
            operators=OperatorRecord(per_action=learning == "action") if learning else None,
            feature_abstraction=beyond.feature_abstraction,
            counting=beyond.success_rates,
            forgetting=(
                Forgetting(beyond.forget_threshold, beyond.forget_min_trials, beyond.forget_horizon)
                if beyond.forget
                else None
            ),
        )
        self._exploration, self._operator = exploration, operator
        self._explore_by = acting.explore_by
        self._matcher: SceneMatcher = matcher if matcher is not None else ToleranceMatcher()
        self._planner = planner_settings(chosen)
        self._patience, self._detour = acting.patience, acting.detour
        self._reach_by_plan = acting.until == "plan"
        self._approach = acting.approach
        self._step_check = acting.step_check
        self._toward: PlanStep | None = None
        self._setbacks = 0
        self._exploring = 0
        self._subscribers: list[Subscriber] = []
        self._counts = {"actions": 0, "plans": 0, "goals_reached": 0}
        self._plan: list[PlanStep] = []
        self._pending: Pending = (None, 0)
        self._plan_failed: tuple[int, Observation] | None = None
        self._failed: list[Transition] = []
        self._goal: Goal | None = None
        if state is None:
            self._seed = seed
            self._rng = np.random.Generator(np.random.PCG64(seed))
            self._observation = environment.observe()
            self.set_goal(goal)
        else:
            self._restore(state)

    @classmethod
    def resume(
        cls,
        model: WorldModel,
        state: LearnerState | None = None,
        environment: Environment | None = None,
        settings: Settings | None = None,
        **arguments: Any,
    ) -> Agent:
        """An agent that goes on exactly where the one that saved ``model`` and ``state`` stopped.

        ``state`` defaults to the one the model carries (``model.learner``, as
        :meth:`to_model` saves it): ``Agent.resume(load_model(path),
        environment=world)``. The environment (required) must be restored to the
        pose it had. The settings are the saved ones; ``settings``, when given, must be the same
        (a state saved without settings takes them). ``arguments`` are the constructor's that
        describe the environment rather than the learner (exploration, operator, matcher, significance).

        Raises:
            ModelError: no state is given and the model carries none; the saved settings are not valid;
                ``settings`` differ from the saved ones (the message names the first that differs).
            TypeError: no environment is given.
        """
        if environment is None:
            raise TypeError("Agent.resume needs the environment, restored to the pose it had")
        if state is None:
            state = model.learner
        if state is None:
            raise ModelError("the model carries no learner state to resume (it was not saved by a learner)")
        return cls(environment, model=model, state=state, settings=resumed_settings(state, settings), **arguments)

    def _restore(self, state: LearnerState) -> None:
        self._seed = state.seed
        self._rng = generator(state)
        self._learner.next_rule_id = state.next_rule_id
        for name, value in state.counters().items():
            if name in self._counts:
                self._counts[name] = value
            else:
                self._learner.counts[name] = value
        self._observation = state.observation if state.observation is not None else self._env.observe()
        if state.goal_scene is not None:
            self._goal = GoalScene(state.goal_scene)
        elif state.goal_condition is not None:
            self._goal = GoalCondition(state.goal_condition)
        self._plan = list(state.plan)
        self._pending = (state.explore_action, state.explore_remaining)
        if state.plan_failed_at is not None and state.plan_failed_model is not None:
            self._plan_failed = (state.plan_failed_model, state.plan_failed_at)
        self._failed = [(obs, tuple(ids)) for obs, ids in state.failed_transitions]
        self._setbacks, self._exploring = state.setbacks, state.exploring
        if self._learner.experience is not None:
            self._learner.experience = Experience(state.experience)
        if self._learner.operators is not None:
            per_action = self._learner.operators.per_action
            self._learner.operators = OperatorRecord(state.operator_counts, state.rule_operators, per_action=per_action)

    @property
    def actions(self) -> tuple[str, ...]:
        """The environment's action labels."""
        return self._actions

    @property
    def observation(self) -> Observation:
        """The last observation."""
        return self._observation

    @property
    def goal(self) -> Goal | None:
        """The current goal, if any."""
        return self._goal

    @property
    def plan(self) -> Plan | None:
        """The remaining steps of the current plan, if any."""
        return Plan(tuple(self._plan)) if self._plan else None

    @property
    def rules(self) -> tuple[Rule, ...]:
        """The rules learned so far, in learning order."""
        return self._memory.rules()

    def creation_priority(self, action: str | None = None) -> tuple[Op, ...]:
        """The operator order creation uses now for ``action``: the given priority, adapted with
        ``priority_learning`` (each action's own order with ``"action"``)."""
        return self._learner.creation_priority(action)

    @property
    def memory(self) -> RuleMemory:
        """The rule store (for the planner and tools; change it only through learning)."""
        return self._memory

    @property
    def counters(self) -> Counters:
        """The counters of Table 2 (actions, predictions, surprises, rules) and more."""
        abstract = sum(1 for rule in self._memory if rule.abstract)
        counts = {**self._learner.counts, **self._counts}
        return Counters(rules=len(self._memory), abstract_rules=abstract, **counts)

    def subscribe(self, subscriber: Subscriber) -> Callable[[], None]:
        """Send every event to ``subscriber``; returns a function that stops it."""
        self._subscribers.append(subscriber)
        return lambda: self._subscribers.remove(subscriber) if subscriber in self._subscribers else None

    def _publish(self, events: list[Event], *new: Event) -> None:
        for event in new:
            events.append(event)
            for subscriber in tuple(self._subscribers):
                subscriber(event)

    def observe(self) -> Observation:
        """Read the environment again without acting, after it was changed from outside.

        In the paper's set E the robot's motion was disabled and a human moved
        it by hand; nothing is learned from such a move, since no action was
        performed. The current plan is dropped (it was made for where the robot was).
        """
        self._observation = self._env.observe()
        if self._plan:
            self._plan = []
            self._publish([], PlanAbandoned(self._counts["actions"], "moved"))
        self._check_goal(self._counts["actions"], self._observation, False, [])
        return self._observation

    def set_goal(self, goal: Goal | Observation | Clause | None) -> None:
        """Give a new goal (a scene, a condition clause), or clear it with ``None``.

        The current plan is dropped; a goal already seen is reached at once.
        """
        events: list[Event] = []
        self._set_goal(as_goal(goal), events)

    def _set_goal(self, goal: Goal | None, events: list[Event]) -> None:
        step = self._counts["actions"]
        if self._plan:
            self._plan = []
            self._publish(events, PlanAbandoned(step, "goal"))
        self._plan_failed = None
        self._failed = []
        self._setbacks = self._exploring = 0
        self._goal = goal
        if goal is not None:
            self._publish(events, GoalSet(step, goal))
            self._check_goal(step, self._observation, False, events)

    def _check_goal(
        self, step: int, observation: Observation, by_plan: bool, events: list[Event], before: Observation | None = None
    ) -> bool:
        """Reach the goal if ``observation`` sees it; ``before``, the observation the action started from, when
        there was an action (a goal still in view after an unplanned action is not seen anew)."""
        goal = self._goal
        if goal is None or not goal.reached(observation, self._matcher):
            return False
        if self._reach_by_plan and not by_plan:
            if before is None or not goal.reached(before, self._matcher):
                self._publish(events, GoalSeen(step, goal))
            return False
        self._counts["goals_reached"] += 1
        self._goal, self._plan, self._plan_failed, self._failed = None, [], None, []
        self._setbacks = self._exploring = 0
        self._publish(events, GoalReached(step, goal, by_plan))
        return True

    def step(self) -> tuple[Event, ...]:
        """Perform one action and learn from it; the events of this step, in order."""
        events: list[Event] = []
        step = self._counts["actions"]
        before = self._observation
        action, source, recommended, plan_step = self._choose(step, before, events)
        selected = self._learner.select(action, before)
        self._publish(events, ActionChosen(step, action, source, recommended, tuple(r.id for r in selected)))
        self._env.perform(action)
        after = self._env.observe()
        self._counts["actions"] += 1
        outcome = self._learner.learn(step, before, action, after, selected)
        self._publish(events, *outcome.events)
        self._observation = after
        if plan_step is not None and self._learner.counting:
            self._count_transitions(plan_step, after)
        if not self._check_goal(step, after, source == "plan", events, before) and plan_step is not None:
            self._follow(step, plan_step, _relied_on_surprised(plan_step, outcome.events), before, after, events)
        forgotten = frozenset(
            rule_id for e in outcome.events if isinstance(e, RuleForgotten) for rule_id in (e.rule.id, *e.abstract)
        ) | frozenset(rule_id for e in outcome.events if isinstance(e, RuleBranched) for rule_id in e.removed)
        if forgotten:
            self._drop_forgotten(step, forgotten, events)
        return tuple(events)

    def _count_transitions(self, done: PlanStep, after: Observation) -> None:
        """Count a trial of each abstract rule the plan step relied on; a success when the outcome was expected."""
        success = self._matcher(after, settled(done.expected, done.uncertain, after))
        for rule_id in done.rules:
            rule = self._memory.get(rule_id)
            if rule is not None and rule.abstract:
                self._memory.replace(counted(rule, success, self._learner.horizon))

    def _drop_forgotten(self, step: int, forgotten: frozenset[str], events: list[Event]) -> None:
        """Forget the plan steps and failed transitions that name forgotten rules."""
        self._failed = [(obs, ids) for obs, ids in self._failed if not forgotten.intersection(ids)]
        if any(forgotten.intersection(plan_step.rules) for plan_step in self._plan):
            self._plan = []
            self._publish(events, PlanAbandoned(step, "forgotten"))

    def run(self, max_actions: int, *, until_goal: bool = False) -> Counters:
        """Perform up to ``max_actions`` actions; with ``until_goal``, stop when a goal is reached."""
        for _ in range(max_actions):
            events = self.step()
            if until_goal and any(isinstance(event, GoalReached) for event in events):
                break
        return self.counters

    def _choose(self, step: int, before: Observation, events: list[Event]) -> tuple[str, Source, str, PlanStep | None]:
        if self._exploring > 0:
            self._exploring -= 1
        elif self._goal is not None:
            self._ensure_plan(step, before, events)
        plan_step = self._plan[0] if self._plan else None
        toward, self._toward = self._toward, None
        source: Source
        if plan_step is not None:
            recommended, source = plan_step.action, "plan"
        elif toward is not None:
            recommended, source, self._pending = toward.action, "explore", (None, 0)
        else:
            recommended, self._pending = explore(self._exploration, self._rng, self._drawn(), self._pending)
            source = "explore"
        action = recommended
        if self._operator is not None:
            context = ActionContext(step, before, recommended, source, plan_step, self._actions)
            action = consult(self._operator, context)
            if action != recommended:
                source = "operator"
                if plan_step is not None:
                    self._plan, plan_step = [], None
                    self._publish(events, PlanAbandoned(step, "operator"))
        return action, source, recommended, plan_step

    def _drawn(self) -> tuple[str, ...]:
        """The actions exploration draws from uniformly. Drawn by effect (the default): while a goal stands,
        by effect and without those just tried in vain from this view (:func:`~.effects.futile`), unless all
        were; without a goal, those never tried from this view, unless all were. Else every action."""
        experience = self._learner.experience
        if self._explore_by != "effect" or experience is None:
            return self._actions
        if self._goal is None:
            tried = experience.tried(self._observation)
            return tuple(action for action in self._actions if action not in tried) or self._actions
        recent = experience.recent()
        drawn = by_effect(self._actions, recent)
        vain = futile(recent, self._observation, self._learner.priority, self._learner.significance)
        return tuple(action for action in drawn if action not in vain) or drawn

    def _ensure_plan(self, step: int, before: Observation, events: list[Event]) -> None:
        if self._plan:
            if self._applies(self._plan[0], before):
                return
            self._plan = []
            self._publish(events, PlanAbandoned(step, "conditions"))
        assert self._goal is not None
        if self._reach_by_plan and self._goal.reached(before, self._matcher):
            return
        fingerprint = self._memory.fingerprint
        if self._plan_failed == (fingerprint, before):
            return
        result = search(
            self._memory,
            before,
            self._goal,
            self._actions,
            matcher=self._matcher,
            settings=self._planner,
            avoid=frozenset(self._failed),
            experience=self._learner.experience.recent() if self._learner.experience is not None else (),
        )
        if result.plan is None or not result.plan.steps:
            self._plan_failed = (fingerprint, before)
            way = result.closest_in_view if self._approach == "in-view" else None
            if way is not None and way.steps:
                self._toward = way.steps[0]
            self._publish(events, PlanNotFound(step, result.expanded))
            self._setback()
            return
        self._plan_failed = None
        self._plan = list(result.plan.steps)
        self._counts["plans"] += 1
        self._publish(events, PlanFound(step, result.plan))

    def _applies(self, plan_step: PlanStep, observation: Observation) -> bool:
        for rule_id in plan_step.rules:
            rule = self._memory.get(rule_id)
            if rule is None or rule.action != plan_step.action or not holds(rule.conditions, observation):
                return False
        return True

    def _follow(
        self, step: int, done: PlanStep, surprised: bool, before: Observation, after: Observation, events: list[Event]
    ) -> None:
        if self._plan and self._plan[0] is done:
            self._plan.pop(0)
        reason = None
        expected = self._matcher(after, settled(done.expected, done.uncertain, after))
        if not expected and not surprised and self._step_check == "rules":
            expected = not self._hoped(done)
        if not expected and surprised:
            reason = "surprise"
        elif not expected:
            reason = "diverged"
            self._avoid(before, done)
        elif not self._plan:
            reason = "finished"
        elif self._known(self._plan[0]) and not self._applies(self._plan[0], after):
            reason = "conditions"
            if self._applies(self._plan[0], done.expected):
                self._avoid(before, done)
        if reason is not None:
            self._plan = []
            self._publish(events, PlanAbandoned(step, reason))
            self._setback()

    def _hoped(self, done: PlanStep) -> bool:
        """Whether the step relied on an abstract rule (or on one no longer in memory)."""
        return any((rule := self._memory.get(rule_id)) is None or rule.abstract for rule_id in done.rules)

    def _known(self, plan_step: PlanStep) -> bool:
        """Whether every rule ``plan_step`` relies on is still in memory (a forgotten one drops the plan as
        ``forgotten``)."""
        return all(self._memory.get(rule_id) is not None for rule_id in plan_step.rules)

    def _avoid(self, before: Observation, done: PlanStep) -> None:
        """Remember the step taken from ``before`` as one that did not lead where its plan needed, unless it
        relied on a probabilistic rule."""
        if not self._probabilistic(done):
            self._failed = [*self._failed[-(FAILED_TRANSITIONS - 1) :], (before, done.rules)]

    def _probabilistic(self, done: PlanStep) -> bool:
        """Whether the step relied on a probabilistic rule: another of its branches may have
        happened, so the step is replanned but not avoided."""
        return any((rule := self._memory.get(rule_id)) is not None and rule.branches for rule_id in done.rules)

    def _setback(self) -> None:
        self._setbacks += 1
        if self._setbacks >= self._patience:
            self._setbacks, self._exploring = 0, self._detour

    def to_model(self) -> WorldModel:
        """The world model learned so far: every rule with its last successful instance, and the learner's state.

        Saved to any model file and given to :meth:`resume`, it continues exactly.
        """
        return WorldModel(
            actions=self._actions,
            priority=self._learner.priority,
            rules=self._memory.rules(),
            provenance=self._provenance,
            learner=self.state(),
        )

    def state(self) -> LearnerState:
        """Everything else needed to resume exactly (see :class:`LearnerState`)."""
        goal = self._goal
        failed = self._plan_failed
        counts = {**self._learner.counts, **self._counts}
        operators = self._learner.operators
        return LearnerState(
            seed=self._seed,
            **generator_fields(self._rng),
            next_rule_id=self._learner.next_rule_id,
            **{name: counts[name] for name in COUNTED},
            observation=self._observation,
            goal_scene=goal.scene if isinstance(goal, GoalScene) else None,
            goal_condition=goal.clause if isinstance(goal, GoalCondition) else None,
            plan=tuple(self._plan),
            explore_action=self._pending[0],
            explore_remaining=self._pending[1],
            plan_failed_at=failed[1] if failed is not None else None,
            plan_failed_model=failed[0] if failed is not None else None,
            failed_transitions=tuple(self._failed),
            setbacks=self._setbacks,
            exploring=self._exploring,
            settings=self.settings.to_data(),
            experience=tuple(self._learner.experience) if self._learner.experience is not None else (),
            operator_counts=operators.saved_counts() if operators is not None else (),
            rule_operators=operators.saved_origins() if operators is not None else (),
            environment=None,
        )


def planner_settings(settings: Settings) -> PlannerSettings:
    """The plan search's bounds that ``settings`` give: its ``planner`` section, with the reliability cost only
    when ``beyond.success_rates`` counts the rules' successes."""
    planner = settings.planner
    return PlannerSettings(
        budget=planner.budget,
        max_length=planner.max_length,
        abstract=planner.abstract,
        uncertainty_cost=planner.uncertainty_cost,
        magnitudes=planner.magnitudes,
        reliability_cost=planner.reliability_cost if settings.beyond.success_rates else 0.0,
        combinations=planner.combinations,
    )


def resumed_settings(state: LearnerState, given: Settings | None = None) -> Settings:
    """The settings a resumed learner runs with: those ``state`` saved, which ``given`` must equal.

    A state saved without settings runs with ``given``, or the defaults.

    Raises:
        ModelError: the saved settings are not valid, or ``given`` differs from them.
    """
    if state.settings is None:
        return given if given is not None else Settings()
    saved = Settings.from_data(state.settings, "the model's saved settings")
    if given is not None and given != saved:
        name = given.differences(saved)[0]
        section, field = name.split(".")
        mine, theirs = getattr(getattr(given, section), field), getattr(getattr(saved, section), field)
        raise ModelError(f"settings {name} is {mine!r}, but the model was learned with {theirs!r}")
    return saved


def _relied_on_surprised(done: PlanStep, events: tuple[Event, ...]) -> bool:
    """Whether a rule the plan step relied on was surprised: a step whose outcome was not the expected one is
    then dropped as ``surprise`` (the model has changed; the step is not avoided) rather than ``diverged``."""
    return any(isinstance(event, Surprise) and event.rule_id in done.rules for event in events)


def _check_rule_actions(rules: tuple[Rule, ...], actions: tuple[str, ...]) -> None:
    offered = set(actions)
    for rule in rules:
        if rule.action not in offered:
            raise ModelError(
                f"rule {rule.id}: action {rule.action} is not offered by the environment ({', '.join(actions)})"
            )


def _next_number(rules: tuple[Rule, ...]) -> int:
    numbers = [int(rule.id) for rule in rules if rule.id.isdigit()]
    return max(numbers, default=0) + 1
