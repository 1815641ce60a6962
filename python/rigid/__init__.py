"""rigid: rotations and rigid transforms over rigid's C++ batch kernels.

rigid.Rotation follows SciPy's scipy.spatial.transform.Rotation (names, defaults,
scalar-last quaternions, upper-case intrinsic / lower-case extrinsic Euler sequences), with
rigid's rules where SciPy has none: from_matrix validates (Rotation.project gives the nearest
rotation), and gimbal lock is a mask (Rotation.gimbal_locked) instead of a warning.
rigid.Slerp is SciPy's keyframe Slerp. rigid.RigidTransform follows SciPy 1.16's class.
rigid.so3, rigid.se3 and rigid.euler are the functional maps (twists in rigid's order (v, w),
linear part first). float32 input is computed in float, everything else in double.
"""

import sys as _sys

from . import _core
from ._rotation import Rotation
from ._slerp import Slerp
from ._transform import RigidTransform
from . import so3, se3, euler

__all__ = ["Rotation", "Slerp", "RigidTransform", "so3", "se3", "euler"]
