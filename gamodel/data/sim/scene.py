"""Scenes of a simulated take: where the subject goes (paths and headings), the world transform,
the world's up axis, a random camera rig and a random detector profile, all drawn from seeded
numpy Generators, and :func:`stage`, which composes them into a take for
gamodel.data.sim.detections.simulate_case.

- Paths (walking): ``line`` is the motion's own back-and-forth along its X; ``circle`` and
  ``figure8`` (two loops, turning left then right, curvature smooth) are closed curves walked onwards. The subject's forward
  coordinate (the state a_x of walking "onwards") is the arc length along the path, its heading
  follows the path's tangent continuously (unwrapped), its sideways sway a_y lies along the
  normal. Every path starts at its first point heading ``heading0`` (rad from world +X) and is
  centred on the world origin.
- World transform: ``X_world = R_z(psi_t) (X - pivot_t) + dest_t`` per frame, applied to markers
  and joints after the chain (psi the heading, pivot the subject's forward point (a_x, 0, 0),
  dest its point on the path); then optionally a change of basis to a Y-up world (Y_UP) applied
  to markers, joints and cameras together, so the images do not change.
- ``random_rig``: 3-12 cameras (CAMERA_MODELS: image sizes, pixel pitch and lens ranges of real
  motion-capture cameras) on a ring around the motion's volume, each aimed at it and with a
  focal length from its lens range short enough for the whole volume to fit in its image.
- ``random_detector``: the detection profile (SimSettings fields) the tracker is not told.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gamodel.vision.camera import Camera, look_at_camera, matrix_to_rodrigues, ring_rig

PATHS = ("line", "circle", "figure8")
UPS = ("z", "y")
# Z-up world -> Y-up world (x stays, up z -> y, y -> -z); a proper rotation (det +1)
Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
CIRCLE_RADIUS = (1.2, 2.0)    # m, drawn
FIGURE8_TURN = (1.0, 1.3)     # m: the figure of eight's tightest turning radius (4.4 x 2.35 m at 1)
FIGURE8_G = -0.6267427083121582   # J0(pi) / J2(pi): the speed profile that closes the figure of eight

# (name, image size px, pixel pitch um, lens focal range mm): approximate catalogue values
CAMERA_MODELS = (
    ("Vicon Vero v2.2", (2048, 1088), 5.5, (6.0, 12.0)),
    ("Vicon Vantage V5", (2432, 2048), 4.8, (8.5, 16.0)),
    ("Qualisys Miqus M3", (1824, 1088), 5.5, (8.0, 16.0)),
    ("Qualisys Arqus A12", (4096, 3072), 3.45, (8.5, 24.0)),
    ("OptiTrack Prime 13", (1280, 1024), 4.8, (5.5, 12.0)),
    ("OptiTrack Prime 41", (2048, 2048), 5.5, (12.0, 24.0)),
)
RIG_CAMERAS, RIG_RADIUS, RIG_HEIGHT = (3, 12), (3.0, 6.0), (0.5, 3.0)
RIG_CLEARANCE = 1.5           # m: the ring stays at least this far outside the volume
FIT_MARGIN = 0.92             # the volume spans at most this fraction of an image half-size


def rz(psi) -> np.ndarray:
    """Right-handed rotations about world Z by psi (T,) rad: (T, 3, 3)."""
    c, s = np.cos(psi), np.sin(psi)
    out = np.zeros((len(c), 3, 3))
    out[:, 0, 0], out[:, 0, 1], out[:, 1, 0], out[:, 1, 1] = c, -s, s, c
    out[:, 2, 2] = 1.0
    return out


# ----------------------------------------------------------------------------- paths

@dataclass(frozen=True)
class PathSpec:
    """A walking path: ``kind`` (PATHS), ``size`` m (the circle's radius, the figure of eight's
    tightest turning radius; 0 for a line), ``heading0`` rad (start heading from world +X)."""

    kind: str
    size: float
    heading0: float

    def describe(self) -> dict:
        return {"kind": self.kind, "size_m": self.size, "start_heading_deg": float(np.degrees(self.heading0))}


def draw_path(kind: str, heading0: float, rng) -> PathSpec:
    """A path of ``kind`` with its size drawn from rng (CIRCLE_RADIUS / FIGURE8_TURN)."""
    if kind == "line":
        return PathSpec("line", 0.0, float(heading0))
    lo, hi = CIRCLE_RADIUS if kind == "circle" else FIGURE8_TURN
    return PathSpec(kind, float(rng.uniform(lo, hi)), float(heading0))


def _curve(path: PathSpec, n: int = 8001):
    """One lap of a closed path on a parameter grid phi in [0, 2 pi]: points (n, 2) m starting
    at the origin heading +X, cumulative arc length (n,) m, unwrapped tangent angle (n,) rad.
    The figure of eight turns left through 2 pi and back, theta = pi (1 - cos phi), at a speed
    ds/dphi = 1 + g cos 2 phi with g = J0(pi) / J2(pi), which closes it (the integral of
    e^(i theta) ds vanishes); its curvature is smooth and scaled so the tightest turn has
    radius ``size``."""
    phi = np.linspace(0.0, 2 * np.pi, n)
    if path.kind == "circle":
        theta, speed = phi, np.ones(n)
    else:
        theta, speed = np.pi * (1 - np.cos(phi)), 1 + FIGURE8_G * np.cos(2 * phi)
    ds = 0.5 * (speed[1:] + speed[:-1]) * np.diff(phi)
    tight = np.abs(np.diff(theta) / ds).max()          # 1 / the tightest radius at scale 1
    ds *= path.size * tight
    step = 0.5 * (np.exp(1j * theta[1:]) + np.exp(1j * theta[:-1])) * ds
    z, arc = np.concatenate([[0.0], np.cumsum(step)]), np.concatenate([[0.0], np.cumsum(ds)])
    z -= z[-1] * arc / arc[-1]                       # the quadrature's ~1e-6 m gap: closed exactly
    return np.c_[z.real, z.imag], arc, theta


def lay_on_path(path: PathSpec, forward) -> tuple[np.ndarray, np.ndarray]:
    """Where the subject is after walking ``forward`` (T,) m along the path: points (T, 2) m
    (the path centred on the world origin) and headings (T,) rad (continuous, from +X)."""
    forward = np.asarray(forward, float)
    if path.kind == "line":
        c, s = np.cos(path.heading0), np.sin(path.heading0)
        return np.c_[c * forward, s * forward], np.full(len(forward), path.heading0)
    xy, arc, angle = _curve(path)
    lap, turn = arc[-1], angle[-1] - angle[0]             # turn: 2 pi (circle) or 0 (figure 8)
    laps, rest = np.divmod(forward, lap)
    pts = np.c_[np.interp(rest, arc, xy[:, 0]), np.interp(rest, arc, xy[:, 1])]
    pts -= 0.5 * (xy.min(axis=0) + xy.max(axis=0))        # centre the lap on the origin
    psi = np.interp(rest, arc, angle) + laps * turn + path.heading0
    return pts @ rz([path.heading0])[0, :2, :2].T, psi


def place(points, psi, pivot, dest) -> np.ndarray:
    """World transform per frame: ``R_z(psi_t) (X - pivot_t) + dest_t``. points (T, K, 3),
    psi (T,) rad, pivot and dest (T, 3) m -> (T, K, 3) m."""
    R = rz(np.broadcast_to(np.asarray(psi, float), (len(points),)))
    local = np.asarray(points, float) - np.asarray(pivot, float)[:, None, :]
    return np.einsum("tij,tkj->tki", R, local) + np.asarray(dest, float)[:, None, :]


def heading_frames(path: PathSpec | None, heading0: float, a_x, walking: bool):
    """(psi (T,), pivot (T, 3), dest (T, 3)) of the world transform of a take whose subject's
    forward coordinate is a_x (T,) m: along ``path`` for walking, else a fixed turn by
    ``heading0`` about the vertical through the world origin."""
    T, zero = len(a_x), np.zeros((len(a_x), 3))
    if not walking or path is None or path.kind == "line":
        return np.full(T, float(heading0)), zero, zero
    xy, psi = lay_on_path(path, a_x)
    pivot = np.c_[a_x, np.zeros(T), np.zeros(T)]
    return psi, pivot, np.c_[xy, np.zeros(T)]


# ----------------------------------------------------------------------------- world basis, cameras

def move_world(cams, points, R, t=(0.0, 0.0, 0.0)):
    """The same scene in another world frame ``X' = R X + t``: (cameras whose images are
    unchanged, points (..., 3) moved). R (3, 3) a rotation, t (3,) m."""
    R, t = np.asarray(R, float), np.asarray(t, float)
    moved = []
    for c in cams:
        Rc = c.R @ R.T                        # X_c = Rc R^T (X' - t) + tc
        moved.append(Camera(c.name, c.size, c.K, c.dist, matrix_to_rodrigues(Rc), c.tvec - Rc @ t))
    return moved, None if points is None else np.asarray(points, float) @ R.T + t


def _volume(points):
    """Centre (3,) and horizontal radius m of world points (..., 3) (NaN ignored)."""
    X = np.asarray(points, float).reshape(-1, 3)
    X = X[np.isfinite(X).all(axis=1)]
    centre = 0.5 * (X.min(axis=0) + X.max(axis=0))
    return centre, float(np.hypot(*(X[:, :2] - centre[:2]).T).max())


def _fit_focal(cam: Camera, points) -> float:
    """Largest focal length px for which every point (N, 3) lies within FIT_MARGIN of the
    image half-sizes of ``cam`` (its rotation and centre)."""
    Xc = cam.to_camera(points)
    x, y = np.abs(Xc[:, :2] / Xc[:, 2:3]).max(axis=0)
    w, h = cam.size
    return float(FIT_MARGIN * min(0.5 * w / x, 0.5 * h / y))


def _draw_camera(rng, i: int, n: int, ring: float, centre, points):
    """Camera i of n: a catalogue model, its place on the ring, its aim, its lens."""
    name, size, pitch, (lo, hi) = CAMERA_MODELS[rng.integers(len(CAMERA_MODELS))]
    phi = 2 * np.pi * (i + rng.uniform(-0.3, 0.3)) / n
    r = ring * rng.uniform(0.95, 1.05)
    pos = np.array([centre[0] + r * np.cos(phi), centre[1] + r * np.sin(phi), rng.uniform(*RIG_HEIGHT)])
    aim = centre + np.r_[rng.uniform(-0.2, 0.2, 2), rng.uniform(-0.2, 0.2)]
    cam = look_at_camera(f"cam_{i + 1}", pos, aim, size)
    fit, per_mm = _fit_focal(cam, points), 1000.0 / pitch
    f = min(rng.uniform(lo, hi) * per_mm, fit)             # a lens that fits the volume
    cx, cy = (np.array(size) - 1) / 2 + rng.uniform(-0.005, 0.005, 2) * size
    dist = np.array([rng.uniform(-0.05, 0.02), 0.0, 0.0, 0.0, 0.0])
    K = [[f, 0.0, cx], [0.0, f, cy], [0.0, 0.0, 1.0]]
    cam = Camera(cam.name, size, K, dist, cam.rvec, cam.tvec)
    info = {"name": cam.name, "model": name, "size": list(size), "focal_px": f,
            "focal_mm": f / per_mm, "lens_mm": [lo, hi], "principal_point": [cx, cy], "k1": dist[0],
            "centre": pos.tolist(), "aim": aim.tolist(),
            "tilt_down_deg": float(np.degrees(np.arctan2(pos[2] - aim[2], np.hypot(*(pos - aim)[:2]))))}
    return cam, info


# Default ring rig per motion: radius, height (m) and look-at point; the walking ring sees the
# whole 4.3 m back-and-forth walkway (checked by tests for 20 s).
RIGS = {
    "walking": dict(radius=6.0, height=2.5, look_at=(0.0, 0.0, 0.5)),
    "tap_dance": dict(radius=3.5, height=2.2, look_at=(0.05, 0.0, 0.5)),
    "golf": dict(radius=3.5, height=2.2, look_at=(0.1, 0.0, 1.25)),
}



def default_rig(motion: str, cameras: int = 3, radius=None, height=None):
    """The motion's default ring of ``cameras`` (gamodel.vision.camera.ring_rig) and its settings."""
    rig = dict(RIGS[motion])
    rig["radius"] = float(radius) if radius is not None else rig["radius"]
    rig["height"] = float(height) if height is not None else rig["height"]
    rig["cameras"] = int(cameras)
    return ring_rig(int(cameras), rig["radius"], rig["height"], rig["look_at"]), rig


