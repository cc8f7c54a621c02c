"""Nonlinear earthquake response of rocking structures, from Python.

SI units inside; accelerations of motions are given in g (multiples of the model's g).

    >>> import rocking
    >>> model = rocking.Model.preset("paper-model")
    >>> r = rocking.simulate(model, rocking.Harmonic(0.2, 3.0, 10.0))
    >>> r.summary["outcome"]

A vertical ground motion (a_v positive upward) goes beside the horizontal one, or alone:

    >>> r = rocking.simulate(model, rocking.Harmonic(0.2, 3.0, 10.0), vertical=rocking.Harmonic(0.1, 5.0, 10.0))
    >>> r.history["ground_accel_v_g"]

Bad input raises ValueError (a parameter or option) or OSError (a file); a computation
that fails raises RuntimeError; the messages are those of the command line.
"""

import numpy as _np

from . import _rocking
from ._rocking import Model, Motion, compare, simulate, sweep

__all__ = ["Model", "Motion", "Harmonic", "Pulse", "Synthetic", "Record", "simulate", "compare", "sweep", "PHASES"]

#: The labels of the phase codes of ``Result.history["phase"]``.
PHASES = ("stick", "rest", "rock+", "rock-", "overturned")


def Harmonic(amp_g, freq_hz, duration_s, phase=0.0):
    """A harmonic ground acceleration a·sin(2π f t + φ).

    amp_g: amplitude a [g] (finite); freq_hz: f [Hz] (> 0); duration_s: how long it
    lasts [s] (> 0), then 5 s at rest; phase: φ [rad].
    """
    return _rocking.harmonic(amp_g, freq_hz, duration_s, phase)


def Pulse(shape, amp_g, period_s):
    """One pulse: shape "sine", "cosine" or "ricker"; amp_g: amplitude [g]; period_s [s] (> 0)."""
    return _rocking.pulse(shape, amp_g, period_s)


def Synthetic(seed, pga_g=0.3, duration_s=20.0):
    """A synthetic Clough-Penzien motion: seed (whole number), pga_g [g] (> 0), duration_s [s] (> 0)."""
    return _rocking.synthetic(seed, pga_g, duration_s)


class Record:
    """A recorded ground motion.

    ``Record(dt, accel, units="g")``: samples at the time step dt [s] (> 0), a 1-D float
    array of finite accelerations in units "g", "m/s2" or "cm/s2".
    ``Record.read(path, format=None, units=None, channel=None)``: a record file
    (PEER AT2, two-column, values, COSMOS V2, CSMIP V2; detected when format is None).
    Both return a Motion.
    """

    def __new__(cls, dt, accel, units="g"):
        # A float64 array is passed as it is; a list or another dtype is converted.
        return _rocking.record(dt, _np.asarray(accel, dtype=_np.float64), units)

    @staticmethod
    def read(path, format=None, units=None, channel=None):
        """A record file; format and units are read from the file where it states them."""
        return _rocking.read_file(path, format, units, channel)
