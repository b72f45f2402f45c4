"""The docs' benchmark figures, rendered from the committed benchmark JSON (docs/data/).

A generated section of a Markdown file is

    <!-- bench:NAME [template] -->
    ...what the renderer writes...
    <!-- /bench -->

NAME is a table or line made from one suite's JSON (``tracking.table``, ``codegen.provenance``,
see GENERATORS) or ``text``: the template, prose with ``{{ expression }}`` placeholders resolved
from the JSON (see Figures), so a figure quoted in prose is the one in the table, never typed.
The JSON is what ``gamodel bench --only SUITE --json docs/data/bench_SUITE.json`` writes.

    python -m gamodel.bench.docs           # rewrite the generated sections
    python -m gamodel.bench.docs --check   # exit 1 naming the files that differ
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
import textwrap
from pathlib import Path

from gamodel.bench import docs_tables
from gamodel.errors import InputError

DOCS = Path(__file__).resolve().parents[2] / "docs"
DATA = DOCS / "data"
FILES = ("benchmarks.md", "realdata.md", "generalisation.md", "models.md")
BLOCK = re.compile(r"<!-- bench:(?P<name>[a-z][\w.]*)(?P<tpl>.*?)-->\n(?P<body>.*?)<!-- /bench -->", re.S)
WIDTH = 100  # the docs' line width
PLACEHOLDER = re.compile(r"\{\{(.*?)\}\}", re.S)
SAFE = {"min": min, "max": max, "len": len, "abs": abs, "round": round, "sum": sum,
        "sorted": sorted, "all": all, "any": any, "set": set, "list": list, "str": str}


class Data:
    """The committed JSON of every suite, read once: ``data(suite)`` is one file's document."""

    def __init__(self, folder: Path = DATA):
        self.folder, self.docs = Path(folder), {}

    def __call__(self, suite: str) -> dict:
        if suite not in self.docs:
            path = self.folder / f"bench_{suite}.json"
            if not path.is_file():
                raise InputError(f"{path} is missing; run gamodel bench --only {suite} --json {path}")
            self.docs[suite] = json.loads(path.read_text(encoding="utf-8"))
        return self.docs[suite]

    def rows(self, suite: str, **where) -> list:
        """The suite's rows whose columns equal ``where`` (``kind=None``: rows without a kind)."""
        return [r for r in self(suite)["rows"] if all(r.get(k) == v for k, v in where.items())]


def fmt(x, spec: str = "") -> str:
    """A figure as the docs print it: the tables' 4 significant digits, or ``format(x, spec)``;
    ``,`` in spec groups thousands; None / NaN as "nan"."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "nan"
    if not spec:
        return docs_tables.cell(x)
    return format(x, spec)


def span(values, spec: str = "") -> str:
    """``lo-hi`` of the values (one figure when they round equal)."""
    vals = [v for v in values if v is not None]
    if not vals:
        return "nan"
    lo, hi = fmt(min(vals), spec), fmt(max(vals), spec)
    return lo if lo == hi else f"{lo}-{hi}"


class Figures:
    """The functions a placeholder may call, on one Data."""

    def __init__(self, data: Data):
        self.data = data

    def row(self, suite: str, **where) -> dict:
        """The one row of ``suite`` matching ``where``."""
        found = self.data.rows(suite, **where)
        if len(found) != 1:
            raise InputError(f"bench_{suite}.json: {len(found)} rows match {where}, expected 1")
        return found[0]

    def val(self, suite: str, column: str, **where):
        return self.row(suite, **where)[column]

    def vals(self, suite: str, column: str, **where) -> list:
        """The column's values over the matching rows that have it."""
        return [r[column] for r in self.data.rows(suite, **where) if r.get(column) is not None]

    def trk(self, motion: str, method: str, column: str):
        """A tracking figure: the row of ``motion`` and ``method``."""
        return self.val("tracking", column, section=motion, item=method)

    def cg(self, section: str, item: str, column: str = "ms"):
        """A codegen figure; section ``single`` / ``batch`` name the H+J speed sections."""
        rows = self.data.rows("codegen")
        names = {"single": "H+J single call",
                 "batch": next((r["section"] for r in rows if r["section"].startswith("H+J batch")), "")}
        return self.val("codegen", column, section=names.get(section, section), item=item)

    def rd(self, trial: str, rig: str, start: str, method: str, column: str):
        """A real-data figure: one trial, rig, start and estimate (start "-" for the oracle)."""
        return self.val("realdata", column, trial=trial, rig=rig, start=start, method=method)

    def ratio(self, trial: str, rig: str, start: str, method: str = "refined"):
        """RMSE@orc of an estimate over the oracle's RMSE (issue 5's target: <= 1.2)."""
        est = self.rd(trial, rig, start, method, "rmse_common")
        orc = self.rd(trial, rig, "-", "oracle", "rmse")
        return None if est is None or orc is None else est / orc

    def cases(self, starts=("own", "given")) -> list:
        """(trial, rig, start) of the real-data result rows started by one of ``starts``."""
        return [(r["trial"], r["rig"], r["start"]) for r in self.data.rows("realdata", kind=None)
                if r["method"] == "refined" and r["start"] in starts]

    def pairs(self) -> list:
        """(trial, rig) of the real-data results, in order."""
        return list(dict.fromkeys((t, g) for t, g, _ in self.cases(("own", "given", "own+refit"))))

    def meta(self, suite: str, key: str):
        return self.data(suite)[key]

    def motions(self) -> list:
        """The tracking suite's motions, in the order of its rows."""
        return list(dict.fromkeys(r["section"] for r in self.data.rows("tracking")))

    def namespace(self) -> dict:
        names = ("row", "val", "vals", "trk", "cg", "rd", "ratio", "cases", "pairs", "meta", "motions")
        return {"__builtins__": SAFE, "fmt": fmt, "span": span, "dur": docs_tables.duration,
                "row_list": self.data.rows,
                **{n: getattr(self, n) for n in names}}


