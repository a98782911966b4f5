"""SBL against PPO and DQN (stable-baselines3) on MiniGrid and the box world.

* :mod:`.window` — the success counting every learner shares: first success, 80 % over a sliding window;
* :mod:`.envs` — the environments by name, as the RL learners and SBL meet them;
* :mod:`.sb3` — PPO and DQN training with a callback that counts episodes and stops at 80 %;
* :mod:`.sbl` — SBL's one life on the same environment and seed, its goal given again after each success;
* :mod:`.report` — the JSON report, its summary, its Markdown and its atomic save;
* :mod:`.plot` — the report's figure drawn with OpenCV.

The CLI is ``benchmarks/rl_baselines.py``.
"""
