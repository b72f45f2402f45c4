"""``report.html``: one self-contained page of a run: the interactive 3D view
(gamodel.evaluation.viewer), the figures embedded as base64 PNG, the metrics (one table,
millimetres) and the settings (folded). Deterministic apart from the figures' bytes (sorted keys, no
timestamps, no external resources); no horizontal scroll at 1,400 px (long values wrap)."""

from __future__ import annotations

import base64
import html
import math
from pathlib import Path
from string import Template

from gamodel.errors import InputError

_PAGE = Template("""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>$title</title>
<style>
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 1360px; padding: 0 1em;
       color: #222; }
h1 { font-size: 1.5em; } h2 { font-size: 1.15em; margin-top: 1.6em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 0.92em; max-width: 100%; }
td, th { border: 1px solid #ddd; padding: 0.25em 0.7em; text-align: left; vertical-align: top;
         overflow-wrap: anywhere; }
canvas { max-width: 100%; border: 1px solid #eee; } .v3d-bar input { width: 60%; }
summary { cursor: pointer; font-weight: 600; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
figure { margin: 1em 0; } figcaption { font-weight: 600; margin-bottom: 0.3em; }
img { max-width: 100%; border: 1px solid #eee; }
.note { color: #555; }
</style>
</head>
<body>
<h1>$title</h1>
$notes
$view
<h2>Figures</h2>
$figures
<h2>Metrics</h2>
$metrics
<h2>Settings</h2>
<details><summary>every setting of the run</summary>
$settings
</details>
</body>
</html>
""")


def format_value(value) -> str:
    """Short text of a setting or metric: 4 significant digits, lists shortened."""
    if isinstance(value, bool) or value is None:
        return "-" if value is None else str(value).lower()
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return "-" if not math.isfinite(value) else f"{value:.4g}"
    if isinstance(value, (list, tuple)):
        items = [format_value(v) for v in value[:12]]
        return "[" + ", ".join(items) + (", ..." if len(value) > 12 else "") + "]"
    if isinstance(value, dict):
        return "; ".join(f"{k}: {format_value(v)}" for k, v in sorted(value.items()))
    return str(value)


def _flatten(doc: dict, prefix: str = "", ordered: bool = False) -> list:
    rows = []
    for key in (doc if ordered else sorted(doc)):
        value = doc[key]
        name = f"{prefix}{key}"
        if isinstance(value, dict) and value and all(not isinstance(v, dict) for v in value.values()) \
                and len(value) > 6:
            rows += _flatten(value, name + ".")
        elif isinstance(value, dict) and any(isinstance(v, dict) for v in value.values()):
            rows += _flatten(value, name + ".")
        else:
            rows.append((name, value))
    return rows


# Settings kept in metres by the configuration (gamodel.track.config), shown in millimetres as
# the rest of the page; by the key's last part, the same meaning wherever it sits.
_METRES = {"marker_radius", "abs_tol", "fit3d_rms", "noise_floor", "pose_scale", "prior_sigma",
           "soft_tissue_sd"}
_UNITS = {"origin_accel": (1.0, "m/s^2"), "soft_tissue_tau": (1.0, "s"),
          "fps": (1.0, "frames/s"), "marker_diameter": (1.0, "mm"), "soft_tissue": (1.0, "mm"),
          "length_tol": (100.0, "%"), "fixed_tol": (100.0, "%"), "length_prior": (100.0, "%"),
          "pose_sigma": (1.0, "rad"), "refit_span": (1.0, "frames"), "span": (1.0, "frames"),
          "window": (1.0, "frames"), "retry_frames": (1.0, "frames")}


def _setting_unit(name: str):
    """(scale, unit) of a flattened settings key, or None when it has no unit."""
    last = name.rsplit(".", 1)[-1]
    if last in _METRES:
        return 1000.0, "mm"
    if last.endswith("_px"):
        return 1.0, "px"
    return _UNITS.get(last)


def _leaves(doc: dict, prefix: str = "") -> list:
    """(dotted key, value) of every non-dict value, keys sorted."""
    out = []
    for key in sorted(doc):
        name, value = f"{prefix}{key}", doc[key]
        out += _leaves(value, name + ".") if isinstance(value, dict) and value else [(name, value)]
    return out


