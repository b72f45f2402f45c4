"""The paper's motions: ranges, floor contact, smoothness, determinism, staying in view."""

import numpy as np
import pytest

from gamodel.runtime import loader as model
from gamodel.data.sim import motions as M
from gamodel.data.sim.detections import default_rig

DEG = np.pi / 180


@pytest.fixture(scope="module")
def takes():
    out = {}
    for name, (model_name, fn) in M.MOTIONS.items():
        mod = model.load(model_name)
        out[name] = (mod, fn(mod, fps=60, duration=20.0, seed=0))
    return out


def col(mod, Q, name):
    return Q[:, mod.STATE_NAMES.index(name)]


def mk(mod, X, name):
    return X[:, mod.MARKER_NAMES.index(name)]


@pytest.mark.parametrize("name", sorted(M.MOTIONS))
def test_shape_limits_and_determinism(takes, name):
    mod, Q = takes[name]
    assert Q.shape == (1200, mod.N_STATE) and np.isfinite(Q).all()
    lo, hi = mod.LIMITS[:, 0], mod.LIMITS[:, 1]
    assert ((Q >= lo - 1e-12) & (Q <= hi + 1e-12)).all(), "a joint leaves its YAML limits"
    fn = M.MOTIONS[name][1]
    assert np.array_equal(fn(mod, fps=60, duration=20.0, seed=0), Q)
    other = fn(mod, fps=60, duration=20.0, seed=1)
    assert not np.allclose(other, Q)
    moving = np.ptp(Q, axis=0) > 1e-3                                # small subject variation
    assert np.allclose(np.ptp(other, axis=0)[moving], np.ptp(Q, axis=0)[moving], rtol=0.3)


@pytest.mark.parametrize("name,bound,fps_tol", [("walking", 150.0, 1e-6), ("tap_dance", 800.0, 1e-9),
                                                ("golf", 400.0, 1e-9)])
def test_smooth_no_jumps(takes, name, bound, fps_tol):
    """Angular accelerations (finite differences at 60 fps) stay bounded: no jumps anywhere."""
    mod, Q = takes[name]
    acc = np.abs(np.diff(Q, 2, axis=0)) * 60.0 ** 2
    assert acc.max() < bound
    # and the trajectory sampled at 120 fps agrees with the 60 fps one at shared instants
    fine = M.MOTIONS[name][1](mod, fps=120, duration=20.0, seed=0)
    assert np.abs(fine[::2] - Q).max() < fps_tol


@pytest.mark.parametrize("name,hover", [("walking", 0.02), ("tap_dance", 0.01)])
def test_knees_and_feet(takes, name, hover):
    mod, Q = takes[name]
    for side in "lr":
        assert col(mod, Q, f"{side}_shank_angle").min() >= 0.0      # never hyperextends
    clear = M.floor_clearance(mod, Q)
    assert clear.min() > -1e-6                                      # never through the floor
    assert clear.min(axis=1).max() < hover                          # some foot always near it
    assert np.median(clear.min(axis=1)) < 0.01


def test_walking_gait(takes):
    mod, Q = takes["walking"]
    X = mod.markers_batch(Q)
    vx = np.diff(col(mod, Q, "a_x")) * 60
    cruise = np.abs(vx) > 0.5 * np.abs(vx).max()
    assert 1.2 < np.median(np.abs(vx[cruise])) < 1.36                  # ~1.3 m/s
    assert np.ptp(col(mod, Q, "a_x")) == pytest.approx(3 * 1.3 * 1.1, rel=0.1)   # 3-stride walkway
    hip = -col(mod, Q, "l_thigh_y") / DEG
    knee, ankle = col(mod, Q, "l_shank_angle") / DEG, col(mod, Q, "l_foot_angle") / DEG
    assert 20 < hip.max() < 32 and -20 < hip.min() < -8
    assert 55 < knee.max() < 70 and knee.min() < 6
    assert -20 < ankle.min() < -5 and 10 < ankle.max() < 22
    bob = col(mod, Q, "a_z")[1:][cruise]
    assert 0.01 < np.ptp(bob) < 0.07
    # the legs pass each other (ankle order along X swaps) about twice per stride
    order = np.sign(mk(mod, X, "l_ankle")[:, 0] - mk(mod, X, "r_ankle")[:, 0])
    passes = np.count_nonzero(np.diff(order) != 0)
    assert passes >= 20
    # half-cycle phase offset: right knee curve = left knee curve shifted by half a stride
    assert np.corrcoef(col(mod, Q, "l_shank_angle"), col(mod, Q, "r_shank_angle"))[0, 1] < 0.2


