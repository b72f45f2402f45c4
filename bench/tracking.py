"""Tracking benchmark: prints one table (see gamodel/bench/tracking.py). Usage: python bench/tracking.py [--quick]"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gamodel.bench.tracking import main  # noqa: E402

if __name__ == "__main__":
    raise SystemExit(main(quick="--quick" in sys.argv[1:]))
