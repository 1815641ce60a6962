"""rigid.Rotation against SciPy 1.10's Rotation on the same inputs (random and hard), and
the properties that need no reference: round trips, composition order, inverse."""

import pickle
import warnings

import numpy as np
import pytest
from conftest import EPS, PI, assert_same_rotations, hard_quats, hard_rotvecs
from scipy.spatial.transform import Rotation as SR

from rigid import Rotation as R

TAIT_BRYAN = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]
PROPER = ["XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
SEQS = TAIT_BRYAN + PROPER + [s.lower() for s in TAIT_BRYAN + PROPER]


def scipy_euler(seq, r):
    with warnings.catch_warnings():  # SciPy warns at gimbal lock; rigid returns a mask
        warnings.simplefilter("ignore", UserWarning)
        return r.as_euler(seq)


# -- rotation vectors ---------------------------------------------------------------------

def test_from_rotvec_matches_scipy():
    rv = hard_rotvecs()
    assert_same_rotations(R.from_rotvec(rv).as_quat(), SR.from_rotvec(rv).as_quat(), 4 * EPS)
    assert np.allclose(R.from_rotvec(rv, degrees=True).as_matrix(),
                       SR.from_rotvec(rv, degrees=True).as_matrix(), rtol=0, atol=4 * EPS)


def test_as_rotvec_matches_scipy():
    q = np.vstack([hard_quats(), SR.from_rotvec(hard_rotvecs()).as_quat()])
    mine, ref = R.from_quat(q).as_rotvec(), SR.from_quat(q).as_rotvec()
    angle = np.linalg.norm(ref, axis=1)
    regular = angle < PI - 1e-6  # below pi the rotation vector is unique
    err = np.linalg.norm(mine - ref, axis=1)[regular]
    assert err.max() <= 8 * EPS * max(1.0, angle.max())
    # At and near pi, w and -w are (almost) the same rotation: compare as rotations.
    assert_same_rotations(R.from_rotvec(mine[~regular]).as_quat(),
                          SR.from_rotvec(ref[~regular]).as_quat(), 8 * EPS)
    assert np.all(np.linalg.norm(mine, axis=1) <= PI * (1 + 2 * EPS))
    assert np.allclose(R.from_quat(q).as_rotvec(degrees=True), np.rad2deg(mine), rtol=2 * EPS,
                       atol=0)


def test_rotvec_round_trip_at_tiny_angles():
    for t in (0.0, 1e-300, 1e-12, 1e-8):
        w = np.array([t, -2 * t, 0.5 * t])
        assert np.allclose(R.from_rotvec(w).as_rotvec(), w, rtol=4 * EPS, atol=0)


# -- quaternions --------------------------------------------------------------------------

def test_from_quat_normalises_as_scipy():
    q = hard_quats()
    mine, ref = R.from_quat(q).as_quat(), SR.from_quat(q).as_quat()
    assert np.abs(mine - ref).max() <= 2 * EPS  # same representative: the sign is kept
    assert np.allclose(np.linalg.norm(mine, axis=1), 1, rtol=0, atol=2 * EPS)


def test_scalar_first_and_canonical():
    q = hard_quats()
    wxyz = np.roll(q, 1, axis=1)
    a = R.from_quat(wxyz, scalar_first=True)
    assert np.array_equal(a.as_quat(), R.from_quat(q).as_quat())
    assert np.array_equal(a.as_quat(scalar_first=True), np.roll(a.as_quat(), 1, axis=1))
    c = a.as_quat(canonical=True)
    # SciPy's rule: w > 0, or w = 0 and the first non-zero of x, y, z positive.
    for row, orig in zip(c, a.as_quat()):
        lead = next(v for v in (row[3], row[0], row[1], row[2]) if v != 0)
        assert lead > 0
        assert np.array_equal(row, orig) or np.array_equal(row, -orig)


# -- matrices -----------------------------------------------------------------------------

def test_matrix_round_trips_and_matches_scipy():
    q = np.vstack([hard_quats(), SR.from_rotvec(hard_rotvecs()).as_quat()])
    m_ref = SR.from_quat(q).as_matrix()
    r = R.from_quat(q)
    assert np.abs(r.as_matrix() - m_ref).max() <= 4 * EPS
    assert_same_rotations(R.from_matrix(m_ref).as_quat(), SR.from_matrix(m_ref).as_quat(),
                          4 * EPS)
    assert R.from_matrix(m_ref[0]).single and R.from_matrix(m_ref[0]).as_matrix().shape == (3, 3)


def test_from_matrix_validates_and_project_is_the_nearest_rotation(rng):
    m = SR.random(20, random_state=1).as_matrix() + 1e-3 * rng.normal(size=(20, 3, 3))
    with pytest.raises(ValueError, match="not orthonormal"):
        R.from_matrix(m)
    with pytest.raises(ValueError, match="project"):
        R.from_matrix(m)
    # The nearest rotation in the Frobenius norm: U V^T of the SVD (no reflections here).
    u, _, vt = np.linalg.svd(m)
    assert np.abs(R.project(m).as_matrix() - u @ vt).max() <= 16 * EPS
    with pytest.raises(ValueError, match="reflection|det"):
        R.from_matrix(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError, match="non-finite"):
        R.from_matrix(np.full((3, 3), np.nan))
    with pytest.raises(ValueError):
        R.project(np.zeros((3, 3)))


# -- Euler angles -------------------------------------------------------------------------

@pytest.mark.parametrize("seq", SEQS)
def test_euler_matches_scipy_away_from_lock(seq, rng):
    ang = rng.uniform(-PI, PI, size=(200, 3))
    ang[:, 1] = rng.uniform(0.05, PI - 0.05, 200) if seq.upper() in PROPER else \
        rng.uniform(-PI / 2 + 0.05, PI / 2 - 0.05, 200)
    mine, ref = R.from_euler(seq, ang), SR.from_euler(seq, ang)
    assert np.abs(mine.as_matrix() - ref.as_matrix()).max() <= 8 * EPS
    back = mine.as_euler(seq)
    assert np.abs(back - scipy_euler(seq, ref)).max() <= 16 * EPS
    assert np.abs(back - ang).max() <= 16 * EPS  # the principal solution is the input
    assert not mine.gimbal_locked(seq).any()
    assert np.allclose(mine.as_euler(seq, degrees=True), np.rad2deg(back), rtol=2 * EPS, atol=0)
    assert np.abs(R.from_euler(seq, np.rad2deg(ang), degrees=True).as_matrix()
                  - ref.as_matrix()).max() <= 8 * EPS


def lock_values(seq):
    return [0.0, PI] if seq.upper() in PROPER else [PI / 2, -PI / 2]


@pytest.mark.parametrize("seq", SEQS)
def test_euler_at_gimbal_lock(seq, rng):
    for be in lock_values(seq):
        ang = rng.uniform(-PI, PI, size=(50, 3))
        ang[:, 1] = be
        mine = R.from_euler(seq, ang)
        assert mine.gimbal_locked(seq).all()
        e = mine.as_euler(seq)
        assert np.all(e[:, 2] == 0)  # the last angle as written, as SciPy
        # The angles reproduce the rotation, and SciPy's (ga = 0 too) are the same rotation.
        assert_same_rotations(R.from_euler(seq, e).as_quat(), mine.as_quat(), 8 * EPS)
        ref = scipy_euler(seq, SR.from_euler(seq, ang))
        assert_same_rotations(R.from_euler(seq, ref).as_quat(), mine.as_quat(), 1e-7)
        assert np.abs(SR.from_euler(seq, e).as_matrix() - SR.from_euler(seq, ang).as_matrix()
                      ).max() <= 8 * EPS


@pytest.mark.parametrize("seq", SEQS)
def test_euler_1e9_from_lock_is_regular(seq, rng):
    for be in lock_values(seq):
        for d in (1e-9, -1e-9):
            ang = rng.uniform(-3, 3, size=(20, 3))
            ang[:, 1] = be + d
            r = R.from_euler(seq, ang)
            assert not r.gimbal_locked(seq).any()
            e = r.as_euler(seq)
            # rigid: a regular case, reproduced to a few ulp (SciPy's 1e-7 window does not).
            assert np.abs(R.from_euler(seq, e).as_matrix() - r.as_matrix()).max() <= 16 * EPS


def test_euler_single_and_short_sequences():
    r = R.from_euler("ZXY", [0.1, 0.2, 0.3])
    assert r.single and r.as_euler("ZXY").shape == (3,)
    assert isinstance(r.gimbal_locked("ZXY"), bool)
    for seq, ang in [("x", 0.3), ("Z", [0.1, 0.2]), ("xy", [0.1, 0.2]), ("YZ", [[0.1, 0.2]]),
                     ("z", [[0.5]])]:
        mine, ref = R.from_euler(seq, ang), SR.from_euler(seq, ang)
        assert mine.single == ref.single
        assert np.abs(mine.as_matrix() - ref.as_matrix()).max() <= 4 * EPS


# -- composition, inverse, apply ----------------------------------------------------------

def test_composition_order_inverse_and_apply(rng):
    a_rv, b_rv = rng.normal(size=(30, 3)), rng.normal(size=(30, 3))
    a, b = R.from_rotvec(a_rv), R.from_rotvec(b_rv)
    sa, sb = SR.from_rotvec(a_rv), SR.from_rotvec(b_rv)
    v = rng.normal(size=(30, 3))
    # a * b applies b first.
    assert np.abs((a * b).apply(v) - a.apply(b.apply(v))).max() <= 16 * EPS
    assert np.abs((a * b).as_matrix() - (sa * sb).as_matrix()).max() <= 8 * EPS
    assert np.abs((a[3] * b).as_matrix() - (sa[3] * sb).as_matrix()).max() <= 8 * EPS
    assert np.abs((a * b[3]).as_matrix() - (sa * sb[3]).as_matrix()).max() <= 8 * EPS
    assert (a[0] * b[1]).single and not (a[0:1] * b[1]).single
    assert np.abs(a.inv().as_matrix() - sa.inv().as_matrix()).max() <= 2 * EPS
    assert np.abs((a * a.inv()).magnitude()).max() <= 8 * EPS
    for inverse in (False, True):
        for ri, si, vi in [(a, sa, v), (a[2], sa[2], v), (a, sa, v[4]), (a[2], sa[2], v[4])]:
            mine, ref = ri.apply(vi, inverse=inverse), si.apply(vi, inverse=inverse)
            assert mine.shape == ref.shape
            assert np.abs(mine - ref).max() <= 16 * EPS
    with pytest.raises(ValueError):
        a * b[:5]
    with pytest.raises(ValueError):
        a.apply(v[:5])


def test_magnitude_approx_equal_and_container_protocol(rng):
    rv = np.vstack([hard_rotvecs(), rng.normal(size=(10, 3))])
    a, s = R.from_rotvec(rv), SR.from_rotvec(rv)
    assert np.abs(a.magnitude() - s.magnitude()).max() <= 8 * EPS
    assert isinstance(a[0].magnitude(), float)
    assert a.approx_equal(R.from_quat(-a.as_quat())).all()
    assert not a[1:].approx_equal(a[:-1]).all()
    assert len(a) == len(rv)
    assert np.array_equal(a[5:9].as_quat(), a.as_quat()[5:9])
    assert [r.as_quat().tolist() for r in a[:3]] == a.as_quat()[:3].tolist()
    c = R.concatenate([a[:2], a[4], a[7:9]])
    assert len(c) == 5 and np.array_equal(c.as_quat(), a.as_quat()[[0, 1, 4, 7, 8]])
    with pytest.raises(TypeError):
        len(a[0])
    with pytest.raises(TypeError):
        a[0][0]
    assert bool(a[0])
    p = pickle.loads(pickle.dumps(a))
    assert np.array_equal(p.as_quat(), a.as_quat()) and p.single == a.single


def test_identity_and_random():
    assert R.identity().single and np.array_equal(R.identity().as_quat(), [0, 0, 0, 1])
    assert np.array_equal(R.identity(3).as_matrix(), np.broadcast_to(np.eye(3), (3, 3, 3)))
    r = R.random(1000, rng=3)
    assert np.allclose(np.linalg.norm(r.as_quat(), axis=1), 1, atol=2 * EPS)
    assert np.array_equal(r.as_quat(), R.random(1000, rng=3).as_quat())
    assert R.random().single
    # Uniform on SO3: the mean rotation matrix of uniform rotations is zero.
    assert np.abs(r.as_matrix().mean(axis=0)).max() < 0.1


# -- dtypes, layouts, bad input -----------------------------------------------------------

def test_float32_uses_the_float_kernels(rng):
    rv = rng.normal(size=(100, 3))
    r32 = R.from_rotvec(rv.astype(np.float32))
    assert r32.as_quat().dtype == np.float32 and r32.as_matrix().dtype == np.float32
    eps32 = float(np.finfo(np.float32).eps)
    ref = SR.from_rotvec(rv.astype(np.float32).astype(np.float64))
    assert np.abs(r32.as_matrix() - ref.as_matrix()).max() <= 8 * eps32
    e = r32.as_euler("ZXY")
    assert e.dtype == np.float32
    assert np.abs(R.from_euler("ZXY", e).as_matrix() - r32.as_matrix()).max() <= 16 * eps32
    mixed = r32 * R.from_rotvec(rv)
    assert mixed.as_quat().dtype == np.float64


def test_any_layout_is_converted_once(rng):
    rv = rng.normal(size=(10, 6))
    strided = rv[:, ::2]  # not C-contiguous
    assert np.array_equal(R.from_rotvec(strided).as_quat(),
                          R.from_rotvec(np.ascontiguousarray(strided)).as_quat())
    assert np.array_equal(R.from_rotvec(strided.tolist()).as_quat(),
                          R.from_rotvec(np.ascontiguousarray(strided)).as_quat())
    assert np.array_equal(R.from_rotvec([1, 2, 3]).as_quat(),
                          R.from_rotvec([1.0, 2.0, 3.0]).as_quat())


@pytest.mark.parametrize("call, match", [
    (lambda: R.from_rotvec([[1.0, 2.0]]), r"shape \(3,\) or \(N, 3\)"),
    (lambda: R.from_rotvec(np.zeros((2, 2, 3))), "shape"),
    (lambda: R.from_rotvec([np.nan, 0, 0]), "non-finite"),
    (lambda: R.from_rotvec([np.inf, 0, 0]), "non-finite"),
    (lambda: R.from_rotvec("abc"), "expected"),
    (lambda: R.from_quat([0.0, 0, 0, 0]), "non-zero finite"),
    (lambda: R.from_quat([np.nan, 0, 0, 1]), "non-zero finite"),
    (lambda: R.from_quat([1.0, 0, 0]), "shape"),
    (lambda: R.from_matrix(np.eye(4)), "shape"),
    (lambda: R.from_matrix(2 * np.eye(3)), "orthonormal"),
    (lambda: R.from_euler("ZXQ", [0, 0, 0]), "axes"),
    (lambda: R.from_euler("ZZY", [0, 0, 0]), "consecutive"),
    (lambda: R.from_euler("ZxY", [0, 0, 0]), "one case"),
    (lambda: R.from_euler("ZXY", [0, 0]), "shape"),
    (lambda: R.from_euler("ZXY", [0, np.nan, 0]), "non-finite"),
    (lambda: R.identity().as_euler("ZX"), "3 characters"),
    (lambda: R.identity(2).apply(np.zeros((3, 3))), "as many vectors"),
    (lambda: R.identity().apply([1.0, 2.0]), "shape"),
])
def test_bad_input_raises_value_error(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_one_rotation_agrees_with_the_batch(rng):
    # One element takes the scalar API, more take the block kernels: the same rotations.
    rv = np.vstack([hard_rotvecs(), rng.normal(size=(20, 3))])
    r = R.from_rotvec(rv)
    v = rng.normal(size=3)
    for i in range(0, len(rv), 7):
        one = R.from_rotvec(rv[i])
        assert_same_rotations(one.as_quat(), r.as_quat()[i], 4 * EPS)
        assert np.abs(one.as_matrix() - r.as_matrix()[i]).max() <= 4 * EPS
        assert np.abs(r[i].apply(v) - r.apply(v)[i]).max() <= 16 * EPS
        assert np.abs((r[i] * r[i]).as_matrix() - (r * r).as_matrix()[i]).max() <= 8 * EPS
        if np.linalg.norm(rv[i]) < PI - 1e-6:
            assert np.abs(r[i].as_rotvec() - r.as_rotvec()[i]).max() <= 8 * EPS * max(
                1, np.linalg.norm(rv[i]))


def test_quaternions_of_extreme_norm_are_normalised():
    for s in (1e-300, 1e-160, 1e160, 1e300):
        q = s * np.array([1.0, -2.0, 3.0, 0.5])
        assert np.abs(R.from_quat(q).as_quat() - q / np.linalg.norm(q / s) / s).max() <= 4 * EPS


@pytest.mark.parametrize("seq", ["ZXY", "yxz", "xyz"])
def test_float32_euler_at_the_lock(seq):
    ang = np.array([[0.4, np.pi / 2, 0.3], [0.4, -np.pi / 2, -0.3]], np.float32)
    r = R.from_euler(seq, ang)
    assert r.gimbal_locked(seq).all()
    e = r.as_euler(seq)
    assert e.dtype == np.float32 and np.all(e[:, 2] == 0)
    eps32 = float(np.finfo(np.float32).eps)
    assert np.abs(R.from_euler(seq, e).as_matrix() - r.as_matrix()).max() <= 8 * eps32


def test_approx_equal_and_concatenate_match_scipy(rng):
    rv = rng.normal(size=(40, 3))
    near = rv + rng.choice([0.0, 1e-10, 1e-6], size=(40, 1)) * rng.normal(size=(40, 3))
    a, b, sa, sb = R.from_rotvec(rv), R.from_rotvec(near), SR.from_rotvec(rv), SR.from_rotvec(near)
    # SciPy 1.10 has no approx_equal; its later definition: |angle(other * self^-1)| < atol.
    assert np.array_equal(a.approx_equal(b), (sb * sa.inv()).magnitude() < 1e-8)
    assert np.array_equal(a.approx_equal(b, atol=1e-4, degrees=True),
                          (sb * sa.inv()).magnitude() < np.deg2rad(1e-4))
    assert 0 < a.approx_equal(b).sum() < len(a)
    assert np.abs(R.concatenate([a, b[3]]).as_matrix()
                  - SR.concatenate([sa, sb[3]]).as_matrix()).max() <= 4 * EPS
