import numpy.typing as npt

def body_rate_matrix(seq: str, angles: npt.ArrayLike) -> npt.NDArray:
    """(..., 3) angles in the order of seq -> (..., 3, 3) E_b, w_b = E_b @ angle_rates."""
