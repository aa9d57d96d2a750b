from typing import Any, Callable, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

class Error(ValueError): ...

class Spline:
    @property
    def dimension(self) -> int: ...
    @property
    def length(self) -> float: ...
    @property
    def tau_end(self) -> float: ...
    @property
    def segments(self) -> int: ...
    @property
    def closed(self) -> bool: ...
    @property
    def knots(self) -> list[float]: ...
    @property
    def summary(self) -> dict[str, Any]: ...
    def evaluate(self, tau: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
    def derivative(self, tau: npt.ArrayLike, order: int = 1) -> npt.NDArray[np.float64]: ...
    def s(self, tau: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
    def tau(self, s: npt.ArrayLike) -> npt.NDArray[np.float64]: ...

# The first argument of fit, sample, measure and implicit: points (n x 2 or n x 3), a file name
# (the command's --in), or None with svg_path=; sample also takes a fitted Spline.
Curve = Union[Spline, npt.ArrayLike, str, None]
Vector = Union[Sequence[float], str]
Number = Union[float, int, str]

def fit(
    points: Union[npt.ArrayLike, str, None] = None,
    /,
    *,
    in_: Optional[str] = None,
    svg_path: Optional[str] = None,
    path_id: Optional[str] = None,
    subpath: Optional[int] = None,
    coords: Optional[Union[str, Sequence[str]]] = None,
    curve: Optional[str] = None,
    alpha: Optional[Number] = None,
    param: Optional[str] = None,
    end: Optional[str] = None,
    extra: Optional[str] = None,
    start_tangent: Optional[Vector] = None,
    end_tangent: Optional[Vector] = None,
    tcb: Optional[Sequence[tuple[float, float, float]]] = None,
) -> Spline: ...

def svg_path(d: str, subpath: Optional[int] = None, extra: str = "none") -> Spline: ...

def sample(
    curve_or_points: Curve = None,
    /,
    *,
    # input and curve (refused with a fitted Spline)
    in_: Optional[str] = None,
    svg_path: Optional[str] = None,
    path_id: Optional[str] = None,
    subpath: Optional[int] = None,
    coords: Optional[Union[str, Sequence[str]]] = None,
    group_by: Optional[str] = None,
    curve: Optional[str] = None,
    alpha: Optional[Number] = None,
    param: Optional[str] = None,
    end: Optional[str] = None,
    extra: Optional[str] = None,
    start_tangent: Optional[Vector] = None,
    end_tangent: Optional[Vector] = None,
    # rule
    rule: Optional[str] = None,
    count: Optional[Union[int, str]] = None,
    spacing: Optional[Number] = None,
    spacing_fit: Optional[bool] = None,
    v_max: Optional[Number] = None,
    a_max: Optional[Number] = None,
    a_normal: Optional[Number] = None,
    j_max: Optional[Number] = None,
    axis_v_max: Optional[Vector] = None,
    axis_a_max: Optional[Vector] = None,
    v_start: Optional[Number] = None,
    v_end: Optional[Number] = None,
    v0: Optional[Number] = None,
    v1: Optional[Number] = None,
    ease: Optional[str] = None,
    speed_expr: Optional[str] = None,
    speed: Union[str, Callable[[Any], float], None] = None,
    features: Union[str, dict[str, Sequence[float]], None] = None,
    increments: Union[str, Sequence[float], None] = None,
    increments_expr: Optional[str] = None,
    positions: Union[str, Sequence[float], None] = None,
    measure: Optional[str] = None,
    curv_measure: Optional[str] = None,
    floor: Optional[Number] = None,
    axis: Optional[str] = None,
    # time
    duration: Optional[Number] = None,
    fps: Optional[Number] = None,
    laps: Optional[Union[int, str]] = None,
    # frames
    frame: Optional[str] = None,
    up: Optional[Union[str, Sequence[float]]] = None,
    closed_twist: Optional[str] = None,
    roll_expr: Optional[str] = None,
    axes: Optional[str] = None,
    frame_vectors: Optional[bool] = None,
    # method
    method: Optional[str] = None,
    tolerance: Optional[Number] = None,
    verify: Optional[bool] = None,
    threads: Optional[Union[int, str]] = None,
    # the paper's method
    m1: Optional[Union[int, str]] = None,
    length: Optional[str] = None,
    carry: Optional[str] = None,
    correction: Optional[str] = None,
    grad: Optional[str] = None,
    # output
    columns: Optional[str] = None,
    on_error: Optional[str] = None,
    **more: Any,
) -> dict[str, Any]: ...

def sample_many(
    paths: Union[Sequence[npt.ArrayLike], Any],
    by: Optional[str] = None,
    coords: Optional[Union[str, Sequence[str]]] = None,
    as_frame: bool = False,
    errors: str = "raise",
    **options: Any,
) -> Any: ...
def frame_columns(columns: Sequence[str], coords: Optional[Union[str, Sequence[str]]] = None) -> list[str]: ...

def measure(points: Union[npt.ArrayLike, str, None] = None, /, *, m1: Optional[Union[int, str]] = None, **fit_options: Any) -> dict[str, Any]: ...
def implicit(points: Union[npt.ArrayLike, str, None] = None, /, *, local: bool = False, **fit_options: Any) -> dict[str, Any]: ...
def options() -> dict[str, list[tuple[str, str, str, str]]]: ...
def ease(name: str, theta: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
def accel_fractions(count: int, v0: float = 0.0, v1: float = 1.0) -> list[float]: ...
def increments_positions(d: Sequence[float]) -> list[float]: ...
