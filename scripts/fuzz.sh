#!/usr/bin/env bash
# Fuzzes the parameter-file loader and the ULog reader with libFuzzer for a bounded time each
# (docs/ROBUSTNESS.md).
#   scripts/fuzz.sh [SECONDS]      (default 60; each fuzzer runs that long)
# Builds fuzz/config_fuzzer and fuzz/ulog_fuzzer with clang (coverage + ASan + UBSan) in
# build-fuzz/, seeds config_fuzzer's corpus from configs/ and tests/data/bad_configs/ and
# ulog_fuzzer's from slices of tests/data/ulog/*.ulg (heads, truncated and corrupted variants),
# runs one after the other, and exits non-zero when an input crashes the loader or reader, trips a
# sanitizer, hangs (> 10 s) or exhausts memory (> 2 GiB). The input that failed is saved as
# build-fuzz/artifacts/crash-* (config_fuzzer: add it to tests/data/bad_configs/ once fixed) or
# build-fuzz/artifacts-ulog/crash-* (ulog_fuzzer).
# Environment: QUADCERT_FUZZ_BUILD (build dir), JOBS (build parallelism, default 2).
set -uo pipefail
secs="${1:-60}"
case "$secs" in ''|*[!0-9]*) echo "usage: $0 [SECONDS]" >&2; exit 2;; esac
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${QUADCERT_FUZZ_BUILD:-$root/build-fuzz}"
jobs="${JOBS:-2}"
cxx="${CXX_FUZZ:-clang++}"
command -v "$cxx" >/dev/null || { echo "fuzz: $cxx not found (Debian: clang, libclang-rt-14-dev)" >&2; exit 1; }

mkdir -p "$build"
echo "fuzz: configuring $build with $cxx"
source "$root/scripts/ccache_args.sh"
if ! cmake -S "$root/fuzz" -B "$build" "${ccache_args[@]}" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
     >"$build/configure.log" 2>&1; then
  cat "$build/configure.log" >&2; echo "fuzz: configure failed" >&2; exit 1
fi
echo "fuzz: building config_fuzzer ulog_fuzzer (-j$jobs)"
if ! cmake --build "$build" --target config_fuzzer ulog_fuzzer -j"$jobs" >"$build/build.log" 2>&1; then
  tail -50 "$build/build.log" >&2; echo "fuzz: build failed" >&2; exit 1
fi

corpus="$build/corpus"
artifacts="$build/artifacts"
mkdir -p "$corpus" "$artifacts"
seeds="$build/seeds"
rm -rf "$seeds"; mkdir -p "$seeds"
cp "$root"/configs/*.yaml "$seeds"/ 2>/dev/null || true
for f in "$root"/tests/data/bad_configs/*.yaml; do cp "$f" "$seeds/bad_$(basename "$f")"; done

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
echo "fuzz: running for ${secs} s (corpus $corpus, $(ls "$seeds" | wc -l) seeds)"
start=$(date +%s)
"$build/config_fuzzer" "$corpus" "$seeds" \
  -dict="$root/fuzz/yaml.dict" -max_total_time="$secs" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$artifacts/" -print_final_stats=1 >"$build/fuzz.log" 2>&1
rc=$?
end=$(date +%s)
grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+ +DONE" "$build/fuzz.log" || true
if [ $rc -ne 0 ]; then
  grep -E "ERROR|SUMMARY|runtime error|Test unit written|deadly signal|==[0-9]+==" "$build/fuzz.log" | head -30 >&2
  echo "fuzz: see $build/fuzz.log; failing inputs in $artifacts/" >&2
  echo "0% tests passed, 1 tests failed out of 1 (config_fuzzer, $((end - start)) s)"
  exit 1
fi
echo "100% tests passed, 0 tests failed out of 1 (config_fuzzer, $((end - start)) s, corpus $(ls "$corpus" | wc -l) inputs)"

# ---- ulog_fuzzer: seeds are small slices of the sample logs, whole and damaged ----
corpus="$build/corpus-ulog"
artifacts="$build/artifacts-ulog"
mkdir -p "$corpus" "$artifacts"
seeds="$build/seeds-ulog"
rm -rf "$seeds"; mkdir -p "$seeds"
for f in "$root"/tests/data/ulog/*.ulg; do
  n="$(basename "$f" .ulg)"
  head -c 4096 "$f" >"$seeds/${n}_4k.ulg"
  head -c 16384 "$f" >"$seeds/${n}_16k.ulg"
  head -c 3001 "$f" >"$seeds/${n}_cut.ulg"                 # ends inside a message
  # the data section: the file header plus 16 KiB from the middle (starts at no message boundary)
  { head -c 16 "$f"; dd if="$f" bs=1024 skip=64 count=16 status=none; } >"$seeds/${n}_mid.ulg"
  cp "$seeds/${n}_16k.ulg" "$seeds/${n}_badsize.ulg"        # a message size that runs off the end
  printf '\xff\xff' | dd of="$seeds/${n}_badsize.ulg" bs=1 seek=2000 conv=notrunc status=none
  cp "$seeds/${n}_16k.ulg" "$seeds/${n}_zeros.ulg"          # 256 zero bytes mid-file
  dd if=/dev/zero of="$seeds/${n}_zeros.ulg" bs=1 seek=6000 count=256 conv=notrunc status=none
done
printf '\x55\x4c\x6f\x67\x01\x12\x35\x01\x00\x00\x00\x00\x00\x00\x00\x00' >"$seeds/header_only.ulg"

echo "fuzz: running ulog_fuzzer for ${secs} s (corpus $corpus, $(ls "$seeds" | wc -l) seeds)"
start=$(date +%s)
"$build/ulog_fuzzer" "$corpus" "$seeds" \
  -max_total_time="$secs" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$artifacts/" -print_final_stats=1 >"$build/fuzz-ulog.log" 2>&1
rc=$?
end=$(date +%s)
grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+ +DONE" "$build/fuzz-ulog.log" || true
if [ $rc -ne 0 ]; then
  grep -E "ERROR|SUMMARY|runtime error|Test unit written|deadly signal|==[0-9]+==" "$build/fuzz-ulog.log" | head -30 >&2
  echo "fuzz: see $build/fuzz-ulog.log; failing inputs in $artifacts/" >&2
  echo "0% tests passed, 1 tests failed out of 1 (ulog_fuzzer, $((end - start)) s)"
  exit 1
fi
echo "100% tests passed, 0 tests failed out of 1 (ulog_fuzzer, $((end - start)) s, corpus $(ls "$corpus" | wc -l) inputs)"
