"""Euler-angle kinematics over batches."""

import numpy as np

from . import _core
from ._rotation import _parse_seq

__all__ = ["body_rate_matrix"]


def body_rate_matrix(seq, angles):
    """E_b (..., 3, 3) with w_b = E_b @ angle_rates: w_b = vee(R^T Rdot) the body angular
    velocity, angles and rates in the order of seq (SciPy's notation: upper case intrinsic,
    lower case extrinsic), radians. det E_b = +-cos(middle) for Tait-Bryan, +-sin(middle) for
    proper sequences: singular at gimbal lock."""
    s, extrinsic = _parse_seq(seq, exact=True)
    if not extrinsic:
        return _core._euler_body_rate_matrix(s, angles)
    a = np.asarray(angles)
    a = np.ascontiguousarray(a[..., ::-1] if a.ndim else a)
    return np.ascontiguousarray(_core._euler_body_rate_matrix(s[::-1], a)[..., ::-1])
