"""A vertical ground motion from Python (`vertical=`): the history's ground_accel_v_g is
the motion given, vertical=None is the run without it, and a run with one is the
binary's run with --vertical-harmonic or --vertical, summary for summary."""

import json
import math

import numpy as np
import pytest

import rocking
from conftest import run_binary, summary_of
from test_simulate import same_summary


def same_with_vertical(py, cli):
    """same_summary, and excitation.vertical's keys that both give (the binary's also
    names the file, its channel, its units) equal."""
    pv, cv = py["excitation"]["vertical"], cli["excitation"]["vertical"]
    strip = lambda s: {**s, "excitation": {k: v for k, v in s["excitation"].items() if k != "vertical"}}
    same_summary(strip(py), strip(cli))
    common = set(pv) & set(cv)
    assert {"type", "pga_g", "end_s"} <= common
    for k in common:
        assert pv[k] == cv[k], k


def test_vertical_harmonic_column_is_the_closed_form():
    # a_v/g = A sin(2π f t + φ) for t < duration (the Harmonic's definition), 0 after.
    a, f, d, phi = 0.3, 2.5, 1.6, 0.7
    model = rocking.Model.preset("paper-model")
    r = rocking.simulate(model, rocking.Pulse("sine", 0.1, 0.5), vertical=rocking.Harmonic(a, f, d, phi))
    t, av = r.history["t_s"], r.history["ground_accel_v_g"]
    inside = t < d
    assert inside.sum() > 100
    np.testing.assert_allclose(av[inside], a * np.sin(2 * math.pi * f * t[inside] + phi), rtol=0, atol=1e-12)
    assert np.all(av[t > d] == 0.0)
    v = r.summary["excitation"]["vertical"]
    assert (v["type"], v["amplitude_g"], v["frequency_hz"], v["duration_s"], v["phase_rad"]) == ("harmonic", a, f, d, phi)


def test_vertical_none_is_the_run_without_it():
    model = rocking.Model.preset("paper-model").with_(kind="rigid")
    motion = rocking.Harmonic(0.3, 2.0, 3.0)
    without = rocking.simulate(model, motion)
    none = rocking.simulate(model, motion, vertical=None)
    assert none.summary == without.summary
    assert none.summary["excitation"]["vertical"] is None
    assert set(none.history) == set(without.history)
    for name, values in without.history.items():
        np.testing.assert_array_equal(none.history[name], values, err_msg=name)
    assert np.all(without.history["ground_accel_v_g"] == 0.0)
    assert none.events == without.events


def test_a_vertical_motion_alone_has_no_horizontal_ground():
    r = rocking.simulate(rocking.Model.preset("block"), vertical=rocking.Harmonic(0.2, 3.0, 1.0))
    assert r.summary["excitation"]["type"] == "none"
    assert np.all(r.history["ground_accel_g"] == 0.0)
    assert np.abs(r.history["ground_accel_v_g"]).max() > 0.19


@pytest.mark.parametrize("kind", ["flexible", "fixed"])
def test_vertical_harmonic_equals_binary(tmp_path, kind):
    cli = summary_of(tmp_path, "--preset", "paper-model", "--kind", kind, "--harmonic", "0.25,2.5,3",
                     "--vertical-harmonic", "0.2,5,4,0.4")
    model = rocking.Model.preset("paper-model").with_(kind=kind)
    r = rocking.simulate(model, rocking.Harmonic(0.25, 2.5, 3.0), vertical=rocking.Harmonic(0.2, 5.0, 4.0, 0.4),
                         history=False)
    same_with_vertical(r.summary, cli)
    # The later end, the vertical harmonic's 4 s, then 5 s at rest.
    assert r.summary["simulated_time_s"] == cli["simulated_time_s"] == 9.0


def test_vertical_record_equals_binary(tmp_path, record_file):
    path, values = record_file
    cli = summary_of(tmp_path, "--preset", "paper-model", "--harmonic", "0.2,3,2", "--vertical", path,
                     "--vertical-units", "g")
    r = rocking.simulate(rocking.Model.preset("paper-model"), rocking.Harmonic(0.2, 3.0, 2.0),
                         vertical=rocking.Record.read(path, units="g"))
    same_with_vertical(r.summary, cli)
    assert r.summary["excitation"]["vertical"]["pga_g"] == pytest.approx(max(abs(x) for x in values), abs=1e-15)


def test_compare_scales_a_vertical_record_with_the_horizontal_one(tmp_path, record_file):
    path, _ = record_file
    out = tmp_path / "cmp"
    run_binary("compare", "--preset", "paper-model", "--record", path, "--units", "g", "--vertical", path,
               "--vertical-units", "g", "--pga", "0.2,0.4", "--out", out)
    cli = json.loads((out / "table.json").read_text())
    model = rocking.Model.preset("paper-model")
    record = rocking.Record.read(path, units="g")
    py = rocking.compare(model, record, [0.2, 0.4], vertical=record)
    assert py == cli
    assert py != rocking.compare(model, record, [0.2, 0.4])


def test_reactions_of_a_block_at_rest_are_the_grounds():
    # docs/model.md#reactions: at rest H = M a_h and V = M(g + a_v), so |H|/V = |a_h/g|/(1 + a_v/g)
    # on every row; M = 1000 kg and g = 9.81 m/s² for the block preset.
    model = rocking.Model.preset("block")
    r = rocking.simulate(model, rocking.Harmonic(0.1, 1.3, 2.0), vertical=rocking.Harmonic(0.3, 4.1, 2.0, 0.4))
    h = r.history
    ah, av = h["ground_accel_g"], h["ground_accel_v_g"]
    assert len(ah) > 200
    np.testing.assert_allclose(h["friction_demand"], np.abs(ah) / (1 + av), rtol=1e-14, atol=0)
    np.testing.assert_allclose(h["reaction_v_n"], 1000 * 9.81 * (1 + av), rtol=1e-12, atol=0)
    assert r.summary["peaks"]["friction_demand"] == h["friction_demand"].max()
    assert r.summary["lift_off_first_s"] is None
