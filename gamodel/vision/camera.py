"""Pinhole cameras with OpenCV radial-tangential distortion, calibration TOML files, rig helpers.

Conventions (docs/architecture.md): world -> camera ``X_c = R(rvec) X + t`` in metres; pixel
origin at the top-left pixel centre, u right, v down; ``dist = k1, k2, p1, p2, k3``.
Calibration files use the aniposelib / Pose2Sim TOML layout, documented in docs/formats.md.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from gamodel.vision import projection
from gamodel.errors import InputError
from gamodel.io.csvbase import natural_key
from gamodel.io.safeload import read_toml

PACKED_SIZE = 21  # fx, fy, cx, cy, k1, k2, p1, p2, k3, R (9, row-major), t (3)


def rodrigues_to_matrix(rvec) -> np.ndarray:
    """Rodrigues vector (3,) radians -> rotation matrix (3, 3)."""
    return Rotation.from_rotvec(np.array(rvec, dtype=float)).as_matrix()


def matrix_to_rodrigues(R) -> np.ndarray:
    """Rotation matrix (3, 3) -> Rodrigues vector (3,), angle in [0, pi]."""
    return Rotation.from_matrix(np.array(R, dtype=float)).as_rotvec()


def _frozen(value, shape: tuple[int, ...]) -> np.ndarray:
    arr = np.array(value, dtype=float).reshape(shape)
    arr.flags.writeable = False
    return arr


@dataclass(frozen=True, eq=False)
class Camera:
    """One calibrated camera.

    name: str; size: (width, height) pixels; K: (3, 3) camera matrix (skew ignored);
    dist: (5,) k1, k2, p1, p2, k3 (4 values are padded with k3 = 0); rvec: (3,) Rodrigues
    world -> camera, radians; tvec: (3,) world -> camera translation, metres.
    """

    name: str
    size: tuple[int, int]
    K: np.ndarray
    dist: np.ndarray
    rvec: np.ndarray
    tvec: np.ndarray

    def __post_init__(self):
        dist = np.asarray(self.dist, dtype=float).ravel()
        if dist.size == 4:
            dist = np.append(dist, 0.0)
        object.__setattr__(self, "name", str(self.name))
        object.__setattr__(self, "size", (int(self.size[0]), int(self.size[1])))
        object.__setattr__(self, "K", _frozen(self.K, (3, 3)))
        object.__setattr__(self, "dist", _frozen(dist, (5,)))
        object.__setattr__(self, "rvec", _frozen(self.rvec, (3,)))
        object.__setattr__(self, "tvec", _frozen(self.tvec, (3,)))

    def __eq__(self, other) -> bool:
        if not isinstance(other, Camera):
            return NotImplemented
        return (self.name, self.size) == (other.name, other.size) and all(
            np.array_equal(getattr(self, k), getattr(other, k)) for k in ("K", "dist", "rvec", "tvec"))

    def __hash__(self) -> int:
        return hash((self.name, self.size, self.packed().tobytes()))

    @cached_property
    def R(self) -> np.ndarray:
        """World -> camera rotation matrix (3, 3)."""
        return _frozen(rodrigues_to_matrix(self.rvec), (3, 3))

    @property
    def centre(self) -> np.ndarray:
        """Optical centre in world coordinates (3,), metres: ``-R^T t``."""
        return -self.R.T @ self.tvec

    def packed(self) -> np.ndarray:
        """Packed row (21,) (read-only): fx, fy, cx, cy, k1, k2, p1, p2, k3, R (row-major), t."""
        return self._packed

    @cached_property
    def _packed(self) -> np.ndarray:
        K = self.K
        row = np.concatenate([[K[0, 0], K[1, 1], K[0, 2], K[1, 2]], self.dist, self.R.ravel(), self.tvec])
        return _frozen(row, (PACKED_SIZE,))

    def to_camera(self, X) -> np.ndarray:
        """World points (N, 3) metres -> camera-frame points (N, 3) metres."""
        return np.atleast_2d(np.asarray(X, dtype=float)) @ self.R.T + self.tvec

    def project(self, X) -> np.ndarray:
        """World points (N, 3) metres -> pixels (N, 2) (no visibility check)."""
        return projection.project(np.atleast_2d(np.asarray(X, dtype=float)), self.packed())

    def project_jacobian(self, X):
        """World points (N, 3) -> (uv (N, 2), d uv / d X (N, 2, 3) pixels per metre)."""
        return projection.project_jacobian(np.atleast_2d(np.asarray(X, dtype=float)), self.packed())

    @cached_property
    def _max_radius(self) -> float:
        """Largest normalised radius sqrt(x^2 + y^2) that can be visible: 1.25 x the undistorted
        image border, capped where the radial distortion stops being monotonic (its fold)."""
        r = np.linspace(0.0, 20.0, 4001)
        k1, k2, _, _, k3 = self.dist
        rd = r * (1.0 + r**2 * (k1 + r**2 * (k2 + r**2 * k3)))
        falling = np.flatnonzero(np.diff(rd) <= 0)
        fold = r[falling[0]] if falling.size else np.inf
        w, h = self.size
        s = np.linspace(0.0, 1.0, 9)
        border = np.concatenate([np.c_[s * (w - 1), np.zeros(9)], np.c_[s * (w - 1), np.full(9, h - 1)],
                                 np.c_[np.zeros(9), s * (h - 1)], np.c_[np.full(9, w - 1), s * (h - 1)]])
        xy = projection.undistort(border, self.packed())
        world = (np.c_[xy, np.ones(len(xy))] - self.tvec) @ self.R  # X = R^T (X_c - t)
        back = projection.project(world, self.packed())
        if not np.isfinite(xy).all() or np.abs(back - border).max() > 0.5:
            return float(fold)
        return float(min(fold, 1.25 * np.hypot(xy[:, 0], xy[:, 1]).max()))

    def visible(self, X, margin: float = 0.0) -> np.ndarray:
        """Boolean mask (N,): in front of the camera and inside the image (``margin`` pixels in).

        Points far outside the field of view (normalised radius beyond ``_max_radius``) are
        rejected before distortion is applied, so a lens model cannot fold them back in.
        """
        Xc = self.to_camera(X)
        z = Xc[:, 2]
        front = z > 1e-9
        with np.errstate(divide="ignore", invalid="ignore"):
            radius = np.hypot(Xc[:, 0], Xc[:, 1]) / np.where(front, z, 1.0)
        ok = front & (radius <= self._max_radius)
        uv = np.full((len(Xc), 2), np.nan)
        if ok.any():
            uv[ok] = self.project(np.atleast_2d(np.asarray(X, dtype=float))[ok])
        w, h = self.size
        lo, hi_u, hi_v = -0.5 + margin, w - 0.5 - margin, h - 0.5 - margin
        with np.errstate(invalid="ignore"):
            inside = (uv[:, 0] >= lo) & (uv[:, 0] <= hi_u) & (uv[:, 1] >= lo) & (uv[:, 1] <= hi_v)
        return ok & inside


def pack_cameras(cams) -> np.ndarray:
    """List of Camera (or an already packed array) -> packed rows (M, 21) float64."""
    if isinstance(cams, np.ndarray):
        arr = np.asarray(cams, dtype=float)
        if arr.ndim != 2 or arr.shape[1] != PACKED_SIZE:
            raise ValueError(f"packed cameras must have shape (M, {PACKED_SIZE}), got {arr.shape}")
        return arr
    return np.array([c.packed() for c in cams], dtype=float).reshape(-1, PACKED_SIZE)


def look_at_camera(name: str, centre, target, size=(1280, 1024), fov_deg: float = 60.0) -> Camera:
    """A distortion-free camera at ``centre`` (3,) m looking at ``target`` (3,) m, no roll.

    ``fov_deg`` is the horizontal field of view; fx = fy, principal point at the image centre
    ((w - 1) / 2, (h - 1) / 2). Image v points down in the world (world Z is up).
    """
    centre, target = np.asarray(centre, dtype=float), np.asarray(target, dtype=float)
    fwd = target - centre
    right = np.cross(fwd, [0.0, 0.0, 1.0])
    if np.linalg.norm(fwd) < 1e-12 or np.linalg.norm(right) < 1e-9 * np.linalg.norm(fwd):
        raise InputError("camera must not look straight up or down, nor sit on its target",
                         key=f"camera {name}")
    fwd, right = fwd / np.linalg.norm(fwd), right / np.linalg.norm(right)
    R = np.vstack([right, np.cross(fwd, right), fwd])
    w, h = size
    f = 0.5 * w / np.tan(np.radians(fov_deg) / 2.0)
    K = [[f, 0.0, (w - 1) / 2.0], [0.0, f, (h - 1) / 2.0], [0.0, 0.0, 1.0]]
    return Camera(name, (w, h), K, np.zeros(5), matrix_to_rodrigues(R), -R @ centre)


def ring_rig(n: int, radius: float, height: float, look_at=(0.0, 0.0, 1.0), size=(1280, 1024),
             fov_deg: float = 60.0, names=None) -> list[Camera]:
    """``n`` cameras evenly on a horizontal ring of ``radius`` m at ``height`` m (world Z),
    centred above ``look_at`` (3,) m and all looking at it. Camera i sits at azimuth
    2 pi i / n from +X. Names default to cam_1 .. cam_n."""
    if int(n) < 1 or not radius > 0 or not 0 < fov_deg < 180:
        raise InputError(f"ring rig needs n >= 1, radius > 0, 0 < fov < 180 (got n={n}, "
                         f"radius={radius}, fov={fov_deg})")
    names = list(names) if names is not None else [f"cam_{i + 1}" for i in range(n)]
    if len(names) != n or len(set(names)) != n:
        raise InputError(f"ring rig needs {n} distinct names (got {names})")
    target = np.asarray(look_at, dtype=float)
    cams = []
    for i, name in enumerate(names):
        phi = 2.0 * np.pi * i / n
        centre = [target[0] + radius * np.cos(phi), target[1] + radius * np.sin(phi), height]
        cams.append(look_at_camera(name, centre, target, size, fov_deg))
    return cams


def require_visible(cams, X, file: str | None = None) -> None:
    """Raise InputError naming the first camera that sees none of the world points X (N, 3)."""
    X = np.asarray(X, dtype=float).reshape(-1, 3)
    X = X[np.isfinite(X).all(axis=1)]
    for cam in cams:
        if not cam.visible(X).any():
            raise InputError(f"sees none of the {len(X)} points of the capture volume (camera "
                             f"behind or facing away)", file=file, key=f"camera {cam.name}")



# ----------------------------------------------------------------------------- calibration TOML

REQUIRED_KEYS = ("size", "matrix", "distortions", "rotation", "translation")


def _short(value) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


class _Locator:
    """Finds the line of a table header, or of a key inside a table, in the TOML text."""

    def __init__(self, path: Path, text: str):
        self.path, self.lines = str(path), text.splitlines()

    def header(self, table: str) -> int | None:
        pat = re.compile(r"^\s*\[\s*(?:\"%s\"|'%s'|%s)\s*\]" % ((re.escape(table),) * 3))
        return next((i + 1 for i, ln in enumerate(self.lines) if pat.match(ln)), None)

    def key(self, table: str, key: str) -> int | None:
        start = self.header(table)
        if start is None:
            return None
        pat = re.compile(r"^\s*(?:\"%s\"|'%s'|%s)\s*=" % ((re.escape(key),) * 3))
        for i in range(start, len(self.lines)):
            if self.lines[i].lstrip().startswith("["):
                break
            if pat.match(self.lines[i]):
                return i + 1
        return start

    def error(self, table: str, key: str | None, message: str) -> InputError:
        line = self.key(table, key) if key else self.header(table)
        return InputError(message, file=self.path, line=line, key=f"{table}.{key}" if key else table)


# The largest magnitude each key may hold: beyond it a value is a corrupt number, not a camera
# (a rotation vector of norm 1e200 makes R all NaN; a translation of 1e308 overflows projection).
LIMITS = {"size": 1e5, "matrix": 1e7, "distortions": 1e6, "rotation": 100.0, "translation": 1e6}


def _numbers(tbl: dict, table: str, key: str, shapes, loc: _Locator) -> np.ndarray:
    """tbl[key] as a finite float array whose shape is one of ``shapes``, within LIMITS[key]."""
    if key not in tbl:
        raise loc.error(table, None, f"is missing the key '{key}'")
    value = tbl[key]
    want = " or ".join(str(s) for s in shapes)
    try:
        if isinstance(value, (str, bool)) or _has_non_number(value):
            raise TypeError
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise loc.error(table, key, f"must be numbers of shape {want} (got {_short(value)})") from None
    if arr.shape not in shapes:
        raise loc.error(table, key, f"must have shape {want} (got shape {arr.shape})")
    if not np.isfinite(arr).all():
        raise loc.error(table, key, f"must be finite numbers (got {_short(value)})")
    if np.abs(arr).max() > LIMITS[key]:
        raise loc.error(table, key, f"must be within +-{LIMITS[key]:g} (got {_short(value)})")
    if key == "rotation" and np.linalg.norm(arr) > LIMITS[key]:
        raise loc.error(table, key, f"must be a rotation vector of norm <= {LIMITS[key]:g} radians "
                        f"(got norm {np.linalg.norm(arr):g})")
    return arr


def _has_non_number(value) -> bool:
    if isinstance(value, list):
        return any(_has_non_number(v) for v in value)
    return isinstance(value, bool) or not isinstance(value, (int, float))


def _check_matrix(K: np.ndarray, table: str, loc: _Locator) -> None:
    if not np.allclose(K[2], [0.0, 0.0, 1.0], atol=1e-9) or K[1, 0] != 0 or K[2, 0] != 0:
        raise loc.error(table, "matrix", f"must be [[fx, s, cx], [0, fy, cy], [0, 0, 1]] "
                        f"(got {_short(K.tolist())})")
    if abs(np.linalg.det(K)) < 1e-12:
        raise loc.error(table, "matrix", f"is singular (got fx={K[0, 0]}, fy={K[1, 1]})")
    if K[0, 0] <= 0 or K[1, 1] <= 0:
        raise loc.error(table, "matrix", f"focal lengths must be > 0 (got fx={K[0, 0]}, fy={K[1, 1]})")


def _camera_from_table(table: str, tbl, loc: _Locator) -> Camera:
    if not isinstance(tbl, dict):
        raise InputError(f"must be a camera table [{table}] (got {_short(tbl)})", file=loc.path,
                         key=table)
    name = tbl.get("name", table)
    if not isinstance(name, str) or not name.strip():
        raise loc.error(table, "name", f"must be a non-empty string (got {_short(name)})")
    fisheye = tbl.get("fisheye", False)
    if not isinstance(fisheye, bool):
        raise loc.error(table, "fisheye", f"must be true or false (got {_short(fisheye)})")
    if fisheye:
        raise loc.error(table, "fisheye", "fisheye cameras are not supported; calibrate with the "
                        "pinhole + radial-tangential model (got true)")
    size = _numbers(tbl, table, "size", [(2,)], loc)
    if (size <= 0).any() or (size != np.round(size)).any():
        raise loc.error(table, "size", f"must be two positive integers [width, height] (got {size.tolist()})")
    K = _numbers(tbl, table, "matrix", [(3, 3)], loc)
    _check_matrix(K, table, loc)
    dist = _numbers(tbl, table, "distortions", [(4,), (5,)], loc)
    rvec = _numbers(tbl, table, "rotation", [(3,)], loc)
    tvec = _numbers(tbl, table, "translation", [(3,)], loc)
    return Camera(name, (int(size[0]), int(size[1])), K, dist, rvec, tvec)


def read_calibration(path) -> tuple[list[Camera], dict]:
    """Calibration TOML -> (cameras in natural name order, metadata dict).

    Unknown keys in camera tables are ignored; ``[metadata]`` is returned as read.
    """
    path = Path(path)
    text, data = read_toml(path, "calibration file")
    loc = _Locator(path, text)
    metadata = data.get("metadata", {})
    if not isinstance(metadata, dict):
        raise InputError(f"must be a table (got {_short(metadata)})", file=str(path), key="metadata")
    cams = [_camera_from_table(k, v, loc) for k, v in data.items() if k != "metadata"]
    if not cams:
        raise InputError("must contain at least one camera table (got 0 cameras)", file=str(path))
    seen: dict[str, str] = {}
    for table, cam in zip([k for k in data if k != "metadata"], cams):
        if cam.name in seen:
            raise loc.error(table, "name", f"duplicate camera name '{cam.name}' (also in [{seen[cam.name]}])")
        seen[cam.name] = table
    return sorted(cams, key=lambda c: natural_key(c.name)), metadata


def load_calibration(path) -> list[Camera]:
    """Calibration TOML -> cameras in natural name order (cam_2 before cam_10)."""
    return read_calibration(path)[0]


def _toml_array(values) -> str:
    """Inline TOML array in the Pose2Sim style, floats in shortest round-trip form."""
    if isinstance(values, (list, tuple)):
        return "[ " + ", ".join(_toml_array(v) for v in values) + "]"
    return repr(int(values)) if isinstance(values, (int, np.integer)) else repr(float(values))


def calibration_toml(cams, metadata: dict | None = None) -> str:
    """Cameras (and a metadata dict of TOML-serialisable values) -> TOML text in the compact
    layout Pose2Sim and aniposelib write (one table per camera, inline arrays)."""
    import tomli_w

    parts, seen = [], set()
    for cam in cams:
        if cam.name == "metadata" or cam.name in seen:
            raise InputError(f"camera name must be unique and not 'metadata' (got '{cam.name}')")
        seen.add(cam.name)
        rows = [("size", list(cam.size)), ("matrix", cam.K.tolist()), ("distortions", cam.dist.tolist()),
                ("rotation", cam.rvec.tolist()), ("translation", cam.tvec.tolist())]
        text = tomli_w.dumps({cam.name: {"name": cam.name}})
        parts.append(text + "".join(f"{k} = {_toml_array(v)}\n" for k, v in rows) + "fisheye = false\n")
    meta = dict(metadata if metadata is not None else {"adjusted": False, "error": 0.0})
    parts.append(tomli_w.dumps({"metadata": meta}) if meta else "[metadata]\n")
    return "\n".join(parts)


def save_calibration(path, cams, metadata: dict | None = None) -> None:
    """Write cameras to an aniposelib / Pose2Sim TOML file, atomically."""
    from gamodel.io import atomic_write

    text = calibration_toml(cams, metadata)
    with atomic_write(path) as fh:
        fh.write(text)
