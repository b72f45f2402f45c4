"""``python -m codegen``: the same command as ``gamodel generate`` (codegen.cli)."""

import sys

from codegen.cli import main

sys.exit(main())
