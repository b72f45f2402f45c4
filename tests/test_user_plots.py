"""Figures readable with many markers: a palette whose colours stay apart for 18-40 markers,
and an error plot of the median and bands over the markers rather than a line per marker."""

import itertools

import numpy as np
import pytest

from gamodel.evaluation.plots import RunData, series
from gamodel.evaluation.plots.style import cielab, marker_colours, plt
from gamodel.runtime.loader import load


def _closest(colours) -> float:
    lab = cielab(np.array(colours))
    return min(np.linalg.norm(a - b) for a, b in itertools.combinations(lab, 2))


@pytest.mark.parametrize("n", [18, 24, 40])
def test_palette_keeps_colours_apart(n):
    colours = marker_colours(n)
    assert len(set(colours)) == n and _closest(colours) > 20
    tab20 = [plt.get_cmap("tab20")(i)[:3] for i in range(20)]
    assert _closest(colours[:18]) > _closest(tab20[:18])  # what it replaced


def test_palette_starts_with_tab10_and_grows_by_appending():
    tab10 = [tuple(plt.get_cmap("tab10")(i)[:3]) for i in range(10)]
    assert marker_colours(10) == tab10 and marker_colours(40)[:18] == marker_colours(18)


def test_error_plot_draws_median_and_bands_whatever_the_marker_count(tmp_path, monkeypatch):
    module = load("two_legs")
    rng = np.random.default_rng(0)
    truth = rng.normal(0.0, 0.3, (50, module.N_MARKER, 3))
    est = truth + rng.normal(0.0, 0.002, truth.shape)
    est[:, 3] += 0.02  # l_toe 20 mm off: the worst marker
    est[10:14] = np.nan  # lost frames
    data = RunData(module, 50.0, np.arange(50), est=est, truth=truth)
    figs = []
    monkeypatch.setattr(series, "save", lambda fig, path: figs.append(fig) or path)
    series.error_over_time(data, tmp_path / "e.png")
    ax = figs[0].axes[0]
    assert len(ax.lines) == 1 and len(ax.collections) == 2  # the median, two bands
    median = ax.lines[0].get_ydata()
    assert np.isnan(median[10:14]).all() and 2.0 < np.nanmedian(median) < 5.0
    assert "worst marker l_toe" in ax.get_title()
    plt.close(figs[0])


def test_error_bands_are_ordered():
    err = np.abs(np.random.default_rng(1).normal(0, 3, (20, 30)))
    b = series.error_bands(err)
    assert (b["q05"] <= b["q25"]).all() and (b["q25"] <= b["median"]).all()
    assert (b["median"] <= b["q75"]).all() and (b["q75"] <= b["q95"]).all()


def test_health_timeline_counts_markers_with_a_detection(monkeypatch, tmp_path):
    module = load("two_legs")
    T, M, N = 40, 3, module.N_MARKER
    assign = np.full((T, M, N), -1)
    assign[:, 0, :5] = 0  # five markers seen by camera 0 in every frame
    est = np.zeros((T, N, 3))
    est[30:] = np.nan  # lost at the end
    data = RunData(module, 20.0, np.arange(T), est=est, assign=assign)
    figs = []
    monkeypatch.setattr(series, "save", lambda fig, path: figs.append(fig) or path)
    series.health_timeline(data, tmp_path / "h.png")
    seen = figs[0].axes[0].lines[0].get_ydata()
    assert len(figs[0].axes) == 1 and (seen[:30] == 5).all() and np.isnan(seen[30:]).all()
    data.nis = np.linspace(1.0, 9.0, T)
    series.health_timeline(data, tmp_path / "h.png")
    assert len(figs[1].axes) == 2 and figs[1].axes[1].get_yscale() == "log"
    for fig in figs:
        plt.close(fig)
