"""rigid.Rotation.mean, align_vectors, from_mrp / as_mrp, ** and rigid.Slerp against SciPy
1.10 on the same inputs, and the properties that need no reference."""

import warnings

import numpy as np
import pytest
from conftest import EPS, PI, assert_same_rotations, hard_quats, hard_rotvecs
from scipy.spatial.transform import Rotation as SR
from scipy.spatial.transform import Slerp as SSlerp

import rigid
from rigid import Rotation as R


def clustered(rng, n, spread=0.5):
    """n rotations within about `spread` rad of a random one (a mean with a wide eigen gap)."""
    base = SR.random(random_state=rng.integers(1 << 30))
    return (base * SR.from_rotvec(spread * rng.normal(size=(n, 3)))).as_quat()


def mean_tolerance(q, w):
    """Rounding bound of the eigenvector of K = sum w q q^T: eps |K| / (l4 - l3), times 16 for
    the two solvers' (LAPACK's and Eigen's) own few-eps errors."""
    k = (w[:, None] * q).T @ q
    ev = np.linalg.eigvalsh(k)
    return 16 * EPS * ev[-1] / (ev[-1] - ev[-2])


# -- mean ---------------------------------------------------------------------------------

def test_mean_matches_scipy(rng):
    for n in (1, 2, 7, 200):
        q = clustered(rng, n)
        w = rng.uniform(0.1, 3.0, size=n)
        for weights in (None, w):
            mine, ref = R.from_quat(q).mean(weights), SR.from_quat(q).mean(weights)
            assert mine.single
            tol = mean_tolerance(q, np.ones(n) if weights is None else w)
            assert_same_rotations(mine.as_quat(), ref.as_quat(), tol)
            assert mine.as_quat()[3] >= 0


def test_mean_of_uniform_rotations_matches_scipy(rng):
    q = SR.random(500, random_state=3).as_quat()
    assert_same_rotations(R.from_quat(q).mean().as_quat(), SR.from_quat(q).mean().as_quat(),
                          mean_tolerance(q, np.ones(len(q))))


def test_mean_properties(rng):
    q = clustered(rng, 30)
    r = R.from_quat(q)
    # Independent of the sign of each quaternion; duplicates are weights; weights scale freely.
    signs = rng.choice([-1.0, 1.0], size=(30, 1))
    tol = mean_tolerance(q, np.ones(30))
    assert_same_rotations(R.from_quat(signs * q).mean().as_quat(), r.mean().as_quat(), tol)
    w = rng.integers(1, 4, size=30).astype(float)
    dup = R.from_quat(np.repeat(q, w.astype(int), axis=0))
    assert_same_rotations(r.mean(w).as_quat(), dup.mean().as_quat(), mean_tolerance(q, w))
    assert_same_rotations(r.mean(5 * w).as_quat(), r.mean(w).as_quat(), mean_tolerance(q, w))
    # Bi-invariant: mean(A R_i B) = A mean(R_i) B.
    a, b = R.from_rotvec([0.3, -1.0, 2.0]), R.from_rotvec([-0.7, 0.2, 0.4])
    assert_same_rotations((a * r * b).mean().as_quat(), (a * r.mean() * b).as_quat(), 4 * tol)
    # A zero weight drops the element.
    w0 = np.ones(30)
    w0[:10] = 0
    assert_same_rotations(r.mean(w0).as_quat(), r[10:].mean().as_quat(), 4 * tol)
    one = R.from_rotvec([0.1, 0.2, 0.3])
    assert_same_rotations(one.mean().as_quat(), one.as_quat(), 4 * EPS)
    assert R.from_quat(q.astype(np.float32)).mean().as_quat().dtype == np.float32


@pytest.mark.parametrize("weights, match", [
    ([1.0, -1.0], "non-negative"),
    ([1.0, np.nan], "non-negative"),
    ([0.0, 0.0], "all zero"),
    ([1.0, 2.0, 3.0], "one per element"),
    ([[1.0, 2.0]], r"shape \(N,\)"),
])
def test_mean_bad_weights(weights, match):
    r = R.from_rotvec([[0.1, 0, 0], [0, 0.2, 0]])
    with pytest.raises(ValueError, match="rigid.Rotation.mean"):
        r.mean(weights)
    with pytest.raises(ValueError, match=match):
        r.mean(weights)


