"""``python -m vivgym``: the ``vivgym`` command (:func:`vivgym.cli.main.main`)."""

import sys

from vivgym.cli.main import main

if __name__ == "__main__":
    sys.exit(main())
