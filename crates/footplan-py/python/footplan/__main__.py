"""``python -m footplan``: the command line (see :mod:`footplan.cli`)."""

import sys

from .cli import main

if __name__ == "__main__":
    sys.exit(main())
