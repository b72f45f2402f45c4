"""Command line of the code generator: ``python -m codegen`` and ``gamodel generate`` (which delegates here).

Import-light on purpose: building the parser needs only argparse, so ``gamodel`` can list this
command without the optional ``[codegen]`` packages; symengine and jinja2 load when generating,
and their absence is a one-line error naming the extra to install.
"""

from __future__ import annotations

import argparse
import difflib
import importlib
import re
import sys
import time
from pathlib import Path

from gamodel.errors import GamodelError, InputError
from codegen.sources import packaged, regen_command
from gamodel.kinematics.spec import STANDARD_MODELS

DESCRIPTION = "emit generated/<model>.py (+ .c) from model YAMLs, or check they are current."
BACKENDS = ("python", "c")
EXTRA_PACKAGES = ("symengine", "jinja2")  # what emitting imports; the extra also pins sympy


class MissingExtra(GamodelError):
    """The optional packages code generation needs are not installed."""


def add_arguments(p) -> None:
    """The command's arguments (one definition for both entry points)."""
    p.add_argument("models", nargs="*", metavar="MODEL",
                   help="model YAML files or standard model names (default: every standard model)")
    p.add_argument("--out", type=Path, default=None,
                   help="output folder (default: the generated/ package for the packaged models, "
                        "the current folder for a model file of yours)")
    p.add_argument("--backend", default="python,c", help="comma-separated subset of python,c (default: both)")
    p.add_argument("--build", action="store_true",
                   help="also compile the C backend into the cache now (default: on first use)")
    p.add_argument("--check", action="store_true",
                   help="do not write; exit 1 with a diff summary if any file in --out is stale")


def require_extra() -> None:
    """Raise MissingExtra (one line, exit 2 in the CLI) unless the codegen packages import."""
    missing = [name for name in EXTRA_PACKAGES if not _importable(name)]
    if missing:
        raise MissingExtra(f"code generation needs the optional packages of the codegen extra "
                           f"(missing: {', '.join(missing)}): pip install 'gamodel[codegen]'")


def _importable(name: str) -> bool:
    """Whether ``name`` imports (tried, not looked up: a broken install must count as missing)."""
    try:
        importlib.import_module(name)
    except ImportError:
        return False
    return True


def default_out() -> Path:
    """The generated/ package (a sibling of codegen, found by path: codegen never imports it)."""
    return Path(__file__).resolve().parents[1] / "generated"


def projection_out() -> Path:
    """Where the Python projection kernels live by default: beside gamodel.vision.projection, their
    only user (the vision layer imports no generated/ module)."""
    return Path(__file__).resolve().parents[1] / "gamodel" / "vision"


def parse_backends(text: str) -> tuple[str, ...]:
    names = tuple(x.strip() for x in text.split(",") if x.strip())
    bad = [x for x in names if x not in BACKENDS]
    if bad or not names:
        raise InputError(f"must be a comma-separated subset of {','.join(BACKENDS)} (got {text!r})",
                         key="--backend")
    return names


def out_folder(source, out: Path | None) -> Path:
    """Where a model's files go: ``out``, else generated/ for a packaged model and the current
    folder for a user's. A user's model never writes into the installed package (a model named
    two_legs would replace the committed generated/two_legs.py)."""
    if out is None:
        return default_out() if packaged(source) else Path.cwd()
    package = default_out().parent / "gamodel"
    if not packaged(source) and out.resolve() in (default_out().resolve(), package.resolve(), projection_out().resolve()):
        raise InputError(f"must not be a folder of the gamodel package for a model that is not "
                         f"packaged (got {out}); write it elsewhere", key="--out")
    return out


def render(source, backends) -> tuple[dict, float]:
    """{file name: text} for one model (YAML path or standard name), and the seconds it took."""
    from codegen import emit
    from gamodel.kinematics.parse import load_model
    start = time.perf_counter()
    files = emit.emit(load_model(source), backends=backends, regen=regen_command(source))
    return files, time.perf_counter() - start


