"""Codegen benchmark: prints one table (see gamodel/bench/codegen.py). Usage: python bench/codegen.py [--quick]"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gamodel.bench.codegen import main  # noqa: E402

if __name__ == "__main__":
    raise SystemExit(main(quick="--quick" in sys.argv[1:]))
