"""``python -m vislight``: the command line (headless commands; ``vislight gui`` adds Qt)."""

from vislight.core import interrupt as _interrupt  # first: stdlib only, loads in microseconds

if __name__ == "__main__":
    _interrupt.install_for_console()  # before the heavy imports: a Ctrl-C there is one line too

import sys  # noqa: E402

from vislight.cli import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
