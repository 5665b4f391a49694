"""examples/gain_sweep.py runs headless and writes what it says (the ctest python.example_gain_sweep
runs it too, from the command line)."""
import csv
import runpy

from conftest import S2, SOURCE_DIR


def test_gain_sweep_writes_csv_and_pngs(tmp_path):
    mod = runpy.run_path(str(SOURCE_DIR / "examples" / "gain_sweep.py"), run_name="gain_sweep")
    rc = mod["main"]([str(S2), str(tmp_path), "--points", "3", "--samples", "1", "--horizon", "3"])
    assert rc == 0
    with open(tmp_path / "gain_sweep.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 3 * 2
    assert sorted({float(r["C1"]) for r in rows}) == [2.0, 4.0, 6.0]
    for png in ("gain_sweep_iae.png", "gain_sweep_phi.png"):
        data = (tmp_path / png).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 1000
