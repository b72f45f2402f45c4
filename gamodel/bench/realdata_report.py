"""Reporting of the real-data benchmark (gamodel.bench.realdata): the text table, and plots of a
run (tracked vs real trajectories, per-frame marker error) as small PNGs for docs/realdata.md."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def plot_run(run, module, out_dir, markers=("LKNE", "LANK", "RTOE"), seconds: float = 3.0):
    """Two small PNGs in out_dir: tracked vs real trajectories (z and x of ``markers`` over the
    first ``seconds``) and the per-frame marker error (median and max over markers) of the run."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    case, T = run.case, int(seconds * run.case.fps)
    t = np.arange(case.n_frames) / case.fps
    fig, axes = plt.subplots(2, 1, figsize=(7.0, 4.6), sharex=True, dpi=90)
    for k, name in enumerate(markers):
        i = list(module.MARKER_NAMES).index(name)
        for ax, c in zip(axes, (2, 0)):
            ax.plot(t[:T], case.markers_true[:T, i, c], color=f"C{k}", lw=2.2, alpha=0.45,
                    label=f"{name} real" if c == 2 else None)
            ax.plot(t[:T], run.estimates["track"][:T, i, c], color=f"C{k}", lw=0.9, ls="--",
                    label=f"{name} model" if c == 2 else None)
            if "refined" in run.estimates:
                ax.plot(t[:T], run.estimates["refined"][:T, i, c], color=f"C{k}", lw=0.8,
                        label=f"{name} refined" if c == 2 else None)
    axes[0].set_ylabel("z (m)"), axes[1].set_ylabel("x (m)"), axes[1].set_xlabel("time (s)")
    axes[0].legend(ncol=3, fontsize=7, loc="upper right")
    axes[0].set_title(f"{run.trial.name}, {run.rig}: tracked (model dashed, refined thin) vs "
                      "real (thick)", fontsize=9)
    fig.tight_layout()
    fig.savefig(out_dir / f"realdata_{run.trial.name}_{run.rig}_traj.png")
    plt.close(fig)
    _plot_error(run, t, out_dir, plt)


def _plot_error(run, t, out_dir: Path, plt) -> None:
    fig, ax = plt.subplots(figsize=(7.0, 2.4), dpi=90)
    for k, (method, E) in enumerate(run.estimates.items()):
        d = np.linalg.norm(E - run.case.markers_true, axis=2) * 1e3
        with np.errstate(all="ignore"):
            ax.plot(t, np.nanmedian(d, axis=1), color=f"C{k}", lw=1.0, label=f"{method} median")
            ax.plot(t, np.nanmax(d, axis=1), color=f"C{k}", lw=0.6, alpha=0.5, ls=":")
    ax.set_yscale("log"), ax.set_ylabel("error (mm)"), ax.set_xlabel("time (s)")
    ax.legend(fontsize=7, ncol=3, loc="upper right")
    ax.set_title(f"{run.trial.name}, {run.rig}: per-frame marker error (dotted: max)", fontsize=9)
    fig.tight_layout()
    fig.savefig(out_dir / f"realdata_{run.trial.name}_{run.rig}_error.png")
    plt.close(fig)


COLUMNS = (("trial", "{:<20}"), ("rig", "{:<9}"), ("start", "{:<9}"), ("method", "{:<10}"), ("rmse", "{:>7.2f}"),
           ("rmse_common", "{:>10.2f}"), ("median", "{:>7.2f}"), ("p95", "{:>7.2f}"),
           ("coverage", "{:>8.4f}"), ("assoc", "{:>7}"), ("swaps", "{:>6}"), ("sustained", "{:>10}"),
           ("lost", "{:>5}"), ("fps", "{:>5}"))
HEADER = ("trial", "rig", "start", "method", "RMSE", "RMSE@orc", "median", "p95", "coverage", "assoc", "swaps",
          "sust.swap", "lost", "fps")


def format_table(rows: list[dict]) -> str:
    """One text table (mm; coverage as a fraction of the real markers present)."""
    widths = [len(fmt.format(rows[0][k])) if rows else 8 for k, fmt in COLUMNS]
    head = " ".join(h.rjust(w) if i > 3 else h.ljust(w) for i, (h, w) in enumerate(zip(HEADER, widths)))
    lines = [head, "-" * len(head)]
    for r in rows:
        lines.append(" ".join(fmt.format(r[k]) for k, fmt in COLUMNS))
    return "\n".join(lines)


def format_targets(rows: list[dict], estimate: str = "refined") -> str:
    """A Markdown table, one line per trial, rig and start: ``estimate``'s RMSE@orc over the
    oracle's RMSE, its coverage (the oracle's), sustained swaps."""
    oracle = {(r["trial"], r["rig"]): r for r in rows if r["method"] == "oracle"}
    lines = ["| trial / rig | start | RMSE ratio | coverage (oracle) | sustained swaps |",
             "|---|---|---|---|---|"]
    for r in rows:
        o = oracle.get((r["trial"], r["rig"]))
        if r["method"] != estimate or o is None:
            continue
        lines.append(f"| {r['trial']} / {r['rig']} | {r['start']} | "
                     f"{r['rmse_common'] / o['rmse']:.2f} | {r['coverage']:.3f} "
                     f"({o['coverage']:.3f}) | {r['sustained']} |")
    return "\n".join(lines)


def run_note(run) -> str:
    """One line on a run (gamodel.bench.realdata.Run): its case, start, placement, refit."""
    c = run.case.counts
    text = (f"{run.trial.name}/{run.rig} {run.part}: {run.case.n_frames} frames, "
            f"{len(run.case.cams)} cameras, {len(run.case.clutter)} clutter markers, started "
            f"from {run.init}; detections {c['true']} true, {c['clutter']} clutter, "
            f"{c['false_alarms']} false alarms, {c['occluded']} occluded, {c['outside']} outside "
            f"the image; placement rotate_z {run.case.placement.rotate_z_deg:.1f} deg, shift "
            f"{np.round(run.case.placement.shift, 3).tolist()} m")
    if run.refit:
        r, sec = run.refit, run.refit.get("seconds", {})
        text += (f"; refit {r['refit']}" + (f" on {r['n_frames']} frames, {r['observations']} "
                 f"observations ({r['dropped']} dropped), {r['rms_px_before']:.2f} -> "
                 f"{r['rms_px_after']:.2f} px, largest parameter change "
                 f"{r['param_change_mm_max']:.1f} mm" if r["refit"] == "done" else
                 f" ({r.get('reason', '')})") +
                 f"; seconds: first pass {sec.get('first_pass', 0):.2f}, refit "
                 f"{sec.get('refit', 0):.2f}, second pass {sec.get('second_pass', 0):.2f}")
    return text
