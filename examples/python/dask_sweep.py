"""A fragility-style sweep on a Dask cluster: a record suite x 20 PGA levels x 3 widths.

Each Dask task runs a batch of cases through ``rocking.sweep`` (in parallel on the
worker's cores, without the GIL) and returns one row a case; the rows are gathered into
a pandas DataFrame, in case order.

    python dask_sweep.py --records DIR_OR_FILES... [--units g] [--scheduler tcp://HOST:8786]

Without --scheduler it starts a LocalCluster on this machine; with it, it runs unchanged
on a multi-machine cluster (every worker needs `pip install ./python` and the record
files at the same paths). Needs `dask[distributed]` and pandas.
"""

import argparse
import pathlib

import rocking

#: 20 PGA levels [g], 0.05 to 1.0.
PGA_LEVELS = [round(0.05 * i, 2) for i in range(1, 21)]
#: 3 half-widths b of the pier's feet [m], around the paper model's 0.20 m.
WIDTHS = [0.16, 0.20, 0.24]


def plan(records, pga_levels=PGA_LEVELS, widths=WIDTHS, units=None, preset="paper-model"):
    """Every case as plain data (picklable): (preset, record path, units, PGA [g], b [m])."""
    return [(preset, str(r), units, p, b) for r in records for b in widths for p in pga_levels]


def cases_of(specs):
    """The (model, motion) pairs of `specs`, for rocking.sweep."""
    out = []
    for preset, path, units, pga, b in specs:
        model = rocking.Model.preset(preset).with_(half_width=b)
        out.append((model, rocking.Record.read(path, units=units).scaled(pga_g=pga)))
    return out


def rows_of(specs, summaries):
    """One row a case: its parameters, outcome and peaks."""
    rows = []
    for (preset, path, units, pga, b), s in zip(specs, summaries):
        row = {"model": preset, "record": pathlib.Path(path).name, "pga_g": pga, "half_width_m": b,
               "outcome": s["outcome"], "overturned": s["outcome"] == "overturned", "uplifts": s["uplifts"],
               "impacts": s["impacts"]}
        row.update({f"peak_{k}": v for k, v in s["peaks"].items()})
        rows.append(row)
    return rows


def run_batch(specs, threads=None):
    """A batch of cases through rocking.sweep: its rows (runs on a worker)."""
    return rows_of(specs, rocking.sweep(cases_of(specs), threads=threads))


def batches(specs, size):
    return [specs[i:i + size] for i in range(0, len(specs), size)]


def dask_sweep(client, specs, batch_size=20):
    """All cases as Dask tasks of `batch_size` cases each; a DataFrame in case order."""
    import pandas as pd

    futures = client.map(run_batch, batches(specs, batch_size), pure=False)
    return pd.DataFrame([row for rows in client.gather(futures) for row in rows])


def local_sweep(specs):
    """The same sweep in this process (one rocking.sweep call)."""
    import pandas as pd

    return pd.DataFrame(run_batch(specs))


def record_files(given):
    files = []
    for g in map(pathlib.Path, given):
        files.extend(sorted(p for p in g.iterdir() if p.is_file()) if g.is_dir() else [g])
    return [f.resolve() for f in files]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--records", nargs="+", required=True, help="record files or folders of them")
    ap.add_argument("--units", default=None, help="units of files that do not state them: g, m/s2, cm/s2")
    ap.add_argument("--scheduler", default=None, help="address of a Dask scheduler (default: a LocalCluster)")
    ap.add_argument("--batch", type=int, default=20, help="cases a task [default 20]")
    ap.add_argument("--out", default="dask_sweep.csv", help="the table of results [CSV]")
    a = ap.parse_args()
    from dask.distributed import Client, LocalCluster

    specs = plan(record_files(a.records), units=a.units)
    if a.scheduler:
        client = Client(a.scheduler)
    else:
        client = Client(LocalCluster(n_workers=2, threads_per_worker=1))
    with client:
        df = dask_sweep(client, specs, a.batch)
    df.to_csv(a.out, index=False)
    print(f"{len(df)} cases, {int(df['overturned'].sum())} overturned; wrote {a.out}")


if __name__ == "__main__":
    main()
