"""report.html's interactive 3D view, checked in a real headless browser (skipped where none
is installed: apt's chromium-headless-shell or chromium): the script runs offline (the DOM
after it has the slider's range and the time label), and a screenshot of the page shows the
markers in their colours; the page references nothing outside itself."""

import re
import shutil
import subprocess

import numpy as np
import pytest
from test_cli_track import simulate_walk

import gamodel
from gamodel.evaluation import plots, report, viewer

BROWSERS = ("chromium-headless-shell", "chromium", "chromium-browser", "google-chrome")


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    """report.html of a tracked 1 s take: the 3D view, the figures, every setting."""
    take = simulate_walk(tmp_path_factory, "1")
    run = gamodel.track(take / "detections.csv", take / "calib.toml", fps=60, refit_span=0,
                        init_state=take / "truth_state.csv")
    t = run.take
    data = plots.from_memory(t.module, t.fps, t.result, None, None, t.report, t.tracker.pm)
    data.cams, data.detections = t.cams, t.det
    figs = [(p, plots.figure_title(p.name)) for p in plots.plot_run(data, take.parent)]
    path = take.parent / "report.html"
    report.write_report(path, "view", t.report["settings"], {"rmse_mm": 1.0}, figs,
                        headline=report.headline({"rmse_mm": 1.0}), view=viewer.report_view(data))
    return path


def _browser():
    found = next((shutil.which(b) for b in BROWSERS if shutil.which(b)), None)
    if found is None:
        pytest.skip("no headless browser (apt-get install chromium-headless-shell)")
    return [found, "--headless", "--no-sandbox", "--disable-gpu", "--virtual-time-budget=3000"]


def test_the_page_is_self_contained(page):
    text = page.read_text()
    assert not re.search(r"""(src|href)=["']?(https?:)?//""", text)
    assert "const S = {" in text and '"cameras":[{' in text


def test_the_script_runs_in_a_browser(page):
    dom = subprocess.run(_browser() + ["--dump-dom", page.as_uri()], capture_output=True,
                         text=True, timeout=120).stdout
    assert re.search(r'<span id="v3d-time">frame 0, 0\.00 s</span>', dom), dom[-2000:]
    assert 'max="59"' in dom  # the slider spans the 60 frames


def test_no_horizontal_scroll_at_1400_px(page, tmp_path):
    probe = tmp_path / "probe.html"  # the page, plus a line that writes its scroll width
    probe.write_text(page.read_text().replace("</body>", "<script>document.body.dataset.sw = "
                                              "document.documentElement.scrollWidth;</script></body>"))
    dom = subprocess.run(_browser() + ["--window-size=1400,900", "--dump-dom", probe.as_uri()],
                         capture_output=True, text=True, timeout=120).stdout
    width = int(re.search(r'data-sw="(\d+)"', dom).group(1))
    assert width <= 1400, width


def test_a_screenshot_shows_the_markers_in_colour(page, tmp_path):
    from PIL import Image
    shot = tmp_path / "shot.png"
    subprocess.run(_browser() + ["--window-size=1200,900", f"--screenshot={shot}", page.as_uri()],
                   capture_output=True, timeout=120, check=True)
    img = np.asarray(Image.open(shot).convert("RGB")).astype(int)
    assert img.shape[:2] == (900, 1200)
    assert (img.sum(axis=2) < 700).mean() > 0.005  # not blank: ink beyond the white page
    blue = np.array([0x1F, 0x77, 0xB4])  # the first marker's colour (tab10)
    assert (np.abs(img - blue).sum(axis=2) < 40).sum() > 20
