"""Where the examples save their pictures (shared by the scripts in this folder).

The folder given as the first argument, else ``$VISLIGHT_EXAMPLES_OUT``, else
``vislight-examples`` in the system's temporary folder: never into the repository unless
asked (``make api-images`` asks for ``docs/images``).
"""

import os
import sys
import tempfile
from pathlib import Path


def output_dir() -> Path:
    """The folder to save pictures in (created)."""
    if len(sys.argv) > 1:
        out = Path(sys.argv[1])
    else:
        out = Path(os.environ.get("VISLIGHT_EXAMPLES_OUT")
                   or Path(tempfile.gettempdir()) / "vislight-examples")
    out.mkdir(parents=True, exist_ok=True)
    return out


def saved(path: Path) -> None:
    """Say where a picture went."""
    print(f"saved {path}")
