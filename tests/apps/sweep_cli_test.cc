// `quadcert sweep` end to end: bad --param values are all listed with exit 2 and nothing
// written; a sweep killed mid-run and resumed writes the same CSV as an uninterrupted one while
// computing only the missing chunks; under mpirun with 2 and 3 ranks the CSV is byte-identical to
// the local run's; a worker rank killed under mpirun loses no finished chunk and --resume completes the
// same CSV (MPI tests skipped with a message only when mpirun is not installed).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <signal.h>
#include <sys/types.h>

#include "tests/apps/test_process.h"

namespace quadcert::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kS2 = fs::path(QUADCERT_SOURCE_DIR) / "configs/paper_s2.yaml";

// paper_s2 on a 3-s horizon: a point is one ~20 ms simulation.
fs::path short_s2(const fs::path& dir) {
  std::string text = read_file(kS2);
  text.replace(text.find("horizon: 10.0"), 13, "horizon: 3.0");
  write_file(dir / "s2.yaml", text);
  return dir / "s2.yaml";
}

/// The finished chunks of a checkpoint directory (chunk_NNNNNN.csv; not the temporary files of a
/// write in progress, which a kill may leave behind).
std::size_t chunk_files(const fs::path& ck) {
  std::size_t n = 0;
  for (const auto& f : files_under(ck))
    if (f.rfind("chunk_", 0) == 0 && f.size() > 4 && f.compare(f.size() - 4, 4, ".csv") == 0) ++n;
  return n;
}