def test_mean_not_unique_raises():
    # The identity and a half turn, equally weighted: K = diag(1, 0, 0, 1) has a double top
    # eigenvalue, and every rotation about x between them is a minimiser.
    with pytest.raises(ValueError, match="not unique"):
        R.from_quat([[0, 0, 0, 1.0], [1.0, 0, 0, 0]]).mean()


# -- align_vectors ------------------------------------------------------------------------

def rssd_of(r, a, b, w):
    return np.sqrt(np.sum(w * np.sum((a - r.apply(b)) ** 2, axis=1)))


def test_align_vectors_matches_scipy(rng):
    for n in (3, 10, 300):
        b = rng.normal(size=(n, 3))
        truth = SR.random(random_state=rng.integers(1 << 30))
        a = truth.apply(b) + 0.05 * rng.normal(size=(n, 3))
        w = rng.uniform(0.1, 2.0, size=n)
        for weights in (None, w):
            mine, rssd, sens = R.align_vectors(a, b, weights, return_sensitivity=True)
            ref, _, ref_sens = SR.align_vectors(a, b, weights, return_sensitivity=True)
            assert mine.single
            assert_same_rotations(mine.as_quat(), ref.as_quat(), 64 * EPS)
            ww = np.ones(n) if weights is None else w
            # SciPy 1.10's rssd subtracts sums of squares (it cancels); the reference is the
            # residual of SciPy's rotation.
            assert abs(rssd - rssd_of(ref, a, b, ww)) <= 64 * EPS * np.sqrt(np.sum(ww * (
                np.sum(a ** 2, axis=1) + np.sum(b ** 2, axis=1))))
            assert np.allclose(sens, ref_sens, rtol=1e-12, atol=0)
            r2 = R.align_vectors(a, b, weights)
            assert len(r2) == 2 and np.array_equal(r2[0].as_quat(), mine.as_quat())


def test_align_vectors_exactly_determined(rng):
    for n in (2, 3):
        b = rng.normal(size=(n, 3))
        truth = SR.from_rotvec(rng.normal(size=3))
        a = truth.apply(b)
        mine, rssd = R.align_vectors(a, b)
        ref, _ = SR.align_vectors(a, b)
        assert_same_rotations(mine.as_quat(), truth.as_quat(), 16 * EPS)
        assert_same_rotations(ref.as_quat(), truth.as_quat(), 16 * EPS)
        assert rssd <= 16 * EPS * np.linalg.norm(b)


def test_align_vectors_single_pair(rng):
    a, b = rng.normal(size=3), rng.normal(size=3)
    mine, rssd, sens = R.align_vectors(a[None], b[None], return_sensitivity=True)
    with warnings.catch_warnings():  # SciPy 1.10 warns that the rotation is not unique
        warnings.simplefilter("ignore", UserWarning)
        ref, ref_rssd = SR.align_vectors(a[None], b[None])
    ua, ub = a / np.linalg.norm(a), b / np.linalg.norm(b)
    # Both carry b onto a; rigid's is the smallest such rotation, about b x a.
    assert np.abs(mine.apply(ub) - ua).max() <= 16 * EPS
    assert np.abs(ref.apply(ub) - ua).max() <= 16 * EPS
    angle = np.arctan2(np.linalg.norm(np.cross(ub, ua)), ub @ ua)
    axis = np.cross(ub, ua) / np.linalg.norm(np.cross(ub, ua))
    assert_same_rotations(mine.as_quat(), SR.from_rotvec(angle * axis).as_quat(), 16 * EPS)
    assert abs(rssd - abs(np.linalg.norm(a) - np.linalg.norm(b))) <= 16 * EPS * np.linalg.norm(a)
    assert abs(rssd - ref_rssd) <= 1e-7  # SciPy's rssd cancels: sqrt(eps) accuracy
    assert np.all(np.isinf(sens))
    # (3,) vectors are one pair too.
    assert np.array_equal(R.align_vectors(a, b)[0].as_quat(), mine.as_quat())


