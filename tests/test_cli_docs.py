"""docs/cli.md documents every subcommand and every flag of the real argparse parser.

Run ``python tests/test_cli_docs.py`` to print the reference tables generated from the parser
(paste them into docs/cli.md when a command changes)."""

from __future__ import annotations

import argparse
import re
from pathlib import Path

DOC = Path(__file__).resolve().parents[1] / "docs" / "cli.md"


def subparsers():
    from gamodel.cli import build_parser
    parser = build_parser()
    action = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return action.choices


def arguments(sub):
    """(name as written, action) of every argument but --help; positionals by metavar."""
    for a in sub._actions:
        if isinstance(a, argparse._HelpAction):
            continue
        yield (max(a.option_strings, key=len) if a.option_strings else (a.metavar or a.dest)), a


def sections(text: str) -> dict:
    """'## `gamodel NAME`' heading -> its body."""
    parts = re.split(r"^## `gamodel ([a-z0-9_-]+)", text, flags=re.M)
    return {parts[i]: parts[i + 1] for i in range(1, len(parts), 2)}


def render_reference() -> str:
    out = []
    for name, sub in subparsers().items():
        desc = re.sub(r"^``gamodel [a-z0-9_-]+``: ", "", sub.description or "")
        out += [f"## `gamodel {name}`", "", desc[:1].upper() + desc[1:], "", "```text",
                sub.format_usage().strip(), "```", "", "| argument | default | meaning |", "|---|---|---|"]
        for flag, a in arguments(sub):
            optional_positional = not a.option_strings and a.nargs in ("*", "?")
            default = "optional" if optional_positional else "required" if a.required else (
                "-" if a.default in (None, False, "") else f"`{a.default}`")
            choices = f" (one of {', '.join(map(str, a.choices))})" if a.choices else ""
            out.append(f"| `{flag}` | {default} | {(a.help or '').replace('|', '/')}{choices} |")
        out.append("")
    return "\n".join(out)


def test_every_subcommand_has_a_section():
    docs = sections(DOC.read_text())
    missing = [n for n in subparsers() if n not in docs]
    assert not missing, f"docs/cli.md has no section for {missing}"


def test_every_flag_is_documented_in_its_section():
    docs = sections(DOC.read_text())
    missing = [(name, flag) for name, sub in subparsers().items() for flag, _ in arguments(sub)
               if f"`{flag}`" not in docs.get(name, "")]
    assert not missing, f"docs/cli.md lacks {missing}"


def test_documented_flags_exist():
    """No stale flags: every `--flag` in a section belongs to that command."""
    docs = sections(DOC.read_text())
    subs = subparsers()
    stale = []
    for name, body in docs.items():
        assert name in subs, f"docs/cli.md documents a command that does not exist: {name}"
        real = {s for a in subs[name]._actions for s in a.option_strings}
        stale += [(name, f) for f in re.findall(r"`(--[a-z][a-z0-9-]*)", body) if f not in real]
    assert not stale, f"docs/cli.md documents flags that do not exist: {stale}"


def test_defaults_in_tables_match_parser():
    docs = sections(DOC.read_text())
    wrong = []
    for name, sub in subparsers().items():
        for flag, a in arguments(sub):
            row = re.search(rf"^\| `{re.escape(flag)}` \| ([^|]*) \|", docs.get(name, ""), flags=re.M)
            if row and a.default not in (None, False, "") and not a.required:
                if f"`{a.default}`" != row.group(1).strip():
                    wrong.append((name, flag, row.group(1).strip(), a.default))
    assert not wrong, f"docs/cli.md defaults differ from the parser: {wrong}"


if __name__ == "__main__":
    print(render_reference())
