// analysis/sweep_mpi.cc: outside mpirun the build reports MPI support but a world of one rank (the
// local runner is used, MPI is never initialised); under mpirun the protocol's edge case of fewer
// chunks than ranks (ranks that never get a chunk are told to stop) ends with the local run's CSV
// and no hang. (The common case, 2 and 3 ranks over many chunks, is SweepCli.MpiRanksWriteTheLocalCsvByteForByte.)
#include "analysis/sweep_runner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>

#include "tests/apps/test_process.h"

namespace quadcert::analysis::sweep {
namespace {

namespace fs = std::filesystem;

TEST(SweepMpi, OutsideMpirunTheWorldIsOneRank) {
  EXPECT_TRUE(mpi_available());
  EXPECT_EQ(mpi_world_size(), 1);
  EXPECT_EQ(mpi_rank(), 0);
  const RunnerResult r = run_points(3, [](long i) { return std::to_string(i); }, RunnerParams{});
  EXPECT_EQ(r.ranks, 1);
  EXPECT_EQ(r.rows, (std::vector<std::string>{"0", "1", "2"}));
}

int mpirun(int np, const std::string& args, const fs::path& log) {
  const std::string cmd = "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(np) + " " +
                          testing::quadcert_binary() + " " + args + " > " + log.string() + " 2>&1";
  return std::system(cmd.c_str());
}

TEST(SweepMpi, FewerChunksThanRanks) {
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0) GTEST_SKIP() << "mpirun is not installed (scripts/setup.sh installs openmpi-bin)";
  const fs::path dir = testing::scratch_dir("sweep_mpi_edges");
  std::string text = testing::read_file(fs::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml");
  text.replace(text.find("horizon: 10.0"), 13, "horizon: 3.0");
  testing::write_file(dir / "s2.yaml", text);
  for (const std::string values : {"3,4", "3"}) {
    const std::string sweep = "sweep " + (dir / "s2.yaml").string() + " --param 'controller.C1[0]=" + values + "' --chunk 1";
    const fs::path local = dir / ("local" + values), mpi = dir / ("np3_" + values);
    const auto l = testing::run_quadcert({"sweep", (dir / "s2.yaml").string(), "--param", "controller.C1[0]=" + values,
                                          "--out", local.string()},
                                         dir);
    ASSERT_EQ(l.exit_code, 0) << l.err;
    // 2 chunks or 1 chunk on 3 ranks: rank 0 (and a worker) never get one and are stopped
    ASSERT_EQ(mpirun(3, sweep + " --out " + mpi.string(), dir / "np3.log"), 0) << testing::read_file(dir / "np3.log");
    EXPECT_EQ(testing::read_file(mpi / "sweep.csv"), testing::read_file(local / "sweep.csv")) << values;
    const auto j = nlohmann::json::parse(testing::read_file(mpi / "sweep.json"));
    EXPECT_EQ(j["ranks"], 3);
    EXPECT_EQ(j["chunks"], values == "3" ? 1 : 2);
  }
}

}  // namespace
}  // namespace quadcert::analysis::sweep
