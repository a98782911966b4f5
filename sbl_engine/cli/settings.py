"""``sbl settings``: every setting of the learner and the planner, as a commented YAML settings file.

::

    sbl settings > mine.yaml
    sbl settings --model box.yaml
    sbl settings --from mine.yaml --out all.yaml

Without arguments it prints the defaults; ``--model`` prints the settings a model
was learned with (saved in its learner state), ``--from`` a settings file's
with the defaults filled in. Each field comes after a comment saying what it
does; the first line names the JSON Schema for editors. Any subset of the file
may be given to ``sbl learn``, ``sbl plan`` or ``sbl experiments`` with
``--settings``. ``--out`` writes the file atomically instead of printing it.
"""

from __future__ import annotations

import argparse
import sys

from sbl_rules import SblError

__all__ = ["register", "settings"]


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add ``settings`` to the ``sbl`` parser."""
    parser = subparsers.add_parser(
        "settings",
        help="print the learner's and the planner's settings as a commented YAML file",
        description="Print every setting of the learner and the planner, with what it does: the defaults, "
        "a model's or a settings file's.",
    )
    source = parser.add_mutually_exclusive_group()
    source.add_argument("--model", metavar="MODEL", help="the settings a saved model was learned with")
    source.add_argument("--from", dest="source", metavar="FILE", help="a settings file, the defaults filled in")
    parser.add_argument("--out", metavar="FILE", help="write the settings file here (atomically) instead")
    parser.set_defaults(handler=settings)


def settings(args: argparse.Namespace) -> int:
    """Run ``sbl settings``; returns the exit status."""
    from sbl_engine.learner.agent import resumed_settings
    from sbl_engine.settings import Settings, load_settings, settings_yaml
    from sbl_rules.io import atomic_write
    from sbl_rules.io.formats import load_model

    chosen = Settings()
    if args.model is not None:
        state = load_model(args.model).learner
        if state is None:
            raise SblError(f"sbl settings: {args.model} carries no learner state, so no settings")
        chosen = resumed_settings(state)
    elif args.source is not None:
        chosen = load_settings(args.source)
    text = settings_yaml(chosen)
    if args.out is None:
        sys.stdout.write(text)
    else:
        atomic_write(args.out, text)
        print(f"settings written to {args.out}")
    return 0
