"""Type stubs of the rigid Python package (rigid.Rotation, rigid.Slerp, rigid.RigidTransform,
rigid.so3, rigid.se3, rigid.euler). float32 arrays are computed in float; everything else in
double."""

from typing import Iterator, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import euler as euler
from . import se3 as se3
from . import so3 as so3

ArrayLike = npt.ArrayLike
Array = npt.NDArray[np.floating]

class Rotation:
    """A batch of rotations held as an (N, 4) array of unit quaternions in rigid's layout
    (x, y, z, w), with SciPy's Rotation API. A rotation made from one element ((3,), (4,),
    (3, 3) input) is `single`: its conversions drop the leading dimension, as SciPy."""

    @property
    def single(self) -> bool:
        """True for one rotation made from a single element (no len, not subscriptable)."""
    @property
    def _quat(self) -> Array:
        """The (N, 4) storage (x, y, z, w), not a copy."""
    @classmethod
    def _from_raw(cls, quat: Array, single: bool) -> "Rotation":
        """Wraps C-contiguous (N, 4) unit quaternions without a copy or a check."""
    @classmethod
    def from_quat(cls, quat: ArrayLike, scalar_first: bool = False) -> "Rotation":
        """From (4,) or (N, 4) quaternions (x, y, z, w), or (w, x, y, z) with
        scalar_first=True, of any non-zero finite norm, normalised (the sign is kept).
        ValueError for a zero or non-finite quaternion."""
    def as_quat(self, canonical: bool = False, scalar_first: bool = False) -> Array:
        """The unit quaternions; canonical=True picks w > 0 (for w = 0 the first non-zero of
        x, y, z positive), as SciPy."""
    @classmethod
    def from_rotvec(cls, rotvec: ArrayLike, degrees: bool = False) -> "Rotation":
        """exp of (3,) or (N, 3) rotation vectors (axis times angle, radians unless
        degrees=True). ValueError for a non-finite entry."""
    def as_rotvec(self, degrees: bool = False) -> Array:
        """log: rotation vectors with |w| in [0, pi]."""
    @classmethod
    def from_matrix(cls, matrix: ArrayLike) -> "Rotation":
        """From (3, 3) or (N, 3, 3) rotation matrices, validated: ValueError for a non-finite
        entry, a matrix more than sqrt(eps) (1.5e-8 double, 3.5e-4 float) from orthonormal, or
        a reflection. SciPy orthogonalises silently; Rotation.project(matrix) gives the
        nearest rotation instead."""
    @classmethod
    def project(cls, matrix: ArrayLike) -> "Rotation":
        """The rotation nearest to each (3, 3) matrix in the Frobenius norm (U diag(1, 1,
        det(U V^T)) V^T of the SVD). ValueError for a non-finite or rank-deficient matrix."""
    def as_matrix(self) -> Array:
        """(3, 3) or (N, 3, 3) rotation matrices (active: v' = R v)."""
    @classmethod
    def from_euler(cls, seq: str, angles: ArrayLike, degrees: bool = False) -> "Rotation":
        """From Euler angles: seq of 1 to 3 axes, upper case intrinsic (R = R_a(al) R_b(be)
        R_c(ga)), lower case extrinsic (about fixed axes, the first applied first); angles in
        sequence order, (k,) or (N, k). ValueError for a non-finite angle."""
    def as_euler(self, seq: str, degrees: bool = False) -> Array:
        """Principal angles (SciPy's ranges) for a 3-axis seq; at gimbal lock the last angle
        is 0 (as SciPy) without a warning: see gimbal_locked."""
    def gimbal_locked(self, seq: str) -> Union[bool, npt.NDArray[np.bool_]]:
        """True where the middle angle of seq is at gimbal lock (within 4 ulp): the mask
        that replaces SciPy's warning; a bool for a single rotation."""
    @classmethod
    def identity(cls, num: Optional[int] = None) -> "Rotation": ...
    @classmethod
    def random(cls, num: Optional[int] = None, rng: object = None,
               random_state: object = None) -> "Rotation":
        """Uniform rotations (normalised normal samples); rng a Generator, RandomState or seed."""
    @classmethod
    def concatenate(cls, rotations: Sequence["Rotation"]) -> "Rotation": ...
    def apply(self, vectors: ArrayLike, inverse: bool = False) -> Array:
        """R v for (3,) or (N, 3) vectors (one side may be single); R^T v with inverse=True."""
    def inv(self) -> "Rotation": ...
    def magnitude(self) -> Union[float, Array]:
        """The rotation angles in [0, pi]."""
    def approx_equal(self, other: "Rotation", atol: Optional[float] = None,
                     degrees: bool = False) -> npt.NDArray[np.bool_]:
        """|angle(other * self^-1)| < atol (default 1e-8 rad; 1e-6 for float32)."""
    def mean(self, weights: Optional[ArrayLike] = None) -> "Rotation":
        """The chordal L2 mean (SciPy's mean): R minimising sum w_i |R - R_i|_F^2, the top
        eigenvector of sum w_i q_i q_i^T, a single rotation with w >= 0. weights None or (N,),
        finite, non-negative, not all zero; ValueError for bad weights and where the mean is
        not unique (the top eigenvalue double)."""
    @classmethod
    def align_vectors(cls, a: ArrayLike, b: ArrayLike, weights: Optional[ArrayLike] = None,
                      return_sensitivity: bool = False
                      ) -> Union[Tuple["Rotation", float], Tuple["Rotation", float, Array]]:
        """R minimising sum w_i |a_i - R b_i|^2 for (N, 3) or (3,) a, b (SciPy's
        align_vectors): (R, rssd) or (R, rssd, sensitivity), rssd = sqrt(sum w_i |a_i - R
        b_i|^2). One pair (or all parallel): the smallest rotation carrying b onto a, with an
        infinite sensitivity. ValueError for bad shapes, non-finite vectors, bad weights or no
        non-zero weighted vector."""
    @classmethod
    def from_mrp(cls, mrp: ArrayLike) -> "Rotation":
        """From (3,) or (N, 3) modified Rodrigues parameters p = tan(theta/4) u, any finite p
        (|p| > 1: the shadow set of the same rotation). ValueError for a non-finite entry."""
    def as_mrp(self) -> Array:
        """Modified Rodrigues parameters with |p| <= 1 (SciPy's set): p = v / (1 + w), w >= 0."""
    def __pow__(self, n: float, modulus: None = None) -> "Rotation":
        """R**n = exp(n log R) for real n (SciPy >= 1.11); n = 0, 1, -1 exactly the identity,
        a copy, the inverse."""
    def __mul__(self, other: "Rotation") -> "Rotation":
        """Composition: self * other applies other first."""
    def __len__(self) -> int: ...
    def __getitem__(self, idx: object) -> "Rotation": ...
    def __iter__(self) -> Iterator["Rotation"]: ...

