"""The surprise-based learner of section VI: Algorithm 1, one module a step.

* :mod:`.surprise` — surprise analysis (VI.A): the most significant change;
* :mod:`.creation` — rule creation (VI.C, eq. 4);
* :mod:`.selection` and :mod:`.memory` — rule selection (VI.D) over an indexed rule store;
* :mod:`.validation` — rule validation (VI.D);
* :mod:`.splitting` — rule splitting (VI.E, eqs. 5, 6);
* :mod:`.refinement` — rule refinement (VI.F, eqs. 7-10);
* :mod:`.abstraction` — rule abstraction (VI.G);
* :mod:`.branching` — probabilistic rules where no reason explains a surprise (VIII);
* :mod:`.priority` — learning creation's operator priority (VIII, optional);
* :mod:`.transfer` — feature abstraction: schema rules tried on a new feature (VIII, optional);
* :mod:`.forgetting` — success rates and forgetting (beyond the paper);
* :mod:`.cycle` — one learning cycle (lines 14, 18-31 of Algorithm 1);
* :mod:`.acting` — action selection: exploration, the plan, an operator;
* :mod:`.effects` — actions' effects learned from experience, and exploration by alike effects;
* :mod:`.agent` — the loop of Algorithm 1 with goals and planning;
* :mod:`.events` and :mod:`.state` — what happens, and what is saved.
"""

from .acting import ActionContext, Operator, console_operator
from .agent import Agent, Subscriber
from .branching import Branching
from .cycle import CycleOutcome, Learner
from .effects import action_effects, by_effect, effect_groups, futile
from .events import (
    ActionChosen,
    Event,
    GoalReached,
    GoalSeen,
    GoalSet,
    NoChange,
    PlanAbandoned,
    PlanFound,
    PlanNotFound,
    PredictionSucceeded,
    RuleAbstracted,
    RuleBranched,
    RuleCreated,
    RuleForgotten,
    RuleRefined,
    RuleSplit,
    Surprise,
    SurpriseUnexplained,
)
from .forgetting import Forgetting
from .memory import RuleMemory
from .state import Counters, LearnerState
from .surprise import Significance

__all__ = [
    "ActionChosen",
    "ActionContext",
    "Agent",
    "Branching",
    "Counters",
    "CycleOutcome",
    "Event",
    "Forgetting",
    "GoalReached",
    "GoalSeen",
    "GoalSet",
    "Learner",
    "LearnerState",
    "NoChange",
    "Operator",
    "PlanAbandoned",
    "PlanFound",
    "PlanNotFound",
    "PredictionSucceeded",
    "RuleAbstracted",
    "RuleBranched",
    "RuleCreated",
    "RuleForgotten",
    "RuleMemory",
    "RuleRefined",
    "RuleSplit",
    "Significance",
    "Subscriber",
    "Surprise",
    "SurpriseUnexplained",
    "action_effects",
    "by_effect",
    "console_operator",
    "effect_groups",
    "futile",
]
