"""Where a table and a key of a TOML spec are (tomllib gives values, not lines): the line of
each table header and of each key under it, so that an error names ``batch.toml:12``."""

from __future__ import annotations

import re
from dataclasses import dataclass

from gamodel.errors import InputError

_HEADER = re.compile(r"^\s*(\[\[|\[)\s*([^\]\s]+)\s*\]")
_KEY = re.compile(r"""^\s*["']?([A-Za-z0-9_-]+)["']?\s*[=.]""")


@dataclass(frozen=True)
class Place:
    """One table of the spec: its label (``trial[3]``, ``defaults``), its header line and the
    line of each of its keys."""

    file: str
    label: str
    header: int | None = None
    keys: tuple[tuple[str, int], ...] = ()

    def line(self, key: str) -> int | None:
        """The line of ``key`` (dashes or underscores alike), else the header's."""
        lines = {k.replace("-", "_"): n for k, n in self.keys}
        return lines.get(key.replace("-", "_"), self.header)

    def error(self, key: str, message: str) -> InputError:
        """``file:line: label.key: message``."""
        path = f"{self.label}.{key}:" if key else f"{self.label}:"
        return InputError(message, file=self.file, line=self.line(key) if key else self.header,
                          key=path)


def _label(bracket: str, name: str, counts: dict) -> str:
    """``trial[2]`` for the third ``[[trial]]``, the dotted name for a ``[table]``."""
    name = name.replace('"', "").replace("'", "")
    if bracket == "[[":
        counts[name] = counts.get(name, -1) + 1
        return f"{name}[{counts[name]}]"
    head, dot, rest = name.partition(".")
    # [trial.render] after a [[trial]] is that trial's: trial[2].render
    return f"{head}[{counts[head]}]{dot}{rest}" if head in counts else name


def scan(file: str, text: str) -> dict[str, Place]:
    """Every table of the spec by label ("" holds the top-level keys)."""
    counts, found = {}, {}
    label, header, keys = "", None, []
    for n, line in enumerate(text.splitlines(), start=1):
        head = _HEADER.match(line)
        if head:
            found[label] = Place(file, label or "spec", header, tuple(keys))
            label, header, keys = _label(head.group(1), head.group(2), counts), n, []
        elif (key := _KEY.match(line)) is not None:
            keys.append((key.group(1), n))
    found[label] = Place(file, label or "spec", header, tuple(keys))
    return found


def place(found: dict, file: str, label: str) -> Place:
    """The table's Place; a table written inline (no header of its own) gets its parent's
    lines, so an error still names a line near it."""
    if label in found:
        return found[label]
    parent = label.rpartition(".")[0]
    while parent and parent not in found:
        parent = parent.rpartition(".")[0]
    near = found.get(parent)
    if near is None:
        return Place(file, label)
    # an inline table (key = { ... }): its keys are on its key's line in the parent
    return Place(file, label, near.line(label[len(parent) + 1:].split(".")[0]))