def fill(template: str, figures: Figures) -> str:
    """The template with every ``{{ expression }}`` replaced by its value (str() of it)."""
    env = figures.namespace()

    def one(m):
        try:
            return str(eval(m.group(1).strip(), env))  # noqa: S307 (the repository's own docs)
        except InputError:
            raise
        except Exception as err:
            expr = m.group(1).strip()
            raise InputError(f"placeholder {{{{{expr}}}}}: {type(err).__name__}: {err}") from None
    return PLACEHOLDER.sub(one, template)


def reflow(text: str, width: int = WIDTH) -> str:
    """Paragraphs and ``- `` list items refilled to ``width`` (a filled template's lines are
    the template's, broken wherever a placeholder was)."""
    out = []
    for para in re.split(r"\n\s*\n", text.strip("\n")):
        items = re.split(r"\n(?=- )", para)
        for item in items:
            out.append(textwrap.fill(" ".join(item.split()), width,
                                     subsequent_indent="  " if item.startswith("- ") else "",
                                     break_long_words=False, break_on_hyphens=False))
        out.append("")
    return "\n".join(out[:-1])


def section(name: str, template: str, data: Data) -> str:
    """What the renderer writes between a section's markers (ending in a newline)."""
    if name == "text":
        text = reflow(fill(template, Figures(data)))
    else:
        gen = docs_tables.GENERATORS.get(name)
        if gen is None:
            raise InputError(f"unknown generated section bench:{name} (known: text, "
                             f"{', '.join(sorted(docs_tables.GENERATORS))})")
        text = gen(data)
    return text.rstrip("\n") + "\n"


def render_text(text: str, data: Data) -> str:
    """A Markdown text with every generated section rewritten."""
    def one(m):
        head = m.group(0)[: m.start("body") - m.start()]
        return head + section(m.group("name"), m.group("tpl"), data) + "<!-- /bench -->"
    return BLOCK.sub(one, text)


def outside(text: str) -> str:
    """The text outside the generated sections (what the docs' authors type)."""
    return BLOCK.sub("", text)


def render_files(folder: Path | None = None, data: Data | None = None, check: bool = False) -> list:
    """Rewrite (or with ``check`` only compare) every file of FILES in ``folder`` (default the
    repository's docs/); returns those that differ."""
    folder = Path(folder or DOCS)
    data = data or Data(folder / "data")
    changed = []
    for name in FILES:
        path = folder / name
        old = path.read_text(encoding="utf-8")
        new = render_text(old, data)
        if new != old:
            changed.append(name)
            if not check:
                from gamodel.io import atomic_write
                with atomic_write(path) as fh:
                    fh.write(new)
    return changed


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="only report the files that differ")
    args = ap.parse_args(argv)
    changed = render_files(check=args.check)
    verb = "differ from the JSON" if args.check else "rewritten"
    print(f"{', '.join(changed) or 'no file'} {verb}", file=sys.stderr)
    return 1 if args.check and changed else 0


if __name__ == "__main__":
    try:
        raise SystemExit(main())
    except InputError as err:
        print(f"gamodel.bench.docs: error: {err}", file=sys.stderr)
        raise SystemExit(2) from None