def test_walking_stance_foot_barely_slips(takes):
    """The weighted lowest floor-contact point moves much slower than the body (planted foot)."""
    mod, Q = takes["walking"]
    h = M.floor_clearance(mod, Q)
    w = np.exp(-(h - h.min(axis=1, keepdims=True)) / 0.003)
    w /= w.sum(axis=1, keepdims=True)
    v = np.diff(M._contact_points(mod, Q)[:, :, :2], axis=0) * 60
    slip = np.abs((w[1:, :, None] * v).sum(axis=1))                  # (T-1, 2) m/s
    body = np.abs(np.diff(col(mod, Q, "a_x"))) * 60
    cruise = body > 1.0
    assert np.median(slip[cruise, 0]) < 0.1 * np.median(body[cruise])
    assert np.median(slip[cruise, 1]) < 0.15


def test_walking_cycle_time(takes):
    """During cruise the knee flexion peaks ~1.1 s apart."""
    mod, Q = takes["walking"]
    knee = col(mod, Q, "l_shank_angle")
    peaks = np.flatnonzero((knee[1:-1] > knee[:-2]) & (knee[1:-1] >= knee[2:]) & (knee[1:-1] > 0.9))
    gaps = np.diff(peaks) / 60.0
    assert 1.0 < np.median(gaps) < 1.25


def test_tap_dance_ranges(takes):
    """Origin nearly still; ankle taps at several Hz; toes at several m/s."""
    mod, Q = takes["tap_dance"]
    X = mod.markers_batch(Q)
    assert np.ptp(Q[:, :2], axis=0).max() < 0.1                       # origin nearly still
    f = np.fft.rfftfreq(len(Q), 1 / 60)
    for side in "lr":
        foot = col(mod, Q, f"{side}_foot_angle")
        spec = np.abs(np.fft.rfft(foot - foot.mean()))
        assert 4.0 < f[f > 1.0][spec[f > 1.0].argmax()] < 8.0           # taps at 4-8 Hz
        assert np.ptp(foot) > 30 * DEG and np.ptp(col(mod, Q, f"{side}_thigh_y")) > 30 * DEG
        speed = np.linalg.norm(np.diff(mk(mod, X, f"{side}_toe"), axis=0), axis=1) * 60
        assert 3.0 < np.percentile(speed, 90) and speed.max() < 12.0    # several m/s


def test_tap_dance_fast_but_finite_jerk(takes):
    """Ankle accelerations of hundreds of rad/s^2, yet C2: the largest third difference hardly
    grows from 120 to 240 fps (a jump in acceleration would double it)."""
    mod, Q = takes["tap_dance"]
    acc = np.abs(np.diff(Q, 2, axis=0)) * 60.0 ** 2
    assert acc[:, mod.STATE_NAMES.index("l_foot_angle")].max() > 150.0
    jerk = [np.abs(np.diff(M.tap_dance(mod, fps=r, duration=8.0), 3, axis=0)).max() * r ** 3
            for r in (120, 240)]
    assert jerk[1] < 1.25 * jerk[0]


def test_tap_dance_legs_cross(takes):
    """Each leg crosses in front of the other (ankle beyond the other's, ahead of it) and
    brushes past the standing ankle within 15 cm at speed, in every 4 s bar."""
    mod, Q = takes["tap_dance"]
    X = mod.markers_batch(Q)
    la, ra = mk(mod, X, "l_ankle"), mk(mod, X, "r_ankle")
    bars = np.arange(len(Q)) // (4 * 60)
    left_front = (la[:, 1] < ra[:, 1]) & (la[:, 0] > ra[:, 0] + 0.1)
    right_front = (ra[:, 1] > la[:, 1]) & (ra[:, 0] > la[:, 0] + 0.1)
    gap = np.linalg.norm(la - ra, axis=1)[1:]
    fast = np.maximum(*(np.linalg.norm(np.diff(a, axis=0), axis=1) * 60 for a in (la, ra))) > 1.5
    for b in range(5):
        assert left_front[bars == b].sum() >= 10 and right_front[bars == b].sum() >= 10
        assert (gap[(bars[1:] == b) & fast] < 0.15).any()


def test_tap_dance_markers_pass_close_in_the_images(takes):
    """In the default rig a left and a right marker come within 15 px of each other while both
    are visible, and many times a marker hidden by the other leg lies within 3 px of a visible
    marker's image (where a nearest-neighbour association goes wrong; the gentle dance before
    had 5 such frames in 20 s, this one ~40)."""
    from gamodel.data.sim.detections import hidden_by_body, visible_mask
    mod, Q = takes["tap_dance"]
    X = mod.markers_batch(Q)
    cams, _ = default_rig("tap_dance", 3)
    hidden = hidden_by_body(mod, cams, Q, X)                             # (T, M, N)
    seen = visible_mask(cams, X).transpose(1, 0, 2) & ~hidden
    side = np.array([n[0] for n in mod.MARKER_NAMES])
    other = side[:, None] != side[None, :]
    closest, near_hidden = np.inf, 0
    for m, cam in enumerate(cams):
        uv = cam.project(X.reshape(-1, 3)).reshape(X.shape[0], -1, 2)
        d = np.linalg.norm(uv[:, :, None] - uv[:, None], axis=-1)        # (T, N, N)
        both = seen[:, m, :, None] & seen[:, m, None, :] & other
        closest = min(closest, d[both].min())
        near_hidden += int((hidden[:, m, :, None] & seen[:, m, None, :] & other & (d < 3)).sum())
    assert closest < 15.0
    assert near_hidden > 25


