"""Regenerate the committed JSON Schemas in ``schemas/`` from the pydantic file models.

Run from anywhere: ``python scripts/generate_schemas.py`` (``--check`` exits 1
when a committed schema is out of date instead of writing it).
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from sbl_rules.io.schema import SCHEMA_FILE, main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main([*sys.argv[1:], str(ROOT / "schemas" / SCHEMA_FILE)]))
