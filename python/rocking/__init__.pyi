from typing import Optional, Tuple, Union
import os

import numpy as np
import numpy.typing as npt

from ._rocking import Model as Model, Motion as Motion, Result as Result
from ._rocking import compare as compare, simulate as simulate, sweep as sweep

PHASES: Tuple[str, ...]

def Harmonic(amp_g: float, freq_hz: float, duration_s: float, phase: float = 0.0) -> Motion:
    """a·sin(2π f t + φ): amp_g [g], freq_hz [Hz] (> 0), duration_s [s] (> 0), phase [rad]."""
def Pulse(shape: str, amp_g: float, period_s: float) -> Motion:
    """One "sine", "cosine" or "ricker" pulse: amp_g [g], period_s [s] (> 0)."""
def Synthetic(seed: int, pga_g: float = 0.3, duration_s: float = 20.0) -> Motion:
    """A synthetic Clough-Penzien motion: pga_g [g] (> 0), duration_s [s] (> 0)."""

class Record:
    def __new__(cls, dt: float, accel: npt.NDArray[np.float64], units: str = "g") -> Motion:  # type: ignore[misc]
        """Samples at dt [s] (> 0): a 1-D float array in "g", "m/s2" or "cm/s2"."""
    @staticmethod
    def read(
        path: Union[str, "os.PathLike[str]"],
        format: Optional[str] = None,
        units: Optional[str] = None,
        channel: Optional[int] = None,
    ) -> Motion:
        """A record file: peer-at2, two-column, values, cosmos-v2, csmip-v2 (detected when None)."""
