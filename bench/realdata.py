"""Real-data benchmark: real recordings rendered into cameras, tracked, compared with the real 3D.

    python bench/realdata.py [--quick] [--extra] [--plots docs/img]

Prints one table per run (see gamodel/bench/realdata.py for what each column means). Needs
../shared/data (the repository's sibling folder); without it, prints a note and exits 0.
Not a test: speed figures depend on the machine and its load.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gamodel.bench.realdata import main  # noqa: E402

if __name__ == "__main__":
    args = sys.argv[1:]
    raise SystemExit(main(quick="--quick" in args, extra="--extra" in args,
                          plots=args[args.index("--plots") + 1] if "--plots" in args else None))
