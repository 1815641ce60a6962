"""The parts of rigid.Rotation written in Python (Euler angles, indexing, random, ...).

The class itself is compiled (rigid._core.Rotation: construction from and conversion to
quaternions, rotation vectors and matrices, composition, inverse, apply, magnitude), so that
a call on one rotation costs no more than SciPy's; the methods here are attached to it.
"""

import functools

import numpy as np

from . import _core

Rotation = _core.Rotation


def _parse_seq(seq, exact):
    """(upper-case intrinsic sequence, extrinsic?) for a SciPy sequence string."""
    if not isinstance(seq, str):
        raise ValueError(f"rigid.Rotation: expected the axis sequence as a string, got {seq!r}")
    return _parse_str(seq, exact)


@functools.lru_cache(maxsize=128)  # parsing is a visible part of a call on one rotation
def _parse_str(seq, exact):
    if not 1 <= len(seq) <= 3 or (exact and len(seq) != 3):
        want = "3 characters" if exact else "1 to 3 characters"
        raise ValueError(f"rigid.Rotation: expected the axis sequence as a string of {want}, "
                         f"got {seq!r}")
    if not (set(seq) <= set("xyz") or set(seq) <= set("XYZ")):
        raise ValueError("rigid.Rotation: expected the axes from 'xyz' (extrinsic) or 'XYZ' "
                         f"(intrinsic), all of one case, got {seq!r}")
    if any(a == b for a, b in zip(seq, seq[1:])):
        raise ValueError(f"rigid.Rotation: expected consecutive axes to differ, got {seq!r}")
    return seq.upper(), seq.islower()


def _dtype_of(x):
    return np.float32 if isinstance(x, np.ndarray) and x.dtype == np.float32 else np.float64


def _from_euler(cls, seq, angles, degrees=False):
    """Rotations from Euler angles (SciPy's from_euler): seq of 1 to 3 axes, upper case
    intrinsic (R = R_a(al) R_b(be) R_c(ga), rotations about the moving axes), lower case
    extrinsic (about the fixed axes, the first applied first). Angles (k,) or (N, k) for k
    axes (a scalar or (N,) for one axis), radians unless degrees=True. ValueError for a
    non-finite angle."""
    s, extrinsic = _parse_seq(seq, exact=False)
    k = len(s)
    a = np.asarray(angles, dtype=_dtype_of(angles))
    if k == 1 and a.ndim <= 1:
        single = a.ndim == 0
        a = a.reshape(-1, 1)
    elif a.ndim in (1, 2) and a.shape[-1] == k:
        single = a.ndim == 1
        a = a.reshape(-1, k)
    else:
        want = "a scalar, (N,) or (N, 1)" if k == 1 else f"({k},) or (N, {k})"
        raise ValueError(f"rigid.Rotation.from_euler: expected angles of shape {want} for the "
                         f"sequence {seq!r}, got shape {a.shape}")
    if degrees:
        a = np.deg2rad(a)
    if extrinsic:  # the extrinsic a-b-c is the intrinsic c-b-a with the angles reversed
        s, a = s[::-1], a[:, ::-1]
    if k < 3:  # pad with zero angles about axes that keep the sequence valid
        axes = ["XYZ".index(c) for c in s]
        while len(axes) < 3:
            axes.append(3 - axes[-1] - axes[-2] if len(axes) == 2 else (axes[-1] + 1) % 3)
        s = "".join("XYZ"[i] for i in axes)
        a = np.concatenate([a, np.zeros((a.shape[0], 3 - k), a.dtype)], axis=1)
    q = _core._euler_to_quat(s, np.ascontiguousarray(a))
    return Rotation._from_raw(q, single)


def _as_euler(self, seq, degrees=False):
    """The principal Euler angles (SciPy's as_euler and ranges: first and third in
    (-pi, pi], the middle in [-pi/2, pi/2] or [0, pi] for proper sequences). At gimbal lock
    the last angle of the sequence as written is 0, as SciPy; see gimbal_locked for the mask
    (no warning). The lock is the middle angle within 4 ulp of it: a rotation 1e-9 from the
    lock is a regular case whose angles reproduce it to a few ulp."""
    s, extrinsic = _parse_seq(seq, exact=True)
    # An extrinsic sequence is the reversed intrinsic one; rigid's Euler::to_extrinsic gives
    # its angles in the order written, with the free angle first at the lock.
    a = _core._euler_from_quat(s[::-1] if extrinsic else s, self._quat, extrinsic)
    if degrees:
        a = np.rad2deg(a)
    return a[0] if self.single else a


def _gimbal_locked(self, seq):
    """True where the rotation is at gimbal lock for seq (the middle angle within 4 ulp of
    +-pi/2, or of 0 or pi for proper sequences): the boolean mask that replaces SciPy's
    warning. A bool for a single rotation."""
    s, extrinsic = _parse_seq(seq, exact=True)
    if extrinsic:
        s = s[::-1]
    m = _core._euler_locked(s, _core._euler_from_quat(s, self._quat))
    return bool(m[0]) if self.single else m


def _random(cls, num=None, rng=None, random_state=None):
    """Uniformly distributed rotations (normalised 4-D normal samples, SciPy's method). rng:
    a numpy Generator or RandomState, a seed, or None; random_state is SciPy's name for it."""
    gen = rng if rng is not None else random_state
    if not isinstance(gen, (np.random.Generator, np.random.RandomState)):
        gen = np.random.default_rng(gen)
    q = gen.normal(size=(1 if num is None else num, 4))
    r = Rotation.from_quat(q)
    return Rotation._from_raw(r._quat, True) if num is None else r


