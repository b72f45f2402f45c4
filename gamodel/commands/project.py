"""Project files: ``gamodel.toml`` in a session folder, in a participant folder inside it and in
a trial folder inside that (as Pose2Sim's Config.toml), each level overriding the one above and
the command-line flags overriding them all.

A file holds one table per command, named like it (``[track]``, ``[plot]``, ``[fit-model]``),
whose keys are the flags' long names with ``_`` for ``-`` (``soft_tissue = 3`` for
``--soft-tissue 3``, ``smooth = true``); relative paths are relative to the file's folder. Every command run in a folder reads the files from the
top of the file system down to that folder. ``gamodel init`` writes a commented one.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from gamodel.errors import InputError

NAME = "gamodel.toml"


def project_files(folder) -> list:
    """The gamodel.toml files from the file system's root down to ``folder`` (outermost first)."""
    here = Path(folder).absolute()
    return [d / NAME for d in reversed([here, *here.parents]) if (d / NAME).is_file()]


def project_defaults(command: str, folder, extra=()) -> dict:
    """{flag dest: (value, file)} of ``command``'s tables in the project files above ``folder``,
    then in ``extra`` (``gamodel --config FILE``), the innermost level and then ``extra``
    winning."""
    files = project_files(folder) + [Path(f) for f in extra]
    if not files:  # the usual case: no TOML reader (numpy, via gamodel.io) for a --help
        return {}
    from gamodel.io.safeload import read_toml
    out = {}
    for path in files:
        table = read_toml(path, "project file")[1].get(command, {})
        if not isinstance(table, dict):
            raise InputError(f"[{command}] must be a table of flags", file=str(path))
        out.update({key.replace("-", "_"): (value, path) for key, value in table.items()})
    return out


def apply(parser: argparse.ArgumentParser, command: str, folder, extra=()) -> None:
    """Make the project files' values ``parser``'s defaults (a flag given still wins); a key
    that is no flag of the command, or a value of the wrong kind, is a one-line InputError."""
    actions = {a.dest: a for a in parser._actions if a.option_strings and a.dest != "help"}
    values = {}
    for dest, (value, path) in project_defaults(command, folder, extra).items():
        if dest not in actions:
            raise InputError(f"is not a flag of gamodel {command} (flags: "
                             f"{', '.join(sorted(actions))})", file=str(path), key=f"{command}.{dest}")
        values[dest] = _value(actions[dest], value, f"{command}.{dest}", path)
        actions[dest].required = False  # given by the project: no longer needed on the line
    parser.set_defaults(**values)


def _value(action, value, key: str, path):
    """A TOML value as the flag's type (a path, a number, a choice, a switch)."""
    if isinstance(action, (argparse._StoreTrueAction, argparse._StoreFalseAction)):
        if not isinstance(value, bool):
            raise InputError(f"must be true or false (got {value!r})", file=str(path), key=key)
        return value
    try:
        value = action.type(value) if action.type is not None else value
        if isinstance(value, Path) and not value.is_absolute():
            value = Path(path).parent / value  # relative to the folder of its project file
    except (TypeError, ValueError):
        raise InputError(f"must be a {action.type.__name__} (got {value!r})", file=str(path),
                         key=key) from None
    if action.choices is not None and value not in action.choices:
        raise InputError(f"must be one of {', '.join(map(str, action.choices))} (got {value!r})",
                         file=str(path), key=key)
    return value
