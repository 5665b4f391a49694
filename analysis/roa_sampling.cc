#include "analysis/roa_sampling.h"

#include <boost/random/sobol.hpp>
#include <chrono>
#include <cmath>
#include <random>

#include "common/process_for.h"
#include "common/wire.h"
#include "common/validate.h"

namespace quadcert::analysis::roa {

std::vector<double> sobol_design(int n, int dim, std::uint64_t seed) {
  std::vector<double> out(static_cast<std::size_t>(n) * static_cast<std::size_t>(dim));
  if (n <= 0 || dim <= 0) return out;
  std::mt19937_64 rng(seed);
  std::vector<std::uint64_t> shift(static_cast<std::size_t>(dim));
  for (auto& r : shift) r = rng();
  boost::random::sobol gen(static_cast<unsigned>(dim));
  for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i)
    for (std::size_t j = 0; j < static_cast<std::size_t>(dim); ++j) {
      // Boost's sequence starts at index 1; index 0 (the origin) is prepended so that the first
      // 2^m points form a (t, m, s)-net
      const std::uint64_t raw = i == 0 ? 0 : static_cast<std::uint64_t>(gen());
      const std::uint64_t s = raw ^ shift[j];
      // top 53 bits + half an ulp of that grid: strictly inside (0, 1)
      out[i * static_cast<std::size_t>(dim) + j] = (static_cast<double>(s >> 11) + 0.5) * std::ldexp(1.0, -53);
    }
  return out;
}

Problems SampledParams::validate(std::string_view prefix) const {
  Problems out;
  if (samples <= 0) out.push_back({join_field(prefix, "samples"), std::to_string(samples), "must be > 0"});
  if (jobs <= 0) out.push_back({join_field(prefix, "jobs"), std::to_string(jobs), "must be > 0"});
  const Problems more = trajectory.validate(join_field(prefix, "trajectory"));
  out.insert(out.end(), more.begin(), more.end());
  return out;
}

Problems Slice::validate(int sample_dim, std::string_view prefix) const {
  Problems out;
  if (name.empty()) out.push_back({join_field(prefix, "name"), "", "must not be empty"});
  for (int k = 0; k < 2; ++k) {
    const std::string f = index_field(join_field(prefix, "axis"), k);
    if (axis[static_cast<std::size_t>(k)] < 0 || axis[static_cast<std::size_t>(k)] >= sample_dim)
      out.push_back({f, std::to_string(axis[static_cast<std::size_t>(k)]),
                     "must name a sample coordinate in [0, " + std::to_string(sample_dim) + ")"});
    const double l = lo[static_cast<std::size_t>(k)], h = hi[static_cast<std::size_t>(k)];
    check_finite(out, index_field(join_field(prefix, "lo"), k), l);
    check_finite(out, index_field(join_field(prefix, "hi"), k), h);
    if (std::isfinite(l) && std::isfinite(h) && !(l < h))
      out.push_back({index_field(join_field(prefix, "hi"), k), format_value(h), "must be > lo = " + format_value(l)});
  }
  if (axis[0] == axis[1]) out.push_back({join_field(prefix, "axis"), std::to_string(axis[0]), "the two axes must differ"});
  if (static_cast<int>(base.size()) != sample_dim)
    out.push_back({join_field(prefix, "base"), std::to_string(base.size()) + " entries",
                   "must have " + std::to_string(sample_dim) + " entries"});
  return out;
}

