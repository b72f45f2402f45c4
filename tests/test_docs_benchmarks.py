"""docs/benchmarks.md records a full run with its machine, in the columns gamodel bench prints;
its tables and quoted figures are generated from the committed JSON (docs/data/) and nothing
outside the generated sections looks like a measured figure."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from gamodel.bench import docs
from gamodel.errors import InputError

ROOT = Path(__file__).resolve().parents[1]
TEXT = (ROOT / "docs" / "benchmarks.md").read_text()


def test_machine_is_recorded():
    section = TEXT.split("## Machine", 1)[1].split("\n## ", 1)[0]
    for what in ("CPU", "Python / numpy", "C compiler"):
        assert f"| {what} |" in section


def test_tracking_table_has_the_command_columns():
    from gamodel.commands.bench import TRACK_COLUMNS
    from gamodel.bench.tracking import METHODS, MOTIONS
    header = next(ln for ln in TEXT.splitlines() if ln.startswith("| motion | method |"))
    assert [c.strip() for c in header.strip("|").split("|")][2:] == [c[0] for c in TRACK_COLUMNS]
    for motion in MOTIONS:
        for method in METHODS:
            assert re.search(rf"^\| {motion} \| {re.escape(method[0])} \| \d", TEXT, flags=re.M), (motion, method[0])


def test_codegen_table_present():
    assert "| H+J single call | ours C (cffi) |" in TEXT and "| op count | ours |" in TEXT


@pytest.mark.parametrize("name", docs.FILES)
def test_generated_sections_are_what_the_json_gives(name):
    text = (ROOT / "docs" / name).read_text()
    assert docs.BLOCK.search(text), f"docs/{name} has no generated section"
    assert docs.render_text(text, docs.Data(ROOT / "docs" / "data")) == text, (
        f"docs/{name} differs from docs/data/*.json: run gamodel bench --docs")


MEASURED = re.compile(r"(?<![\w.,])(\d(?:[\d,]*\d)?(?:\.\d+)?)(?:\s?(?:CPU |cpu )?(?:mm|us|µs|ms|fps|frames/s|MiB|GiB|%)"
                      r"(?![\w/])|x(?!\w))")
TARGET = re.compile(r"[<>]=?\s*$")    # "<= 5 mm": a target, not a measurement
RATE = re.compile(r"\bat\s*$")        # "at 60 fps": a recording's frame rate


def measured_figures(text: str) -> list:
    """Numbers outside the generated sections, code spans and code blocks that look measured."""
    text = re.sub(r"```.*?```", "", docs.outside(text), flags=re.S)
    text = re.sub(r"`[^`]*`", "", text)
    return [m.group(0) for m in MEASURED.finditer(text) if not TARGET.search(text[:m.start()])
            and not (m.group(0).endswith(" fps") and RATE.search(text[:m.start()]))]


def test_no_typed_figures_outside_the_generated_sections():
    assert measured_figures(TEXT) == []


def test_the_figure_check_sees_typed_figures():
    typed = "the EKF runs at 1,435 CPU frames/s, 2.75 mm, 5.25 us, 2.9x; at 60 fps, <= 5 mm, 48 x 17"
    assert measured_figures(typed) == ["1,435 CPU frames/s", "2.75 mm", "5.25 us", "2.9x"]


def _data(tmp_path, rows):
    import json
    (tmp_path / "bench_tracking.json").write_text(json.dumps({"rows": rows}))
    return docs.Data(tmp_path)


def test_placeholders_are_resolved_from_the_rows(tmp_path):
    data = _data(tmp_path, [{"section": "walking", "item": "EKF", "RMSE mm": 2.748},
                            {"section": "golf", "item": "EKF", "RMSE mm": 3.2}])
    text = ("<!-- bench:text\nRMSE {{ span([trk(m, 'EKF', 'RMSE mm') for m in motions()], '.1f') }} mm\n"
            "-->\nstale 1.0 mm\n<!-- /bench -->\n")
    assert docs.render_text(text, data).splitlines()[3] == "RMSE 2.7-3.2 mm"


def test_bad_sections_are_one_line_errors(tmp_path):
    data = _data(tmp_path, [{"section": "walking", "item": "EKF"}])
    with pytest.raises(InputError, match="unknown generated section bench:nope"):
        docs.render_text("<!-- bench:nope -->\n<!-- /bench -->", data)
    with pytest.raises(InputError, match="0 rows match"):
        docs.render_text("<!-- bench:text {{ trk('golf', 'EKF', 'x') }} -->\n<!-- /bench -->", data)
    with pytest.raises(InputError, match="bench_codegen.json is missing"):
        docs.render_text("<!-- bench:codegen.table -->\n<!-- /bench -->", data)
