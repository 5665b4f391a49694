#!/usr/bin/env bash
# A sweep run directory for reports.browser_sweep: the hand-written fixture tests/data/sweep_1d
# (one grid parameter, a timed-out point; the same texts as tests/reports/sweep_fixture.h's
# sweep_grid_1d, checked by reports_tests) copied to OUT_DIR/run, then `quadcert report` on it.
#   reports/web/test/sweep_run.sh QUADCERT SOURCE_DIR OUT_DIR
set -euo pipefail
q="$1"; src="$2"; out="$3"
rm -rf "$out/run"
mkdir -p "$out/run"
cp "$src/tests/data/sweep_1d/run.json" "$src/tests/data/sweep_1d/sweep.json" "$src/tests/data/sweep_1d/sweep.csv" "$out/run/"
"$q" report "$out/run"