def jobs(models, backends, out: Path | None) -> list:
    """[(folder, files, seconds)]: each model asked for, or every standard model and the shared
    projection kernels (into ``out`` when given, else into their default folders)."""
    result = [(out_folder(source, out), *render(source, backends)) for source in (models or STANDARD_MODELS)]
    if not models:
        from codegen import emit
        start = time.perf_counter()
        files = emit.emit_projection()
        result.append((out or projection_out(), files, time.perf_counter() - start))
    return result


def stale(out: Path, files: dict) -> list[str]:
    """One summary line per file in ``files`` that is missing or differs in ``out``."""
    lines = []
    for name, text in sorted(files.items()):
        path = out / name
        if not path.is_file():
            lines.append(f"{path}: missing")
            continue
        old = path.read_text(encoding="utf-8")
        if old != text:
            lines.append(f"{path}: stale ({_diff_summary(old, text)})")
    return lines


def _diff_summary(old: str, new: str) -> str:
    diff = list(difflib.unified_diff(old.splitlines(), new.splitlines(), lineterm="", n=0))
    plus = sum(1 for d in diff if d.startswith("+") and not d.startswith("+++"))
    minus = sum(1 for d in diff if d.startswith("-") and not d.startswith("---"))
    first = next((d for d in diff if d.startswith("@@")), "")
    return f"+{plus} -{minus} lines, first change {first}"


def write(out: Path, files: dict) -> None:
    from gamodel.io import atomic_write
    out.mkdir(parents=True, exist_ok=True)
    for name, text in sorted(files.items()):
        with atomic_write(out / name) as fh:
            fh.write(text)


def _note_stem(files: dict) -> None:
    """Say so when a model's name could not be its file name (``__init__``, ``../x``, quotes)."""
    stems = sorted({Path(n).stem for n in files if re.fullmatch(r"model_[0-9a-f]{12}\.\w+", n)})
    for stem in stems:
        print(f"note: the model's name is not a plain Python identifier (or is a dunder such as "
              f"__init__), so its files are named {stem}.*")


def _build(out: Path, files: dict) -> None:
    from codegen.cbuild import CompileUnavailable, prebuild
    for name in sorted(f for f in files if f.endswith(".c")):
        try:
            print(f"compiled {name} ({prebuild(out / name):.2f} s)")
        except CompileUnavailable as err:
            print(f"warning: {name} not compiled, the Python backend will be used ({err})")


def run(args) -> int:
    """Generate (or with ``--check`` compare); 0 on success, 1 when ``--check`` finds stale files."""
    backends = parse_backends(args.backend)
    require_extra()
    results = jobs(args.models, backends, args.out)
    if args.check:
        problems = [line for folder, files, _ in results for line in stale(folder, files)]
        for line in problems:
            print(line)
        print("generated files are stale: run `gamodel generate`" if problems else "generated files are up to date")
        return 1 if problems else 0
    for folder, files, seconds in results:
        write(folder, files)
        print(f"generated {', '.join(sorted(files))} in {folder} ({seconds:.2f} s)")
        _note_stem(files)
        if args.build:
            _build(folder, files)
    return 0


class _Parser(argparse.ArgumentParser):
    """A usage error is one line and exit status 2, as in the ``gamodel`` CLI (whose parser the
    codegen layer may not import)."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {' '.join(message.split())} (see {self.prog} --help)\n")


def main(argv: list[str] | None = None, prog: str = "python -m codegen") -> int:
    """Parse ``argv`` and run; a user's mistake prints one line and returns 2 (as ``gamodel`` does)."""
    parser = _Parser(prog=prog, description=DESCRIPTION[:1].upper() + DESCRIPTION[1:])
    add_arguments(parser)
    args = parser.parse_args(argv)
    try:
        return run(args)
    except (GamodelError, OSError) as err:
        where = f"{err.filename}: " if getattr(err, "filename", None) else ""
        print(f"{prog}: error: {where}{getattr(err, 'strerror', None) or err}", file=sys.stderr)
        return 2
