"""rigid.RigidTransform: SciPy 1.16's RigidTransform API over rigid's SE3 batch kernels."""

import numpy as np

from . import _core
from ._rotation import Rotation, _dtype_of

_se3 = _core.se3


class RigidTransform:
    """A batch of rigid transforms p -> R p + t (SciPy 1.16's RigidTransform names), held as
    an (N, 7) array in rigid's layout (qx, qy, qz, qw, tx, ty, tz).

    Exponential coordinates follow SciPy's order in this class: (rx, ry, rz, vx, vy, vz),
    the rotation vector first; rigid.se3 and rigid's C++ API take twists (v, w), linear part
    first. Both mean T = exp([[hat(w), v], [0, 0]]).
    """

    __slots__ = ("_p", "_single")

    def __init__(self, matrix):
        """From a (4, 4) or (N, 4, 4) homogeneous matrix, validated as from_matrix."""
        t = RigidTransform.from_matrix(matrix)
        self._p, self._single = t._p, t._single

    @classmethod
    def _raw(cls, p, single):
        t = object.__new__(cls)
        t._p, t._single = p, single
        return t

    # -- construction ----------------------------------------------------------------------
    @classmethod
    def from_matrix(cls, matrix):
        """From (4, 4) or (N, 4, 4) matrices [[R, t], [0, 1]]: ValueError unless R is a
        rotation within rigid's tolerance and the last row is (0, 0, 0, 1)."""
        m = np.asarray(matrix, dtype=_dtype_of(matrix))
        if m.ndim not in (2, 3):
            raise ValueError("rigid.RigidTransform.from_matrix: expected matrix of shape (4, 4) "
                             f"or (N, 4, 4), got shape {m.shape}")
        p = _se3._from_matrix(m)
        return cls._raw(p.reshape(-1, 7), m.ndim == 2)

    @classmethod
    def from_components(cls, translation, rotation):
        """T = from_translation(translation) * from_rotation(rotation): apply(v) is
        translation + rotation.apply(v). A single transform when both are single."""
        if not isinstance(rotation, Rotation):
            raise TypeError("rigid.RigidTransform.from_components: expected a rigid.Rotation")
        t = np.asarray(translation, dtype=rotation._quat.dtype)
        if t.ndim not in (1, 2) or t.shape[-1] != 3:
            raise ValueError("rigid.RigidTransform.from_components: expected translation of "
                             f"shape (3,) or (N, 3), got shape {t.shape}")
        t2 = t.reshape(-1, 3)
        q = rotation._quat
        n = max(len(q), len(t2))
        if len(q) not in (1, n) or len(t2) not in (1, n):
            raise ValueError("rigid.RigidTransform.from_components: expected as many "
                             f"translations as rotations, got {len(t2)} and {len(q)}")
        p = np.empty((n, 7), q.dtype)
        p[:, :4] = q
        p[:, 4:] = t2
        if not np.isfinite(t2).all():
            raise ValueError("rigid.RigidTransform.from_components: the translation has a "
                             "non-finite entry (NaN or inf); expected finite values")
        return cls._raw(p, rotation.single and t.ndim == 1)

    @classmethod
    def from_rotation(cls, rotation):
        return cls.from_components(np.zeros(3, rotation._quat.dtype), rotation)

    @classmethod
    def from_translation(cls, translation):
        t = np.asarray(translation, dtype=_dtype_of(translation))
        n = None if t.ndim == 1 else len(t.reshape(-1, 3))
        r = Rotation.identity(n)
        if t.dtype == np.float32:
            r = Rotation._from_raw(r._quat.astype(np.float32), r.single)
        return cls.from_components(t, r)

    @classmethod
    def from_exp_coords(cls, exp_coords):
        """exp of (6,) or (N, 6) exponential coordinates in SciPy's order (rx, ry, rz, vx, vy,
        vz): R = exp(r), t = J_l(r) v."""
        e = np.asarray(exp_coords, dtype=_dtype_of(exp_coords))
        if e.ndim not in (1, 2) or e.shape[-1] != 6:
            raise ValueError("rigid.RigidTransform.from_exp_coords: expected exp_coords of "
                             f"shape (6,) or (N, 6), got shape {e.shape}")
        xi = np.concatenate([e[..., 3:], e[..., :3]], axis=-1).reshape(-1, 6)
        if not np.isfinite(xi).all():
            raise ValueError("rigid.RigidTransform.from_exp_coords: non-finite entry (NaN or "
                             "inf); expected finite values")
        return cls._raw(_se3.exp(xi), e.ndim == 1)

    @classmethod
    def identity(cls, num=None):
        p = np.zeros((1 if num is None else num, 7))
        p[:, 3] = 1
        return cls._raw(p, num is None)

    @classmethod
    def concatenate(cls, transforms):
        p = np.concatenate([t._p for t in transforms], axis=0)
        return cls._raw(np.ascontiguousarray(p), False)

    # -- conversion ------------------------------------------------------------------------
    def _out(self, a):
        return a[0] if self._single else a

    def as_matrix(self):
        return self._out(_se3._to_matrix(self._p))

    def as_components(self):
        return self.translation, self.rotation

    def as_exp_coords(self):
        """(rx, ry, rz, vx, vy, vz), SciPy's order: the rotation vector (|r| <= pi) first."""
        xi = _se3.log(self._p)
        return self._out(np.concatenate([xi[:, 3:], xi[:, :3]], axis=1))

    @property
    def rotation(self):
        return Rotation._from_raw(np.ascontiguousarray(self._p[:, :4]), self._single)

    @property
    def translation(self):
        return self._out(self._p[:, 4:].copy())

    @property
    def single(self):
        return self._single

    # -- operations ------------------------------------------------------------------------
    def apply(self, vector, inverse=False):
        """R v + t for each transform and vector (one side may be single), or R^T (v - t)
        with inverse=True."""
        p = _se3._inverse(self._p) if inverse else self._p
        v = np.asarray(vector, dtype=p.dtype)
        out = _se3._transform(p, v)
        return out[0] if self._single and v.ndim == 1 else out

    def inv(self):
        return RigidTransform._raw(_se3._inverse(self._p), self._single)

    def __mul__(self, other):
        """self * other: other applied first (T_ac = T_ab * T_bc)."""
        if not isinstance(other, RigidTransform):
            return NotImplemented
        return RigidTransform._raw(_se3._compose(self._p, other._p),
                                   self._single and other._single)

    def __len__(self):
        if self._single:
            raise TypeError("Single transform has no len")
        return len(self._p)

    def __bool__(self):
        return True

    def __getitem__(self, idx):
        if self._single:
            raise TypeError("Single transform is not subscriptable")
        p = self._p[idx]
        if p.ndim == 1:
            return RigidTransform._raw(p.reshape(1, 7).copy(), True)
        return RigidTransform._raw(np.ascontiguousarray(p), False)

    def __iter__(self):
        for i in range(len(self)):
            yield self[i]

    def __repr__(self):
        return f"RigidTransform.from_matrix({np.array2string(self.as_matrix(), separator=', ')})"
