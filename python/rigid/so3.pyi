import numpy.typing as npt

def exp(w: npt.ArrayLike) -> npt.NDArray:
    """(..., 3) rotation vectors -> (..., 4) unit quaternions (x, y, z, w)."""
def log(q: npt.ArrayLike) -> npt.NDArray:
    """(..., 4) unit quaternions -> (..., 3) rotation vectors, |w| in [0, pi]."""
def right_jacobian(w: npt.ArrayLike) -> npt.NDArray:
    """(..., 3) -> (..., 3, 3) J_r(w): exp(w + d) ~ exp(w) exp(J_r(w) d)."""
def right_jacobian_inverse(w: npt.ArrayLike) -> npt.NDArray:
    """(..., 3) -> (..., 3, 3) J_r(w)^-1."""
