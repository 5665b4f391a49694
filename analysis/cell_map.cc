#include "analysis/cell_map.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <random>

#include <cs.h>  // CXSparse (defines a macro `cs`: keep it in this file)
#include <umfpack.h>

#include "common/check.h"
#include "common/process_for.h"
#include "common/wire.h"
#include "common/validate.h"

namespace quadcert::analysis::roa {
namespace {

struct CsFree {
  void operator()(cs_di* a) const { cs_di_spfree(a); }
};
struct CsdFree {
  void operator()(cs_did* d) const { cs_di_dfree(d); }
};
using CsPtr = std::unique_ptr<cs_di, CsFree>;

// Compressed (CSC, duplicates summed) n × n matrix with entry (to, from) = p.
CsPtr transition_matrix(int n, const std::vector<Transition>& t) {
  CsPtr trip(cs_di_spalloc(n, n, static_cast<int>(std::max<std::size_t>(1, t.size())), 1, 1));
  for (const auto& e : t) cs_di_entry(trip.get(), e.to, e.from, e.p);
  CsPtr a(cs_di_compress(trip.get()));
  if (!a || !cs_di_dupl(a.get())) throw NumericalError("CXSparse: out of memory building the transition matrix");
  return a;
}

std::vector<double> solve_capture(const cs_di* P, const ChainAnalysis& c, const std::vector<char>& in_target_class) {
  const int n = c.states;
  // transient states, numbered compactly
  std::vector<int> idx(static_cast<std::size_t>(n), -1);
  int m = 0;
  for (int i = 0; i < n; ++i)
    if (!c.closed[static_cast<std::size_t>(c.component[static_cast<std::size_t>(i)])]) idx[static_cast<std::size_t>(i)] = m++;
  std::vector<double> x(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i)
    if (in_target_class[static_cast<std::size_t>(i)]) x[static_cast<std::size_t>(i)] = 1.0;
  if (m == 0) return x;
  // row i (source) of M = I − Q: M(i, i) = 1, M(i, j) −= P(i → j) for transient j; r_i = Σ P(i → target)
  std::vector<double> r(static_cast<std::size_t>(m), 0.0);
  CsPtr trip(cs_di_spalloc(m, m, P->nzmax + m, 1, 1));
  for (int i = 0; i < n; ++i) {
    const int a = idx[static_cast<std::size_t>(i)];
    if (a < 0) continue;
    cs_di_entry(trip.get(), a, a, 1.0);
    for (int k = P->p[i]; k < P->p[i + 1]; ++k) {
      const int j = P->i[k];
      const int b = idx[static_cast<std::size_t>(j)];
      if (b >= 0)
        cs_di_entry(trip.get(), a, b, -P->x[k]);
      else if (in_target_class[static_cast<std::size_t>(j)])
        r[static_cast<std::size_t>(a)] += P->x[k];
    }
  }
  CsPtr M(cs_di_compress(trip.get()));
  if (!M || !cs_di_dupl(M.get())) throw NumericalError("CXSparse: out of memory building I - Q");
  void *symbolic = nullptr, *numeric = nullptr;
  double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
  umfpack_di_defaults(control);
  int status = umfpack_di_symbolic(m, m, M->p, M->i, M->x, &symbolic, control, info);
  if (status == UMFPACK_OK) status = umfpack_di_numeric(M->p, M->i, M->x, symbolic, &numeric, control, info);
  std::vector<double> y(static_cast<std::size_t>(m), 0.0);
  if (status == UMFPACK_OK)
    status = umfpack_di_solve(UMFPACK_A, M->p, M->i, M->x, y.data(), r.data(), numeric, control, info);
  if (symbolic) umfpack_di_free_symbolic(&symbolic);
  if (numeric) umfpack_di_free_numeric(&numeric);
  if (status != UMFPACK_OK)
    throw NumericalError("UMFPACK failed on (I - Q) x = r with status " + std::to_string(status));
  for (int i = 0; i < n; ++i)
    if (idx[static_cast<std::size_t>(i)] >= 0) x[static_cast<std::size_t>(i)] = y[static_cast<std::size_t>(idx[static_cast<std::size_t>(i)])];
  return x;
}

}  // namespace

ChainAnalysis analyse_chain(int n, const std::vector<Transition>& transitions, const std::vector<char>& target,
                            bool solve) {
  QUADCERT_DEMAND(static_cast<int>(target.size()) == n, "one target flag per state");
  std::vector<Transition> t;
  t.reserve(transitions.size() + static_cast<std::size_t>(n));
  for (const auto& e : transitions)
    if (!target[static_cast<std::size_t>(e.from)]) t.push_back(e);
  for (int i = 0; i < n; ++i)
    if (target[static_cast<std::size_t>(i)]) t.push_back({i, i, 1.0});
  CsPtr P = transition_matrix(n, t);
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    for (int k = P->p[i]; k < P->p[i + 1]; ++k) s += P->x[k];
    QUADCERT_DEMAND(std::fabs(s - 1.0) < 1e-9, "a cell's outgoing probabilities sum to 1");
  }
  ChainAnalysis c;
  c.states = n;
  c.component.assign(static_cast<std::size_t>(n), -1);
  {
    std::unique_ptr<cs_did, CsdFree> d(cs_di_scc(P.get()));
    if (!d) throw NumericalError("CXSparse cs_scc failed (out of memory)");
    c.components = d->nb;
    for (int b = 0; b < d->nb; ++b)
      for (int k = d->r[b]; k < d->r[b + 1]; ++k) c.component[static_cast<std::size_t>(d->p[k])] = b;
  }
  c.closed.assign(static_cast<std::size_t>(c.components), 1);
  for (int i = 0; i < n; ++i)
    for (int k = P->p[i]; k < P->p[i + 1]; ++k)
      if (c.component[static_cast<std::size_t>(P->i[k])] != c.component[static_cast<std::size_t>(i)])
        c.closed[static_cast<std::size_t>(c.component[static_cast<std::size_t>(i)])] = 0;
  std::vector<char> target_comp(static_cast<std::size_t>(c.components), 0);
  for (int i = 0; i < n; ++i)
    if (target[static_cast<std::size_t>(i)]) target_comp[static_cast<std::size_t>(c.component[static_cast<std::size_t>(i)])] = 1;
  for (int b = 0; b < c.components; ++b) {
    c.closed_components += c.closed[static_cast<std::size_t>(b)];
    c.target_components += c.closed[static_cast<std::size_t>(b)] && target_comp[static_cast<std::size_t>(b)];
  }
  // reachability of the target: cs_reach on Pᵀ (column j of Pᵀ = the predecessors of j)
  c.reaches_target.assign(static_cast<std::size_t>(n), 0);
  {
    CsPtr Pt(cs_di_transpose(P.get(), 0));
    int nt = 0;
    for (char v : target) nt += v != 0;
    CsPtr B(cs_di_spalloc(n, 1, std::max(1, nt), 0, 0));
    B->p[0] = 0;
    int k = 0;
    for (int i = 0; i < n; ++i)
      if (target[static_cast<std::size_t>(i)]) B->i[k++] = i;
    B->p[1] = k;
    std::vector<int> xi(2 * static_cast<std::size_t>(n));
    const int top = cs_di_reach(Pt.get(), B.get(), 0, xi.data(), nullptr);  // restores Pt's marks
    for (int q = top; q < n; ++q) c.reaches_target[static_cast<std::size_t>(xi[static_cast<std::size_t>(q)])] = 1;
  }
  if (solve) {
    std::vector<char> in_target_class(static_cast<std::size_t>(n), 0);
    for (int i = 0; i < n; ++i) {
      const int b = c.component[static_cast<std::size_t>(i)];
      in_target_class[static_cast<std::size_t>(i)] = c.closed[static_cast<std::size_t>(b)] && target_comp[static_cast<std::size_t>(b)];
    }
    c.capture = solve_capture(P.get(), c, in_target_class);
  }
  return c;
}

