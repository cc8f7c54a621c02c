"""Type stubs of the native module (SI units; accelerations of motions in g)."""

import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

_Path = Union[str, "os.PathLike[str]"]

class Model:
    """A structure with its analysis options, named by its preset or model file."""

    @staticmethod
    def preset(name: str) -> "Model":
        """A built-in model: "paper-model", "paper-model-wide", "paper-prototype", ...
        Unknown names raise ValueError listing the known ones."""
    @staticmethod
    def from_toml(path: _Path) -> "Model":
        """A model file (the TOML of `rocking preset NAME`). OSError when it cannot be
        opened, ValueError naming FILE:LINE and the key when a value is wrong."""
    @property
    def name(self) -> str: ...
    @property
    def kind(self) -> str:
        """"flexible", "rigid" or "fixed"."""
    def info(self) -> Dict[str, Any]:
        """Every derived constant, the keys of `rocking info --json` (units in the keys)."""
    def with_(self, **changes: Any) -> "Model":
        """A changed copy: any key of a model file's [structure] or [analysis] by name, SI
        units, checked as the model file would be: height, half_width, deck_weight,
        column_weight, column_stiffness, youngs_modulus and column_area (k = EA/R),
        column_capacity, material={"youngs_modulus": E, "density": rho}; for a block mass,
        half_width, half_height; kind "flexible" | "rigid" | "fixed", law "nonlinear" |
        "linear" | "housner", restitution "momentum" | "paper" | a number in (0, 1],
        overturn_angle, gravity, damping={"sticking_horizontal": z1, ...}. None removes an
        optional key (column_capacity=None). dt [s] (> 0) is the command line's --dt,
        checked against stability and the motion at run time; without it the automatic
        step."""

class Motion:
    """A ground motion (see Harmonic, Pulse, Synthetic, Record)."""

    def scaled(self, *, pga_g: float) -> "Motion":
        """A copy with peak ground acceleration pga_g [g] (> 0)."""
    def time_scaled(self, f: float) -> "Motion":
        """A copy played f times slower: durations and periods × f (f > 0)."""

class Result:
    """The result of simulate."""

    summary: Dict[str, Any]
    """The structure of summary.json (outcome, peaks, stats, time_step, excitation, ...)."""
    history: Optional[Dict[str, Any]]
    """history.csv's columns as float arrays (t_s [s], ground_accel_g [g], ground_accel_v_g
    [g] (the vertical ground acceleration a_v/g, positive upward; 0 without a vertical
    motion), theta_rad [rad], u1_m [m], deck_accel_g [g], axial_force_left_n [N], ...;
    missing values NaN), "phase" as uint8 codes into "phase_labels". None with
    history=False."""
    events: Optional[List[Dict[str, Any]]]
    """events.csv's rows: t_s, event, theta_dot_before_rad_s, theta_dot_after_rad_s, outcome."""
    def to_pandas(self) -> Tuple[Any, Any]:
        """(history, events) as pandas DataFrames; the phase as a categorical."""

def harmonic(amp_g: float, freq_hz: float, duration_s: float, phase: float = 0.0) -> Motion: ...
def pulse(shape_name: str, amp_g: float, period_s: float) -> Motion: ...
def synthetic(seed: int, pga_g: float = 0.3, duration_s: float = 20.0) -> Motion: ...
def record(dt: float, accel: npt.NDArray[np.float64], units: str = "g") -> Motion: ...
def read_file(
    path: _Path, format: Optional[str] = None, units: Optional[str] = None, channel: Optional[int] = None
) -> Motion: ...
def simulate(
    model: Model,
    motion: Optional[Motion] = None,
    free: Optional[float] = None,
    duration: Optional[float] = None,
    history: bool = True,
    vertical: Optional[Motion] = None,
) -> Result:
    """One run of model under motion, or free rocking from free·θcr (free a ratio, 0 <
    |free| < θ_ov/θcr), with the vertical ground motion vertical beside it, or alone
    (a_v positive upward, g' = g + a_v; any Motion, played as given: its own scaled() and
    time_scaled(); summary["excitation"]["vertical"] describes it, None without one).
    duration [s] defaults to the later end of the motions + 5 s (free: 60 s, or the
    vertical motion's end + 5 s if later). Releases the GIL while it runs."""
def sweep(cases: Sequence[Tuple[Model, Motion]], threads: Optional[int] = None) -> List[Dict[str, Any]]:
    """The summaries of (model, motion) cases in their order, run in parallel on threads
    threads (default one a core) without the GIL."""
def compare(
    model: Model, motion: Motion, pga: Sequence[float], tail: float = 5.0, vertical: Optional[Motion] = None
) -> List[Dict[str, Any]]:
    """The table.json of `rocking compare`: the fixed-base twin against the rocking pier
    (kind flexible or rigid) under a Record or Synthetic scaled to each PGA [g], then tail
    [s] at rest; at a level where the rocking pier overturned every reduction is None.
    Both piers get the vertical motion vertical, if given: a Record or Synthetic scaled
    with the horizontal motion to each level (V/H kept), a Harmonic or Pulse as given.
    Releases the GIL."""
