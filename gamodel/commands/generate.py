"""``gamodel generate``: emit generated/<model>.py (+ .c) from model YAMLs, or check they are current.

The only runtime module allowed to import codegen (and through it symengine and jinja2).
"""

from __future__ import annotations

import difflib
import time
from pathlib import Path

from gamodel.errors import InputError
from gamodel.runtime.loader import STANDARD_MODELS

BACKENDS = ("python", "c")


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("generate", help="generate model code (Python and C) from model YAML",
                              description=__doc__.splitlines()[0])
    p.add_argument("models", nargs="*", metavar="MODEL",
                   help="model YAML files or standard model names (default: every standard model)")
    p.add_argument("--out", type=Path, default=None, help="output folder (default: the generated/ package)")
    p.add_argument("--backend", default="python,c", help="comma-separated subset of python,c (default: both)")
    p.add_argument("--build", action="store_true",
                   help="also compile the C backend into the cache now (default: on first use)")
    p.add_argument("--check", action="store_true",
                   help="do not write; exit 1 with a diff summary if any file in --out is stale")
    p.set_defaults(run=run)


def default_out() -> Path:
    import generated
    return Path(generated.__file__).resolve().parent


def parse_backends(text: str) -> tuple[str, ...]:
    names = tuple(x.strip() for x in text.split(",") if x.strip())
    bad = [x for x in names if x not in BACKENDS]
    if bad or not names:
        raise InputError(f"must be a comma-separated subset of {','.join(BACKENDS)} (got {text!r})",
                         key="--backend")
    return names


def render(source, backends) -> tuple[dict, float]:
    """{file name: text} for one model (YAML path or standard name), and the seconds it took."""
    from codegen import emit
    from gamodel.kinematics.parse import load_model
    start = time.perf_counter()
    model = load_model(source)
    files = emit.emit(model, backends=backends)
    return files, time.perf_counter() - start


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
            diff = list(difflib.unified_diff(old.splitlines(), text.splitlines(), lineterm="", n=0))
            plus = sum(1 for d in diff if d.startswith("+") and not d.startswith("+++"))
            minus = sum(1 for d in diff if d.startswith("-") and not d.startswith("---"))
            first = next((d for d in diff if d.startswith("@@")), "")
            lines.append(f"{path}: stale (+{plus} -{minus} lines, first change {first})")
    return lines


def write(out: Path, files: dict) -> None:
    from gamodel.io import atomic_write
    out.mkdir(parents=True, exist_ok=True)
    for name, text in sorted(files.items()):
        with atomic_write(out / name) as fh:
            fh.write(text)


def _build(out: Path, files: dict) -> None:
    from codegen.cbuild import CompileUnavailable, prebuild
    for name in sorted(f for f in files if f.endswith(".c")):
        try:
            print(f"compiled {name} ({prebuild(out / name):.2f} s)")
        except CompileUnavailable as err:
            print(f"warning: {name} not compiled, the Python backend will be used ({err})")


def run(args) -> int:
    backends = parse_backends(args.backend)
    out = args.out or default_out()
    problems = []
    for source in args.models or STANDARD_MODELS:
        files, seconds = render(source, backends)
        if args.check:
            problems += stale(out, files)
            continue
        write(out, files)
        print(f"generated {', '.join(sorted(files))} in {out} ({seconds:.2f} s)")
        if args.build:
            _build(out, files)
    if args.check:
        for line in problems:
            print(line)
        print("generated files are stale: run `gamodel generate`" if problems else "generated files are up to date")
        return 1 if problems else 0
    return 0
