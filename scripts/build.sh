#!/usr/bin/env bash
# Configures and builds quadcert (Release) into ${QUADCERT_BUILD_DIR:-build}.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${QUADCERT_BUILD_DIR:-build}
source scripts/ccache_args.sh
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "${ccache_args[@]}" "$@" >/dev/null
cmake --build "$build" -j"$(nproc)"
