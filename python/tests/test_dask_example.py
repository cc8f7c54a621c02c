"""The Dask example (examples/python/dask_sweep.py) on a LocalCluster of 2 workers gives
the same table as one rocking.sweep in this process."""

import importlib.util
import math

import pytest

from conftest import REPO


def load_example():
    spec = importlib.util.spec_from_file_location("dask_sweep", REPO / "examples" / "python" / "dask_sweep.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_dask_sweep_equals_local_sweep(tmp_path):
    pytest.importorskip("pandas")
    distributed = pytest.importorskip("distributed")
    ex = load_example()
    # A suite of two short records (two-column, in g) written here.
    records = []
    for i, f in enumerate([1.5, 3.0]):
        p = tmp_path / f"rec{i}.csv"
        p.write_text("".join(f"{k * 0.01!r},{0.3 * math.sin(2 * math.pi * f * k * 0.01)!r}\n" for k in range(301)))
        records.append(p)
    specs = ex.plan(records, units="g")
    assert len(specs) == 2 * 20 * 3
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c:
        with distributed.Client(c) as client:
            got = ex.dask_sweep(client, specs, batch_size=15)
    want = ex.local_sweep(specs)
    assert got.equals(want)
    assert got["overturned"].any() and not got["overturned"].all()
