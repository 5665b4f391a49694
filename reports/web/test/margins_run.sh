#!/usr/bin/env bash
# A small `quadcert margins` run with the Crazyflie's motors (two margins, 4 scan points), then
# `quadcert report` on it: the non-reproduce run directory that reports.browser_margins opens in
# headless Chromium (scan plots with log axes, spec line and edge, the attainable-set projections,
# the torque distance).
#   reports/web/test/margins_run.sh QUADCERT SOURCE_DIR OUT_DIR
set -euo pipefail
q="$1"; src="$2"; out="$3"
mkdir -p "$out"
{
  # paper_s2.yaml without its own margins: section (replaced by the small one below)
  awk '/^margins:/ {skip = 1; next} skip && /^[^ #]/ {skip = 0} !skip' "$src/configs/paper_s2.yaml"
  # a coarse first-failure grid on the delay (the default 50 µs would grid 1–63 ms on this scan)
  printf '\nmargins:\n  margins: [torque_limit, input_delay]\n  scan_points: 4\n  jobs: 2\n  resolution: {input_delay: 0.002}\n'
  cat "$src/configs/airframes/crazyflie21.yaml"
} > "$out/margins.yaml"
"$q" margins "$out/margins.yaml" --out "$out/run" --force
"$q" report "$out/run"
