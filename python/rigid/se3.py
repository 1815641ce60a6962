"""SE3 maps over batches (any leading shape; float32 in float, else double).

Poses are (qx, qy, qz, qw, tx, ty, tz); twists are rigid's (v, w), linear part first
(RigidTransform's exp coordinates use SciPy's (w, v) instead).
"""

from ._core.se3 import adjoint, exp, log  # noqa: F401

__all__ = ["exp", "log", "adjoint"]
