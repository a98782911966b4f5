"""Running Python code in fresh interpreters, to check what must not depend on the process."""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Iterable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def outputs_under_hash_seeds(code: str, seeds: Iterable[str]) -> set[str]:
    """The distinct standard outputs of ``python -c code`` run once under each ``PYTHONHASHSEED`` of ``seeds``.

    String hashes are salted per process; one output for all seeds means ``code``'s result does not
    depend on the salt.
    """
    environment = {**os.environ, "PYTHONPATH": str(ROOT)}
    return {
        subprocess.run(
            [sys.executable, "-c", code],
            capture_output=True,
            text=True,
            check=True,
            env={**environment, "PYTHONHASHSEED": seed},
        ).stdout
        for seed in seeds
    }