def settings_table(settings: dict) -> str:
    """The settings as :func:`table`, lengths in millimetres (the configuration keeps metres)
    and every number with a unit named."""
    rows, units = {}, {}
    for name, value in _leaves(settings):
        unit = _setting_unit(name)
        number = isinstance(value, (int, float)) and not isinstance(value, bool)
        if unit and number:
            rows[name], units[name] = value * unit[0], unit[1]
        elif name.endswith(".sd0") and isinstance(value, (list, tuple)) and len(value) == 4:
            rows[name] = "origin {:g} mm, angles {:g} rad, origin velocity {:g} mm/s, angular " \
                         "velocities {:g} rad/s".format(1e3 * value[0], value[1], 1e3 * value[2],
                                                        value[3])
        else:
            rows[name] = value
    return table(rows, units, ordered=True)


def table(doc: dict, units: dict | None = None, ordered: bool = False) -> str:
    """Two-column HTML table of a (nested) dict, keys sorted (or in their order when
    ``ordered``); ``units`` name -> suffix."""
    if not doc:
        return '<p class="note">(none)</p>'
    units = units or {}
    cells = []
    for name, value in _flatten(doc, ordered=ordered):
        unit = units.get(name, "")
        cls = ' class="num"' if isinstance(value, (int, float)) and not isinstance(value, bool) else ""
        text = format_value(value) + (f" {unit}" if unit and value is not None else "")
        cells.append(f"<tr><th>{html.escape(name)}</th><td{cls}>{html.escape(text)}</td></tr>")
    return "<table>\n" + "\n".join(cells) + "\n</table>"


def headline(metrics: dict) -> dict:
    """The main metrics with readable names and units (gamodel.evaluation.evaluate's table rows)."""
    from gamodel.evaluation.evaluate import ROWS
    out = {}
    for label, key, unit, digits in ROWS:
        v = metrics.get(key)
        if v is None:
            out[label] = "-"
        elif unit == "%":
            out[label] = f"{100 * v:.{digits}f} %"
        else:
            out[label] = f"{v:.{digits}f}" + (f" {unit}" if unit else "")
    return out


def _figure(path: Path, caption: str) -> str:
    data = base64.b64encode(path.read_bytes()).decode("ascii")
    return (f'<figure><figcaption>{html.escape(caption)}</figcaption>'
            f'<img alt="{html.escape(path.name)}" src="data:image/png;base64,{data}"></figure>')


def metrics_table(metrics: dict, headline=None) -> str:
    """One table: the headline rows (label -> text, in order), then the metrics they do not
    show (each number once, in the unit of its name)."""
    from gamodel.evaluation.evaluate import ROWS
    if not headline:
        return table(metrics)
    shown = {key for _, key, _, _ in ROWS}
    rest = {k: v for k, v in metrics.items() if k not in shown}
    rows = {**headline, **{k: format_value(v) for k, v in sorted(rest.items())}}
    return table(rows, ordered=True)


def render(title: str, settings: dict, metrics: dict, figures=(), notes=(), headline=None,
           view: str = "") -> str:
    """The page as text. figures: (path, caption) pairs of PNG files; notes: lines of text;
    headline: the main metrics (label -> text, shown first, in order), e.g. :func:`headline`;
    view: the interactive 3D view's HTML (gamodel.evaluation.viewer.html), or none."""
    figs = []
    for path, caption in figures:
        path = Path(path)
        if not path.is_file():
            raise InputError("figure not found", file=str(path))
        figs.append(_figure(path, caption))
    note = "\n".join(f'<p class="note">{html.escape(n)}</p>' for n in notes)
    view = f"<h2>The take in 3D</h2>\n{view}" if view else ""
    return _PAGE.substitute(title=html.escape(title), notes=note,
                            metrics=metrics_table(metrics, headline), view=view,
                            settings=settings_table(settings), figures="\n".join(figs) or "<p>(none)</p>")


def write_report(path, title: str, settings: dict, metrics: dict, figures=(), notes=(),
                 headline=None, view: str = "") -> Path:
    """Write report.html atomically (see :func:`render`); returns the path."""
    from gamodel import io
    text = render(title, settings, metrics, figures, notes, headline, view)
    with io.atomic_write(path) as fh:
        fh.write(text)
    return Path(path)
