from typing import Any, Optional, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

class Solution:
    def __init__(self, *args: Any, **kwargs: Any) -> None: ...
    @property
    def status(self) -> NDArray[np.str_]: ...
    @property
    def a(self) -> NDArray[np.float64]: ...
    @property
    def sag(self) -> NDArray[np.float64]: ...
    @property
    def lowest_point(self) -> NDArray[np.float64]: ...
    @property
    def tension_outlet(self) -> NDArray[np.float64]: ...
    @property
    def tension_uav(self) -> NDArray[np.float64]: ...
    @property
    def horizontal_tension(self) -> NDArray[np.float64]: ...
    @property
    def lying_length(self) -> NDArray[np.float64]: ...
    @property
    def points(self) -> Optional[NDArray[np.float64]]: ...

def solve(
    p_from: ArrayLike,
    p_to: ArrayLike,
    length: Union[float, ArrayLike],
    *,
    weight: Union[float, ArrayLike] = ...,
    ground: Union[None, float, ArrayLike] = ...,
    samples: int = ...,
) -> Solution: ...

__all__ = ["Solution", "solve"]
