"""Reading YAML and TOML text from users, bounded: every failure is one line, none a hang.

PyYAML and tomllib do the parsing; this module adds what they leave to the caller:

- YAML: aliases and anchors are refused (a 490-byte "billion laughs" expands to 10^9 nodes in
  any pass that walks the tree, and a self-referencing anchor makes a cyclic one), nesting is
  bounded (PyYAML composes recursively: 3,000 levels is a RecursionError), and the errors the
  constructor raises outside ``MarkedYAMLError`` (an integer of 5,000 digits is a ValueError)
  become one line too.
- TOML: tomllib parses recursively, so an array nested 20,000 deep is a RecursionError.
"""

from __future__ import annotations

import re
import sys

import yaml

from gamodel.errors import GamodelError, InputError

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

MAX_DEPTH = 64  # nested mappings/sequences: a model needs 5, a config 3
MAX_TOML_BYTES = 50_000_000  # a calibration of 1,000 cameras is 0.5 MB


def yaml_tree(text: str, filename: str, error: type[GamodelError] = InputError):
    """YAML text -> (plain data, {key path tuple: line}); ``error`` (one line) for anything
    invalid, an alias or anchor, nesting deeper than MAX_DEPTH, or a value Python cannot hold."""
    try:
        _check_events(text, filename, error)
        loader = yaml.SafeLoader(text)
        try:
            node = loader.get_single_node()
            data = loader.construct_document(node) if node is not None else None
        finally:
            loader.dispose()
    except yaml.MarkedYAMLError as err:
        mark = err.problem_mark or err.context_mark
        what = " ".join(str(err.problem or err.context or "invalid YAML").split())
        raise error(f"invalid YAML: {what}", file=filename, line=mark.line + 1 if mark else None) from None
    except (yaml.YAMLError, ValueError, OverflowError, RecursionError) as err:
        if isinstance(err, GamodelError):
            raise
        why = str(err).split(":")[0][:120]  # ValueError: "Exceeds the limit (4300 digits) ...: value has ..."
        raise error(f"invalid YAML: {type(err).__name__}: {why}", file=filename) from None
    lines: dict = {}
    if node is not None:
        _collect_lines(node, (), lines)
    return data, lines


def _check_events(text: str, filename: str, error) -> None:
    """One pass over the parser's events (PyYAML parses iteratively): aliases, anchors, depth."""
    depth = 0
    for event in yaml.parse(text, Loader=yaml.SafeLoader):
        line = event.start_mark.line + 1
        if isinstance(event, yaml.AliasEvent) or getattr(event, "anchor", None):
            raise error("must not use YAML anchors or aliases (&name, *name): write each value out",
                        file=filename, line=line)
        if isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
            depth += 1
            if depth > MAX_DEPTH:
                raise error(f"is nested too deeply (more than {MAX_DEPTH} levels)", file=filename, line=line)
        elif isinstance(event, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
            depth -= 1


def _collect_lines(node, path, lines) -> None:
    """The line of every key path (the tree has no shared nodes: aliases are refused)."""
    lines[path] = node.start_mark.line + 1
    if isinstance(node, yaml.MappingNode):
        for key, value in node.value:
            _collect_lines(value, path + (key.value,), lines)
            lines[path + (key.value,)] = key.start_mark.line + 1
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            _collect_lines(item, path + (i,), lines)


def read_toml(path, what: str = "file") -> tuple[str, dict]:
    """(text, tables) of a TOML file; InputError (one line, with the line where known) when it
    cannot be read, is too large, is not TOML, or is nested too deeply for the parser."""
    try:
        with open(path, "rb") as fh:
            raw = fh.read(MAX_TOML_BYTES + 1)
        text = raw.decode("utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise InputError(f"cannot read {what} ({type(err).__name__}: {err})", file=str(path)) from None
    if len(raw) > MAX_TOML_BYTES:
        raise InputError(f"is too large (more than {MAX_TOML_BYTES} bytes)", file=str(path))
    try:
        return text, tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        m = re.search(r"line (\d+)", str(err))
        raise InputError(f"is not valid TOML ({err})", file=str(path), line=int(m.group(1)) if m else None) from None
    except RecursionError:
        raise InputError("is not valid TOML (nested too deeply for the parser)", file=str(path)) from None
