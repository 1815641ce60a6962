"""SO3 maps over batches (any leading shape; float32 in float, else double).

Quaternions are unit (x, y, z, w), rotation vectors in radians; J_r is the right Jacobian of
Sola, Deray & Atchuthan: exp(w + d) ~ exp(w) exp(J_r(w) d).
"""

from ._core.so3 import exp, log, right_jacobian, right_jacobian_inverse  # noqa: F401

__all__ = ["exp", "log", "right_jacobian", "right_jacobian_inverse"]