Problems CellMapParams::validate(std::string_view prefix) const {
  Problems out;
  if (nx < 2) out.push_back({join_field(prefix, "nx"), std::to_string(nx), "must be >= 2"});
  if (ny < 2) out.push_back({join_field(prefix, "ny"), std::to_string(ny), "must be >= 2"});
  if (static_cast<long>(nx) * ny > 4'000'000)
    out.push_back({join_field(prefix, "nx"), std::to_string(nx), "nx·ny must be <= 4e6"});
  check_positive(out, join_field(prefix, "tau"), tau);
  if (gcm_samples < 0) out.push_back({join_field(prefix, "gcm_samples"), std::to_string(gcm_samples), "must be >= 0"});
  check_nonnegative(out, join_field(prefix, "gcm_amplitude"), gcm_amplitude);
  if (jobs <= 0) out.push_back({join_field(prefix, "jobs"), std::to_string(jobs), "must be > 0"});
  const Problems more = trajectory.validate(join_field(prefix, "trajectory"));
  out.insert(out.end(), more.begin(), more.end());
  return out;
}

CellMapResult cell_map(const OdeSystem& sys, const Slice& slice, const CellMapParams& p) {
  const int k = sys.sample_dim();
  Problems problems = p.validate();
  const Problems more = slice.validate(k, "roa.slices." + slice.name);
  problems.insert(problems.end(), more.begin(), more.end());
  throw_if_any(problems);
  using Clock = std::chrono::steady_clock;
  const auto t_start = Clock::now();
  CellMapResult r;
  r.nx = p.nx;
  r.ny = p.ny;
  r.slice = slice;
  const int cells = p.nx * p.ny, sink = cells;
  const double hx = (slice.hi[0] - slice.lo[0]) / p.nx, hy = (slice.hi[1] - slice.lo[1]) / p.ny;
  r.cell_area = hx * hy;
  const double t0 = sys.t0();
  struct Scratch {
    Workspace ws;
    std::vector<double> s, x, w;
  };
  // One scratch per process: with jobs > 1 each forked worker has its own copy of it.
  Scratch scratch{Workspace(sys), std::vector<double>(static_cast<std::size_t>(k)),
                  std::vector<double>(static_cast<std::size_t>(sys.dim())),
                  std::vector<double>(static_cast<std::size_t>(std::max(1, sys.param_dim())), 0.0)};
  const auto a0 = static_cast<std::size_t>(slice.axis[0]), a1 = static_cast<std::size_t>(slice.axis[1]);
  // image of the point (u, v) of the slice with parameter w
  auto image_of = [&](Scratch& sc, double u, double v, const double* w) -> int {
    std::copy(slice.base.begin(), slice.base.end(), sc.s.begin());
    sc.s[a0] = u;
    sc.s[a1] = v;
    sys.initial_state(sc.s.data(), sc.x.data());
    const TrajectoryResult tr = sc.ws.flow(sc.x.data(), t0, p.tau, w, p.trajectory);
    if (tr.outcome == Outcome::kDiverged || tr.outcome == Outcome::kSingular || tr.step_failure) return sink;
    sys.sample_of(t0 + p.tau, sc.ws.state().data(), sc.s.data());
    const double fx = (sc.s[a0] - slice.lo[0]) / hx, fy = (sc.s[a1] - slice.lo[1]) / hy;
    if (!(fx >= 0 && fx < p.nx && fy >= 0 && fy < p.ny)) return sink;
    return static_cast<int>(fx) + p.nx * static_cast<int>(fy);
  };
  r.image.assign(static_cast<std::size_t>(cells), sink);
  r.target.assign(static_cast<std::size_t>(cells + 1), 0);
  const int M = p.gcm_samples;
  std::vector<int> gcm_images(static_cast<std::size_t>(cells) * static_cast<std::size_t>(M), sink);
  auto map_cell = [&](long cl) {
    const int c = static_cast<int>(cl);
    Scratch& sc = scratch;
    const int ix = c % p.nx, iy = c / p.nx;
    const double u = slice.lo[0] + (ix + 0.5) * hx, v = slice.lo[1] + (iy + 0.5) * hy;
    std::copy(slice.base.begin(), slice.base.end(), sc.s.begin());
    sc.s[a0] = u;
    sc.s[a1] = v;
    sys.initial_state(sc.s.data(), sc.x.data());
    r.target[static_cast<std::size_t>(c)] = sys.converged(t0, sc.x.data());
    r.image[static_cast<std::size_t>(c)] = image_of(sc, u, v, nullptr);
    if (M > 0) {
      std::seed_seq seq{static_cast<std::uint32_t>(p.seed), static_cast<std::uint32_t>(p.seed >> 32),
                        static_cast<std::uint32_t>(c)};
      std::mt19937_64 rng(seq);
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      for (int m = 0; m < M; ++m) {
        const double uu = slice.lo[0] + (ix + unit(rng)) * hx, vv = slice.lo[1] + (iy + unit(rng)) * hy;
        for (int q = 0; q < sys.param_dim(); ++q) sc.w[static_cast<std::size_t>(q)] = p.gcm_amplitude * (2 * unit(rng) - 1);
        gcm_images[static_cast<std::size_t>(c) * static_cast<std::size_t>(M) + static_cast<std::size_t>(m)] =
            image_of(sc, uu, vv, sys.param_dim() > 0 ? sc.w.data() : nullptr);
      }
    }
  };
  const auto uM = static_cast<std::size_t>(std::max(M, 0));
  process_for(
      cells, p.jobs, map_cell,
      [&](long c, wire::Writer& w) {
        const auto u = static_cast<std::size_t>(c);
        w.l(r.target[u]);
        w.l(r.image[u]);
        for (std::size_t m = 0; m < uM; ++m) w.l(gcm_images[u * uM + m]);
      },
      [&](long c, wire::Reader& rd) {
        const auto u = static_cast<std::size_t>(c);
        r.target[u] = static_cast<decltype(r.target)::value_type>(rd.l());
        r.image[u] = static_cast<int>(rd.l());
        for (std::size_t m = 0; m < uM; ++m) gcm_images[u * uM + m] = static_cast<int>(rd.l());
      });
  const auto t_mapped = Clock::now();
  r.map_seconds = std::chrono::duration<double>(t_mapped - t_start).count();

  for (int c = 0; c < cells; ++c) r.target_cells += r.target[static_cast<std::size_t>(c)] != 0;
  if (r.target_cells == 0)
    r.message = "no cell centre lies in the target set: every basin is empty (is the slice's base point, "
                "off the slice, inside the target set?)";
  std::vector<Transition> t;
  t.reserve(static_cast<std::size_t>(cells) + 1);
  for (int c = 0; c < cells; ++c) t.push_back({c, r.image[static_cast<std::size_t>(c)], 1.0});
  t.push_back({sink, sink, 1.0});
  r.scm = analyse_chain(cells + 1, t, r.target, false);
  for (int c = 0; c < cells; ++c) r.scm_basin_area += r.scm.reaches_target[static_cast<std::size_t>(c)] * r.cell_area;
  {
    const int sink_comp = r.scm.component[static_cast<std::size_t>(sink)];
    std::vector<char> tc(static_cast<std::size_t>(r.scm.components), 0);
    for (int c = 0; c < cells; ++c)
      if (r.target[static_cast<std::size_t>(c)]) tc[static_cast<std::size_t>(r.scm.component[static_cast<std::size_t>(c)])] = 1;
    for (int b = 0; b < r.scm.components; ++b)
      r.scm_other_attractors += r.scm.closed[static_cast<std::size_t>(b)] && !tc[static_cast<std::size_t>(b)] && b != sink_comp;
  }
  if (r.target_cells == 1)
    r.warnings.push_back(fmt::format(
        "the target set covers a single cell (a cell is {:.3g} x {:.3g}): cell mapping cannot resolve a basin around a "
        "target smaller than a cell; widen the target (the settle band) or use more cells",
        (slice.hi[0] - slice.lo[0]) / p.nx, (slice.hi[1] - slice.lo[1]) / p.ny));
  if (r.scm_other_attractors > 0)
    r.warnings.push_back(fmt::format(
        "{} closed class(es) that are neither the target nor the escape: spurious attractors of the discretisation "
        "(or periodic orbits); cells trapped there are not counted in the basin (a longer tau or a finer grid removes "
        "spurious ones)",
        r.scm_other_attractors));
  if (M > 0) {
    r.has_gcm = true;
    t.clear();
    t.reserve(gcm_images.size() + 1);
    for (int c = 0; c < cells; ++c)
      for (int m = 0; m < M; ++m)
        t.push_back({c, gcm_images[static_cast<std::size_t>(c) * static_cast<std::size_t>(M) + static_cast<std::size_t>(m)],
                     1.0 / M});
    t.push_back({sink, sink, 1.0});
    r.gcm = analyse_chain(cells + 1, t, r.target, true);
    std::vector<int> sorted;
    for (int c = 0; c < cells; ++c) {
      const double x = r.gcm.capture[static_cast<std::size_t>(c)];
      r.gcm_capture_area += x * r.cell_area;
      if (x >= 1 - 1e-9) r.gcm_sure_area += r.cell_area;
      sorted.assign(gcm_images.begin() + static_cast<std::ptrdiff_t>(c) * M, gcm_images.begin() + static_cast<std::ptrdiff_t>(c + 1) * M);
      std::sort(sorted.begin(), sorted.end());
      r.gcm_nonzeros += std::unique(sorted.begin(), sorted.end()) - sorted.begin();
    }
  }
  r.graph_seconds = std::chrono::duration<double>(Clock::now() - t_mapped).count();
  return r;
}

}  // namespace quadcert::analysis::roa
