"""Command-line flags shared by the commands that make detections (simulate, render)."""

from __future__ import annotations


def add_detection_flags(p, occlusion_help: str) -> None:
    """The detection simulator's knobs: seed, pixel noise, P_D0, false alarms, reflections, merging."""
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--noise", type=float, default=0.5, help="pixel noise sigma, px (default 0.5)")
    p.add_argument("--pd", type=float, default=0.95, help="detection probability P_D0 (default 0.95)")
    p.add_argument("--false-alarms", type=float, default=1.0,
                   help="mean false alarms per camera per frame (Poisson, default 1)")
    p.add_argument("--reflections", type=int, default=0,
                   help="persistent reflections per camera (default 0)")
    p.add_argument("--merge-px", type=float, default=2.0,
                   help="merge detections closer than this, px (default 2)")
    p.add_argument("--marker-diameter", type=float, default=0.0, metavar="MM",
                   help="marker ball diameter, mm: a marker hides the markers behind it in a "
                        "camera (default 0: markers never hide markers)")
    p.add_argument("--no-occlusion", action="store_true", help=occlusion_help)
    p.add_argument("--quiet", action="store_true", help="print nothing on success")
