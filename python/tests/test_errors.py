"""Bad input raises ValueError or OSError with the binary's message; nothing panics."""

import numpy as np
import pytest

import rocking
from conftest import run_binary


def binary_error(*args):
    p = run_binary(*args, check=False)
    assert p.returncode == 2, p.stderr
    return p.stderr.strip().removeprefix("error: ")


def test_unknown_preset():
    msg = binary_error("info", "--preset", "no-such-model")
    with pytest.raises(ValueError) as e:
        rocking.Model.preset("no-such-model")
    assert str(e.value) == msg


def test_negative_width(tmp_path):
    text = run_binary("preset", "paper-model").stdout
    lines = [("half_width = -0.2" if l.strip().startswith("half_width") else l) for l in text.splitlines()]
    path = tmp_path / "bad.toml"
    path.write_text("\n".join(lines) + "\n")
    msg = binary_error("info", path)
    with pytest.raises(ValueError) as e:
        rocking.Model.from_toml(path)
    assert str(e.value) == msg
    with pytest.raises(ValueError, match="half_width"):
        rocking.Model.preset("paper-model").with_(half_width=-0.2)


def test_missing_files(tmp_path):
    missing = tmp_path / "missing.toml"
    msg = binary_error("info", missing)
    with pytest.raises(OSError) as e:
        rocking.Model.from_toml(missing)
    assert str(e.value) == msg
    rec = tmp_path / "missing.at2"
    msg = binary_error("simulate", "--preset", "paper-model", "--record", rec)
    with pytest.raises(OSError) as e:
        rocking.Record.read(rec)
    assert str(e.value) == msg


def test_nan_in_array():
    with pytest.raises(ValueError, match="finite"):
        rocking.Record(0.01, np.array([0.0, np.nan, 0.1]))


def test_two_dimensional_array():
    with pytest.raises(ValueError, match="1-D"):
        rocking.Record(0.01, np.zeros((10, 2)))


def test_bad_parameters():
    with pytest.raises(ValueError, match="kind"):
        rocking.Model.preset("paper-model").with_(kind="wobbly")
    with pytest.raises(ValueError):
        rocking.Harmonic(0.2, -3.0, 10.0)
    with pytest.raises(ValueError, match="pulse shape"):
        rocking.Pulse("square", 0.2, 0.5)
    with pytest.raises(ValueError, match="duration"):
        rocking.simulate(rocking.Model.preset("paper-model"), rocking.Harmonic(0.2, 3.0, 1.0), duration=float("inf"))


def test_record_from_a_list_and_its_repr():
    m = rocking.Record(0.01, [0, 1, 0, -1])
    assert "4 points" in repr(m)


def test_sweep_names_the_bad_case():
    m = rocking.Model.preset("paper-model")
    with pytest.raises(ValueError, match="case 1: "):
        # dt = 0.5 s is beyond the stability limit: refused before any case runs.
        rocking.sweep([(m, rocking.Harmonic(0.2, 3.0, 1.0)), (m.with_(dt=0.5), rocking.Harmonic(0.2, 3.0, 1.0))])


def test_to_pandas_without_history():
    r = rocking.simulate(rocking.Model.preset("paper-model"), rocking.Harmonic(0.2, 3.0, 1.0), history=False)
    with pytest.raises(ValueError, match="history=True"):
        r.to_pandas()


def test_huge_runs_are_refused_before_they_start():
    # 1e9 s at a step of about 3e-4 s is 3e12 steps: refused as the binary refuses it.
    m = rocking.Model.preset("paper-model")
    with pytest.raises(ValueError, match="time steps, more than the limit"):
        rocking.simulate(m, rocking.Harmonic(0.2, 3.0, 1e9))
    # 2e5 s at dt = 0.0025 s: 8e7 steps, under the step limit, but 7.8 GB of history.
    with pytest.raises(ValueError, match="history=False"):
        rocking.simulate(m.with_(kind="rigid", dt=0.0025), rocking.Harmonic(0.2, 3.0, 2e5))
