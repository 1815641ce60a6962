"""rigid.Slerp: keyframe interpolation of rotations (SciPy's scipy.spatial.transform.Slerp)
over rigid::Slerp."""

import numpy as np

from . import _core
from ._rotation import Rotation


class Slerp:
    """Spherical linear interpolation between keyframe rotations at strictly increasing times
    (at least two): between t_i <= t <= t_{i+1} the rotation is R_i exp(u log(R_i^-1 R_{i+1})),
    u = (t - t_i) / (t_{i+1} - t_i), the shorter arc at a constant rate (SciPy's Slerp).
    ValueError for fewer than two rotations, a count of times other than that of rotations,
    non-finite or not strictly increasing times."""

    def __init__(self, times, rotations):
        if not isinstance(rotations, Rotation):
            raise TypeError("rigid.Slerp: expected rotations as a rigid.Rotation, got "
                            f"{type(rotations).__name__}")
        if rotations.single:
            raise ValueError("rigid.Slerp: expected a sequence of rotations (at least 2), got a "
                             "single rotation")
        dtype = rotations._quat.dtype
        self.times = np.asarray(times, dtype=dtype)
        self.rotations = rotations
        self._impl = _core._Slerp(self.times, rotations._quat)

    def __call__(self, times):
        """The rotations at `times` (a scalar gives a single rotation, (M,) a batch), each
        within [times[0], times[-1]]; ValueError outside it."""
        t = np.asarray(times, dtype=self.times.dtype)
        if t.ndim > 1:
            raise ValueError("rigid.Slerp.__call__: expected a scalar or (M,) times, got shape "
                             f"{t.shape}")
        return Rotation._from_raw(self._impl(t.reshape(-1)), t.ndim == 0)
