"""``python -m vislight``: the command line (headless commands; ``vislight gui`` adds Qt)."""

import sys

from vislight.cli import signals

signals.install()  # before the heavy imports: a Ctrl-C there is one line too

from vislight.cli import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
