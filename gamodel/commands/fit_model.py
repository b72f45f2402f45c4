"""``gamodel fit-model``: fit subject lengths and marker offsets to labelled 3D data, write a YAML.

Reads labelled marker trajectories (C3D or TRC) and writes the fitted model as a new YAML file.

Every parameter marked ``estimate: true`` is fitted, with per-frame poses, by nonlinear least
squares on the generated Jacobians (gamodel.fitting.fit.fit_3d; robust soft-L1 loss by default, joint
limits as bounds). Residuals are printed per marker. See docs/fitting.md.

Without ``--model`` the shipped model whose markers match the recording's labels best is used
(gamodel.kinematics.labels: subject prefixes, case and spacing variants, each marker's aliases), and
the matched, missing and extra markers are printed. After the fit every length and offset is
classed by how well the data determine it (gamodel.fitting.determined), with a warning for each
that moved beyond its range from the YAML value and for those only the prior decided.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from gamodel.errors import InputError


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("fit-model", help="fit subject lengths and offsets to labelled 3D data",
                              description=__doc__.splitlines()[0])
    p.add_argument("--model", default=None,
                   help="standard model name or model .yaml (default: the shipped model "
                        "matching the recording's labels best)")
    p.add_argument("--c3d", type=Path, required=True, metavar="RECORDING",
                   help="labelled recording (.c3d or .trc)")
    p.add_argument("--frames", default=None, help="frame range A:B of the recording (default all)")
    p.add_argument("--map", default="", metavar="MODEL_MARKER=LABEL,...",
                   help="recording label of a model marker when the names differ")
    p.add_argument("--up", choices=("z", "y"), default=None,
                   help="the recording's up axis (default: what the file says, else z); "
                        "y-up data is turned Z-up like the models")
    p.add_argument("--max-frames", type=int, default=60,
                   help="frames used, spread evenly over the range (default 60)")
    p.add_argument("--passes", type=int, default=2,
                   help="fit passes (default 2: the second re-poses every frame from a fresh "
                        "search with the first pass's subject, then fits again)")
    p.add_argument("--loss", choices=("soft_l1", "linear"), default="soft_l1",
                   help="least-squares loss (default soft_l1: robust to marker outliers)")
    p.add_argument("--prior", type=float, default=0.03,
                   help="std (m) of a prior toward the YAML values; only poorly observed "
                        "parameters feel it (default 0.03)")
    p.add_argument("--warn-change", type=float, default=0.04, metavar="METRES",
                   help="warn when a fitted value moves further than this from its YAML value "
                        "(lengths: or 20%% of the YAML length if more; default 0.04)")
    p.add_argument("--json", type=Path, default=None, metavar="PATH",
                   help="also write the fit (residuals, parameters and how well the data "
                        "determine them, the label match) as JSON")
    p.add_argument("--out", type=Path, required=True, help="fitted model .yaml to write")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --out file")
    p.add_argument("--quiet", action="store_true", help="do not print the residual tables")
    p.set_defaults(run=run)


def parse_frames(text: str | None, n: int) -> tuple[int, int]:
    """'A:B' (either side optional, B exclusive) -> (a, b) within 0..n; InputError otherwise."""
    if not text:
        return 0, n
    parts = text.split(":")
    try:
        if len(parts) != 2:
            raise ValueError
        a = int(parts[0]) if parts[0].strip() else 0
        b = int(parts[1]) if parts[1].strip() else n
    except ValueError:
        raise InputError(f"must be A:B with integer frames (got {text!r})", key="--frames") from None
    if not 0 <= a < b <= n:
        raise InputError(f"must lie within 0:{n} with A < B (got {text!r})", key="--frames")
    return a, b


def parse_map(text: str, marker_names) -> dict:
    """'M1=L1,M2=L2' -> {model marker: recording label}; unknown model markers are an error."""
    out = {}
    for item in filter(None, (s.strip() for s in text.split(","))):
        name, sep, label = item.partition("=")
        if not sep or not name.strip() or not label.strip():
            raise InputError(f"entries must be MODEL_MARKER=LABEL (got {item!r})", key="--map")
        if name.strip() not in marker_names:
            raise InputError(f"{name.strip()!r} is not a marker of the model "
                             f"({', '.join(marker_names)})", key="--map")
        out[name.strip()] = label.strip()
    return out


def pick_frames(X: np.ndarray, max_frames: int, min_fraction: float = 0.6) -> np.ndarray:
    """Indices of up to ``max_frames`` frames of X (T, N, 3), evenly spread over those with at
    least ``min_fraction`` of the markers observed."""
    seen = np.all(np.isfinite(X), axis=2).mean(1)
    good = np.flatnonzero(seen >= min_fraction)
    if not len(good):
        raise InputError(f"no frame has {min_fraction:.0%} of the model's markers observed",
                         key="--frames")
    if len(good) <= max_frames:
        return good
    return good[np.unique(np.linspace(0, len(good) - 1, max_frames).round().astype(int))]


def _load(args):
    """(Model, generated module, labelled points (T, N, 3) m Z-up (NaN: missing marker), used
    frame indices, a, label Match)."""
    from gamodel.data import render
    labels, points, _, up = render.load_recording(args.c3d, args.up)
    spec, match = _match(args, labels)
    a, b = parse_frames(args.frames, len(points))
    cols = [c if c is not None else len(labels) for c in match.cols]  # one NaN column past the end
    padded = np.concatenate([points[a:b], np.full((b - a, 1, 3), np.nan)], axis=1)
    X = render.to_world(padded[:, cols], up)
    if args.max_frames < 1:
        raise InputError(f"must be >= 1 (got {args.max_frames})", key="--max-frames")
    return spec, _module(args.model), X, pick_frames(X, args.max_frames), a, match


def _match(args, labels):
    """The model (given, or the best-matching shipped one, announced) and its label Match."""
    from gamodel.kinematics import labels as lab
    from gamodel.kinematics.parse import load_model
    if args.model is None:
        args.model, match, runners = lab.best_model(labels, str(args.c3d))
        spec = load_model(args.model)
        if not args.quiet:
            print(lab.format_choice(args.model, match, runners, len(spec.markers)))
        return spec, match
    spec = load_model(args.model)
    match = lab.match_labels(spec, labels, parse_map(args.map, spec.marker_names))
    if match.missing:  # a model given by name must match whole: a typo is never a gap
        raise InputError(f"is not a label of the recording (labels: {', '.join(labels[:12])}"
                         f"{' ...' if len(labels) > 12 else ''}; give --map)",
                         key=f"marker {match.missing[0]!r}")
    return spec, match


def _module(name):
    """The generated module of a model name or path."""
    from gamodel.kinematics.spec import standard_model_path
    from gamodel.runtime import loader
    packaged = not Path(name).is_file() and name not in loader.STANDARD_MODELS
    return loader.load(standard_model_path(name) if packaged else name)


def run(args) -> int:
    from gamodel.fitting import determined
    from gamodel.io import atomic_write, check_output_file
    from gamodel.kinematics.parse import parse_model
    from gamodel.kinematics.spec import dump_model, with_params

    check_output_file(args.out, args.overwrite)  # before the fit
    if args.json is not None:
        check_output_file(args.json, args.overwrite)
    spec, module, X, used, a, match = _load(args)
    if not args.prior > 0:
        raise InputError(f"must be > 0 metres (got {args.prior})", key="--prior")
    if not args.warn_change > 0:
        raise InputError(f"must be > 0 metres (got {args.warn_change})", key="--warn-change")
    if args.passes < 1:
        raise InputError(f"must be >= 1 (got {args.passes})", key="--passes")
    res = fit_passes(module, X[used], args.passes, loss=args.loss, prior_sigma=args.prior)
    params = determined.classify(module, X[used], res, args.prior, args.warn_change)
    fitted = with_params(spec, dict(zip(module.PARAM_NAMES, res.p)))
    note = f"Subject fit to {args.c3d.name} frames {a + used[0]}..{a + used[-1]}"
    fitted = dataclasses.replace(fitted, description=f"{spec.description} {note}.".strip())
    text = dump_model(fitted)
    parse_model(text.encode(), str(args.out))  # what we write must load back
    with atomic_write(args.out) as fh:
        fh.write(text)
    _say(args, module, spec, res, X[used], a + used, params)
    if args.json is not None:
        _write_json(args, module, res, X[used], a + used, params, match)
    return 0


def fit_passes(module, X, passes: int, **kw):
    """fit_3d, then ``passes - 1`` times: every frame re-posed from a fresh multi-start with the
    fitted subject (gamodel.fitting.fit.repose_3d) and fitted again from there; the best fit.

    The first poses come from a robust (soft-L1) pose search: a marker whose YAML offset is far
    from this subject's (CMU's thigh markers sit 13-18 cm from HDM05's) would otherwise bend every
    pose toward it, and the subject fitted from those poses is a wrong, self-consistent minimum
    (a 17 cm forearm with wrist markers 20 cm off it on CMU karate). Every start is taken into
    one turn (the frames are far apart: no turn count to keep), so no heading stops at its wide
    bound."""
    from gamodel.fitting import fit
    pose = {"loss": "soft_l1", "wrap": True}
    res = fit.fit_3d(module, X, Q0=fit.initial_poses_3d(module, X, **pose), **kw)
    for _ in range(passes - 1):
        Q0 = fit.repose_3d(module, X, res.p, res.Q, **pose)
        again = fit.fit_3d(module, X, Q0=Q0, p0=res.p, **kw)
        res = again if again.rms < res.rms else res
    return res


def _say(args, module, spec, res, X, frames, params) -> None:
    """The residual and parameter tables (unless --quiet), the warnings on stderr (always)."""
    import sys

    from gamodel.fitting import determined
    if not args.quiet:
        print(format_report(module, spec, res, X, frames, params))
        print(determined.summary(params))
        print(f"wrote {args.out}")
    for line in determined.warnings_for(params):
        print(f"gamodel fit-model: warning: {line}", file=sys.stderr)


def fit_summary(module, res, X, frames) -> dict:
    """Plain data of a fit: frames, RMS and max residual (mm), per-marker RMS (mm, None unseen)."""
    seen = np.all(np.isfinite(X), axis=2)
    d = res.residuals[seen]
    per = {n: (None if not np.isfinite(v) else round(float(v), 2))
           for n, v in zip(module.MARKER_NAMES, res.per_marker)}
    return {"frames": len(frames), "first_frame": int(frames[0]),
            "last_frame": int(frames[-1]), "rms_mm": round(res.rms, 2),
            "max_mm": round(float(d.max()), 2) if d.size else None, "per_marker_mm": per}


def _write_json(args, module, res, X, frames, params, match) -> None:
    import json

    from gamodel.fitting import determined
    from gamodel.io import atomic_write
    out = {"model": args.model, "recording": str(args.c3d), **fit_summary(module, res, X, frames),
           "matched": dict(match.matched), "missing": list(match.missing),
           "extra": list(match.extra), "params": determined.as_json(params),
           "warnings": determined.warnings_for(params)}
    with atomic_write(args.json) as fh:
        fh.write(json.dumps(out, indent=1) + "\n")


def format_report(module, spec, res, X: np.ndarray, frames: np.ndarray, params=None) -> str:
    """Per-marker residual table (mm) and the fitted parameters against the YAML values, with
    each one's std and status (gamodel.fitting.determined.ParamFit) when ``params`` are given."""
    seen = np.all(np.isfinite(X), axis=2)
    lines = [(f"fitted {module.N_PARAM} parameters and {len(frames)} poses "
              f"(frames {frames[0]}..{frames[-1]}); RMS residual {res.rms:.1f} mm"),
             f"{'marker':<16}{'frames':>7}{'rms mm':>9}{'max mm':>9}"]
    for k, name in enumerate(module.MARKER_NAMES):
        d = res.residuals[:, k][seen[:, k]]
        mx = f"{d.max():9.1f}" if len(d) else f"{'-':>9}"
        lines.append(f"{name:<16}{int(seen[:, k].sum()):>7}{res.per_marker[k]:>9.1f}{mx}")
    lines.append(f"{'parameter':<24}{'yaml':>9}{'fitted':>9}{'change mm':>11}"
                 + (f"{'std mm':>8}  determined" if params else ""))
    for k, (name, old, new) in enumerate(zip(module.PARAM_NAMES, module.DEFAULT_PARAMS, res.p)):
        row = f"{name:<24}{old:>9.4f}{new:>9.4f}{(new - old) * 1e3:>11.1f}"
        if params:
            pf = params[k]
            row += f"{pf.sd * 1e3:>8.1f}  {pf.status}{'  MOVED' if pf.moved else ''}"
        lines.append(row)
    lines.append(_held_line(module))
    return "\n".join(lines)


def _held_line(module) -> str:
    """Which parameter directions were held at their YAML values (gamodel.fitting.fit.unobservable_params)."""
    from gamodel.fitting import fit
    V = fit.unobservable_params(module)
    if not V.shape[1]:
        return "every parameter is observable from the markers"
    main = sorted({module.PARAM_NAMES[int(np.argmax(np.abs(v)))] for v in V.T})
    return (f"held at the YAML values: {V.shape[1]} parameter direction(s) the markers cannot "
            f"determine (mainly {', '.join(main)})")