TEST(SweepCli, BadParamsAreAllListedAndNothingIsWritten) {
  const fs::path dir = scratch_dir("sweep_bad");
  const auto r = run_quadcert({"sweep", kS2.string(), "--param", "controller.C9=1:2:3", "--param", "plant.J[0]=3:1:4",
                               "--param", "observer.k=normal(1,-1)", "--param", "controller.aux_sign=1,2", "--param",
                               "controller.C1[0]=1:2:0", "--out", (dir / "out").string()},
                              dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("problems in the input"));
  for (const char* what : {"controller.C9", "lo must be <= hi", "sigma > 0", "not a number or a list", "n must be an integer"})
    EXPECT_THAT(r.err, HasSubstr(what)) << what;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(SweepCli, AKilledSweepResumesToTheSameCsv) {
  const fs::path dir = scratch_dir("sweep_resume");
  const fs::path cfg = short_s2(dir);
  const std::vector<std::string> args = {"sweep", cfg.string(), "--param", "controller.C1[0]=2:6:24", "--param",
                                         "controller.C3[1]=6,8", "--chunk", "1", "--jobs", "1"};
  auto with_out = [&](const std::string& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"--out", (dir / out).string()});
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const auto ref = run_quadcert(with_out("ref"), dir);
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  EXPECT_FALSE(fs::exists(dir / "ref/.sweep_checkpoint"));  // removed once complete

  Child c(with_out("killed"), dir);
  ASSERT_TRUE(c.started());
  const fs::path ck = dir / "killed/.sweep_checkpoint";
  const auto t0 = std::chrono::steady_clock::now();
  while (c.running() && chunk_files(ck) < 5 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  c.signal(SIGKILL);
  const auto killed = c.wait();
  ASSERT_EQ(killed.exit_code, 128 + SIGKILL) << "the sweep finished before it could be killed: " << killed.err;
  const std::size_t done = chunk_files(ck);
  ASSERT_GE(done, 5u);
  ASSERT_LT(done, 48u);
  EXPECT_FALSE(fs::exists(dir / "killed/sweep.csv"));

  const auto resumed = run_quadcert(with_out("killed", {"--resume"}), dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(read_file(dir / "killed/sweep.csv"), read_file(dir / "ref/sweep.csv"));
  const auto j = nlohmann::json::parse(read_file(dir / "killed/sweep.json"));
  EXPECT_EQ(j["resumed_chunks"].get<std::size_t>(), done);
  EXPECT_EQ(j["computed_points"].get<std::size_t>(), 48 - done);
  // a resume of another sweep's checkpoint is refused
  Child again(with_out("again"), dir);
  while (again.running() && chunk_files(dir / "again/.sweep_checkpoint") < 2) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  again.signal(SIGKILL);
  again.wait();
  std::vector<std::string> other = {"sweep", cfg.string(), "--param", "controller.C1[0]=2:6:48", "--chunk", "1",
                                    "--out", (dir / "again").string(), "--resume"};
  const auto foreign = run_quadcert(other, dir);
  EXPECT_EQ(foreign.exit_code, 2) << foreign.err;
  EXPECT_THAT(foreign.err, HasSubstr("belongs to another sweep"));
}

TEST(SweepCli, MpiRanksWriteTheLocalCsvByteForByte) {
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0) GTEST_SKIP() << "mpirun is not installed (scripts/setup.sh installs openmpi-bin)";
  const fs::path dir = scratch_dir("sweep_mpi");
  const fs::path cfg = short_s2(dir);
  const std::string common = " sweep " + cfg.string() +
                             " --param 'controller.C1[0]=2:6:5' --param 'plant.J[2]=rel(±10%)' --samples 4 --what metrics,spec";
  const auto local = run_quadcert({"sweep", cfg.string(), "--param", "controller.C1[0]=2:6:5", "--param",
                                   "plant.J[2]=rel(±10%)", "--samples", "4", "--what", "metrics,spec", "--out",
                                   (dir / "local").string()},
                                  dir);
  ASSERT_EQ(local.exit_code, 0) << local.err;
  for (int np : {2, 3}) {
    const fs::path out = dir / ("np" + std::to_string(np));
    const std::string cmd = "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(np) + " " + quadcert_binary() +
                            common + " --out " + out.string() + " > " + (dir / "mpi.log").string() + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << read_file(dir / "mpi.log");
    EXPECT_EQ(read_file(out / "sweep.csv"), read_file(dir / "local/sweep.csv")) << np;
    const auto j = nlohmann::json::parse(read_file(out / "sweep.json"));
    EXPECT_EQ(j["ranks"], np);
    EXPECT_EQ(j["computed_points"], 20);
  }
  // A failure on rank 0 alone (another sweep's checkpoint) ends every rank with its message, no hang.
  const fs::path ck = dir / "np2/.sweep_checkpoint";
  fs::create_directories(ck);
  write_file(ck / "chunk_000000.csv", "# quadcert sweep chunk 0 points 0 1 key someoneelse\n0\n# end\n");
  const std::string cmd = "mpirun --allow-run-as-root --oversubscribe -np 2 " + quadcert_binary() + common + " --out " +
                          (dir / "np2").string() + " --resume --force > " + (dir / "mpi.log").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_NE(rc, 0);
  EXPECT_THAT(read_file(dir / "mpi.log"), HasSubstr("belongs to another sweep"));
}

/// The pid of the MPI rank `rank` whose command line mentions `marker` (−1: none yet).
pid_t mpi_rank_pid(int rank, const std::string& marker) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline, env;
    try {
      cmdline = read_file(e.path() / "cmdline");
      env = read_file(e.path() / "environ");
    } catch (...) {
      continue;  // exited meanwhile, or not ours
    }
    if (cmdline.find(marker) == std::string::npos || cmdline.find("mpirun") == 0 || cmdline.find("orterun") == 0) continue;
    if (env.find("OMPI_COMM_WORLD_RANK=" + std::to_string(rank) + std::string(1, '\0')) != std::string::npos)
      return static_cast<pid_t>(std::stol(name));
  }
  return -1;
}

