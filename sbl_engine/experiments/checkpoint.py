"""Checkpoints of a learning run: the model saved atomically as the run goes, and on a signal.

A :class:`Checkpointer` is the ``checkpoint`` hook of
:func:`~sbl_engine.experiments.run.run_learning`. After every ``every``
actions of the life it saves the run's model (rules, learner state and the
robot's world, :meth:`~sbl_engine.experiments.run.RunResult.model`) to its
file with :func:`~sbl_rules.io.atomic.atomic_write`: a temporary file,
synced, renamed over the old one, so that a process killed at any moment,
during a save included, leaves the previous checkpoint or the new one,
never a mix. While :meth:`Checkpointer.catching_signals` is active, SIGINT
and SIGTERM do not stop the process at once: the action in progress is
finished (an agent is never saved half-updated), the model is saved, and the
run stops; a second signal stops it at once, leaving the last checkpoint.
``run_learning(..., resume=load_model(path), continue_run=True)`` then goes on
exactly where the run stopped (``docs/checkpoints.md``).

>>> import os, tempfile
>>> from sbl_engine.experiments.run import run_learning
>>> path = os.path.join(tempfile.mkdtemp(), "m.yaml")
>>> saver = Checkpointer(path, every=5)
>>> result = run_learning(seed=1, max_actions=5, checkpoint=saver)
>>> saver.saved_at, os.path.exists(path)
(5, True)
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys
import threading
from collections.abc import Callable, Iterator
from types import FrameType

from sbl_rules import WorldModel
from sbl_rules.io.atomic import atomic_write
from sbl_rules.io.formats import dumps, format_of

__all__ = ["DEFAULT_EVERY", "EXIT_STATUS", "SIGNALS", "Checkpointer"]

DEFAULT_EVERY = 25
"""Actions between checkpoints by default: a checkpoint exists within seconds of the start."""

SIGNALS = (signal.SIGINT, signal.SIGTERM)
"""The signals that stop a run cleanly, with a checkpoint."""

EXIT_STATUS: dict[int, int] = {signal.SIGINT: 130, signal.SIGTERM: 143}
"""The exit status after each of :data:`SIGNALS`: 128 plus the signal's number, as shells report it."""


class Checkpointer:
    """Saves a run's model every ``every`` actions, and stops the run after a signal.

    Args:
        path: the model file (``.yaml``, ``.json`` or ``.sbl``); ``None`` saves nothing
            (signals still stop the run cleanly).
        every: save when the life's action count is a multiple of it; 0 saves only
            when asked (:meth:`save`), at the end and after a signal.

    Attributes:
        signal: the first signal caught, or ``None``.
        saved_at: the life's action count at the last save, or ``None``.

    Raises:
        ValueError: ``every`` is negative.
        UnknownFormatError: the extension of ``path`` names no format.
    """

    def __init__(self, path: str | os.PathLike[str] | None, every: int = DEFAULT_EVERY) -> None:
        if every < 0:
            raise ValueError(f"every must not be negative, not {every}")
        self.path = path
        self.every = every
        self._format = format_of(path) if path is not None else None
        self._written: str | None = None
        self.signal: int | None = None
        self.saved_at: int | None = None

    def __call__(self, actions: int, model: Callable[[], WorldModel]) -> bool:
        """The hook: save when due or when a signal was caught; ``True`` stops the run."""
        stop = self.signal is not None
        if stop or (self.every and actions % self.every == 0):
            self.save(model(), actions)
        return stop

    def save(self, model: WorldModel, actions: int | None = None) -> None:
        """Write ``model`` to the file atomically, unless the file already holds these very bytes.

        Raises:
            OSError: the file could not be written; the previous checkpoint is unchanged.
        """
        if self.path is None or self._format is None:
            return
        text = dumps(model, self._format)
        if text != self._written:
            atomic_write(self.path, text)
            self._written = text
        self.saved_at = actions if actions is not None else (model.learner.actions if model.learner else None)

    @contextlib.contextmanager
    def catching_signals(self) -> Iterator[Checkpointer]:
        """Within the block, SIGINT and SIGTERM ask the run to stop after the current action.

        The previous handlers come back when the block ends. Outside the main
        thread (where Python runs no signal handlers) nothing is installed.
        """
        if threading.current_thread() is not threading.main_thread():
            yield self
            return
        previous = {number: signal.signal(number, self._caught) for number in SIGNALS}
        try:
            yield self
        finally:
            for number, handler in previous.items():
                signal.signal(number, handler)

    def _caught(self, number: int, frame: FrameType | None) -> None:
        if self.signal is None:
            self.signal = number
            return
        print("sbl learn: stopped at once by a second signal; the last checkpoint stands", file=sys.stderr)
        raise SystemExit(EXIT_STATUS.get(number, 128 + number))
