"""The interactive 3D view of a take in report.html: the estimated markers and rods, the truth
when known (faint), the cameras, a time slider and play/pause; drag to turn, wheel to zoom.

Self-contained and offline: the scene is JSON in the page and the viewer a small canvas script
written here (no library, no CDN), so the page opens anywhere, also without a network.
"""

from __future__ import annotations

import json

import numpy as np

MAX_FRAMES = 900  # frames kept in the page (every k-th beyond): a 30 s take at 30 fps


def scene(data) -> dict:
    """The view's data from a gamodel.evaluation.plots.RunData: millimetres, rounded to 0.1 mm,
    null where not estimated; frames subsampled to at most MAX_FRAMES."""
    step = max(1, -(-data.T // MAX_FRAMES))
    keep = np.arange(0, data.T, step)
    out = {"fps": data.fps / step, "rate": data.fps, "frames": data.frames[keep].tolist(),
           "markers": list(data.marker_names), "est": _mm(data.est, keep),
           "truth": _mm(data.truth, keep), "rods": _rods(data, data.q, keep),
           "truth_rods": _rods(data, data.truth_q, keep), "cameras": _cameras(data.cams)}
    return out


def _mm(X, keep):
    if X is None:
        return None
    Y = np.round(np.asarray(X)[keep] * 1000.0, 1)
    return [[None if not np.isfinite(p).all() else p.tolist() for p in frame] for frame in Y]


def _rods(data, q, keep):
    """Per frame, the rods' end points (S, 2, 3) mm from the generated joints (None: no pose)."""
    if q is None:
        return None
    module, p = data.module, data.params
    ends = np.asarray(module.SEGMENT_ENDS)
    out = []
    for k in keep.tolist():
        if not np.isfinite(q[k]).all():
            out.append(None)
            continue
        J = np.asarray(module.joints(np.asarray(q[k], float), p))
        out.append(np.round(J[ends] * 1000.0, 1).tolist())
    return out


def _cameras(cams):
    """Camera centres and a point 500 mm along each optical axis (mm), with their names."""
    if not cams:
        return []
    return [{"name": c.name, "centre": np.round(c.centre * 1000.0, 1).tolist(),
             "look": np.round((c.centre + 0.5 * c.R[2]) * 1000.0, 1).tolist()} for c in cams]


def report_view(data) -> str:
    """The view for report.html, markers coloured as in the figures."""
    from matplotlib.colors import to_hex

    from gamodel.evaluation.plots.style import marker_colours
    return html(data, [to_hex(c) for c in marker_colours(len(data.marker_names))])


def html(data, colours) -> str:
    """The view's HTML (a canvas, a slider, a play button, the script); ``colours``: one CSS
    colour per marker (the figures' palette)."""
    doc = scene(data)
    doc["colours"] = list(colours)
    text = json.dumps(doc, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")
    return _HTML.replace("__SCENE__", text)


_HTML = """<div class="view3d">
<canvas id="v3d-canvas" width="1000" height="560"></canvas>
<div class="v3d-bar"><button id="v3d-play" type="button">play</button>
<input id="v3d-slider" type="range" min="0" value="0" step="1">
<span id="v3d-time"></span></div>
<p class="note">Drag to turn, wheel to zoom. Coloured: the estimate (rods and markers);
grey: the truth; triangles: the cameras.</p>
</div>
<script>
(function () {
const S = __SCENE__;
const cv = document.getElementById("v3d-canvas"), g = cv.getContext("2d");
const slider = document.getElementById("v3d-slider"), play = document.getElementById("v3d-play");
const label = document.getElementById("v3d-time");
let az = -0.9, el = 0.35, zoom = 1.0, k = 0, timer = null, drag = null;
slider.max = S.frames.length - 1;
const pts = [];  // the view fits the subject; the cameras may lie outside (zoom out)
[S.est, S.truth].forEach(A => A && A.forEach(f => f.forEach(p => p && pts.push(p))));
if (!pts.length) S.cameras.forEach(c => pts.push(c.centre));
const lo = [0, 1, 2].map(i => Math.min(...pts.map(p => p[i])));
const hi = [0, 1, 2].map(i => Math.max(...pts.map(p => p[i])));
const mid = lo.map((v, i) => (v + hi[i]) / 2);
const span = 1.2 * Math.max(...hi.map((v, i) => v - lo[i]), 1500);
function project(p) {
  const x = p[0] - mid[0], y = p[1] - mid[1], z = p[2] - mid[2];
  const ca = Math.cos(az), sa = Math.sin(az), ce = Math.cos(el), se = Math.sin(el);
  const u = ca * x + sa * y, d = -sa * x + ca * y;
  const s = zoom * 0.9 * Math.min(cv.width, cv.height) / span;
  return [cv.width / 2 + s * u, cv.height / 2 - s * (ce * z - se * d), ce * d + se * z];
}
function line(a, b, colour, width) {
  const p = project(a), q = project(b);
  g.strokeStyle = colour; g.lineWidth = width;
  g.beginPath(); g.moveTo(p[0], p[1]); g.lineTo(q[0], q[1]); g.stroke();
}
function dot(a, colour, r) {
  const p = project(a);
  g.fillStyle = colour; g.beginPath(); g.arc(p[0], p[1], r, 0, 2 * Math.PI); g.fill();
}
function floor() {
  const n = 6, z = Math.min(lo[2], 0), h = span / 2;
  for (let i = -n; i <= n; i++) {
    const t = i * h / n;
    line([mid[0] + t, mid[1] - h, z], [mid[0] + t, mid[1] + h, z], "#e4e4e4", 1);
    line([mid[0] - h, mid[1] + t, z], [mid[0] + h, mid[1] + t, z], "#e4e4e4", 1);
  }
}
function cameras() {
  S.cameras.forEach(c => {
    line(c.centre, c.look, "#888", 1.5);
    const p = project(c.centre);
    g.fillStyle = "#555"; g.beginPath();
    g.moveTo(p[0], p[1] - 7); g.lineTo(p[0] - 6, p[1] + 5); g.lineTo(p[0] + 6, p[1] + 5); g.fill();
    g.fillText(c.name, p[0] + 8, p[1]);
  });
}
function pose(rods, markers, grey) {
  (rods || []).forEach(r => line(r[0], r[1], grey ? "#bbb" : "#333", grey ? 2 : 2.5));
  (markers || []).forEach((m, i) => m && dot(m, grey ? "#aaa" : S.colours[i], grey ? 3 : 4.5));
}
function draw() {
  g.clearRect(0, 0, cv.width, cv.height);
  g.font = "12px sans-serif";
  floor(); cameras();
  if (S.truth) pose(S.truth_rods && S.truth_rods[k], S.truth[k], true);
  pose(S.rods && S.rods[k], S.est && S.est[k], false);
  slider.value = k;
  label.textContent = "frame " + S.frames[k] + ", " + (S.frames[k] / S.rate).toFixed(2) + " s";
}
play.onclick = () => {
  if (timer) { clearInterval(timer); timer = null; play.textContent = "play"; return; }
  play.textContent = "pause";
  timer = setInterval(() => { k = (k + 1) % S.frames.length; draw(); }, 1000 / S.fps);
};
slider.oninput = () => { k = +slider.value; draw(); };
cv.onmousedown = e => { drag = [e.clientX, e.clientY, az, el]; };
window.addEventListener("mouseup", () => { drag = null; });
cv.onmousemove = e => {
  if (!drag) return;
  az = drag[2] - (e.clientX - drag[0]) / 150;
  el = Math.max(-1.5, Math.min(1.5, drag[3] + (e.clientY - drag[1]) / 150));
  draw();
};
cv.onwheel = e => { e.preventDefault(); zoom *= e.deltaY < 0 ? 1.1 : 1 / 1.1; draw(); };
draw();
})();
</script>"""
