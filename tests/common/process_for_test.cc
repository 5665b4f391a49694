// common/process_for.h: the arrays the items fill are bit-identical for jobs 1, 2, 5 and more
// jobs than items; with jobs <= 1 nothing is encoded and an item's exception keeps its type; with
// jobs > 1 a throwing item surfaces as NumericalError; a worker that writes more than its items
// is caught.
#include "common/process_for.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace quadcert::analysis {
namespace {

// Item i's results depend on i only; values whose every bit must survive the pipe.
struct Arrays {
  std::vector<double> x;
  std::vector<long> k;
  std::vector<std::string> s;
  explicit Arrays(long n) : x(static_cast<std::size_t>(n)), k(static_cast<std::size_t>(n)), s(static_cast<std::size_t>(n)) {}
};

Arrays fill(long n, int jobs, long max_chunks = 0, int* encodes = nullptr) {
  Arrays a(n);
  int enc = 0;
  process_for(
      n, jobs,
      [&](long i) {
        const auto u = static_cast<std::size_t>(i);
        a.x[u] = std::sin(static_cast<double>(i)) * 1e-9 + std::exp(-static_cast<double>(i));
        a.k[u] = i * i - 7;
        a.s[u] = std::string(static_cast<std::size_t>(i % 5), static_cast<char>('a' + i % 26));
      },
      [&](long i, wire::Writer& w) {
        ++enc;
        const auto u = static_cast<std::size_t>(i);
        w.d(a.x[u]);
        w.l(a.k[u]);
        w.s(a.s[u]);
      },
      [&](long i, wire::Reader& r) {
        const auto u = static_cast<std::size_t>(i);
        a.x[u] = r.d();
        a.k[u] = r.l();
        a.s[u] = r.s();
      },
      max_chunks);
  if (encodes) *encodes = enc;
  return a;
}

TEST(ProcessFor, ArraysAreBitIdenticalForAnyJobsAndChunking) {
  const long n = 37;
  int encodes = -1;
  const Arrays serial = fill(n, 1, 0, &encodes);
  EXPECT_EQ(encodes, 0) << "jobs = 1 runs in this process and encodes nothing";
  for (int jobs : {2, 5, 64}) {
    for (long chunks : {0L, 3L, n}) {
      SCOPED_TRACE(std::to_string(jobs) + " jobs, max_chunks " + std::to_string(chunks));
      const Arrays par = fill(n, jobs, chunks);
      for (long i = 0; i < n; ++i) {
        const auto u = static_cast<std::size_t>(i);
        EXPECT_EQ(std::memcmp(&par.x[u], &serial.x[u], sizeof(double)), 0) << i;
        EXPECT_EQ(par.k[u], serial.k[u]) << i;
        EXPECT_EQ(par.s[u], serial.s[u]) << i;
      }
    }
  }
}

TEST(ProcessFor, NoItemsRunsNothing) {
  int runs = 0;
  process_for(
      0, 4, [&](long) { ++runs; }, [](long, wire::Writer&) {}, [](long, wire::Reader&) {});
  EXPECT_EQ(runs, 0);
}

TEST(ProcessFor, ExceptionsKeepTheirTypeInProcessAndBecomeNumericalErrorAcrossProcesses) {
  auto run = [](long i) {
    if (i == 5) throw std::invalid_argument("item 5 is bad");
  };
  auto enc = [](long, wire::Writer& w) { w.l(1); };
  auto dec = [](long, wire::Reader& r) { r.l(); };
  EXPECT_THROW(process_for(9, 1, run, enc, dec), std::invalid_argument);
  try {
    process_for(9, 2, run, enc, dec);
    FAIL() << "no exception";
  } catch (const NumericalError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("task"));
  }
}

TEST(ProcessFor, AWorkerThatWritesMoreThanItsItemsIsCaught) {
  auto run = [](long) {};
  auto enc = [](long, wire::Writer& w) { w.l(1); w.l(2); };  // two numbers per item
  auto dec = [](long, wire::Reader& r) { r.l(); };            // the parent reads one
  EXPECT_THROW(process_for(6, 2, run, enc, dec), NumericalError);
}

}  // namespace
}  // namespace quadcert::analysis