def test_golf(takes):
    mod, Q = takes["golf"]
    X = mod.markers_batch(Q)
    hand_speed = np.linalg.norm(np.diff(mk(mod, X, "r_hand"), axis=0), axis=1) * 60
    assert hand_speed.max() > 6.0                                      # fast downswing
    # arms cross the body: each wrist reaches beyond the opposite shoulder
    assert (mk(mod, X, "l_wrist")[:, 1] < mk(mod, X, "r_shoulder")[:, 1]).any()
    assert (mk(mod, X, "r_wrist")[:, 1] > mk(mod, X, "l_shoulder")[:, 1]).any()
    # both hands on one club
    grip = np.linalg.norm(mk(mod, X, "l_wrist") - mk(mod, X, "r_wrist"), axis=1)
    assert grip.min() > 0.04 and grip.max() < 0.12
    pair = np.linalg.norm(X[:, :, None] - X[:, None], axis=-1) + np.eye(mod.N_MARKER)
    assert pair.min() > 0.04                                           # no two markers coincide
    lh, rh = (mk(mod, X, f"{s}_hand") - mk(mod, X, f"{s}_wrist") for s in "lr")
    cos = np.einsum("ti,ti->t", lh, rh) / np.linalg.norm(lh, axis=1) / np.linalg.norm(rh, axis=1)
    assert cos.min() > 0.98                                            # hands along one grip
    # lead arm nearly straight at the top and at impact, trail elbow folded at the top
    top = np.argmin(col(mod, Q, "l_shoulder_z")[: int(2.8 * 60)])
    assert col(mod, Q, "l_forearm_angle")[top] < 30 * DEG < 60 * DEG < col(mod, Q, "r_forearm_angle")[top]
    turn = col(mod, Q, "l_shoulder_z")
    assert turn.min() < -60 * DEG and turn.max() > 60 * DEG
    assert np.array_equal(turn, col(mod, Q, "r_shoulder_z"))          # rigid shoulder turn
    # one swing every ~2.8 s: address (turn ~ 0) recurs
    assert np.abs(turn[: int(0.3 * 60)]).max() < 1e-6


@pytest.mark.parametrize("name", sorted(M.MOTIONS))
def test_default_rig_sees_everything_for_20_s(takes, name):
    mod, Q = takes[name]
    cams, _ = default_rig(name, 3)
    X = mod.markers_batch(Q).reshape(-1, 3)
    for cam in cams:
        assert cam.visible(X, margin=10.0).all(), f"{cam.name} loses a marker in {name}"


def test_bad_duration():
    from gamodel.errors import InputError
    with pytest.raises(InputError):
        M.walking(model.load("two_legs"), duration=0)


@pytest.mark.parametrize("name", ["walking", "tap_dance"])
def test_legs_do_not_pass_through_each_other(takes, name):
    """Thigh, shank and foot capsules of the two legs never overlap by more than 1 cm."""
    from gamodel.vision.geometry import segment_closest
    mod, Q = takes[name]
    J, ends, radii = mod.joints_batch(Q), mod.SEGMENT_ENDS, mod.SEGMENT_RADII
    names = [s["name"] for s in mod.SEGMENTS]
    for a in ("thigh", "shank", "foot"):
        for b in ("thigh", "shank", "foot"):
            i, j = names.index(f"l_{a}"), names.index(f"r_{b}")
            d, _, _ = segment_closest(J[:, ends[i, 0]], J[:, ends[i, 1]], J[:, ends[j, 0]], J[:, ends[j, 1]])
            assert (d > radii[i] + radii[j] - 0.01).all(), f"l_{a} goes through r_{b}"


@pytest.mark.parametrize("name", sorted(M.MOTIONS))
def test_every_seed_is_valid(name):
    """Subject variation never breaks limits, the floor or marker separation."""
    model_name, fn = M.MOTIONS[name]
    mod = model.load(model_name)
    for seed in range(1, 6):
        Q = fn(mod, fps=30, duration=6.0, seed=seed)
        assert ((Q >= mod.LIMITS[:, 0] - 1e-12) & (Q <= mod.LIMITS[:, 1] + 1e-12)).all()
        if model_name == "two_legs":
            assert M.floor_clearance(mod, Q).min() > -1e-6
        X = mod.markers_batch(Q)
        assert (np.linalg.norm(X[:, :, None] - X[:, None], axis=-1) + np.eye(mod.N_MARKER)).min() > 0.03


@pytest.mark.parametrize("name", sorted(M.MOTIONS))
def test_origin_accelerations_are_human(takes, name):
    """The trunk origin never jolts (|a''| < 2 g; walking's vertical bob is smooth)."""
    mod, Q = takes[name]
    acc = np.linalg.norm(np.diff(Q[:, :3], 2, axis=0), axis=1) * 60.0 ** 2
    assert acc.max() < 20.0
