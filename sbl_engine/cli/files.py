"""Reading a model and writing a file the way every sub-command reports it.

Problems go to standard output as ``FILE:LINE:COL: message`` lines, so that
``convert``, ``export`` and the others fail with the same contract as ``check``.
"""

from __future__ import annotations

from sbl_rules import LocatedError, SblError, WorldModel
from sbl_rules.io import atomic_write, load_model

__all__ = ["read_model", "write_text"]


def read_model(path: str) -> WorldModel | None:
    """The model in ``path``, or ``None`` after printing every problem found in it."""
    try:
        return load_model(path)
    except LocatedError as error:
        for problem in error.problems:
            print(problem)
    except SblError as error:
        print(f"{path}:1:1: {error}")
    return None


def write_text(path: str, text: str) -> bool:
    """Write ``text`` to ``path`` atomically; ``False`` after printing why it could not be written."""
    try:
        atomic_write(path, text)
    except OSError as error:
        print(f"{path}:1:1: cannot write the file: {error.strerror or error}")
        return False
    return True