class Slerp:
    """Keyframe slerp (SciPy's Slerp): rotations at strictly increasing times (at least two);
    between t_i <= t <= t_{i+1}: R_i exp(u log(R_i^-1 R_{i+1})), u = (t - t_i) / (t_{i+1} -
    t_i). ValueError for a count mismatch, fewer than two keyframes, non-finite or
    non-increasing times; TypeError unless rotations is a Rotation."""

    times: Array
    rotations: Rotation
    def __init__(self, times: ArrayLike, rotations: Rotation) -> None: ...
    def __call__(self, times: ArrayLike) -> Rotation:
        """The rotations at a scalar time (a single rotation) or (M,) times, each within
        [times[0], times[-1]] (ValueError outside)."""

class RigidTransform:
    """A batch of rigid transforms p -> R p + t, (N, 7) in rigid's layout (qx, qy, qz, qw,
    tx, ty, tz), with SciPy 1.16's RigidTransform names. Exponential coordinates use SciPy's
    order (rx, ry, rz, vx, vy, vz); rigid.se3 uses rigid's twists (v, w)."""

    def __init__(self, matrix: ArrayLike) -> None: ...
    @classmethod
    def from_matrix(cls, matrix: ArrayLike) -> "RigidTransform":
        """From (4, 4) or (N, 4, 4) matrices, validated (rotation block, last row 0 0 0 1)."""
    @classmethod
    def from_components(cls, translation: ArrayLike, rotation: Rotation) -> "RigidTransform": ...
    @classmethod
    def from_rotation(cls, rotation: Rotation) -> "RigidTransform": ...
    @classmethod
    def from_translation(cls, translation: ArrayLike) -> "RigidTransform": ...
    @classmethod
    def from_exp_coords(cls, exp_coords: ArrayLike) -> "RigidTransform":
        """exp of (rx, ry, rz, vx, vy, vz): R = exp(r), t = J_l(r) v."""
    @classmethod
    def identity(cls, num: Optional[int] = None) -> "RigidTransform": ...
    @classmethod
    def concatenate(cls, transforms: Sequence["RigidTransform"]) -> "RigidTransform": ...
    def as_matrix(self) -> Array: ...
    def as_components(self) -> Tuple[Array, Rotation]: ...
    def as_exp_coords(self) -> Array: ...
    @property
    def rotation(self) -> Rotation: ...
    @property
    def translation(self) -> Array: ...
    @property
    def single(self) -> bool: ...
    def apply(self, vector: ArrayLike, inverse: bool = False) -> Array:
        """R v + t, or R^T (v - t) with inverse=True."""
    def inv(self) -> "RigidTransform": ...
    def __mul__(self, other: "RigidTransform") -> "RigidTransform":
        """self * other applies other first."""
    def __len__(self) -> int: ...
    def __getitem__(self, idx: object) -> "RigidTransform": ...
    def __iter__(self) -> Iterator["RigidTransform"]: ...
