"""rigid.so3, rigid.se3, rigid.euler and rigid.RigidTransform: against SciPy (Rotation,
RigidTransform's definition T = expm(hat)), numerical differentiation and identities."""

import numpy as np
import pytest
from conftest import EPS, assert_same_rotations, hard_rotvecs
from scipy.linalg import expm
from scipy.spatial.transform import Rotation as SR

import rigid
from rigid import RigidTransform as RT
from rigid import Rotation as R


def hat3(w):
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def vee3(m):
    return np.array([m[2, 1], m[0, 2], m[1, 0]])


def hat6(xi):  # rigid's twist order (v, w)
    m = np.zeros((4, 4))
    m[:3, :3], m[:3, 3] = hat3(xi[3:]), xi[:3]
    return m


def test_so3_exp_log_any_leading_shape():
    rv = hard_rotvecs()[:60].reshape(3, 4, 5, 3)
    q = rigid.so3.exp(rv)
    assert q.shape == (3, 4, 5, 4)
    assert_same_rotations(q.reshape(-1, 4), SR.from_rotvec(rv.reshape(-1, 3)).as_quat(), 4 * EPS)
    assert rigid.so3.log(q).shape == (3, 4, 5, 3)
    assert_same_rotations(rigid.so3.exp(rigid.so3.log(q)).reshape(-1, 4), q.reshape(-1, 4),
                          8 * EPS)


def test_so3_right_jacobian_by_numerical_differentiation(rng):
    h = 1e-6
    for w in np.vstack([rng.normal(size=(5, 3)), [[0, 0, 0], [1e-9, 0, 0], [0, 3.1, 0]]]):
        jr = rigid.so3.right_jacobian(w)
        num = np.zeros((3, 3))
        r0_inv = SR.from_rotvec(w).inv()
        for k in range(3):
            d = np.zeros(3)
            d[k] = h
            # exp(w + d) ~ exp(w) exp(J_r d): J_r d = log(exp(w)^-1 exp(w + d)), central.
            num[:, k] = ((r0_inv * SR.from_rotvec(w + d)).as_rotvec()
                         - (r0_inv * SR.from_rotvec(w - d)).as_rotvec()) / (2 * h)
        assert np.abs(jr - num).max() < 1e-8
        assert np.abs(rigid.so3.right_jacobian_inverse(w) @ jr - np.eye(3)).max() < 1e-13
    assert rigid.so3.right_jacobian(np.zeros((2, 5, 3))).shape == (2, 5, 3, 3)


def test_se3_exp_is_the_matrix_exponential_and_log_inverts_it(rng):
    xi = np.vstack([rng.normal(size=(20, 6)), np.zeros(6), [1, 2, 3, 1e-10, 0, 0]])
    p = rigid.se3.exp(xi)
    for xi_i, p_i in zip(xi, p):
        m = expm(hat6(xi_i))
        assert np.abs(R.from_quat(p_i[:4]).as_matrix() - m[:3, :3]).max() < 1e-13
        assert np.abs(p_i[4:] - m[:3, 3]).max() < 1e-13 * max(1, np.abs(xi_i).max())
    back = rigid.se3.log(p)
    small = np.linalg.norm(xi[:, 3:], axis=1) < np.pi
    assert np.abs(back[small] - xi[small]).max() < 1e-13


def test_se3_adjoint_conjugates_twists(rng):
    p = rigid.se3.exp(rng.normal(size=(10, 6)))
    ad = rigid.se3.adjoint(p)
    assert ad.shape == (10, 6, 6)
    for p_i, ad_i in zip(p, ad):
        t = np.eye(4)
        t[:3, :3], t[:3, 3] = R.from_quat(p_i[:4]).as_matrix(), p_i[4:]
        xi = rng.normal(size=6)
        m = t @ hat6(xi) @ np.linalg.inv(t)  # vee(T hat(xi) T^-1) = Ad_T xi
        assert np.abs(ad_i @ xi - np.concatenate([m[:3, 3], vee3(m[:3, :3])])).max() < 1e-13


@pytest.mark.parametrize("seq", ["ZXY", "XYZ", "ZYZ", "xyz", "zxz", "yxz"])
def test_body_rate_matrix_by_numerical_differentiation(seq, rng):
    h = 1e-6
    for _ in range(5):
        ang = rng.uniform(-1.2, 1.2, size=3)
        ang[1] = ang[1] + (1.6 if seq.upper()[0] == seq.upper()[2] else 0.0)
        rates = rng.normal(size=3)
        rp = SR.from_euler(seq, ang + h * rates).as_matrix()
        rm = SR.from_euler(seq, ang - h * rates).as_matrix()
        r0 = SR.from_euler(seq, ang).as_matrix()
        w_b = vee3(r0.T @ (rp - rm) / (2 * h))  # w_b = vee(R^T Rdot)
        e = rigid.euler.body_rate_matrix(seq, ang)
        assert np.abs(e @ rates - w_b).max() < 1e-8
    assert rigid.euler.body_rate_matrix(seq, np.zeros((4, 2, 3))).shape == (4, 2, 3, 3)


