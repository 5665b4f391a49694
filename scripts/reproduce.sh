#!/usr/bin/env bash
# The main job: set up, build, reproduce the paper's Section 4, certify its gain sets and write the
# report to out/reproduce/index.html.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
./build/apps/quadcert reproduce --out out/reproduce --jobs "$(nproc)"
echo "report: $(pwd)/out/reproduce/index.html" >&2
