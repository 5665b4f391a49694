#!/usr/bin/env bash
# The report as a reader sees it: opens RUN_DIR/index.html in Debian's headless Chromium (driven by
# playwright-core from reports/web/node_modules, pinned by reports/web/package-lock.json; it uses
# the system browser and downloads nothing) and checks: no console error, no request besides the
# page itself, every plot drew (non-empty canvas), every condition typeset, one certificate row per
# check, one claims row per claim, the worst-case section, no horizontal page overflow. Saves a
# full-page PNG screenshot.
#
#   scripts/browser_test.sh RUN_DIR SCREENSHOT.png
# Exit 0: every check passed; 1: a check failed; 2: bad usage or something missing (named).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ $# -ne 2 ]; then
  echo "usage: $0 RUN_DIR SCREENSHOT.png" >&2
  exit 2
fi
run_dir="$1"
shot="$2"
chromium="${CHROMIUM:-/usr/bin/chromium}"
[ -f "$run_dir/index.html" ] || { echo "browser_test: $run_dir/index.html is missing (run quadcert reproduce first)" >&2; exit 2; }
command -v node >/dev/null 2>&1 || { echo "browser_test: node is missing (scripts/setup.sh installs it)" >&2; exit 2; }
[ -x "$chromium" ] || { echo "browser_test: $chromium is missing (apt-get install chromium; scripts/setup.sh does)" >&2; exit 2; }
[ -f "$here/reports/web/node_modules/playwright-core/package.json" ] ||
  { echo "browser_test: reports/web/node_modules/playwright-core is missing: (cd reports/web && npm ci)" >&2; exit 2; }
mkdir -p "$(dirname "$shot")"
CHROMIUM="$chromium" exec node "$here/reports/web/test/browser_test.mjs" "$run_dir" "$shot"
