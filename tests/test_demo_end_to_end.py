"""gamodel demo on a shortened take writes every promised file, atomically; report.html is
self-contained and deterministic apart from the figures."""

from __future__ import annotations

import json
import re

import pytest

from gamodel.cli import main

PROMISED = {"calib.toml", "detections.csv", "truth.csv", "truth_state.csv", "truth_assoc.csv",
            "case.json", "markers.csv", "markers_refined.csv", "state.csv", "associations.csv",
            "report.json",
            "metrics.json", "report.html", "figures"}
FIGURES = {"stick_figure.png", "markers_xyz.png", "error.png", "coverage.png",
           "detection_probability.png", "camera_cam_1.png", "camera_cam_2.png", "camera_cam_3.png",
           "health.png"}


@pytest.fixture(scope="module")
def demo(tmp_path_factory):
    out = tmp_path_factory.mktemp("demo") / "demo_out"
    assert main(["demo", "--duration", "1", "--out", str(out), "--quiet"]) == 0
    return out


def test_demo_writes_every_file(demo):
    assert {p.name for p in demo.iterdir()} == PROMISED
    assert {p.name for p in (demo / "figures").iterdir()} == FIGURES
    metrics = json.loads((demo / "metrics.json").read_text())
    assert metrics["frames"] == 60
    assert metrics["rmse_mm"] < 20 and metrics["association_accuracy"] > 0.95
    report = json.loads((demo / "report.json").read_text())
    assert report["settings"]["motion"] == "walking" and report["settings"]["filter"] == "ekf"


def test_report_html_is_self_contained(demo):
    html = (demo / "report.html").read_text()
    assert html.count("data:image/png;base64,") == len(FIGURES)
    assert not re.search(r'src="(?!data:)', html) and "http" not in html.replace("http-equiv", "")
    assert "marker RMSE" in html and "association accuracy" in html and "walking" in html


def test_report_deterministic_apart_from_figures(demo, tmp_path):
    out = tmp_path / "again"
    assert main(["demo", "--duration", "1", "--out", str(out), "--quiet"]) == 0
    strip = lambda p: re.sub(r"base64,[A-Za-z0-9+/=]+", "", (p / "report.html").read_text())
    a, b = strip(demo), strip(out)
    a = re.sub(r"\d+ frames/s|frames per second</th><td>[^<]*|fps</th><td[^>]*>[^<]*|timings[^<]*</th><td[^>]*>[^<]*", "", a)
    b = re.sub(r"\d+ frames/s|frames per second</th><td>[^<]*|fps</th><td[^>]*>[^<]*|timings[^<]*</th><td[^>]*>[^<]*", "", b)
    assert a == b
    for name in ("markers.csv", "associations.csv", "truth.csv"):
        assert (demo / name).read_bytes() == (out / name).read_bytes()


def test_demo_refuses_to_overwrite_and_keeps_old_run(demo, capsys):
    before = (demo / "markers.csv").read_bytes()
    assert main(["demo", "--duration", "1", "--out", str(demo)]) == 2
    assert "--overwrite" in capsys.readouterr().err
    assert (demo / "markers.csv").read_bytes() == before


@pytest.mark.parametrize("argv, key", [(["--duration", "0"], "--duration"),
                                       (["--cameras", "0"], "--cameras"),
                                       (["--particles", "3"], "--particles")])
def test_demo_bad_arguments(tmp_path, capsys, argv, key):
    out = tmp_path / "x"
    assert main(["demo", "--out", str(out), *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert key in err and len(err.splitlines()) == 1
    assert not out.exists()
