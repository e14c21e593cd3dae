"""``python -m msds``: see :mod:`msds.cli`."""

import sys

from .cli import main

sys.exit(main())