def _concatenate(cls, rotations):
    """One Rotation holding all of `rotations` (a sequence of Rotation) in order."""
    rotations = list(rotations)
    if not all(isinstance(r, Rotation) for r in rotations):
        raise TypeError("rigid.Rotation.concatenate: expected a sequence of Rotation objects")
    q = np.concatenate([r._quat for r in rotations], axis=0) if rotations else np.empty((0, 4))
    return Rotation._from_raw(np.ascontiguousarray(q), False)


def _default_atol(r):
    return 1e-6 if r._quat.dtype == np.float32 else 1e-8


def _approx_equal(self, other, atol=None, degrees=False):
    """|angle of other * self^-1| < atol element by element (SciPy's test; default atol 1e-8
    rad, 1e-6 for float32)."""
    if atol is None:
        atol = _default_atol(self)
    elif degrees:
        atol = np.deg2rad(atol)
    return (other * self.inv()).magnitude() < atol


def _mean(self, weights=None):
    """The chordal L2 mean (SciPy's Rotation.mean): the rotation R minimising
    sum w_i |R - R_i|_F^2, the eigenvector of the largest eigenvalue of sum w_i q_i q_i^T
    (Markley et al. 2007), a single rotation with w >= 0. weights: None (all equal) or (N,),
    finite and non-negative, not all zero. ValueError for bad weights, and where the mean is not
    unique (the largest eigenvalue double: rotations spread symmetrically)."""
    return Rotation._from_raw(_core._mean(self._quat, weights), True)


def _align_vectors(cls, a, b, weights=None, return_sensitivity=False):
    """The rotation R minimising sum w_i |a_i - R b_i|^2 (SciPy's align_vectors: R maps the
    b vectors onto the a vectors), a and b (N, 3) or (3,). Returns (R, rssd) with
    rssd = sqrt(sum w_i |a_i - R b_i|^2), and the 3x3 sensitivity matrix third with
    return_sensitivity=True (infinite where R is not unique). One vector pair (or all parallel)
    gives the smallest rotation carrying b onto a. ValueError for mismatched or bad shapes,
    non-finite vectors, bad weights, or no non-zero weighted vector."""
    q, rssd, sensitivity = _core._align_vectors(a, b, weights)
    r = Rotation._from_raw(q, True)
    return (r, rssd, sensitivity) if return_sensitivity else (r, rssd)


def _from_mrp(cls, mrp):
    """From (3,) or (N, 3) modified Rodrigues parameters p = tan(theta/4) u:
    q = (2 p, 1 - |p|^2) / (1 + |p|^2). Any finite p (|p| > 1 is the shadow set of the same
    rotation). ValueError for a non-finite entry."""
    q, single = _core._from_mrp(mrp)
    return Rotation._from_raw(q, single)


def _as_mrp(self):
    """The modified Rodrigues parameters p = v / (1 + w) of the quaternion with w >= 0, so
    |p| <= 1 (SciPy's choice of the two sets p and -p / |p|^2); |p| = 1 at a half turn."""
    p = _core._as_mrp(self._quat)
    return p[0] if self.single else p


def _pow(self, n, modulus=None):
    """R**n = exp(n log R) for a real n (SciPy's Rotation.__pow__): fractional and negative
    powers along the axis of log R (its choice at exactly a half turn); n = 0, 1, -1 are the
    identity, a copy and the inverse exactly."""
    if modulus is not None:
        raise NotImplementedError("rigid.Rotation.__pow__: modulus is not supported")
    n = float(n)
    if n == 0:
        q = np.zeros_like(self._quat)
        q[:, 3] = 1
    elif n == 1:
        q = self._quat.copy()
    elif n == -1:
        return self.inv()
    else:
        q = _core._pow(self._quat, n)
    return Rotation._from_raw(q, self.single)


def _getitem(self, idx):
    if self.single:
        raise TypeError("Single rotation is not subscriptable")
    q = self._quat[idx]
    if q.ndim == 1:
        return Rotation._from_raw(q.reshape(1, 4).copy(), True)
    return Rotation._from_raw(np.ascontiguousarray(q), False)


def _iter(self):
    if self.single:
        raise TypeError("Single rotation is not iterable")
    for i in range(len(self)):
        yield self[i]


def _repr(self):
    q = self._quat[0] if self.single else self._quat
    return f"Rotation.from_quat({np.array2string(q, separator=', ')})"


def _unpickle(quat, single):
    return Rotation._from_raw(quat, single)


def _reduce(self):
    return (_unpickle, (self._quat, self.single))


Rotation.from_euler = classmethod(_from_euler)
Rotation.as_euler = _as_euler
Rotation.gimbal_locked = _gimbal_locked
Rotation.random = classmethod(_random)
Rotation.concatenate = classmethod(_concatenate)
Rotation.approx_equal = _approx_equal
Rotation.mean = _mean
Rotation.align_vectors = classmethod(_align_vectors)
Rotation.from_mrp = classmethod(_from_mrp)
Rotation.as_mrp = _as_mrp
Rotation.__pow__ = _pow
Rotation.__getitem__ = _getitem
Rotation.__iter__ = _iter
Rotation.__bool__ = lambda self: True
Rotation.__repr__ = _repr
Rotation.__reduce__ = _reduce