@pytest.mark.parametrize("a, b, kw, match", [
    (np.ones((3, 3)), np.ones((2, 3)), {}, "same number"),
    (np.ones((3, 2)), np.ones((3, 2)), {}, "shape"),
    ([[np.nan, 0, 0]], [[1.0, 0, 0]], {}, "non-finite"),
    ([[1.0, 0, 0]], [[1.0, 0, np.inf]], {}, "non-finite"),
    ([[1.0, 0, 0]], [[0, 1.0, 0]], {"weights": [-1.0]}, "non-negative"),
    ([[1.0, 0, 0]], [[0, 1.0, 0]], {"weights": [1.0, 2.0]}, "one per column"),
    (np.zeros((2, 3)), np.zeros((2, 3)), {}, "not unique"),
    (np.zeros((0, 3)), np.zeros((0, 3)), {}, "at least one"),
])
def test_align_vectors_bad_input(a, b, kw, match):
    with pytest.raises(ValueError, match=match):
        R.align_vectors(a, b, **kw)


# -- modified Rodrigues parameters --------------------------------------------------------

def test_from_mrp_matches_scipy(rng):
    p = np.vstack([np.zeros(3), rng.normal(size=(50, 3)), 5 * rng.normal(size=(20, 3)),
                   1e-12 * rng.normal(size=(5, 3)), np.eye(3), -np.eye(3)])
    assert_same_rotations(R.from_mrp(p).as_quat(), SR.from_mrp(p).as_quat(), 4 * EPS)
    assert R.from_mrp(p[1]).single and not R.from_mrp(p[1:2]).single
    # The shadow set -p / |p|^2 is the same rotation.
    q = p[1:40]
    shadow = -q / np.sum(q ** 2, axis=1, keepdims=True)
    assert_same_rotations(R.from_mrp(shadow).as_quat(), R.from_mrp(q).as_quat(), 8 * EPS)


def test_as_mrp_matches_scipy():
    q = np.vstack([hard_quats(), SR.from_rotvec(hard_rotvecs()).as_quat()])
    mine, ref = R.from_quat(q).as_mrp(), SR.from_quat(q).as_mrp()
    n = np.linalg.norm(mine, axis=1)
    assert np.all(n <= 1 + 2 * EPS)  # SciPy's set: |p| <= 1
    half = np.abs(R.from_quat(q).as_quat()[:, 3]) == 0  # p and -p: the same half turn
    assert np.abs(mine[~half] - ref[~half]).max() <= 4 * EPS
    assert np.abs(np.abs(mine[half]) - np.abs(ref[half])).max() <= 4 * EPS
    assert np.allclose(n[half], 1, rtol=0, atol=4 * EPS)
    assert_same_rotations(R.from_mrp(mine).as_quat(), R.from_quat(q).as_quat(), 8 * EPS)
    assert R.from_quat(q[0]).as_mrp().shape == (3,)


def test_mrp_bad_input():
    with pytest.raises(ValueError, match="non-finite"):
        R.from_mrp([np.nan, 0, 0])
    with pytest.raises(ValueError, match="shape"):
        R.from_mrp([[1.0, 2.0]])
    with pytest.raises(ValueError, match="not finite"):
        R.from_mrp([1e200, 1e200, 0])  # |p|^2 overflows


# -- powers -------------------------------------------------------------------------------

def test_pow_matches_rotvec_scaling():
    rv = hard_rotvecs()
    regular = np.linalg.norm(rv, axis=1) < PI - 1e-6  # log is unique below pi
    r = R.from_rotvec(rv)
    for t in (0.5, -0.3, 2.0, 3.7, -2.0, 1e-9):
        ref = SR.from_rotvec(t * SR.from_rotvec(rv[regular]).as_rotvec())
        assert_same_rotations((r ** t).as_quat()[regular], ref.as_quat(), 16 * EPS * max(1, abs(t)))
        # At and near pi the axis is rigid's log's: the reference in rigid's own log.
        ref_all = R.from_rotvec(t * r.as_rotvec())
        assert_same_rotations((r ** t).as_quat(), ref_all.as_quat(), 16 * EPS * max(1, abs(t)))


