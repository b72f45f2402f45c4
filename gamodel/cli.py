"""gamodel: track articulated bodies from multi-camera marker detections with generated GA models.

Each subcommand lives in ``gamodel/commands/<name>.py`` and exposes ``add_parser(subparsers)``
and ``run(args) -> int``. A user's mistake (bad file, bad flag) prints one line and exits 2.
Only the command being run builds its parser: ``gamodel --help`` lists the others by their
module docstrings, so that it imports none of their dependencies (scipy, matplotlib, ezc3d).
"""

from __future__ import annotations

import argparse
import importlib
import importlib.util
import sys
from pathlib import Path

from gamodel.errors import GamodelError

COMMANDS = ("generate", "simulate", "track", "evaluate", "render", "plot", "demo", "bench",
            "fit-model", "batch", "init")


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line (and exit status 2), not usage + error, and the
    help is plain text (the docstrings' reStructuredText backticks removed)."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {' '.join(message.split())} (see {self.prog} --help)\n")

    def format_help(self) -> str:
        return _plain(super().format_help())


def _plain(text: str) -> str:
    return text.replace("``", "").replace("`", "")


def _module(name: str) -> str:
    return f"gamodel.commands.{name.replace('-', '_')}"


def _summary(name: str) -> str:
    """A command's line in ``gamodel --help``: its module docstring's first line without the
    ``gamodel NAME``: prefix, read from the source (importing it would import numpy)."""
    import ast
    from pathlib import Path
    source = Path(importlib.util.find_spec(_module(name)).origin).read_text(encoding="utf-8")
    first = (ast.get_docstring(ast.parse(source)) or name).strip().splitlines()[0]
    return _plain(first.split(": ", 1)[-1]).rstrip(".")


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version
    try:
        return version("gamodel")
    except PackageNotFoundError:  # run from a source tree that was never installed
        from gamodel import __version__
        return __version__


class _Version(argparse.Action):
    """--version, looked up only when asked for (importlib.metadata costs an import)."""

    def __init__(self, option_strings, dest, **kwargs):
        super().__init__(option_strings, dest, nargs=0, help="print the version and exit")

    def __call__(self, parser, namespace, values, option_string=None):
        print(f"gamodel {_version()}")  # on stdout, as argparse's own version action does
        parser.exit(0)


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """The parser of every command, or with ``only`` of that one command (the others listed by
    name and summary only; ``only=""``: none built, for ``gamodel --help``)."""
    parser = _Parser(prog="gamodel", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action=_Version)
    parser.add_argument("--config", metavar="FILE.toml", help="a project file (as gamodel.toml, "
                        "one table per command) read after those found from this folder up; "
                        "flags still win")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for name in COMMANDS:
        if only is None or name == only:
            importlib.import_module(_module(name)).add_parser(sub)
        else:
            sub.add_parser(name, help=_summary(name))
    return parser


def _command(argv: list[str]) -> str:
    """The command ``argv`` names ("" when it names none: ``gamodel --help``, a typo)."""
    first = next((a for a in argv if not a.startswith("-")), "")
    return first if first in COMMANDS else ""


def _project_defaults(parser, command: str, extra=()) -> None:
    """The project files' values (gamodel.toml in this folder and those above it, then the
    ``gamodel --config FILE`` ones) as the command's defaults (gamodel.commands.project)."""
    if not command or command == "init":
        return
    from gamodel.commands import project
    for path in extra:
        if not Path(path).is_file():
            raise GamodelError("--config: no such project file (a gamodel.toml with one table "
                               "per command; gamodel init writes one)", file=str(path))
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    project.apply(sub.choices[command], command, Path.cwd(), extra)


def _global_config(argv: list[str]) -> tuple[list[str], list[str]]:
    """(argv without them, files) of the ``--config FILE`` options given before the command
    (after it, ``--config`` is the command's own flag: track's tracker settings)."""
    rest, files, i = [], [], 0
    while i < len(argv) and argv[i].startswith("-"):
        if argv[i] == "--config" and i + 1 < len(argv):
            files.append(argv[i + 1])
            i += 2
        elif argv[i].startswith("--config="):
            files.append(argv[i].split("=", 1)[1])
            i += 1
        else:
            rest.append(argv[i])
            i += 1
    return rest + argv[i:], files


def main(argv: list[str] | None = None) -> int:
    argv, files = _global_config(sys.argv[1:] if argv is None else list(argv))
    command = _command(argv)
    try:  # from the first line on: an interrupt while a command's modules import is one line too
        return _main(argv, command, files)
    except KeyboardInterrupt:
        print(f"gamodel{' ' + command if command else ''}: interrupted", file=sys.stderr)
        return 130


def _main(argv: list[str], command: str, files=()) -> int:
    parser = build_parser(command)
    try:
        _project_defaults(parser, command, files)
    except GamodelError as err:
        print(f"gamodel {command}: error: {err}", file=sys.stderr)
        return 2
    args = parser.parse_args(argv)
    from gamodel.io import progress
    progress.set_quiet(bool(getattr(args, "quiet", False)))
    try:
        return int(args.run(args) or 0)
    except GamodelError as err:
        print(f"gamodel {args.command}: error: {err}", file=sys.stderr)
        return 2
    except OSError as err:  # a path the user gave that cannot be read or written
        where = f"{err.filename}: " if err.filename else ""
        print(f"gamodel {args.command}: error: {where}{err.strerror or err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
