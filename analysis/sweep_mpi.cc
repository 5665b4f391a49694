// The MPI runner of analysis/sweep_runner.h (protocol described there). Built only with
// QUADCERT_HAVE_MPI (OpenMPI found by CMake); without it mpi_world_size() is 1.
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/sweep_runner.h"
#include "common/wire.h"

#if QUADCERT_HAVE_MPI
#include <mpi.h>
#endif

namespace quadcert::analysis::sweep {

#if QUADCERT_HAVE_MPI
namespace {

constexpr int kAssign = 1, kResult = 2, kStop = 3;

/// Started by mpirun: OpenMPI sets OMPI_COMM_WORLD_SIZE, MPICH/Hydra and PMIx set PMI_SIZE.
bool started_by_mpirun() { return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr; }

struct MpiSession {
  int size = 1, rank = 0;
  MpiSession() {
    if (!started_by_mpirun()) return;
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  }
  ~MpiSession() {
    int init = 0, fin = 0;
    MPI_Initialized(&init);
    MPI_Finalized(&fin);
    if (init && !fin) MPI_Finalize();
  }
};

MpiSession& session() {
  static MpiSession s;  // initialised at the first call, finalised at exit
  return s;
}

void send_text(const std::string& t, int dest, int tag) {
  MPI_Send(t.data(), static_cast<int>(t.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD);
}

std::string recv_text(int source, int tag, MPI_Status& st) {
  MPI_Probe(source, tag, MPI_COMM_WORLD, &st);
  int count = 0;
  MPI_Get_count(&st, MPI_BYTE, &count);
  std::string t(static_cast<std::size_t>(count), '\0');
  MPI_Recv(t.data(), count, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return t;
}

std::string encode_chunk(long k, const std::vector<std::string>& rows) {
  wire::Writer w;
  w.l(k);
  w.l(static_cast<long>(rows.size()));
  for (const auto& r : rows) w.s(r);
  return std::move(w.buf);
}

}  // namespace

bool mpi_available() { return true; }

int mpi_world_size() { return session().size; }
int mpi_rank() { return session().rank; }

namespace detail {
RunnerResult run_points_mpi_unguarded(long n, const PointFn& fn, const RunnerParams& p);

// A failure on one rank (a foreign checkpoint on rank 0, a checkpoint that cannot be written)
// would leave the others waiting for messages forever: it ends the whole job with MPI_Abort,
// after saying why (the exit code of an InputError is 2, of anything else 3, as the command's).
RunnerResult run_points_mpi(long n, const PointFn& fn, const RunnerParams& p) {
  try {
    return run_points_mpi_unguarded(n, fn, p);
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s (MPI rank %d: aborting every rank)\n", e.what(), session().rank);
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, 2);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: numerical failure: %s (MPI rank %d: aborting every rank)\n", e.what(), session().rank);
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, 3);
  }
  return {};
}

RunnerResult run_points_mpi_unguarded(long n, const PointFn& fn, const RunnerParams& p) {
  const MpiSession& s = session();
  RunnerResult r;
  r.ranks = s.size;
  r.root = s.rank == 0;
  const long cs = p.chunk_size > 0 ? p.chunk_size : auto_chunk_size(n, s.size);
  r.chunks = n == 0 ? 0 : (n + cs - 1) / cs;
  auto range = [&](long k) { return std::pair<long, long>{k * cs, std::min(n, k * cs + cs)}; };

  if (!r.root) {  // a worker rank: compute what rank 0 assigns until it says stop
    for (;;) {
      MPI_Status st;
      const std::string msg = recv_text(0, MPI_ANY_TAG, st);
      if (st.MPI_TAG == kStop) break;
      wire::Reader rd{msg};
      const long k = rd.l();
      const auto [a, b] = range(k);
      send_text(encode_chunk(k, compute_chunk(a, b, fn)), 0, kResult);
      r.computed_points += b - a;
    }
    return r;
  }

  std::vector<std::vector<std::string>> chunk_rows(static_cast<std::size_t>(r.chunks));
  std::vector<char> have(static_cast<std::size_t>(r.chunks), 0);
  std::deque<long> queue;
  if (!p.checkpoint_dir.empty()) std::filesystem::create_directories(p.checkpoint_dir);
  for (long k = 0; k < r.chunks; ++k) {
    const auto [a, b] = range(k);
    if (p.resume && read_chunk(p.checkpoint_dir, k, a, b, p.key, chunk_rows[static_cast<std::size_t>(k)])) {
      have[static_cast<std::size_t>(k)] = 1;
      ++r.resumed_chunks;
    } else {
      queue.push_back(k);
    }
  }
  long missing = static_cast<long>(queue.size());
  std::vector<int> outstanding(static_cast<std::size_t>(s.size), 0);
  auto assign_or_stop = [&](int w) {
    if (!queue.empty()) {
      wire::Writer wr;
      wr.l(queue.front());
      queue.pop_front();
      send_text(wr.buf, w, kAssign);
      ++outstanding[static_cast<std::size_t>(w)];
    } else if (outstanding[static_cast<std::size_t>(w)] == 0) {
      send_text({}, w, kStop);
      outstanding[static_cast<std::size_t>(w)] = -1;  // stopped
    }
  };
  auto store = [&](long k, std::vector<std::string> rows) {
    const auto [a, b] = range(k);
    if (!p.checkpoint_dir.empty()) write_chunk(p.checkpoint_dir, k, chunk_text(k, a, b, p.key, rows));
    chunk_rows[static_cast<std::size_t>(k)] = std::move(rows);
    have[static_cast<std::size_t>(k)] = 1;
    r.computed_points += b - a;
    --missing;
  };
  auto receive_one = [&](bool block) {
    int flag = 1;
    MPI_Status st;
    if (!block) MPI_Iprobe(MPI_ANY_SOURCE, kResult, MPI_COMM_WORLD, &flag, &st);
    if (!flag) return false;
    const std::string msg = recv_text(block ? MPI_ANY_SOURCE : st.MPI_SOURCE, kResult, st);
    wire::Reader rd{msg};
    const long k = rd.l();
    std::vector<std::string> rows(static_cast<std::size_t>(rd.l()));
    for (auto& row : rows) row = rd.s();
    store(k, std::move(rows));
    --outstanding[static_cast<std::size_t>(st.MPI_SOURCE)];
    assign_or_stop(st.MPI_SOURCE);
    return true;
  };
  // Two chunks per worker rank in flight; then rank 0 computes chunks too, answering the workers
  // between its own points, and finally waits for the last results.
  for (int round = 0; round < 2; ++round)
    for (int w = 1; w < s.size; ++w)
      if (!queue.empty()) assign_or_stop(w);
  for (int w = 1; w < s.size; ++w)
    if (outstanding[static_cast<std::size_t>(w)] == 0) assign_or_stop(w);
  while (!queue.empty()) {
    const long k = queue.front();
    queue.pop_front();
    const auto [a, b] = range(k);
    std::vector<std::string> rows;
    for (long i = a; i < b; ++i) {
      rows.push_back(fn(i));
      while (receive_one(false)) {
      }
    }
    store(k, std::move(rows));
  }
  while (missing > 0) receive_one(true);
  for (int w = 1; w < s.size; ++w)  // every worker has been told to stop by now
    if (outstanding[static_cast<std::size_t>(w)] == 0) assign_or_stop(w);
  r.rows.reserve(static_cast<std::size_t>(n));
  for (auto& rows : chunk_rows)
    for (auto& row : rows) r.rows.push_back(std::move(row));
  return r;
}

}  // namespace detail

#else  // no MPI in this build

bool mpi_available() { return false; }
int mpi_world_size() { return 1; }
int mpi_rank() { return 0; }
namespace detail {
RunnerResult run_points_mpi(long, const PointFn&, const RunnerParams&) {
  throw NumericalError("this quadcert was built without MPI (Debian: libopenmpi-dev)");
}
}  // namespace detail

#endif

}  // namespace quadcert::analysis::sweep
