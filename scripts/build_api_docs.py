"""Build the API reference, HTML generated from the docstrings by pdoc.

Run from anywhere, after ``pip install '.[docs]'``::

    python scripts/build_api_docs.py            # writes build/api/index.html and a page a module
    python scripts/build_api_docs.py --out DIR

Each package's ``__init__`` names its public API (``__all__``), so pdoc documents
those names on the package's page; the subpackages and modules people import
from are listed in :data:`MODULES` and get pages of their own.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

MODULES: tuple[str, ...] = (
    "sbl_rules",
    "sbl_rules.io",
    "sbl_rules.notation",
    "sbl_rules.strategies",
    "sbl_engine",
    "sbl_engine.settings",
    "sbl_engine.environment",
    "sbl_engine.semantics",
    "sbl_engine.symbolic_world",
    "sbl_engine.learner",
    "sbl_engine.planning",
    "sbl_engine.prover",
    "sbl_engine.reporting",
    "sbl_engine.experiments",
    "sbl_engine.robot",
    "sbl_engine.gym",
    "sbl_engine.benchmarking",
    "sbl_engine.cli",
)
"""The modules with a page of the reference, each package's first."""


def build(out: Path) -> list[Path]:
    """Write the reference into ``out``; the pages written."""
    import pdoc
    import pdoc.render

    pdoc.render.configure(docformat="google", footer_text="sbl API reference")
    pdoc.pdoc(*MODULES, output_directory=out)
    return sorted(out.rglob("*.html"))


def main(argv: Sequence[str] | None = None) -> int:
    """Build the reference; the exit status."""
    parser = argparse.ArgumentParser(prog="python scripts/build_api_docs.py", description=main.__doc__)
    parser.add_argument("--out", type=Path, default=ROOT / "build" / "api", help="the folder (default: build/api)")
    args = parser.parse_args(argv)
    try:
        import pdoc  # noqa: F401
    except ImportError:
        print("the API reference needs pdoc: pip install '.[docs]'", file=sys.stderr)
        return 2
    pages = build(args.out)
    print(f"{len(pages)} pages written to {args.out} (open {args.out / 'index.html'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
