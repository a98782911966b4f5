"""``python -m sbl_engine.cli``: the same as the ``sbl`` command."""

import sys

from .main import main

sys.exit(main())
