"""report.html: escaped, self-contained, ordered headline, deterministic, bad figures refused."""

from __future__ import annotations

import base64

import pytest

from gamodel.errors import InputError
from gamodel.evaluation.report import format_value, render, write_report

PNG = base64.b64decode("iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8BQDwAEhQGAhKmMIQAAAABJRU5ErkJggg==")


def test_render_escapes_and_embeds(tmp_path):
    fig = tmp_path / "a.png"
    fig.write_bytes(PNG)
    page = render("<script>x</script>", {"model": "two<legs"}, {"rmse_mm": 2.3, "other": 2.345678},
                  [(fig, "caption & more")], notes=["a < b"], headline={"z first": "1", "a second": "2"})
    assert "<script>" not in page and "&lt;script&gt;" in page and "two&lt;legs" in page
    assert "caption &amp; more" in page and "a &lt; b" in page
    assert page.count("data:image/png;base64,") == 1 and base64.b64encode(PNG).decode() in page
    # one metrics table: the headline rows in order, then only what they do not show
    assert page.index("z first") < page.index("a second") < page.index("other")
    assert ">2.346<" in page and "rmse_mm" not in page and page.count("<table>") == 2


def test_write_report_deterministic_and_refuses_missing_figure(tmp_path):
    a, b = tmp_path / "a.html", tmp_path / "b.html"
    doc = {"b": [1, 2.5, None], "a": {"x": True, "y": float("nan")}}
    write_report(a, "t", doc, doc)
    write_report(b, "t", dict(reversed(doc.items())), doc)
    assert a.read_bytes() == b.read_bytes()
    with pytest.raises(InputError, match="figure not found"):
        write_report(tmp_path / "c.html", "t", {}, {}, [(tmp_path / "missing.png", "x")])
    assert not (tmp_path / "c.html").exists()


@pytest.mark.parametrize("value, text", [(None, "-"), (True, "true"), (3, "3"), (0.000123456, "0.0001235"),
                                         (float("inf"), "-"), (list(range(14)), "[0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, ...]"),
                                         ({"b": 1, "a": 2.0}, "a: 2; b: 1")])
def test_format_value(value, text):
    assert format_value(value) == text


def test_settings_table_in_millimetres():
    """The configuration keeps metres; the page shows millimetres (and a unit on each number)."""
    import re
    from dataclasses import asdict

    from gamodel.evaluation.report import settings_table
    from gamodel.track.config import TrackerConfig
    cfg = asdict(TrackerConfig())
    page = settings_table({"fps": 100.0, "marker_diameter": 14.0, "tracker": cfg})
    cells = dict(re.findall(r"<tr><th>([^<]+)</th><td[^>]*>([^<]+)</td></tr>", page))
    assert cells["tracker.occlusion.marker_radius"] == "7 mm"
    assert cells["tracker.startup.init.abs_tol"] == "20 mm"
    assert cells["tracker.startup.init.fit3d_rms"] == "20 mm"
    assert cells["tracker.refit.prior_sigma"] == "20 mm"
    assert cells["tracker.startup.init.epipolar_px"] == "3 px"
    assert cells["fps"] == "100 frames/s" and cells["marker_diameter"] == "14 mm"
    assert cells["tracker.filter.sd0"].startswith("origin 10 mm, angles 0.02 rad")
    assert all(not k.endswith(("radius", "_tol", "rms", "sigma")) or "mm" in v or "%" in v
               or "rad" in v for k, v in cells.items()), cells