def random_rig(rng, volume) -> tuple[list, dict]:
    """3-12 cameras (RIG_CAMERAS) on a ring of radius RIG_RADIUS m (pushed out to RIG_CLEARANCE
    beyond the volume) around world points ``volume`` (..., 3) m (Z up), heights RIG_HEIGHT m,
    aimed at the volume. Returns (cameras, a description of every drawn value)."""
    X = np.asarray(volume, float).reshape(-1, 3)
    X = X[np.isfinite(X).all(axis=1)]
    centre, reach = _volume(X)
    n = int(rng.integers(RIG_CAMERAS[0], RIG_CAMERAS[1] + 1))
    drawn = float(rng.uniform(*RIG_RADIUS))
    ring = max(drawn, reach + RIG_CLEARANCE)
    cams, infos = zip(*(_draw_camera(rng, i, n, ring, centre, X) for i in range(n)))
    return list(cams), {"kind": "random", "cameras": n, "radius_drawn": drawn, "radius": ring,
                        "volume_centre": centre.tolist(), "volume_radius": reach, "camera": list(infos)}


# ----------------------------------------------------------------------------- detector

def random_detector(rng) -> dict:
    """A detection profile (SimSettings fields): noise 0.3-1.5 px, 2 % outliers of 3-10 px,
    marker balls of 10-20 mm (hiding each other), merging within 2-6 px (about a ball's image), 0-3 reflections and
    0-2 false alarms per camera and frame."""
    return {"noise_px": float(rng.uniform(0.3, 1.5)), "outlier_rate": 0.02, "outlier_px": (3.0, 10.0),
            "marker_diameter_mm": float(rng.uniform(10.0, 20.0)), "merge_px": float(rng.uniform(2.0, 6.0)),
            "reflections": int(rng.integers(0, 4)), "false_alarms": float(rng.uniform(0.0, 2.0))}


