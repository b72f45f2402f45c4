"""The flags of ``gamodel track`` that set TrackerConfig values (gamodel.track.config): each
one's key path, units and range, and their argparse definitions with the defaults shown."""

from __future__ import annotations

from typing import Callable, NamedTuple


class Flag(NamedTuple):
    """A flag that sets one TrackerConfig value: its key path, the flag's units per config unit
    (mm per m; 1: the same) or a {choice: value} table, and the range (on the config value) with
    what the flag and the file are expected to hold."""

    flag: str
    path: str
    scale: float | dict = 1.0
    ok: Callable | None = None
    expected: str = ""
    expected_file: str = ""

    @property
    def dest(self) -> str:
        return self.flag[2:].replace("-", "_")

    def to_config(self, value):
        if isinstance(self.scale, dict):
            return self.scale[value]
        return value / self.scale if self.scale != 1.0 else value

    def from_config(self, value):
        if isinstance(self.scale, dict):
            return next(k for k, v in self.scale.items() if v == value)
        return round(value * self.scale, 9) if self.scale != 1.0 else value


FLAGS = (
    Flag("--filter", "filter.kind"),
    Flag("--particles", "filter.n_particles", 1.0, lambda v: v >= 10, ">= 10"),
    Flag("--seed", "seed"),
    Flag("--lengths", "startup.fit_lengths", {"fit": True, "fixed": False}),
    Flag("--origin", "motion.origin"),
    Flag("--clutter-density", "association.clutter_density", 1.0, lambda v: v >= 0,
         "a finite number >= 0"),
    Flag("--p-absent", "association.p_absent", 1.0, lambda v: 0 <= v < 1, "a number in [0, 1)"),
    Flag("--soft-tissue", "motion.soft_tissue_sd", 1000.0, lambda v: v >= 0,
         "a finite number >= 0", "a finite number of metres >= 0"),
    Flag("--soft-tissue-tau", "motion.soft_tissue_tau", 1.0, lambda v: v > 0,
         "a finite number > 0"),
    Flag("--marker-diameter", "occlusion.marker_radius", 2000.0, lambda v: 0 <= v <= 0.05,
         "a number of mm in [0, 100]", "a radius in metres in [0, 0.05]"),
)
FLAG = {f.flag: f for f in FLAGS}


def default(flag: str):
    """The flag's default in its own units: the TrackerConfig field's default."""
    from gamodel.track.config import TrackerConfig
    f = FLAG[flag]
    return f.from_config(TrackerConfig().get(f.path))


def refit_default() -> int:
    from gamodel.track.config import TrackerConfig
    return TrackerConfig().refit.span


def add_config_flags(p) -> None:
    """The flags that set TrackerConfig values; None (not given): the file's or the default."""
    d = default
    p.add_argument("--filter", choices=("ekf", "pf"), help=f"filter (default {d('--filter')})")
    p.add_argument("--particles", type=int,
                   help=f"particles for --filter pf (default {d('--particles')})")
    p.add_argument("--seed", type=int, help=f"random seed (default {d('--seed')})")
    p.add_argument("--lengths", choices=("fit", "fixed"),
                   help="fit subject lengths at start-up or keep the model's "
                        f"(default {d('--lengths')})")
    p.add_argument("--origin", choices=("constant_velocity", "random_walk"),
                   help=f"origin process model (default {d('--origin')})")
    p.add_argument("--clutter-density", type=float, metavar="PER_M3",
                   help="unmodelled 3D points (markers the model does not track) per m^3 near "
                        "the body, for the association (default "
                        f"{d('--clutter-density'):g}; 0: the paper's 2-D false alarms only)")
    p.add_argument("--p-absent", type=float, metavar="P",
                   help="probability that a marker is absent from a frame (a gap in the "
                        "recording: fallen off, hidden from every camera), for the association "
                        f"(default {d('--p-absent'):g}; 0: every marker always present, the "
                        "paper's model)")
    p.add_argument("--soft-tissue", type=float, metavar="MM",
                   help="give every marker a displacement state against its segment (soft "
                        "tissue, a subject's offsets a little off): its stationary std in mm "
                        f"(EKF; default {d('--soft-tissue'):g}: off; 3 suits skin markers a few "
                        "cm apart)")
    p.add_argument("--soft-tissue-tau", type=float, metavar="SECONDS",
                   help="correlation time of those displacements "
                        f"(default {d('--soft-tissue-tau'):g})")
    p.add_argument("--marker-diameter", type=float, metavar="MM",
                   help="diameter of the marker balls, which hide markers behind them in a "
                        f"camera (default {d('--marker-diameter'):g}; 0: only the model's rods "
                        "hide markers)")
