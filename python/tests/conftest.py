"""Shared inputs of the rigid Python tests: random and hard rotations, and comparisons of
rotations as rotations (q and -q, the free angle at gimbal lock)."""

import numpy as np
import pytest

import rigid  # noqa: F401  (the built package on PYTHONPATH, see python/CMakeLists.txt)

EPS = np.finfo(np.float64).eps
PI = np.pi


def hard_rotvecs():
    """Angles 0, 1e-12, pi - 1e-9 and exactly pi about assorted axes, and random ones."""
    rng = np.random.default_rng(7)
    axes = np.vstack([np.eye(3), -np.eye(3), rng.normal(size=(6, 3))])
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    out = [np.zeros(3)]
    for t in (1e-12, 1e-6, 1.0, PI - 1e-9, PI):
        out.extend(t * axes)
    out.extend(rng.normal(size=(50, 3)))
    return np.array(out)


def hard_quats():
    """Unit, non-unit, negative-w and w = 0 quaternions (x, y, z, w)."""
    rng = np.random.default_rng(8)
    q = rng.normal(size=(40, 4))
    q[:10, 3] = 0.0  # half turns
    q[10:20, 3] = -np.abs(q[10:20, 3])  # negative w
    q[20:30] *= rng.uniform(1e-3, 1e3, size=(10, 1))  # not unit
    return np.vstack([q, [[0, 0, 0, 1], [0, 0, 0, -1], [1, 0, 0, 0], [0, 0, 0, 2.5]]])


def same_rotation_quats(a, b):
    """|a . b| per row: 1 when a and b are the same rotation (q or -q)."""
    return np.abs(np.sum(np.asarray(a) * np.asarray(b), axis=-1))


def assert_same_rotations(qa, qb, atol=8 * EPS):
    qa, qb = np.atleast_2d(qa), np.atleast_2d(qb)
    # |q1 - q2| or |q1 + q2|, whichever is the same representative: the distance in R^4.
    d = np.minimum(np.linalg.norm(qa - qb, axis=1), np.linalg.norm(qa + qb, axis=1))
    assert d.max() <= atol, f"max quaternion distance {d.max():.3g} > {atol:.3g}"


@pytest.fixture
def rng():
    return np.random.default_rng(2024)
