"""What the figures draw: one tracking run (and, when known, its truth) gathered in memory.

:func:`load_run` reads a run folder written by ``gamodel track`` (markers.csv, state.csv,
associations.csv, report.json; docs/formats.md) and optionally a truth folder written by
``gamodel simulate`` (truth.csv, truth_state.csv, truth_assoc.csv, case.json, and the
calib.toml / detections.csv the run was made from). :func:`from_memory` builds the same
:class:`RunData` from in-memory results (the demo), without touching the disk.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gamodel.errors import InputError


@dataclass
class RunData:
    """Everything a figure may need. Shapes: T frames, N markers, S states, M cameras.

    module: generated model module; fps: frames per second; frames (T,) int;
    est (T, N, 3) m tracked markers (NaN = not estimated) or None; q (T, S) tracked state,
    q_std (T, S) its standard deviation and qdot (T, S) its rate (NaN where the process model
    has none), or None; q_pred (T, S) and P_pred (T, S, S) the EKF's predictions when the run
    kept its covariances (in memory only), or None; p (N_PARAM,) subject parameters;
    reinit: frames where the tracker (re-)initialised; assign (T, M, N) detection index given to
    each marker or -1, or None; truth (T, N, 3) m, truth_q (T, S), truth_label (T, M) list of
    (Q,) marker index per detection (-1 false alarm) or None; cams: list of Camera or None;
    detections: gamodel.io.Detections or None; samples: list over frames of (X (P, n_x),
    weights (P,)) particle-filter samples or None; report / metrics: dicts (may be empty);
    notes: warnings for the user (e.g. a --model other than the run's); nis (T,) the per-frame
    normalised innovation of a run in memory, or None.
    """

    module: object
    fps: float
    frames: np.ndarray
    est: np.ndarray | None = None
    q: np.ndarray | None = None
    q_std: np.ndarray | None = None
    qdot: np.ndarray | None = None
    q_pred: np.ndarray | None = None
    P_pred: np.ndarray | None = None
    p: np.ndarray | None = None
    reinit: list = field(default_factory=list)
    assign: np.ndarray | None = None
    truth: np.ndarray | None = None
    truth_q: np.ndarray | None = None
    truth_label: list | None = None
    cams: list | None = None
    detections: object = None
    samples: list | None = None
    report: dict = field(default_factory=dict)
    metrics: dict = field(default_factory=dict)
    notes: list = field(default_factory=list)
    nis: np.ndarray | None = None

    @property
    def T(self) -> int:
        return len(self.frames)

    @property
    def times(self) -> np.ndarray:
        """(T,) seconds."""
        return np.asarray(self.frames, dtype=float) / self.fps

    @property
    def marker_names(self) -> tuple:
        return tuple(self.module.MARKER_NAMES)

    @property
    def params(self) -> np.ndarray:
        return np.asarray(self.module.DEFAULT_PARAMS if self.p is None else self.p, dtype=float)


# ----------------------------------------------------------------------------- from files

def _first(folders, name: str):
    for folder in folders:
        if folder is not None and (Path(folder) / name).is_file():
            return Path(folder) / name
    return None


def _model_name(report: dict, case: dict, run_dir: Path) -> str:
    for doc in (report, report.get("settings") or {}, case):
        if isinstance(doc, dict) and isinstance(doc.get("model"), str):
            return doc["model"]
    raise InputError("names no model: report.json (or the truth's case.json) must have 'model'",
                     file=str(run_dir / "report.json"))


def run_model(report: dict, case: dict, run_dir: Path, model=None):
    """(generated module, notes) of a run: ``model`` when given (a note if its sha256 differs
    from the run's), else the file report.json's ``model_file`` names when its sha256 still
    matches ``model_sha256``, else (older reports, a packaged model moved) the model's name.
    A user's file that changed or vanished is an error asking for --model: its name could be a
    packaged model's (a fitted subject.yaml is named hdm05_lower) and drawing that would mislead."""
    from gamodel import io
    from gamodel.runtime import loader
    path, digest = report.get("model_file"), report.get("model_sha256")
    if model is not None:
        same = digest is None or not Path(model).is_file() or io.file_sha256(model) == digest
        return loader.load(model), ([] if same else [
            f"--model {model} differs from the model the run was tracked with ({path})"])
    if isinstance(path, str) and Path(path).is_file() and io.file_sha256(path) == digest:
        return loader.load(path), []
    name = _model_name(report, case, run_dir)
    given = str((report.get("settings") or {}).get("model", name))
    if isinstance(path, str) and not _packaged(given):
        state = "has changed since" if Path(path).is_file() else "no longer exists after"
        raise InputError(f"the run's model file {path} {state} the run: pass --model FILE",
                         file=str(run_dir / "report.json"), key="model_file")
    return loader.load(name), []


def _packaged(name: str) -> bool:
    from gamodel.kinematics.spec import available_models
    return not Path(name).exists() and name in available_models()


def _fps(report: dict, case: dict) -> float:
    for doc in (report.get("settings") or {}, case):  # report["fps"] is the tracking speed
        if isinstance(doc, dict) and isinstance(doc.get("fps"), (int, float)) and doc["fps"] > 0:
            return float(doc["fps"])
    return 60.0


def _read_json_if(path) -> dict:
    from gamodel import io
    return io.read_json(path) if path is not None and Path(path).is_file() else {}


def _fitted_params(module, report: dict) -> np.ndarray | None:
    """Subject parameters from report.json (``params`` / ``fitted_lengths`` as a name -> value
    mapping or a list in PARAM_NAMES order), or None."""
    for key in ("params", "fitted_params", "fitted_lengths", "lengths"):
        val = report.get(key)
        if isinstance(val, dict) and all(n in val for n in module.PARAM_NAMES):
            return np.array([float(val[n]) for n in module.PARAM_NAMES])
        if isinstance(val, list) and len(val) == module.N_PARAM:
            return np.array(val, dtype=float)
    return None


def _aligned(table_frames, values, frames) -> np.ndarray:
    """Rows of ``values`` (by ``table_frames``) placed at ``frames``; NaN where absent."""
    out = np.full((len(frames),) + values.shape[1:], np.nan)
    pos = np.searchsorted(frames, table_frames)
    ok = (pos < len(frames)) & (frames[np.minimum(pos, len(frames) - 1)] == table_frames)
    out[pos[ok]] = values[ok]
    return out


def _assign_from(assoc, det, names: tuple, frames: np.ndarray, M: int) -> np.ndarray:
    """associations.csv -> (T, M, N) detection index per marker, -1 where none."""
    cams = {c: i for i, c in enumerate(det.cameras)} if det is not None else None
    out = np.full((len(frames), M, len(names)), -1, dtype=np.int64)
    mk = assoc.marker_index(names)
    for f, c, d, n in zip(assoc.frame.tolist(), assoc.camera, assoc.det_index.tolist(), mk.tolist()):
        if n >= 0 and cams is not None and c in cams and 0 <= f < len(frames):
            out[f, cams[c], n] = d
    return out


def _truth_labels(assoc, det, names: tuple) -> list:
    """truth_assoc.csv -> [frame][camera] (Q,) marker index per detection, -1 false alarm."""
    labels = [[np.full(len(det.get(f, m)), -1, dtype=np.int64) for m in range(len(det.cameras))]
              for f in range(det.n_frames)]
    cams = {c: i for i, c in enumerate(det.cameras)}
    mk = assoc.marker_index(names)
    for f, c, d, n in zip(assoc.frame.tolist(), assoc.camera, assoc.det_index.tolist(), mk.tolist()):
        if f < det.n_frames and c in cams and d < len(labels[f][cams[c]]):
            labels[f][cams[c]][d] = n
    return labels


def load_run(run_dir, truth_dir=None, model=None) -> RunData:
    """Read a run folder (and its truth folder, if any) into a :class:`RunData`. The
    calibration and detections are looked for in both folders, then at the paths report.json's
    settings name (where gamodel track read them). ``model``: the model file or name to draw
    with (default: the run's own, see :func:`run_model`)."""
    from gamodel import io
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise InputError("is not a run folder", file=str(run_dir))
    truth_dir = Path(truth_dir) if truth_dir is not None else None
    if truth_dir is not None and not truth_dir.is_dir():
        raise InputError("is not a folder", file=str(truth_dir))
    if not (run_dir / "markers.csv").is_file():
        raise InputError("has no markers.csv (is this a 'gamodel track' output folder?)",
                         file=str(run_dir))
    folders = (run_dir, truth_dir)
    report = _read_json_if(run_dir / "report.json")
    case = _read_json_if(_first(folders, "case.json"))
    module, notes = run_model(report, case, run_dir, model)
    module = _in_calibration_world(module, report)
    names = tuple(module.MARKER_NAMES)
    est = io.read_markers(run_dir / "markers.csv", names)
    frames = np.arange(int(est.frames.max()) + 1 if len(est.frames) else 0)
    data = RunData(module, _fps(report, case), frames, est=_aligned(est.frames, est.xyz, frames),
                   report=report, p=_fitted_params(module, report), notes=notes)
    data.reinit = [int(f) for f in report.get("reinitialised_frames", []) if isinstance(f, int)]
    data.metrics = _read_json_if(_first(folders, "metrics.json"))
    _load_state(data, run_dir / "state.csv", io)
    _load_inputs(data, folders, io, run_dir)
    _load_truth(data, folders, io)
    _load_samples(data, run_dir / "samples.npz")
    return data


def _in_calibration_world(module, report: dict):
    """The module as the run's calibration world sees it: state.csv is in the tracker's Z-up
    frame, markers.csv and the truth in the calibration's (report.json's ``up``)."""
    up = report.get("up") or {}
    if up.get("axis", "z") == "z" or "R_up" not in up:
        return module
    from gamodel.vision.world import WorldModule
    return WorldModule(module, np.asarray(up["R_up"], float))


def _load_state(data: RunData, path: Path, io) -> None:
    if path.is_file():
        st = io.read_states(path, list(data.module.STATE_NAMES))
        data.q = _aligned(st.frames, st.values, data.frames)
        data.q_std = None if st.std is None else _aligned(st.frames, st.std, data.frames)
        names = [f"{n}_dot" for n in data.module.STATE_NAMES]
        table = io.read_states(path)
        have = [table.names.index(n) if n in table.names else -1 for n in names]
        rates = np.where(np.array(have) >= 0, table.values[:, have], np.nan)
        data.qdot = _aligned(table.frames, rates, data.frames)


def _setting_path(data: RunData, key: str, run_dir: Path):
    """A file named in report.json's settings (as given to gamodel track), if it still exists."""
    value = (data.report.get("settings") or {}).get(key)
    if not isinstance(value, str) or not value:
        return None
    for path in (Path(value), run_dir / value):
        if path.is_file():
            return path
    return None


def _load_inputs(data: RunData, folders, io, run_dir: Path) -> None:
    from gamodel.vision.camera import load_calibration
    calib = _first(folders, "calib.toml") or _setting_path(data, "calib", run_dir)
    det_path = _first(folders, "detections.csv") or _setting_path(data, "detections", run_dir)
    if calib is not None:
        data.cams = load_calibration(calib)
    if det_path is not None and data.cams is not None:
        data.detections = io.read_detections(det_path, [c.name for c in data.cams])
    assoc = run_dir / "associations.csv"
    if assoc.is_file() and data.detections is not None:
        a = io.read_associations(assoc, data.detections.cameras, data.marker_names)
        data.assign = _assign_from(a, data.detections, data.marker_names, data.frames,
                                   len(data.detections.cameras))


def _load_truth(data: RunData, folders, io) -> None:
    names = data.marker_names
    truth = _first(folders[1:], "truth.csv") or _first(folders, "truth.csv")
    if truth is not None:
        t = io.read_markers(truth, names)
        data.truth = _aligned(t.frames, t.xyz, data.frames)
    ts = _first(folders[1:], "truth_state.csv") or _first(folders, "truth_state.csv")
    if ts is not None:
        st = io.read_states(ts, list(data.module.STATE_NAMES))
        data.truth_q = _aligned(st.frames, st.values, data.frames)
    ta = _first(folders, "truth_assoc.csv")
    if ta is not None and data.detections is not None:
        a = io.read_associations(ta, data.detections.cameras, names)
        data.truth_label = _truth_labels(a, data.detections, names)


def _load_samples(data: RunData, path: Path) -> None:
    """samples.npz (``X`` (T, P, n_x), ``weights`` (T, P)) kept by a particle-filter run."""
    if not path.is_file():
        return
    try:
        with np.load(path) as z:
            X, w = z["X"], z["weights"]
    except (OSError, KeyError, ValueError) as err:
        raise InputError(f"cannot read particle samples ({err})", file=str(path)) from None
    data.samples = [(X[k], w[k]) for k in range(len(X))]


# ----------------------------------------------------------------------------- from memory

def from_memory(module, fps: float, result=None, case=None, metrics=None, report=None,
                pm=None) -> RunData:
    """RunData from a ``gamodel.track`` TrackResult and/or a ``gamodel.data.sim`` SimCase; ``pm`` the
    tracker's process model (for the state rates)."""
    T = result.x.shape[0] if result is not None else case.n_frames
    data = RunData(module, float(fps), np.arange(T), report=dict(report or {}),
                   metrics=dict(metrics or {}))
    if result is not None:
        nq = module.N_STATE
        data.q, data.q_std = result.x[:, :nq], result.std[:, :nq]
        data.qdot = _rates(result, nq, pm)
        data.p = np.asarray(result.p, dtype=float)
        data.est = _markers_of(module, data.q, data.p)
        data.reinit = [int(f) for f in result.reinit_frames]
        data.assign = np.asarray(result.assign)
        data.samples = result.samples
        data.nis = np.asarray(result.nis, dtype=float)
        cov = getattr(result, "covariances", None)
        if cov is not None:
            data.q_pred, data.P_pred = cov["x_pred"][:, :nq], cov["P_pred"][:, :nq, :nq]
    if case is not None:
        data.truth, data.truth_q = case.markers_true, case.Q_true
        data.cams, data.truth_label = list(case.cams), case.labels
        from gamodel import io
        res = case.result
        data.detections = io.Detections.from_arrays(res.frame, res.camera, res.uv,
                                                    [c.name for c in case.cams], case.n_frames)
    return data


def _markers_of(module, q: np.ndarray, p) -> np.ndarray:
    out = np.full((len(q), module.N_MARKER, 3), np.nan)
    ok = np.isfinite(q).all(axis=1)
    if ok.any():
        out[ok] = module.markers_batch(q[ok], p)
    return out


def _rates(result, nq: int, pm) -> np.ndarray | None:
    if pm is None:
        return None
    idx = np.asarray(pm.vel_index)
    out = np.full((result.x.shape[0], nq), np.nan)
    out[:, idx >= 0] = result.x[:, idx[idx >= 0]]
    return out