def test_pow_integers_and_shortcuts(rng):
    r = R.from_rotvec(rng.normal(size=(20, 3)))
    assert_same_rotations((r ** 3).as_quat(), (r * r * r).as_quat(), 32 * EPS)
    assert_same_rotations((r ** -2).as_quat(), (r.inv() * r.inv()).as_quat(), 32 * EPS)
    assert np.array_equal((r ** 1).as_quat(), r.as_quat())
    assert np.array_equal((r ** -1).as_quat(), r.inv().as_quat())
    assert np.array_equal((r ** 0).as_quat(), R.identity(20).as_quat())
    assert_same_rotations((r ** 0.5 * r ** 0.5).as_quat(), r.as_quat(), 16 * EPS)
    one = r[0]
    assert (one ** 0.5).single and (one ** 0).single and not (r[:1] ** 2.5).single
    with pytest.raises(NotImplementedError):
        pow(r, 2, 5)


# -- Slerp --------------------------------------------------------------------------------

def test_slerp_matches_scipy(rng):
    key_t = np.cumsum(rng.uniform(0.1, 2.0, size=8))
    key = SR.random(8, random_state=5)
    t = np.concatenate([key_t, rng.uniform(key_t[0], key_t[-1], size=200)])
    keys = R.from_quat(key.as_quat())
    slerp = rigid.Slerp(key_t, keys)
    mine = slerp(t)
    ref = SSlerp(key_t, key)(t)
    assert_same_rotations(mine.as_quat(), ref.as_quat(), 32 * EPS)
    # At the keyframe times: the keyframes themselves.
    assert np.array_equal(mine[:8].as_quat(), keys.as_quat())
    assert slerp(key_t[2] + 0.01).single and not slerp([key_t[2]]).single
    f32 = rigid.Slerp(key_t, R.from_quat(key.as_quat().astype(np.float32)))(t)
    assert f32.as_quat().dtype == np.float32
    assert_same_rotations(f32.as_quat().astype(float), ref.as_quat(),
                          64 * float(np.finfo(np.float32).eps))


def test_slerp_is_the_geodesic_at_a_constant_rate(rng):
    a, b = R.from_rotvec(rng.normal(size=3)), R.from_rotvec(rng.normal(size=3))
    key = R.concatenate([a, b])
    s = rigid.Slerp([0.0, 2.0], key)
    u = np.linspace(0, 1, 11)
    rel = (a.inv() * b).as_rotvec()
    for ui, r in zip(u, s(2 * u)):
        assert_same_rotations(r.as_quat(), (a * R.from_rotvec(ui * rel)).as_quat(), 16 * EPS)


@pytest.mark.parametrize("times, quats, match", [
    ([0.0, 1.0, 2.0], [[0, 0, 0, 1.0]] * 2, "one time per rotation"),
    ([0.0, 0.0], [[0, 0, 0, 1.0]] * 2, "strictly increasing"),
    ([1.0, 0.0], [[0, 0, 0, 1.0]] * 2, "strictly increasing"),
    ([0.0, np.nan], [[0, 0, 0, 1.0]] * 2, "not finite"),
    ([0.0], [[0, 0, 0, 1.0]], "at least 2"),
    ([[0.0, 1.0]], [[0, 0, 0, 1.0]] * 2, r"shape \(N,\)"),
])
def test_slerp_bad_keyframes(times, quats, match):
    with pytest.raises(ValueError, match=match):
        rigid.Slerp(times, R.from_quat(quats))


def test_slerp_bad_times():
    s = rigid.Slerp([0.0, 1.0], R.from_rotvec([[0, 0, 0], [0.1, 0.2, 0.3]]))
    with pytest.raises(ValueError, match="outside"):
        s(1.5)
    with pytest.raises(ValueError, match="outside"):
        s([0.5, np.nan])
    with pytest.raises(ValueError, match="shape"):
        s([[0.5]])
    with pytest.raises(ValueError, match="sequence"):
        rigid.Slerp([0.0], R.identity())
    with pytest.raises(TypeError):
        rigid.Slerp([0.0, 1.0], [[0, 0, 0, 1.0]] * 2)