SampledResult classify_points(const OdeSystem& sys, std::vector<double> samples, const SampledParams& p) {
  throw_if_any(p.validate());
  const auto start = std::chrono::steady_clock::now();
  const int k = sys.sample_dim();
  const int n = static_cast<int>(samples.size() / static_cast<std::size_t>(k));
  SampledResult r;
  r.dim = k;
  r.points = std::move(samples);
  r.outcome.assign(static_cast<std::size_t>(n), Outcome::kUndecided);
  r.t_converge.assign(static_cast<std::size_t>(n), std::nan(""));
  std::vector<long> evals(static_cast<std::size_t>(n), 0);
  std::vector<char> failed(static_cast<std::size_t>(n), 0);
  // One workspace per process: with jobs > 1 each forked worker has its own copy of it.
  Workspace ws(sys);
  process_for(
      n, p.jobs,
      [&](long i) {
        const auto u = static_cast<std::size_t>(i);
        const TrajectoryResult t = ws.run(r.points.data() + u * static_cast<std::size_t>(k), nullptr, p.trajectory);
        r.outcome[u] = t.outcome;
        r.t_converge[u] = t.t_converge;
        evals[u] = t.rhs_evals;
        failed[u] = t.step_failure;
      },
      [&](long i, wire::Writer& w) {
        const auto u = static_cast<std::size_t>(i);
        w.l(static_cast<long>(r.outcome[u]));
        w.d(r.t_converge[u]);
        w.l(evals[u]);
        w.b(failed[u] != 0);
      },
      [&](long i, wire::Reader& rd) {
        const auto u = static_cast<std::size_t>(i);
        const long o = rd.l();
        if (o < 0 || o >= kOutcomeCount) throw NumericalError("corrupt sample outcome from a worker process");
        r.outcome[u] = static_cast<Outcome>(o);
        r.t_converge[u] = rd.d();
        evals[u] = rd.l();
        failed[u] = rd.b() ? 1 : 0;
      });
  std::vector<double> x0(static_cast<std::size_t>(sys.dim()));
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    ++r.counts[static_cast<std::size_t>(r.outcome[u])];
    r.rhs_evals += evals[u];
    r.step_failures += failed[u];
    if (r.outcome[u] == Outcome::kSingular) {  // started outside the chart, or became singular?
      sys.initial_state(r.points.data() + u * static_cast<std::size_t>(k), x0.data());
      if (sys.singular(sys.t0(), x0.data())) ++r.singular_at_start;
    }
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

namespace {
void finish_measure(SampledResult& r, double measure) {
  const double n = static_cast<double>(r.outcome.size());
  const double f = n > 0 ? static_cast<double>(r.counts[static_cast<std::size_t>(Outcome::kConverged)]) / n : 0.0;
  r.box_measure = measure;
  r.converged_measure = measure * f;
  r.iid_standard_error = n > 0 ? measure * std::sqrt(f * (1 - f) / n) : 0.0;
}
}  // namespace

SampledResult sample_box(const OdeSystem& sys, const std::vector<double>& lo, const std::vector<double>& hi,
                         const SampledParams& p) {
  const int k = sys.sample_dim();
  Problems problems = p.validate();
  if (static_cast<int>(lo.size()) != k || static_cast<int>(hi.size()) != k)
    problems.push_back({"roa.box", std::to_string(lo.size()) + "/" + std::to_string(hi.size()) + " entries",
                        "lo and hi must have " + std::to_string(k) + " entries"});
  else
    for (int j = 0; j < k; ++j)
      if (!(std::isfinite(lo[static_cast<std::size_t>(j)]) && std::isfinite(hi[static_cast<std::size_t>(j)]) &&
            lo[static_cast<std::size_t>(j)] < hi[static_cast<std::size_t>(j)]))
        problems.push_back({index_field("roa.box.hi", j), format_value(hi[static_cast<std::size_t>(j)]),
                            "must be finite and > lo = " + format_value(lo[static_cast<std::size_t>(j)])});
  throw_if_any(problems);
  std::vector<double> pts = sobol_design(p.samples, k, p.seed);
  double measure = 1.0;
  for (int j = 0; j < k; ++j) measure *= hi[static_cast<std::size_t>(j)] - lo[static_cast<std::size_t>(j)];
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::size_t j = i % static_cast<std::size_t>(k);
    pts[i] = lo[j] + (hi[j] - lo[j]) * pts[i];
  }
  SampledResult r = classify_points(sys, std::move(pts), p);
  finish_measure(r, measure);
  return r;
}

SampledResult sample_slice(const OdeSystem& sys, const Slice& slice, const SampledParams& p) {
  const int k = sys.sample_dim();
  Problems problems = p.validate();
  const Problems more = slice.validate(k, "roa.slices." + (slice.name.empty() ? std::string("?") : slice.name));
  problems.insert(problems.end(), more.begin(), more.end());
  throw_if_any(problems);
  const std::vector<double> u = sobol_design(p.samples, 2, p.seed);
  std::vector<double> full(static_cast<std::size_t>(p.samples) * static_cast<std::size_t>(k));
  std::vector<double> plane(u.size());
  for (std::size_t i = 0; i < static_cast<std::size_t>(p.samples); ++i) {
    std::copy(slice.base.begin(), slice.base.end(), full.begin() + static_cast<std::ptrdiff_t>(i * static_cast<std::size_t>(k)));
    for (std::size_t a = 0; a < 2; ++a) {
      const double v = slice.lo[a] + (slice.hi[a] - slice.lo[a]) * u[2 * i + a];
      plane[2 * i + a] = v;
      full[i * static_cast<std::size_t>(k) + static_cast<std::size_t>(slice.axis[a])] = v;
    }
  }
  SampledResult r = classify_points(sys, std::move(full), p);
  r.dim = 2;
  r.points = std::move(plane);
  finish_measure(r, (slice.hi[0] - slice.lo[0]) * (slice.hi[1] - slice.lo[1]));
  return r;
}

}  // namespace quadcert::analysis::roa
