#!/usr/bin/env bash
# ctest: install quadcert from the build tree into a temporary prefix, then configure, build and
# run a downstream project that uses find_package(quadcert).
set -euo pipefail
build=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
test -x "$tmp/prefix/bin/quadcert"
cmake -S "$src/tests/install" -B "$tmp/consumer" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$tmp/prefix" >/dev/null
cmake --build "$tmp/consumer" -j2 >/dev/null
"$tmp/consumer/consumer"
"$tmp/prefix/bin/quadcert" --help >/dev/null
"$tmp/prefix/bin/quadcert" --version | grep -q '^quadcert '
# the installed data: configs and docs under share/, and reproduce finds its configs relative to the
# executable from any working directory; the worst-case search, the margins and the
# region of attraction are skipped to keep it short (reports.reproduce_run runs them all)
test -f "$tmp/prefix/share/quadcert/configs/paper_s2.yaml"
test -f "$tmp/prefix/share/doc/quadcert/README.md"
mkdir "$tmp/elsewhere"
(cd "$tmp/elsewhere" && "$tmp/prefix/bin/quadcert" reproduce --out run --worst-case none --margins none --roa none --jobs 2 \
   2>"$tmp/reproduce.err") \
  || { cat "$tmp/reproduce.err"; exit 1; }
test -f "$tmp/elsewhere/run/index.html"
grep -q "$tmp/prefix/share/quadcert/configs/paper_s2.yaml" "$tmp/elsewhere/run/summary.json"
