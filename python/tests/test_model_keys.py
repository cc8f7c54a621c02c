"""Model.with_ takes every key of a model file's [structure] and [analysis] and checks it
as the file would; motions quote bad amplitudes in g, the unit they were given in."""

import json
import math

import pytest

import rocking
from conftest import run_binary


def info_of_file(tmp_path, text):
    path = tmp_path / "m.toml"
    path.write_text(text)
    return json.loads(run_binary("info", path, "--json").stdout)


def test_every_structure_key_as_in_a_file(tmp_path):
    text = run_binary("preset", "paper-model").stdout
    edited = (
        text.replace("height = 2.0", "height = 2.5")
        .replace("deck_weight = 1.789e4", "deck_weight = 2.0e4")
        .replace("column_weight = 171.2", "column_weight = 150.0")
        .replace("column_stiffness = 1.12e8", "column_stiffness = 2.0e8")
        .replace("gravity = 9.81", "gravity = 9.80665")
    )
    expected = info_of_file(tmp_path, edited)
    m = rocking.Model.preset("paper-model").with_(
        height=2.5, deck_weight=2.0e4, column_weight=150.0, column_stiffness=2.0e8, gravity=9.80665
    )
    assert m.info() == expected


def test_stiffness_by_modulus_and_area():
    # Table I: E = 203 GPa, A = 0.00111 m^2; k = EA/R, R = sqrt(h^2 + b^2) = sqrt(4.04).
    m = rocking.Model.preset("paper-model").with_(youngs_modulus=203e9, column_area=0.00111)
    k = 203e9 * 0.00111 / math.sqrt(4.04)
    # f1 of Eq. 2 scales as sqrt(k): against the preset's k = 1.12e8 N/m.
    f0 = rocking.Model.preset("paper-model").info()["f1_hz"]
    assert m.info()["f1_hz"] == pytest.approx(f0 * math.sqrt(k / 1.12e8), rel=1e-12)


def test_analysis_keys_and_removal():
    m = rocking.Model.preset("paper-model").with_(
        restitution=0.9,
        overturn_angle="alpha",
        law="linear",
        damping={"sticking_horizontal": 0.05},
        column_capacity=None,
    )
    r = rocking.simulate(m, rocking.Harmonic(0.2, 3.0, 1.0), history=False).summary
    assert r["restitution"] == 0.9
    block = rocking.Model.preset("block").with_(mass=500.0, half_height=2.0)
    # Housner block: alpha = atan(b/h) with b = 0.2 m, h = 2 m.
    assert block.info()["alpha_rad"] == pytest.approx(math.atan(0.1), rel=1e-15)


def test_bad_keys_name_the_key():
    m = rocking.Model.preset("paper-model")
    with pytest.raises(ValueError, match=r"structure\.height = -1"):
        m.with_(height=-1.0)
    with pytest.raises(ValueError, match="unknown key `hieght`"):
        m.with_(hieght=2.0)
    with pytest.raises(ValueError, match="sticking_horizontal"):
        m.with_(damping={"sticking_horizontal": 1.5})
    with pytest.raises(ValueError, match="a-frame"):
        rocking.Model.preset("block").with_(deck_weight=1.0)


def test_motions_quote_bad_amplitudes_in_g():
    with pytest.raises(ValueError, match=r"pga_g -0\.3: expected a finite number > 0 \[g\]"):
        rocking.Synthetic(1, pga_g=-0.3)
    with pytest.raises(ValueError, match=r"amp_g -0\.2: .*\[g\]"):
        rocking.Harmonic(-0.2, 3.0, 10.0)
    with pytest.raises(ValueError, match=r"amp_g -0\.2: .*\[g\]"):
        rocking.Pulse("sine", -0.2, 0.5)
