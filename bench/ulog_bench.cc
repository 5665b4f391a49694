// The ULog reader (analysis/ulog.h) on the sample logs of tests/data/ulog, parsed from memory
// (the file is read once, outside the timing). Target: a 4-MB log in well under 1 s.
//   BM_ParseUlog/<log>   wall time per parse; counters: MB/s, topics, messages (data points)
//   BM_ParseUlog_Doubled a 3.8-MB log (the tagged one with its data twice)
//   BM_MessagesText      merging and formatting the logged messages and events of the events log
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include "analysis/ulog.h"

namespace {

using namespace quadcert;

std::string slurp(const std::string& name) {
  std::ifstream in(std::string(QUADCERT_SOURCE_DIR) + "/tests/data/ulog/" + name, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void parse_bench(benchmark::State& state, const std::string& name) {
  const std::string bytes = slurp(name);
  if (bytes.empty()) {
    state.SkipWithError(("cannot read tests/data/ulog/" + name).c_str());
    return;
  }
  std::size_t topics = 0, points = 0;
  for (auto _ : state) {
    const analysis::UlogFile f = analysis::parse_ulog(bytes);
    topics = f.topics.size();
    points = 0;
    for (const auto& t : f.topics) points += t.size();
    benchmark::DoNotOptimize(points);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
  state.counters["topics"] = static_cast<double>(topics);
  state.counters["data_points"] = static_cast<double>(points);
  state.counters["file_MB"] = static_cast<double>(bytes.size()) / 1e6;
}

void BM_ParseUlog_Events(benchmark::State& state) { parse_bench(state, "sample_px4_events.ulg"); }
void BM_ParseUlog_TaggedDefaultParams(benchmark::State& state) {
  parse_bench(state, "sample_logging_tagged_and_default_params.ulg");
}
BENCHMARK(BM_ParseUlog_Events)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ParseUlog_TaggedDefaultParams)->Unit(benchmark::kMillisecond)->UseRealTime();

// a 4-MB-class log: the tagged log with its data section (from the first subscription on) written
// twice; the second copy re-subscribes the same topics, so it parses as one log with twice the data
std::string doubled_log() {
  std::string b = slurp("sample_logging_tagged_and_default_params.ulg");
  std::size_t pos = 16;
  while (pos + 3 <= b.size()) {
    const std::size_t size = static_cast<unsigned char>(b[pos]) | static_cast<std::size_t>(static_cast<unsigned char>(b[pos + 1])) << 8;
    if (b[pos + 2] == 'A') break;
    pos += 3 + size;
  }
  if (pos >= b.size()) return {};
  return b + b.substr(pos);
}

void BM_ParseUlog_Doubled(benchmark::State& state) {
  static const std::string bytes = doubled_log();
  if (bytes.empty()) {
    state.SkipWithError("cannot build the doubled log");
    return;
  }
  std::size_t points = 0, warnings = 0;
  for (auto _ : state) {
    const analysis::UlogFile f = analysis::parse_ulog(bytes);
    points = 0;
    warnings = f.warnings.size();
    for (const auto& t : f.topics) points += t.size();
    benchmark::DoNotOptimize(points);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
  state.counters["data_points"] = static_cast<double>(points);
  state.counters["warnings"] = static_cast<double>(warnings);
  state.counters["file_MB"] = static_cast<double>(bytes.size()) / 1e6;
}
BENCHMARK(BM_ParseUlog_Doubled)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MessagesText(benchmark::State& state) {
  const analysis::UlogFile f = analysis::parse_ulog(slurp("sample_px4_events.ulg"));
  for (auto _ : state) benchmark::DoNotOptimize(analysis::messages_text(f));
}
BENCHMARK(BM_MessagesText)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
