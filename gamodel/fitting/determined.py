"""How well a 3D subject fit determines each subject parameter, and which fitted values to doubt.

After :func:`gamodel.fitting.fit.fit_3d`, every parameter (segment length, marker offset) is
classed from the information the data carry about it at the fitted poses (the Schur complement
on p with every pose free, :func:`gamodel.fitting.lsq.schur_information`, the same test as the
start-up's :func:`gamodel.fitting.fit.unobservable_params`) against the fit's prior:

- ``held``: in a direction the markers cannot determine (the fit kept it at the YAML value);
- ``prior``: its posterior std is still most (> :data:`PRIOR_SHARE`) of the prior's: the value
  is the YAML's, hardly the data's;
- ``weak``: the data determine it, to worse than :data:`WELL_SD` m;
- ``well``: to within :data:`WELL_SD` m.

A value that moved further than its stated range from the YAML (``change`` metres, or
:data:`LENGTH_SHARE` of a YAML length if larger) is flagged ``moved``: a badly placed YAML default,
a mislabelled marker, or a fit that wandered along a weak direction.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from gamodel.fitting.lsq import Problem3D, schur_information, union_directions

WELL_SD = 0.003  # m: a parameter known to 3 mm is "well determined"
PRIOR_SHARE = 0.7  # posterior std above 70 % of the prior's: the prior decided it
LENGTH_SHARE = 0.2  # a length may move 20 % of its YAML value before it is flagged
HELD_SHARE = 0.5  # a parameter whose unit vector lies over half in the held space is held


@dataclass(frozen=True)
class ParamFit:
    """One fitted parameter: name, YAML and fitted values (m), posterior std (m), status (well,
    weak, prior, held), the range it may move (m) and whether it moved further."""

    name: str
    yaml: float
    fitted: float
    sd: float
    status: str
    allowed: float
    moved: bool


def posterior_sd(module, X, res, prior_sigma, held) -> np.ndarray:
    """(N_PARAM,) std (m) of each parameter from the data at the fitted poses plus the prior
    (``prior_sigma``: one or one per parameter, m), with the ``held`` directions (N_PARAM, k)
    fixed. Gauss-Newton with the fit's own residual as the noise per coordinate (soft tissue,
    not the camera noise, is what limits a skin-marker fit), ignoring the robust loss."""
    sigma = max(res.rms * 1e-3 / np.sqrt(3.0), 1e-4)
    prob = Problem3D(module, X, res.Q, res.p, True, None, sigma)
    S = schur_information(*prob.blocks(res.Q, res.p))
    prior = np.broadcast_to(np.asarray(prior_sigma, float), (module.N_PARAM,))
    A = S + np.diag(1.0 / prior ** 2) + held @ held.T / (1e-4) ** 2
    return np.sqrt(np.clip(np.diag(np.linalg.inv(A)), 0.0, None))


def held_directions(module, X, res, sigma: float = 0.005) -> np.ndarray:
    """The directions fit_3d holds (hold="auto"): the model's and those the data cannot see."""
    from gamodel.fitting.fit import unobservable_params
    from gamodel.fitting.lsq import unobservable_directions
    prob = Problem3D(module, X, res.Q, res.p, True, None, sigma)
    return union_directions(unobservable_params(module),
                            unobservable_directions(*prob.blocks(res.Q, res.p)))


def classify(module, X, res, prior_sigma, change: float = 0.04) -> list[ParamFit]:
    """A :class:`ParamFit` per parameter of the fit ``res`` (a FitResult) to X (T, N, 3) m."""
    if not module.N_PARAM:
        return []
    held = held_directions(module, X, res)
    sd = posterior_sd(module, X, res, prior_sigma, held)
    prior = np.broadcast_to(np.asarray(prior_sigma, float), sd.shape)
    in_held = (held ** 2).sum(1) if held.size else np.zeros(module.N_PARAM)
    out = []
    for i, name in enumerate(module.PARAM_NAMES):
        old, new = float(module.DEFAULT_PARAMS[i]), float(res.p[i])
        allowed = max(change, LENGTH_SHARE * abs(old)) if name.endswith(".length") else change
        status = ("held" if in_held[i] > HELD_SHARE else "prior" if sd[i] > PRIOR_SHARE * prior[i]
                  else "well" if sd[i] <= WELL_SD else "weak")
        out.append(ParamFit(name, old, new, float(sd[i]), status, allowed,
                            abs(new - old) > allowed))
    return out


def warnings_for(params: list[ParamFit]) -> list[str]:
    """One line per parameter that moved beyond its range, and one naming the prior-only ones."""
    out = [f"{p.name} moved {abs(p.fitted - p.yaml) * 1e3:.0f} mm from its YAML value "
           f"({p.yaml:.3f} -> {p.fitted:.3f} m; range {p.allowed * 1e3:.0f} mm)"
           f"{' and the data determine it only weakly' if p.status != 'well' else ''}"
           for p in params if p.moved]
    prior = [p.name for p in params if p.status == "prior"]
    if prior:
        out.append(f"{len(prior)} parameter(s) determined only by the prior (their YAML values "
                   f"stand): {', '.join(prior)}")
    return out


def summary(params: list[ParamFit]) -> str:
    """Counts per status and the names of the poorly determined ones."""
    n = {s: sum(p.status == s for p in params) for s in ("well", "weak", "prior", "held")}
    lines = [(f"determined by the data: {n['well']} well (std <= {WELL_SD * 1e3:.0f} mm), "
             f"{n['weak']} weakly; {n['prior']} by the prior only; {n['held']} held at the "
             "YAML values")]
    for status, how in (("well", "well"), ("weak", "weakly"), ("prior", "by the prior only")):
        lengths = [p.name for p in params if p.status == status and p.name.endswith(".length")]
        if lengths:
            lines.append(f"lengths determined {how}: {', '.join(lengths)}")
    return "\n".join(lines)


def as_json(params: list[ParamFit]) -> list[dict]:
    return [asdict(p) for p in params]
