"""compare equals table.json of `rocking compare`; sweep equals simulate case by case;
two Python threads each running a long sweep both finish with the right results."""

import json
import threading

import rocking
from conftest import run_binary


def same_table(py, cli):
    """The same library at the same step on the same scaled motions: the same floats
    (compared exactly; table.json prints them shortest-round-trip)."""
    assert py == cli


def test_compare_equals_table_json(tmp_path, record_file):
    path, _ = record_file
    out = tmp_path / "cmp"
    run_binary("compare", "--preset", "paper-model", "--record", path, "--units", "g", "--pga", "0.2,0.4", "--out", out)
    cli = json.loads((out / "table.json").read_text())
    model = rocking.Model.preset("paper-model")
    same_table(rocking.compare(model, rocking.Record.read(path, units="g"), pga=[0.2, 0.4]), cli)


def test_compare_synthetic_equals_table_json(tmp_path):
    out = tmp_path / "cmp"
    run_binary("compare", "--preset", "paper-model", "--synthetic", "3,,4", "--pga", "0.3", "--out", out)
    cli = json.loads((out / "table.json").read_text())
    model = rocking.Model.preset("paper-model")
    same_table(rocking.compare(model, rocking.Synthetic(3, 0.3, 4.0), pga=[0.3]), cli)


def test_compare_overturned_level_has_no_reductions_as_table_json(tmp_path):
    # Real time, 10 s of seed 1: the pier stands at 0.15 g and overturns at 0.3 g.
    out = tmp_path / "cmp"
    run_binary("compare", "--preset", "paper-model", "--synthetic", "1,,10", "--pga", "0.15,0.3", "--out", out)
    cli = json.loads((out / "table.json").read_text())
    py = rocking.compare(rocking.Model.preset("paper-model"), rocking.Synthetic(1, 0.3, 10.0), pga=[0.15, 0.3])
    same_table(py, cli)
    assert py[0]["rocking"]["outcome"] != "overturned" and py[1]["rocking"]["outcome"] == "overturned"
    assert all(v is None for v in py[1]["reduction_percent"].values())
    assert all(v is not None for v in py[0]["reduction_percent"].values())


def cases():
    m = rocking.Model.preset("paper-model")
    motion = rocking.Synthetic(11, pga_g=0.3, duration_s=4.0)
    return [(m.with_(half_width=b), motion.scaled(pga_g=p)) for b in (0.18, 0.2, 0.22) for p in (0.1, 0.2, 0.3)]


def test_sweep_equals_simulate_in_case_order():
    cs = cases()
    out = rocking.sweep(cs, threads=2)
    assert len(out) == len(cs)
    for (m, g), s in zip(cs, out):
        assert s == rocking.simulate(m, g, history=False).summary


def test_two_threads_each_running_a_sweep_finish():
    # Each thread's results equal the same sweep run alone; a deadlock or a lost GIL
    # would leave a thread unfinished (join with a generous timeout, then assert).
    cs = cases() * 3
    expected = rocking.sweep(cs)
    results = [None, None]

    def work(i):
        results[i] = rocking.sweep(cs, threads=1)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=600)
    assert not any(t.is_alive() for t in threads)
    assert results[0] == expected and results[1] == expected
