"""The ``sbl`` command line (see :mod:`sbl_engine.cli.main`)."""

from .main import COMMANDS, build_parser, main

__all__ = ["COMMANDS", "build_parser", "main"]