# ----------------------------------------------------------------------------- a whole take

STREAMS = ("subject", "path", "up", "rig", "detector")   # one rng each: options stay independent


def streams(seed: int) -> dict:
    """The scene's numpy Generators, apart from the motion's and the detector's own streams
    (so a take with every option at its default draws exactly what it did before)."""
    return {k: np.random.default_rng([int(seed), 0x5CE, i]) for i, k in enumerate(STREAMS)}


@dataclass(frozen=True)
class SceneOptions:
    """What simulate_case draws: subject None/"default"/"random"; heading None/"random"/degrees;
    path None/"line"/"circle"/"figure8"; rig None/"ring"/"random"; up "z"/"y"/"random";
    detector None/"fixed"/"random"; model a model YAML (None: the motion's); states a
    joint-angle CSV (None: the motion)."""

    subject: str | None = None
    heading: object = None
    path: str | None = None
    rig: str | None = None
    up: str = "z"
    detector: str | None = None
    model: str | None = None
    states: str | None = None

    def check(self, motion: str, calibrated: bool) -> None:
        """InputError naming the flag of the first bad option."""
        from gamodel.errors import InputError
        rules = (("--subject", self.subject, (None, "default", "random")),
                 ("--path", self.path, (None, "line", "circle", "figure8")),
                 ("--rig", self.rig, (None, "ring", "random")), ("--up", self.up, ("z", "y", "random")),
                 ("--detector", self.detector, (None, "fixed", "random")))
        for key, value, allowed in rules:
            if value not in allowed:
                raise InputError(f"must be one of {', '.join(a for a in allowed if a)} (got {value!r})", key=key)
        if self.heading is not None and self.heading != "random" and not _finite(self.heading):
            raise InputError(f"must be 'random' or degrees (got {self.heading!r})", key="--heading")
        if self.path not in (None, "line") and motion != "walking":
            raise InputError(f"applies to walking only (got {self.path!r} for {motion})", key="--path")
        if self.rig == "random" and calibrated:
            raise InputError("random cannot be combined with a calibration (--calib)", key="--rig")