def test_headline_zxy_body_rates_closed_form(rng):
    # CONVENTIONS.md: in (phi, theta, psi) order [p q r] = [[c th, 0, -c ph s th], [0, 1, s ph],
    # [s th, 0, c ph c th]] (phidot, thetadot, psidot); ZXY stores (psi, phi, theta).
    psi, ph, th = rng.uniform(-1, 1, 3)
    e = rigid.euler.body_rate_matrix("ZXY", [psi, ph, th])
    c, s = np.cos, np.sin
    ref = np.array([[c(th), 0, -c(ph) * s(th)], [0, 1, s(ph)], [s(th), 0, c(ph) * c(th)]])
    assert np.abs(e[:, [1, 2, 0]] - ref).max() <= 4 * EPS


# -- RigidTransform -----------------------------------------------------------------------

def test_rigid_transform_exp_coords_follow_scipy_order(rng):
    ec = rng.normal(size=(15, 6))  # (rx, ry, rz, vx, vy, vz)
    t = RT.from_exp_coords(ec)
    for e, m in zip(ec, t.as_matrix()):
        tau = np.zeros((4, 4))
        tau[:3, :3], tau[:3, 3] = hat3(e[:3]), e[3:]
        assert np.abs(m - expm(tau)).max() < 1e-13
    small = np.linalg.norm(ec[:, :3], axis=1) < np.pi
    assert np.abs(t.as_exp_coords()[small] - ec[small]).max() < 1e-13
    assert RT.from_exp_coords(ec[0]).single and RT.from_exp_coords(ec[0]).as_matrix().shape == (4, 4)


def test_rigid_transform_composition_inverse_apply(rng):
    a = RT.from_exp_coords(rng.normal(size=(10, 6)))
    b = RT.from_exp_coords(rng.normal(size=(10, 6)))
    v = rng.normal(size=(10, 3))
    assert np.abs((a * b).as_matrix() - a.as_matrix() @ b.as_matrix()).max() < 1e-14
    assert np.abs((a[2] * b).as_matrix() - a.as_matrix()[2] @ b.as_matrix()).max() < 1e-14
    assert np.abs((a * b[2]).as_matrix() - a.as_matrix() @ b.as_matrix()[2]).max() < 1e-14
    assert np.abs((a * a.inv()).as_matrix() - np.eye(4)).max() < 1e-14
    m = a.as_matrix()
    ref = np.einsum("nij,nj->ni", m[:, :3, :3], v) + m[:, :3, 3]
    assert np.abs(a.apply(v) - ref).max() < 1e-14
    assert np.abs(a.apply(ref, inverse=True) - v).max() < 1e-13
    assert np.abs(a[1].apply(v) - (v @ m[1, :3, :3].T + m[1, :3, 3])).max() < 1e-14
    assert a[1].apply(v[0]).shape == (3,)


def test_rigid_transform_components_and_matrix(rng):
    rot = R.from_rotvec(rng.normal(size=(5, 3)))
    tr = rng.normal(size=(5, 3))
    t = RT.from_components(tr, rot)
    v = rng.normal(size=3)
    assert np.abs(t.apply(v) - (tr + rot.apply(v))).max() < 1e-14
    assert np.array_equal(t.translation, tr)
    assert_same_rotations(t.rotation.as_quat(), rot.as_quat(), 0)
    back = RT.from_matrix(t.as_matrix())
    assert np.abs(back.as_matrix() - t.as_matrix()).max() < 1e-15
    assert np.abs((RT.from_translation(tr) * RT.from_rotation(rot)).as_matrix()
                  - t.as_matrix()).max() < 1e-15
    assert len(t) == 5 and t[0].single and len(RT.concatenate([t, t[1]])) == 6
    assert RT.identity().single and np.array_equal(RT.identity(2).as_matrix()[1], np.eye(4))
    bad = t.as_matrix()[0].copy()
    bad[3] = [0, 0, 1, 1]
    with pytest.raises(ValueError):
        RT.from_matrix(bad)
    bad = t.as_matrix()[0].copy()
    bad[:3, :3] *= 2
    with pytest.raises(ValueError, match="orthonormal"):
        RT.from_matrix(bad)
    with pytest.raises(ValueError, match="shape"):
        RT.from_exp_coords(np.zeros(5))
