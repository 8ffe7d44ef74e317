"""``python -m ccd build`` and ``python -m ccd handout DEST``: see :mod:`ccd.course.__main__`."""

import sys

from .course.__main__ import main

if __name__ == "__main__":
    sys.exit(main())