def _finite(value) -> bool:
    try:
        return bool(np.isfinite(float(value))) and not isinstance(value, bool)
    except (TypeError, ValueError):
        return False


@dataclass
class Staged:
    """A take before detection: the tracker's ``module``, the ``body`` posed (module or
    SubjectBody), states Q (T, N_STATE) (subject frame), world markers X (T, N_MARKER, 3) and
    joints J (T, N_SEG + 1, 3) (None: the module's at Q), cameras, rig, detector knobs,
    ``draw`` and the heading (T,) rad (None without a heading)."""

    model_name: str
    module: object
    body: object
    Q: np.ndarray
    X: np.ndarray
    J: np.ndarray | None
    cams: list
    rig: dict
    knobs: dict
    draw: dict
    heading: np.ndarray | None


def _heading(opts: SceneOptions, motion: str, rng):
    """(PathSpec or None, start heading rad) of the options; None when nothing turns."""
    if opts.heading is None and opts.path is None:
        return None, 0.0
    heading0 = rng.uniform(0.0, 2 * np.pi) if opts.heading == "random" else np.radians(float(opts.heading or 0.0))
    kind = opts.path or "line"
    if opts.heading == "random" and opts.path is None and motion == "walking":
        kind = ("circle", "figure8")[int(rng.integers(2))]
    return draw_path(kind, heading0, rng) if motion == "walking" else PathSpec("line", 0.0, heading0), heading0


