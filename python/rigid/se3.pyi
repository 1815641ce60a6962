import numpy.typing as npt

def exp(xi: npt.ArrayLike) -> npt.NDArray:
    """(..., 6) twists (v, w), linear first -> (..., 7) poses (qx, qy, qz, qw, tx, ty, tz)."""
def log(pose: npt.ArrayLike) -> npt.NDArray:
    """(..., 7) poses -> (..., 6) twists (v, w)."""
def adjoint(pose: npt.ArrayLike) -> npt.NDArray:
    """(..., 7) poses -> (..., 6, 6) Ad_T = [[R, hat(t) R], [0, R]]."""
