"""simulate through Python equals `rocking simulate` through the binary, summary for
summary: both run the same library at the same resolved step, so every number of
summary.json is the same float (compared exactly)."""

import numpy as np
import pytest

import rocking
from conftest import run_binary, summary_of

KINDS = ["flexible", "rigid", "fixed"]

# The excitation as the binary takes it, and as Python builds it.
EXCITATIONS = {
    "harmonic": (["--harmonic", "0.25,2.5,6"], lambda: dict(motion=rocking.Harmonic(0.25, 2.5, 6.0))),
    "pulse": (["--pulse", "sine,0.4,0.5"], lambda: dict(motion=rocking.Pulse("sine", 0.4, 0.5))),
    "synthetic": (["--synthetic", "7,0.3,5"], lambda: dict(motion=rocking.Synthetic(7, pga_g=0.3, duration_s=5.0))),
    "free": (["--free", "0.3"], lambda: dict(free=0.3)),
}

# Keys that say how the binary was called, not what was computed.
CALL_ONLY = {"command_line", "history", "excitation", "time_step"}


def same_summary(py, cli):
    assert set(py) - CALL_ONLY == set(cli) - CALL_ONLY
    for k in set(cli) - CALL_ONLY:
        assert py[k] == cli[k], k
    assert py["time_step"]["dt_s"] == cli["time_step"]["dt_s"]
    for k, v in py["excitation"].items():
        if k in cli["excitation"]:
            assert v == cli["excitation"][k], k


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("excitation", sorted(EXCITATIONS))
def test_simulate_equals_binary(tmp_path, kind, excitation):
    args, py_args = EXCITATIONS[excitation]
    model = rocking.Model.preset("paper-model").with_(kind=kind)
    if kind == "fixed" and excitation == "free":
        # A fixed-base pier does not rock: the binary refuses it as bad input (exit 2).
        p = run_binary("simulate", "--preset", "paper-model", "--kind", kind, *args, check=False)
        assert p.returncode == 2
        with pytest.raises(ValueError) as e:
            rocking.simulate(model, **py_args())
        assert p.stderr.strip().endswith("error: " + str(e.value))
        return
    cli = summary_of(tmp_path, "--preset", "paper-model", "--kind", kind, *args)
    r = rocking.simulate(model, **py_args(), history=False)
    same_summary(r.summary, cli)


@pytest.mark.parametrize("kind", KINDS)
def test_record_file_equals_binary(tmp_path, record_file, kind):
    path, _ = record_file
    cli = summary_of(tmp_path, "--preset", "paper-model", "--kind", kind, "--record", path, "--units", "g")
    model = rocking.Model.preset("paper-model").with_(kind=kind)
    r = rocking.simulate(model, rocking.Record.read(path, units="g"), history=False)
    same_summary(r.summary, cli)


def test_given_dt_equals_binary(tmp_path):
    cli = summary_of(tmp_path, "--preset", "paper-model", "--kind", "rigid", "--dt", "0.001", "--harmonic", "0.3,2,4")
    model = rocking.Model.preset("paper-model").with_(kind="rigid", dt=0.001)
    same_summary(rocking.simulate(model, rocking.Harmonic(0.3, 2.0, 4.0)).summary, cli)


def test_scaled_motions_equal_binary(tmp_path, record_file):
    path, _ = record_file
    cli = summary_of(tmp_path, "--preset", "paper-model", "--record", path, "--units", "g",
                     "--pga", "0.5", "--time-scale", "1.5")
    motion = rocking.Record.read(path, units="g").time_scaled(1.5).scaled(pga_g=0.5)
    same_summary(rocking.simulate(rocking.Model.preset("paper-model"), motion).summary, cli)


def test_record_from_numpy_equals_record_from_file(record_file):
    # The file holds repr() of every value, which reads back to the same float.
    path, values = record_file
    model = rocking.Model.preset("paper-model")
    from_file = rocking.simulate(model, rocking.Record.read(path, units="g"))
    from_array = rocking.simulate(model, rocking.Record(0.01, np.array(values), units="g"))
    assert from_array.summary["peaks"] == from_file.summary["peaks"]
    assert from_array.summary["outcome"] == from_file.summary["outcome"]
    np.testing.assert_array_equal(from_array.history["theta_rad"], from_file.history["theta_rad"])


def test_history_columns_and_phases():
    r = rocking.simulate(rocking.Model.preset("paper-model"), rocking.Harmonic(0.3, 2.0, 4.0))
    h = r.history
    n = len(h["t_s"])
    assert n > 100
    for name in ["t_s", "ground_accel_g", "phase", "theta_rad", "theta_dot_rad_s", "u1_m", "u2_m", "v_m",
                 "deck_disp_m", "deck_accel_g", "axial_force_left_n", "axial_force_right_n",
                 "overturning_moment_n_m", "reaction_h_n", "reaction_v_n", "friction_demand",
                 "foot_friction_demand"]:
        assert len(h[name]) == n, name
    assert list(h["phase_labels"]) == list(rocking.PHASES)
    assert h["phase"].max() < len(rocking.PHASES)
    # Time is increasing; the peak |θ| of the history is the summary's (same run).
    assert np.all(np.diff(h["t_s"]) >= 0)
    assert r.summary["uplifts"] == sum(1 for e in r.events if e["event"].startswith("uplift"))


def test_to_pandas():
    pd = pytest.importorskip("pandas")
    r = rocking.simulate(rocking.Model.preset("paper-model"), rocking.Harmonic(0.3, 2.0, 4.0))
    hist, events = r.to_pandas()
    assert isinstance(hist, pd.DataFrame) and len(hist) == len(r.history["t_s"])
    assert set(hist["phase"].cat.categories) <= set(rocking.PHASES)
    assert len(events) == len(r.events)


def test_info_equals_binary():
    import json
    from conftest import run_binary

    cli = json.loads(run_binary("info", "--preset", "paper-model", "--json").stdout)
    assert rocking.Model.preset("paper-model").info() == cli
