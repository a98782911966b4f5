"""The paper's robot and learner as settings, for the tests of the behaviour the paper describes.

The defaults are the simulated robot's; the paper's robot draws every action alike, takes no step
towards a nearest forecast, judges a plan step by its forecast and reaches a goal whenever it sees
it, and its planner takes magnitudes from each rule's last success and up to four ways its rules
come true together. Its learner takes the first difference in priority order as a reason.
"""

from sbl_engine.settings import Settings

PAPER_ROBOT = Settings.of(
    explore_by="action", approach="off", step_check="forecast", until="seen", magnitudes="last", combinations=4
)
"""The paper's robot with the learner's default reasons."""

PAPER_LEARNER = PAPER_ROBOT.replace(reasons="first")
"""The paper's robot and the paper's reasons."""
