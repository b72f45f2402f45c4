"""``gamodel generate``: emit generated/<model>.py (+ .c) from model YAMLs, or check they are current.

A delegate: the command lives in :mod:`codegen.cli` (also ``python -m codegen``). Its module is
import-light, so listing the command needs none of the optional ``[codegen]`` packages.
"""

from __future__ import annotations


def add_parser(subparsers) -> None:
    from codegen import cli
    p = subparsers.add_parser("generate", help="generate model code (Python and C) from model YAML",
                              description=__doc__.splitlines()[0])
    cli.add_arguments(p)
    p.set_defaults(run=run)


def run(args) -> int:
    from codegen import cli
    return cli.run(args)