def _body(opts: SceneOptions, target: str, module, rng):
    """The body posed for the truth: the tracker's module itself when nothing about the subject
    or model changes (so default takes stay bit-identical), else a SubjectBody."""
    from gamodel.data.sim.subject import Subject, SubjectBody
    from gamodel.kinematics.parse import load_model
    spec = load_model(target)
    if opts.subject != "random" and opts.model is None:
        return module, spec, Subject.default(spec)
    subject = Subject.random(spec, rng) if opts.subject == "random" else Subject.default(spec)
    return SubjectBody(spec, subject), spec, subject


def _drive(opts, motion: str, body, spec, frames, fps, duration, seed, onwards: bool):
    """States Q (T, N_STATE) of ``body`` and how they were made: the joint-angle CSV, the
    motion run on the body (a model with every state and marker of the motion's), or the
    motion's angles given to the model by state name (the feet then put back on the floor)."""
    from gamodel.data.sim.base import has_feet, refloor
    from gamodel.data.sim.motions import MOTIONS
    from gamodel.data.sim.subject import map_states, read_drive
    from gamodel.errors import InputError
    from gamodel.kinematics import chain
    from gamodel.kinematics.parse import load_model
    from gamodel.runtime import loader
    if opts.states is not None:
        return read_drive(opts.states, spec.state_names, frames), {"driven_by": "states", "states": str(opts.states)}
    model_name, fn = MOTIONS[motion]
    extra = {"path": "onwards"} if onwards else {}
    own = loader.load(model_name)
    own_spec = load_model(model_name)
    if set(own.STATE_NAMES) <= set(body.STATE_NAMES) and set(own.MARKER_NAMES) <= set(body.MARKER_NAMES):
        return fn(body, fps=fps, duration=duration, seed=seed, **extra), {"driven_by": "motion"}
    Q, matched = map_states(fn(own, fps=fps, duration=duration, seed=seed, **extra), own.STATE_NAMES,
                            body.STATE_NAMES)
    root = set(own.STATE_NAMES[:chain.root_slice(own_spec).stop])  # the origin and its heading
    joints = [n for n in own.STATE_NAMES if n not in root]
    if not set(matched) - root:
        raise InputError(f"has none of the joint states {motion} drives (expected names such as "
                         f"{', '.join(joints[:3])})", file=str(opts.model), key="--model")
    if motion != "golf" and has_feet(body):
        Q = refloor(body, Q)
    return Q, {"driven_by": "motion mapped by state name", "mapped_states": matched}


