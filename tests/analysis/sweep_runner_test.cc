// analysis/sweep_runner.h (local runner): the rows come back in point order and identical for any
// number of workers and any chunk size; finished chunks are checkpointed as documented, a resume
// computes only the missing ones (an incomplete chunk file counts as missing), and a checkpoint
// of another sweep is refused, never mixed in.
#include "analysis/sweep_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

namespace quadcert::analysis::sweep {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string row_of(long i) { return fmt::format("{},{}", i, std::sin(static_cast<double>(i)) * 1e-3); }

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / fmt::format("quadcert_sweep_runner_{}_{}", name, ::getpid());
  fs::remove_all(d);
  return d;
}

TEST(SweepRunner, RowsInOrderForAnyJobsAndChunkSize) {
  std::vector<std::string> want;
  for (long i = 0; i < 37; ++i) want.push_back(row_of(i));
  for (int jobs : {1, 2, 3})
    for (long chunk : {0L, 1L, 5L, 100L}) {
      RunnerParams p;
      p.jobs = jobs;
      p.chunk_size = chunk;
      const RunnerResult r = run_points(37, row_of, p);
      EXPECT_EQ(r.rows, want) << jobs << " " << chunk;
      EXPECT_EQ(r.computed_points, 37);
      EXPECT_EQ(r.resumed_chunks, 0);
      EXPECT_TRUE(r.root);
      EXPECT_EQ(r.ranks, 1);
    }
  EXPECT_TRUE(run_points(0, row_of, RunnerParams{}).rows.empty());
}

TEST(SweepRunner, CheckpointsAndResumesOnlyWhatIsMissing) {
  const fs::path dir = fresh_dir("resume");
  RunnerParams p;
  p.jobs = 2;
  p.chunk_size = 4;
  p.checkpoint_dir = dir.string();
  p.key = "abc";
  const RunnerResult full = run_points(10, row_of, p);
  ASSERT_EQ(full.chunks, 3);
  for (long k = 0; k < 3; ++k) EXPECT_TRUE(fs::exists(dir / detail::chunk_file_name(k))) << k;
  // the documented file: header, rows, end line
  std::ifstream in(dir / detail::chunk_file_name(2));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "# quadcert sweep chunk 2 points 8 10 key abc");
  // a lost chunk and a truncated one (no end line) are recomputed; the rest is read back
  fs::remove(dir / detail::chunk_file_name(0));
  std::ofstream(dir / detail::chunk_file_name(1)) << "# quadcert sweep chunk 1 points 4 8 key abc\n" << row_of(4) << "\n";
  p.resume = true;
  const RunnerResult resumed = run_points(10, row_of, p);
  EXPECT_EQ(resumed.rows, full.rows);
  EXPECT_EQ(resumed.resumed_chunks, 1);
  EXPECT_EQ(resumed.computed_points, 8);
  // another sweep's checkpoint (a different key) is refused
  p.key = "other";
  try {
    run_points(10, row_of, p);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("belongs to another sweep"));
  }
  fs::remove_all(dir);
}

TEST(SweepRunner, BadParamsAreListed) {
  RunnerParams p;
  p.chunk_size = -1;
  p.jobs = 0;
  p.resume = true;
  EXPECT_EQ(p.validate().size(), 3u);
  EXPECT_THROW(run_points(3, row_of, p), InputError);
}

TEST(SweepRunner, AutoChunkSize) {
  EXPECT_EQ(auto_chunk_size(10, 2), 1);        // few points: one per chunk
  EXPECT_EQ(auto_chunk_size(1600, 2), 50);     // 16 chunks per worker
  EXPECT_EQ(auto_chunk_size(10'000'000, 2), 64);  // capped
}

}  // namespace
}  // namespace quadcert::analysis::sweep
