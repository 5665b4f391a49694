#!/usr/bin/env bash
# Installs what quadcert needs on Debian 12, idempotently: only missing packages are installed.
# System packages come from Debian (apt-get); the report's front-end packages from npm, pinned by
# reports/web/package-lock.json. Nothing is downloaded at run time.
set -euo pipefail
cd "$(dirname "$0")/.."

PKGS=(
  build-essential cmake pkg-config git ccache
  libeigen3-dev coinor-libipopt-dev libcgal-dev libgmp-dev libmpfr-dev libsuitesparse-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libfmt-dev libspdlog-dev libboost-dev libssl-dev
  libgtest-dev libgmock-dev libbenchmark-dev liblzma-dev
  libopenmpi-dev openmpi-bin
  clang libclang-rt-14-dev
  chromium fonts-dejavu-core
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib python3-yaml
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js + npm build the report's inlined scripts; any Node >= 18 will do (Debian's or another).
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  missing+=(nodejs npm)
fi

if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "error: missing Debian packages: ${missing[*]}" >&2
    echo "       run this script as root, or: sudo apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
  echo "setup: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  if ! { apt-get update -qq && apt-get install -y -qq --no-install-recommends "${missing[@]}"; } >/tmp/quadcert-apt.log 2>&1; then
    echo "error: apt-get could not install: ${missing[*]} (log: /tmp/quadcert-apt.log)" >&2
    tail -n 5 /tmp/quadcert-apt.log >&2 || true
    exit 1
  fi
else
  echo "setup: all Debian packages present" >&2
fi

# Front-end packages of the HTML report (uPlot, KaTeX, …), exactly as locked.
if [ -f reports/web/package-lock.json ]; then
  if [ ! -d reports/web/node_modules ] || [ reports/web/package-lock.json -nt reports/web/node_modules/.package-lock.json ]; then
    echo "setup: npm ci in reports/web" >&2
    if ! (cd reports/web && npm ci --no-audit --no-fund --loglevel=error) >&2; then
      echo "error: npm ci failed in reports/web (is the npm registry reachable?)" >&2
      exit 1
    fi
  fi
fi
