"""Shared helpers: the `rocking` binary the Python results are checked against, and a
small record file written in a temporary folder."""

import json
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


def binary():
    """The command-line program: $ROCKING_BIN, else target/release/rocking of this checkout."""
    path = pathlib.Path(os.environ.get("ROCKING_BIN", REPO / "target" / "release" / "rocking"))
    if not path.exists():
        pytest.skip(f"{path} not found: build it with `cargo build --release -p rocking-cli` or set ROCKING_BIN")
    return path


def run_binary(*args, check=True):
    """Runs `rocking ARGS`; returns the completed process."""
    p = subprocess.run([str(binary()), *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"rocking {' '.join(map(str, args))} failed: {p.stderr}")
    return p


def summary_of(tmp_path, *args):
    """summary.json of `rocking simulate ARGS --out DIR`."""
    out = tmp_path / "run"
    run_binary("simulate", *args, "--out", out)
    return json.loads((out / "summary.json").read_text())


@pytest.fixture
def record_file(tmp_path):
    """A two-column record (t [s], a [g]) of a decaying 2 Hz sine at dt = 0.01 s, 6 s long."""
    import math

    path = tmp_path / "decay.csv"
    rows = [(i * 0.01, 0.3 * math.exp(-0.3 * i * 0.01) * math.sin(2 * math.pi * 2.0 * i * 0.01)) for i in range(601)]
    path.write_text("".join(f"{t!r},{a!r}\n" for t, a in rows))
    return path, [a for _, a in rows]