def _cameras(opts, motion: str, cameras, radius, height, X, rng):
    """(cameras, rig dict, drawn rig or None) in the Z-up world of X (T, N, 3)."""
    if opts.rig == "random":
        cams, info = random_rig(rng, X)
        return cams, {k: v for k, v in info.items() if k != "camera"}, info
    if isinstance(cameras, (int, np.integer)):
        cams, rig = default_rig(motion, cameras, radius, height)
        return cams, rig, None
    return list(cameras), {"cameras": len(cameras), "source": "calibration"}, None


def stage(motion: str, cameras, fps: float, duration: float, seed: int, frames, radius, height,
          opts: SceneOptions, knobs: dict) -> Staged:
    """Everything of a take but its detections (see simulate_case for the arguments)."""
    from gamodel.data.sim.motions import MOTIONS
    from gamodel.runtime import loader
    opts.check(motion, not isinstance(cameras, (int, np.integer)))
    rng, target = streams(seed), opts.model or MOTIONS[motion][0]
    module = loader.load(target) if opts.model is None else None   # a user's: generated once driven
    body, spec, subject = _body(opts, target, module, rng["subject"])
    path, heading0 = _heading(opts, motion, rng["path"])
    onwards = path is not None and path.kind != "line"
    Q, driven = _drive(opts, motion, body, spec, frames, fps, duration, seed, onwards)
    module = module or loader.load(target)
    X, J, psi = _world(body, Q, path, heading0, motion)
    cams, rig, drawn_rig = _cameras(opts, motion, cameras, radius, height, X, rng["rig"])
    up = opts.up if opts.up != "random" else UPS[int(rng["up"].integers(2))]
    if up == "y":
        cams, X = move_world(cams, X, Y_UP)
        J = (body.joints_batch(Q) if J is None else J) @ Y_UP.T
    knobs = dict(knobs)
    profile = random_detector(rng["detector"]) if opts.detector == "random" else None
    knobs.update(profile or {})
    draw = {"model": str(target), "subject": subject.describe(spec), **driven, "up": up,
            "path": None if path is None else path.describe(), "rig": drawn_rig or dict(rig, kind=rig.get("source", "ring")),
            "detector": profile or "fixed",
            "world": {"transform": "X = R_up R_z(heading_t) (X_subject - pivot_t) + dest_t",
                      "start_heading_deg": float(np.degrees(heading0)),
                      "R_up": (Y_UP if up == "y" else np.eye(3)).tolist()}}
    return Staged(spec.name, module, body, Q, X, J, cams, rig, knobs, draw, psi)


def _world(body, Q, path, heading0: float, motion: str):
    """World markers (T, N, 3), joints (T, S + 1, 3) or None and headings (T,) or None."""
    if path is None:
        return body.markers_batch(Q), None, None
    psi, pivot, dest = heading_frames(path, heading0, Q[:, 0], motion == "walking")
    X, J = (place(P, psi, pivot, dest) for P in (body.markers_batch(Q), body.joints_batch(Q)))
    return X, J, psi
