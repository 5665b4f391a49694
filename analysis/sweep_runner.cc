#include "analysis/sweep_runner.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/check.h"
#include "common/process_pool.h"
#include "common/wire.h"

namespace quadcert::analysis::sweep {

namespace fs = std::filesystem;

Problems RunnerParams::validate() const {
  Problems ps;
  if (chunk_size < 0) ps.push_back({"sweep.chunk", std::to_string(chunk_size), "must be >= 0 (0: automatic)"});
  if (jobs < 1 || jobs > 256) ps.push_back({"sweep.jobs", std::to_string(jobs), "must be in [1, 256]"});
  if (resume && checkpoint_dir.empty()) ps.push_back({"--resume", "", "needs a checkpoint directory"});
  return ps;
}

long auto_chunk_size(long n, int workers) {
  const long per = n / (16L * std::max(workers, 1));
  return std::clamp<long>(per, 1, 64);
}

namespace detail {

std::string chunk_file_name(long k) { return fmt::format("chunk_{:06d}.csv", k); }

std::string chunk_text(long k, long a, long b, const std::string& key, const std::vector<std::string>& rows) {
  std::string t = fmt::format("# quadcert sweep chunk {} points {} {} key {}\n", k, a, b, key);
  for (const auto& r : rows) {
    QUADCERT_DEMAND(r.find('\n') == std::string::npos, "a chunk row is one line");
    t += r;
    t += '\n';
  }
  t += "# end\n";
  return t;
}

void write_chunk(const std::string& dir, long k, const std::string& text) {
  const fs::path final_path = fs::path(dir) / chunk_file_name(k);
  const fs::path tmp = fs::path(dir) / fmt::format(".{}.tmp.{}", chunk_file_name(k), ::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.flush();
    if (!out) throw NumericalError("cannot write the checkpoint " + tmp.string());
  }
  std::error_code ec;
  fs::rename(tmp, final_path, ec);
  if (ec) throw NumericalError("cannot rename the checkpoint " + tmp.string() + ": " + ec.message());
}

bool read_chunk(const std::string& dir, long k, long a, long b, const std::string& key, std::vector<std::string>& rows) {
  const fs::path path = fs::path(dir) / chunk_file_name(k);
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string line;
  std::getline(in, line);
  const std::string want = fmt::format("# quadcert sweep chunk {} points {} {} key {}", k, a, b, key);
  if (line != want)
    throw InputError("--resume", path.string(),
                     "belongs to another sweep (its header is '" + line + "', this sweep's is '" + want +
                         "'): resume only with the same file, parameters and quantities, or use a new --out");
  rows.clear();
  bool ended = false;
  while (std::getline(in, line)) {
    if (line == "# end") {
      ended = true;
      break;
    }
    rows.push_back(line);
  }
  if (!ended || static_cast<long>(rows.size()) != b - a) {
    rows.clear();
    return false;  // incomplete (cannot happen with the atomic rename; recomputed all the same)
  }
  return true;
}

std::vector<std::string> compute_chunk(long a, long b, const PointFn& fn) {
  std::vector<std::string> rows;
  rows.reserve(static_cast<std::size_t>(b - a));
  for (long i = a; i < b; ++i) rows.push_back(fn(i));
  return rows;
}

}  // namespace detail

RunnerResult run_points(long n, const PointFn& fn, const RunnerParams& p) {
  throw_if_any(p.validate());
  if (mpi_world_size() > 1) return detail::run_points_mpi(n, fn, p);
  RunnerResult r;
  const long cs = p.chunk_size > 0 ? p.chunk_size : auto_chunk_size(n, p.jobs);
  r.chunks = n == 0 ? 0 : (n + cs - 1) / cs;
  std::vector<std::vector<std::string>> chunk_rows(static_cast<std::size_t>(r.chunks));
  std::vector<long> pending;
  if (!p.checkpoint_dir.empty()) fs::create_directories(p.checkpoint_dir);
  for (long k = 0; k < r.chunks; ++k) {
    const long a = k * cs, b = std::min(n, a + cs);
    if (p.resume && detail::read_chunk(p.checkpoint_dir, k, a, b, p.key, chunk_rows[static_cast<std::size_t>(k)]))
      ++r.resumed_chunks;
    else
      pending.push_back(k);
  }
  const auto blobs = process_map(static_cast<int>(pending.size()), p.jobs, [&](int j) {
    const long k = pending[static_cast<std::size_t>(j)];
    const long a = k * cs, b = std::min(n, a + cs);
    const std::vector<std::string> rows = detail::compute_chunk(a, b, fn);
    if (!p.checkpoint_dir.empty()) detail::write_chunk(p.checkpoint_dir, k, detail::chunk_text(k, a, b, p.key, rows));
    wire::Writer w;
    w.l(static_cast<long>(rows.size()));
    for (const auto& row : rows) w.s(row);
    return std::move(w.buf);
  });
  for (std::size_t j = 0; j < pending.size(); ++j) {
    wire::Reader rd{blobs[j]};
    auto& rows = chunk_rows[static_cast<std::size_t>(pending[j])];
    rows.resize(static_cast<std::size_t>(rd.l()));
    for (auto& row : rows) row = rd.s();
    r.computed_points += static_cast<long>(rows.size());
  }
  r.rows.reserve(static_cast<std::size_t>(n));
  for (auto& rows : chunk_rows)
    for (auto& row : rows) r.rows.push_back(std::move(row));
  return r;
}

}  // namespace quadcert::analysis::sweep
