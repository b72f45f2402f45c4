"""gamodel: track articulated bodies from multi-camera marker detections with generated GA models.

Each subcommand lives in ``gamodel/commands/<name>.py`` and exposes ``add_parser(subparsers)``
and ``run(args) -> int``. A user's mistake (bad file, bad flag) prints one line and exits 2.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from gamodel.errors import GamodelError

COMMANDS = ("generate", "simulate", "track", "evaluate", "render", "plot", "demo", "bench",
            "fit-model", "batch")


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line (and exit status 2), not usage + error."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {' '.join(message.split())} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="gamodel", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for name in COMMANDS:
        importlib.import_module(f"gamodel.commands.{name.replace('-', '_')}").add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.run(args) or 0)
    except GamodelError as err:
        print(f"gamodel {args.command}: error: {err}", file=sys.stderr)
        return 2
    except OSError as err:  # a path the user gave that cannot be read or written
        where = f"{err.filename}: " if err.filename else ""
        print(f"gamodel {args.command}: error: {where}{err.strerror or err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"gamodel {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
