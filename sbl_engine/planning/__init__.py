"""The planner of section VI.G: goals, predicted observations and the search for a plan.

:func:`find_plan` chains prediction rules and abstract rules, whose
predictions satisfy the next rule's conditions, from the current observation to
a goal (:class:`GoalScene` or :class:`GoalCondition`), predicting each
qualitative change with the magnitude the rule saw last (:func:`forecast`).
"""

from .goals import Goal, GoalCondition, GoalScene, SceneMatcher, ToleranceMatcher, as_goal, goal_reached
from .planner import (
    Plan,
    PlannerSettings,
    PlanStep,
    RuleIndex,
    SearchResult,
    Transition,
    find_plan,
    search,
    settled,
)
from .prediction import Forecaster, alternatives, chosen_predictions, forecast, forecast_appearing

__all__ = [
    "Forecaster",
    "Goal",
    "GoalCondition",
    "GoalScene",
    "Plan",
    "PlanStep",
    "PlannerSettings",
    "RuleIndex",
    "SceneMatcher",
    "SearchResult",
    "ToleranceMatcher",
    "Transition",
    "alternatives",
    "as_goal",
    "chosen_predictions",
    "find_plan",
    "forecast",
    "forecast_appearing",
    "goal_reached",
    "search",
    "settled",
]
