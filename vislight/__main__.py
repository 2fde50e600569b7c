"""``python -m vislight``: the command line (headless commands; ``vislight gui`` adds Qt)."""

import sys

from vislight.cli import main

if __name__ == "__main__":
    sys.exit(main())
