"""The ``gamodel`` console script: the command line's entry point, before anything heavy loads.

Its first statement takes over Ctrl-C, so that an interrupt while the command line's own modules
import (before :func:`gamodel.cli.main` has its handler in place) is the same one line and exit
status 130 as later, not a traceback. What is left is the interpreter's own start-up (``site``),
which runs before any of the package's code. Library users never import this module (the API
leaves Ctrl-C alone).
"""

import os
import signal
import sys


def _early_interrupt(signum, frame):  # nothing has been written yet: leave at once
    sys.stderr.write("gamodel: interrupted\n")
    sys.stderr.flush()
    os._exit(130)


signal.signal(signal.SIGINT, _early_interrupt)


def run() -> int:
    """Hand Ctrl-C back to Python (gamodel.cli.main turns it into one line and cleans up) and run."""
    from gamodel.cli import main
    signal.signal(signal.SIGINT, signal.default_int_handler)
    return main()
