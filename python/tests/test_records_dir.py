"""Recorded accelerograms from $ROCKING_RECORDS_DIR (kept outside the repository): a PEER
AT2 and a multi-channel COSMOS V2 file through Python equal the binary, summary for
summary (the same library at the same step: exact floats)."""

import os
import pathlib

import pytest

import rocking
from conftest import summary_of
from test_simulate import same_summary


def records_dir():
    d = os.environ.get("ROCKING_RECORDS_DIR")
    if not d:
        pytest.skip("ROCKING_RECORDS_DIR is not set: the recorded ground motions are not available")
    return pathlib.Path(d)


@pytest.mark.parametrize("name,channel", [("IELC180.AT2", None), ("CE58667.V2", 2)])
def test_recorded_file_equals_binary(tmp_path, name, channel):
    path = records_dir() / name
    if not path.exists():
        pytest.skip(f"{path} is not in ROCKING_RECORDS_DIR")
    extra = ["--channel", channel] if channel else []
    cli = summary_of(tmp_path, "--preset", "paper-model", "--record", path, "--pga", "0.3", *extra)
    motion = rocking.Record.read(path, channel=channel).scaled(pga_g=0.3)
    same_summary(rocking.simulate(rocking.Model.preset("paper-model"), motion, history=False).summary, cli)
