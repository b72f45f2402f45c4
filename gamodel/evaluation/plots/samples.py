"""The paper's Fig. 5b: histograms of the particle filter's samples of one limb's parameters
at one frame (weighted by the particle weights), with the truth and the estimate marked."""

from __future__ import annotations

import numpy as np

from gamodel.errors import InputError
from gamodel.evaluation.plots.style import TRUTH_COLOUR, marker_colours, need, pick_frame, plt, save


def _segment_of_state(module) -> list:
    """Segment index owning each state (-1 for the origin): the longest segment-name prefix."""
    names = [s["name"] for s in module.SEGMENTS]
    out = []
    for state in module.STATE_NAMES:
        hits = [i for i, n in enumerate(names) if state.startswith(n + "_")]
        out.append(max(hits, key=lambda i: len(names[i])) if hits else -1)
    return out


def limbs(module) -> dict:
    """Limb name (a segment attached to the origin) -> indices of its segments, in order."""
    segs = module.SEGMENTS
    root = {}
    for i, s in enumerate(segs):
        parent = next((j for j, t in enumerate(segs) if t["name"] == s["parent"]), None)
        root[i] = i if parent is None else root[parent]
    return {segs[r]["name"]: [i for i in range(len(segs)) if root[i] == r] for r in sorted(set(root.values()))}


def limb_states(module, limb: str | None) -> tuple[str, list]:
    """(limb name, state indices of its joint angles); default: the first limb with angles."""
    table = limbs(module)
    owner = _segment_of_state(module)
    states = {name: [j for j, s in enumerate(owner) if s in segs] for name, segs in table.items()}
    if limb is None:
        limb = next((n for n, idx in states.items() if idx), None)
    if limb not in states or not states[limb]:
        raise InputError(f"must be one of {', '.join(n for n, i in states.items() if i)} (got {limb!r})",
                         key="--limb")
    return limb, states[limb]


def pf_histograms(data, path, limb: str | None = None, frame: int | None = None, bins: int = 30):
    """Weighted histograms of one limb's joint angles (degrees) over the particles of one
    frame (default: the middle frame), truth (when known) and weighted mean marked."""
    need(data.samples, "particle-filter samples", "a --filter pf run that kept them")
    if not data.samples:
        raise InputError("the run kept no particle-filter samples")
    limb, idx = limb_states(data.module, limb)
    k = len(data.samples) // 2 if frame is None else pick_frame(data, frame)
    if k >= len(data.samples):
        raise InputError(f"must be < {len(data.samples)}, the frames with samples (got {k})", key="--frame")
    X, w = (np.asarray(a, float) for a in data.samples[k])
    w = w / w.sum()
    cols = min(4, len(idx))
    rows = -(-len(idx) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.7 * rows + 0.6), squeeze=False)
    colour = marker_colours(len(limbs(data.module)))[list(limbs(data.module)).index(limb)]
    for ax, j in zip(axes.ravel(), idx):
        _one(ax, data, X[:, j], w, j, k, bins, colour)
    for ax in axes.ravel()[len(idx):]:
        ax.set_visible(False)
    axes[0, 0].legend(loc="upper left", fontsize=7, frameon=False)
    segs = ", ".join(data.module.SEGMENTS[i]["name"] for i in limbs(data.module)[limb])
    fig.suptitle(f"particle filter, limb {limb} ({segs}): {len(w)} samples at frame {k} (t = {k / data.fps:.2f} s), "
                 f"effective sample size {1.0 / np.sum(w**2):.0f}")
    fig.tight_layout()
    return save(fig, path)


def _one(ax, data, x, w, j, k, bins, colour) -> None:
    deg = np.degrees(x)
    ax.hist(deg, bins=bins, weights=w, color=colour, alpha=0.75, edgecolor="white", lw=0.4)
    ax.axvline(np.degrees(np.sum(w * x)), color="k", lw=1.5, label="weighted mean")
    if data.truth_q is not None and np.isfinite(data.truth_q[k, j]):
        ax.axvline(np.degrees(data.truth_q[k, j]), color=TRUTH_COLOUR, lw=1.5, ls="--", label="truth")
    ax.set_title(data.module.STATE_NAMES[j])
    ax.set_xlabel("angle (deg)")
    ax.set_ylabel("weight")
