"""docs/markerless_benchmark.md's generated sections, from docs/data/bench_markerless.json.

The sections use gamodel.bench.docs' markers (``<!-- bench:NAME -->`` ... ``<!-- /bench -->``)
with the names of :data:`SECTIONS`; this module renders them (its own file list and names, so
the shared renderer's tables stay untouched):

    python -m gamodel.bench.markerless_docs           # rewrite the sections
    python -m gamodel.bench.markerless_docs --check   # exit 1 if the file differs from the JSON
"""

from __future__ import annotations

import argparse
import sys

from gamodel.bench import docs, docs_tables
from gamodel.bench.markerless_targets import target_lines
from gamodel.bench.table import format_markdown

PAGE = docs.DOCS / "markerless_benchmark.md"
REAL_COLUMNS = ["item", "reproj px", "reproj med px", "bone CV %", "complete %",
                "2-cam vs 4 mm", "2-cam complete %", "s", "note"]
TRUTH_COLUMNS = ["section", "item", "RMSE mm", "RMSE legs mm", "RMSE upper mm", "bone CV %", "complete %", "reproj px",
                 "reproj med px", "s", "note"]


def _renamed(rows: list) -> list:
    return [{("method" if k == "item" else "take" if k == "section" else k): v
             for k, v in r.items()} for r in rows]


def _cols(cols: list) -> list:
    return [{"item": "method", "section": "take"}.get(c, c) for c in cols]


def real_table(data) -> str:
    rows = [r for r in data.rows("markerless") if "real" in r["section"]]
    return format_markdown(_renamed(rows), _cols(REAL_COLUMNS))


def truth_table(data) -> str:
    rows = [r for r in data.rows("markerless") if "real" not in r["section"]]
    return format_markdown(_renamed(rows), _cols(TRUTH_COLUMNS))


def targets(data) -> str:
    return "```text\n" + "\n".join(target_lines(data.rows("markerless"))) + "\n```"


SECTIONS = {"markerless.real": real_table, "markerless.truth": truth_table,
            "markerless.targets": targets,
            "markerless.provenance": docs_tables.provenance("markerless")}


def render(text: str, data) -> str:
    """The page with every markerless section rewritten."""
    def one(m):
        name = m.group("name")
        if name not in SECTIONS:
            return m.group(0)
        head = m.group(0)[: m.start("body") - m.start()]
        return head + SECTIONS[name](data).rstrip("\n") + "\n<!-- /bench -->"
    return docs.BLOCK.sub(one, text)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="only report whether the page differs")
    args = ap.parse_args(argv)
    old = PAGE.read_text(encoding="utf-8")
    new = render(old, docs.Data())
    if new != old and not args.check:
        from gamodel.io import atomic_write
        with atomic_write(PAGE) as fh:
            fh.write(new)
    state = "differs from the JSON" if new != old and args.check else \
        "rewritten" if new != old else "up to date"
    print(f"{PAGE.name} {state}", file=sys.stderr)
    return 1 if args.check and new != old else 0


if __name__ == "__main__":
    raise SystemExit(main())
