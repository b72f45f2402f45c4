"""``gamodel init``: write a commented project file (gamodel.toml) into a folder.

Every flag of every command is listed, commented out, with its default and meaning; uncomment
and set the ones a session, a participant or a trial shares (gamodel.commands.project).
"""

from __future__ import annotations

import argparse
import importlib
import json
from pathlib import Path

from gamodel.commands.project import NAME

SECTIONS = ("simulate", "render", "fit-model", "track", "evaluate", "plot", "demo")
HEADER = """# gamodel project file. A gamodel.toml in a session folder, in a participant folder inside it
# and in a trial folder inside that apply to every gamodel command run in that folder; a deeper
# level overrides the one above it, and a flag on the command line overrides them all. Keys are
# the flags' long names with _ for - (false_alarms = 2 for --false-alarms 2); relative paths are
# relative to this file's folder.
"""


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("init", help="write a commented project file (gamodel.toml)",
                              description=__doc__.splitlines()[0])
    p.add_argument("folder", type=Path, nargs="?", default=None, metavar="FOLDER",
                   help="where to write gamodel.toml (default: the current folder)")
    p.add_argument("--overwrite", action="store_true", help="replace an existing gamodel.toml")
    p.set_defaults(run=run)


def _toml(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    return json.dumps(str(value))  # a TOML basic string


def section(command: str) -> str:
    """The commented ``[command]`` table: one line per flag with its default and help."""
    sub = argparse.ArgumentParser().add_subparsers()
    importlib.import_module(f"gamodel.commands.{command.replace('-', '_')}").add_parser(sub)
    lines = [f"[{command}]"]
    for a in sub.choices[command]._actions:
        if not a.option_strings or a.dest == "help":
            continue
        value = "..." if a.default is None else _toml(a.default)
        help_text = " ".join((a.help or "").split()).replace("%%", "%")
        lines.append(f"# {a.dest} = {value}    # {help_text}")
    return "\n".join(lines)


def run(args) -> int:
    from gamodel import io
    path = (args.folder or Path(".")) / NAME
    io.check_output_file(path, args.overwrite)
    text = HEADER + "".join(f"\n{section(c)}\n" for c in SECTIONS)
    with io.atomic_write(path) as fh:
        fh.write(text)
    print(f"wrote {path}")
    return 0
