"""Regenerate the committed JSON Schemas in ``schemas/`` from the pydantic file models.

Run from anywhere: ``python scripts/generate_schemas.py`` writes

* ``schemas/world-model.schema.json``, from :mod:`sbl_rules.io.filemodel`,
* ``schemas/world.schema.json``, from :mod:`sbl_engine.robot.worldfile`, and
* ``schemas/settings.schema.json``, from :mod:`sbl_engine.settings`.

``--check`` writes nothing and exits 1 when a committed schema is out of date;
``--dir DIR`` writes (or checks) the schemas in ``DIR`` instead of ``schemas/``.
The script may import both packages; ``sbl_rules`` itself never imports the engine.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from sbl_engine.robot.worldfile import WORLD_SCHEMA_FILE, world_schema_text  # noqa: E402
from sbl_engine.settings import SETTINGS_SCHEMA_FILE, settings_schema_text  # noqa: E402
from sbl_rules.io import atomic_write  # noqa: E402
from sbl_rules.io.schema import SCHEMA_FILE, schema_text  # noqa: E402

SCHEMAS: dict[str, Callable[[], str]] = {
    SCHEMA_FILE: schema_text,
    WORLD_SCHEMA_FILE: world_schema_text,
    SETTINGS_SCHEMA_FILE: settings_schema_text,
}
"""Each committed schema file and the function that generates its text."""


def main(argv: Sequence[str] | None = None) -> int:
    """Write every schema, or with ``--check`` report which are out of date; the exit status."""
    parser = argparse.ArgumentParser(prog="python scripts/generate_schemas.py", description=main.__doc__)
    parser.add_argument("--check", action="store_true", help="write nothing; exit 1 when a schema is out of date")
    parser.add_argument("--dir", type=Path, default=ROOT / "schemas", help="the folder of the schemas (schemas/)")
    args = parser.parse_args(argv)
    status = 0
    for name, generate in SCHEMAS.items():
        path = args.dir / name
        text = generate()
        current = path.read_text(encoding="utf-8") if path.is_file() else None
        if args.check:
            if current != text:
                print(f"{path}: out of date; regenerate with python scripts/generate_schemas.py")
                status = 1
        elif current == text:
            print(f"{path}: unchanged")
        else:
            atomic_write(path, text)
            print(f"{path}: written")
    return status


if __name__ == "__main__":
    sys.exit(main())