TEST(SweepCli, AKilledMpiRankLosesNoFinishedChunk) {
  // A node lost mid-run: worker rank 2 of 3 is killed with SIGKILL. mpirun then ends the job;
  // every chunk finished before that is on disk, and --resume (here on one machine, without MPI)
  // computes only the missing ones, to the CSV of an uninterrupted local run.
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0) GTEST_SKIP() << "mpirun is not installed (scripts/setup.sh installs openmpi-bin)";
  const fs::path dir = scratch_dir("sweep_mpi_kill");
  const fs::path cfg = short_s2(dir);
  const std::vector<std::string> sweep = {"sweep", cfg.string(), "--param", "controller.C1[0]=2:6:24", "--param",
                                          "controller.C3[1]=6,8", "--chunk", "1"};
  auto with_out = [&](const std::string& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> a = sweep;
    a.insert(a.end(), {"--out", (dir / out).string()});
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const auto ref = run_quadcert(with_out("ref", {"--jobs", "1"}), dir);
  ASSERT_EQ(ref.exit_code, 0) << ref.err;

  std::vector<std::string> mpi = {"--allow-run-as-root", "--oversubscribe", "-np", "3", quadcert_binary()};
  const std::vector<std::string> rest = with_out("killed");
  mpi.insert(mpi.end(), rest.begin(), rest.end());
  Child job("/usr/bin/mpirun", mpi, dir);
  ASSERT_TRUE(job.started());
  const fs::path ck = dir / "killed/.sweep_checkpoint";
  const std::string marker = (dir / "killed").string();
  const auto t0 = std::chrono::steady_clock::now();
  while (job.running() && chunk_files(ck) < 5 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const pid_t victim = mpi_rank_pid(2, marker);
  ASSERT_GT(victim, 0) << "rank 2 not found (the job ended?): " << job.err_so_far();
  ASSERT_EQ(::kill(victim, SIGKILL), 0);
  const auto killed = job.wait();
  EXPECT_NE(killed.exit_code, 0) << "the job finished although a rank was killed: " << killed.err;
  const std::size_t done = chunk_files(ck);
  ASSERT_GE(done, 5u);
  ASSERT_LT(done, 48u) << "every chunk finished before the kill";
  EXPECT_FALSE(fs::exists(dir / "killed/sweep.csv"));
  EXPECT_EQ(mpi_rank_pid(0, marker), -1) << "rank 0 still runs after mpirun returned";

  const auto resumed = run_quadcert(with_out("killed", {"--resume", "--jobs", "1"}), dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(read_file(dir / "killed/sweep.csv"), read_file(dir / "ref/sweep.csv"));
  const auto j = nlohmann::json::parse(read_file(dir / "killed/sweep.json"));
  EXPECT_EQ(j["resumed_chunks"].get<std::size_t>(), done);
  EXPECT_EQ(j["computed_points"].get<std::size_t>() + j["resumed_chunks"].get<std::size_t>(), 48u);
}

}  // namespace
}  // namespace quadcert::testing

namespace quadcert::testing {
namespace {

// `--what certificate` has one probability per certificate row (sweep.json keeps them all); the
// terminal prints the summary ones and counts the rest.
TEST(SweepCli, CertificateSweepPrintsTheSummaryProbabilitiesOnly) {
  const fs::path dir = scratch_dir("sweep_cert_terminal");
  const auto r = run_quadcert({"sweep", kS2.string(), "--param", "observer.A1[0]=80,120", "--what", "certificate",
                               "--out", (dir / "out").string()},
                              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("sweep: P(conditions_hold)"));
  // the probability is not of certification — the caveat and the rows left out are on stdout too
  EXPECT_THAT(r.err, HasSubstr("sweep:   conditions_hold = every required certificate row on the gains alone holds (NOT a certificate: "));
  EXPECT_THAT(r.err, HasSubstr("--what certificate_all runs them)"));
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("P(T2s.")));
  EXPECT_THAT(r.err, HasSubstr("per-row probabilities of the certificate"));
  const auto j = nlohmann::json::parse(read_file(dir / "out/sweep.json"));
  bool per_row = false;
  for (const auto& p : j["probabilities"]) per_row |= p["name"].get<std::string>().find("T2s.Pi[p]") != std::string::npos;
  EXPECT_TRUE(per_row);
}

}  // namespace
}  // namespace quadcert::testing
