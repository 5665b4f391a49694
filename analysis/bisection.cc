#include "analysis/bisection.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/process_for.h"
#include "common/wire.h"
#include "common/interruption.h"
#include "common/validate.h"

namespace quadcert::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

std::string_view to_string(EdgeStatus s) {
  switch (s) {
    case EdgeStatus::kFound: return "found";
    case EdgeStatus::kNonMonotone: return "non_monotone";
    case EdgeStatus::kNoEdge: return "no_edge";
    case EdgeStatus::kNominalFails: return "nominal_fails";
  }
  return "?";
}

Problems BisectionParams::validate(std::string_view prefix) const {
  Problems out;
  check_finite(out, join_field(prefix, "start"), start);
  check_finite(out, join_field(prefix, "first"), first);
  check_finite(out, join_field(prefix, "limit"), limit);
  if (std::isfinite(start) && std::isfinite(limit) && start == limit)
    out.push_back({join_field(prefix, "limit"), format_value(limit), "must differ from start"});
  if (scan_points < 1 || scan_points > 10000)
    out.push_back({join_field(prefix, "scan_points"), std::to_string(scan_points), "must lie in [1, 10000]"});
  check_range(out, join_field(prefix, "rtol"), rtol, 0.0, 0.5);
  check_nonnegative(out, join_field(prefix, "atol"), atol);
  if (rtol == 0.0 && atol == 0.0)
    out.push_back({join_field(prefix, "rtol"), "0", "rtol and atol cannot both be 0"});
  check_nonnegative(out, join_field(prefix, "resolution"), resolution);
  check_range(out, join_field(prefix, "near"), near, 0.0, 1.0);
  if (after_failure < 0 || after_failure > 1000000)
    out.push_back({join_field(prefix, "after_failure"), std::to_string(after_failure), "must lie in [0, 1000000]"});
  if (max_refinement < 1 || max_refinement > 1000000)
    out.push_back({join_field(prefix, "max_refinement"), std::to_string(max_refinement), "must lie in [1, 1000000]"});
  if (max_bisections < 1 || max_bisections > 200)
    out.push_back({join_field(prefix, "max_bisections"), std::to_string(max_bisections), "must lie in [1, 200]"});
  const double f = first != 0.0 ? first : start;
  if (spacing == ScanSpacing::kGeometric && !(f > 0 && limit > 0))
    out.push_back({join_field(prefix, "spacing"), "geometric", "needs first (or start) > 0 and limit > 0"});
  if (first != 0.0 && std::isfinite(first) && std::isfinite(limit) && std::isfinite(start) &&
      !((first - start) * (limit - start) > 0 && (limit - first) * (limit - start) >= 0))
    out.push_back({join_field(prefix, "first"), format_value(first), "must lie between start and limit"});
  return out;
}

std::vector<double> scan_grid(const BisectionParams& p) {
  std::vector<double> v{p.start};
  const int n = p.scan_points;
  const bool has_first = p.first != 0.0;
  for (int i = 1; i <= n; ++i) {
    // without `first`, the grid runs from start (excluded) to limit; with it, from first to limit
    const double s = has_first ? (n == 1 ? 1.0 : static_cast<double>(i - 1) / (n - 1)) : static_cast<double>(i) / n;
    const double a = has_first ? p.first : p.start;
    v.push_back(p.spacing == ScanSpacing::kGeometric ? a * std::pow(p.limit / a, s) : a + (p.limit - a) * s);
  }
  v.back() = p.limit;
  return v;
}

void encode(const Evaluation& e, wire::Writer& w) {
  w.b(e.pass);
  w.d(e.metric);
  w.s(e.why);
}

Evaluation decode_evaluation(wire::Reader& r) {
  Evaluation e;
  e.pass = r.b();
  e.metric = r.d();
  e.why = r.s();
  return e;
}

namespace {
void encode_points(const std::vector<ScanPoint>& v, wire::Writer& w) {
  w.l(static_cast<long>(v.size()));
  for (const ScanPoint& p : v) {
    w.d(p.value);
    encode(p.eval, w);
  }
}
std::vector<ScanPoint> decode_points(wire::Reader& r) {
  const long n = r.l();
  if (n < 0) throw NumericalError("truncated result from a worker process");
  std::vector<ScanPoint> v;
  for (long i = 0; i < n; ++i) {
    const double value = r.d();
    v.push_back({value, decode_evaluation(r)});
  }
  return v;
}
}  // namespace

void encode(const EdgeResult& e, wire::Writer& w) {
  w.l(static_cast<long>(e.status));
  w.s(e.message);
  w.d(e.value);
  w.d(e.passing);
  w.d(e.failing);
  w.d(e.tolerance);
  w.l(e.evaluations);
  encode_points(e.scan, w);
  encode_points(e.refinement, w);
  w.d(e.resolution);
  w.b(e.refinement_truncated);
  encode_points(e.bisection, w);
  w.vec(e.passes_again);
}

EdgeResult decode_edge(wire::Reader& r) {
  EdgeResult e;
  const long status = r.l();
  if (status < 0 || status > static_cast<long>(EdgeStatus::kNominalFails))
    throw NumericalError("corrupt edge status from a worker process");
  e.status = static_cast<EdgeStatus>(status);
  e.message = r.s();
  e.value = r.d();
  e.passing = r.d();
  e.failing = r.d();
  e.tolerance = r.d();
  e.evaluations = static_cast<int>(r.l());
  e.scan = decode_points(r);
  e.refinement = decode_points(r);
  e.resolution = r.d();
  e.refinement_truncated = r.b();
  e.bisection = decode_points(r);
  e.passes_again = r.vec();
  return e;
}

namespace {

/// Step 3 of find_edge (bisection.h): refines the scan intervals up to the first failing scan
/// point `fi` on grids of step <= p.resolution. Updates the bracket [good, bad] (and `why`) to
/// the first failing grid point and the point before it, records the grid in r.refinement and
/// the passes after the first failure in r.passes_again. Returns whether a grid point failed.
bool refine_first_failure(const Evaluator& f, const BisectionParams& p, std::size_t fi, EdgeResult& r, double& good,
                          double& bad, std::string& why) {
  r.resolution = p.resolution;
  for (std::size_t i = 1; i <= fi; ++i) {
    const ScanPoint& a = r.scan[i - 1];
    const ScanPoint& b = r.scan[i];
    const bool near = std::max(a.eval.metric, b.eval.metric) >= 1.0 - p.near || !b.eval.pass;
    if (!near) continue;
    const long n = static_cast<long>(std::ceil(std::abs(b.value - a.value) / p.resolution));
    if (static_cast<long>(r.refinement.size()) + n > p.max_refinement) {
      r.refinement_truncated = true;  // the guard: the rest stays the coarse scan's bracket
      return false;
    }
    double prev = a.value;
    bool failed = false;
    long after = 0;
    for (long k = 1; k < n && after < p.after_failure; ++k) {
      interruption_point();
      const double v = a.value + (b.value - a.value) * static_cast<double>(k) / static_cast<double>(n);
      const Evaluation e = f(v);
      r.refinement.push_back({v, e});
      ++r.evaluations;
      if (failed) {
        ++after;
        if (e.pass) r.passes_again.push_back(v);
      } else if (!e.pass) {
        failed = true;
        good = prev;
        bad = v;
        why = e.why;
      }
      prev = v;
    }
    if (failed) {
      for (std::size_t j = i; j < fi; ++j) r.passes_again.push_back(r.scan[j].value);  // coarse passes after it
      return true;
    }
    if (i == fi) {  // every grid point of the failing interval passes: the bracket is its last step
      good = prev;
      bad = b.value;
      why = b.eval.why;
      return n > 1;
    }
  }
  return false;
}

}  // namespace

EdgeResult find_edge(const Evaluator& f, const BisectionParams& p, int jobs) {
  throw_if_any(p.validate());
  EdgeResult r;
  const std::vector<double> grid = scan_grid(p);
  r.scan.resize(grid.size());
  process_for(
      static_cast<long>(grid.size()), jobs,
      [&](long i) {
        const auto ii = static_cast<std::size_t>(i);
        r.scan[ii] = {grid[ii], f(grid[ii])};
      },
      [&](long i, wire::Writer& w) { encode(r.scan[static_cast<std::size_t>(i)].eval, w); },
      [&](long i, wire::Reader& rd) {
        const auto ii = static_cast<std::size_t>(i);
        r.scan[ii] = {grid[ii], decode_evaluation(rd)};
      },
      static_cast<long>(grid.size()));  // one scan point per task: each is a whole simulation
  r.evaluations = static_cast<int>(grid.size());
  if (!r.scan.front().eval.pass) {
    r.status = EdgeStatus::kNominalFails;
    r.value = r.passing = r.failing = kNaN;
    r.message = "the spec fails at the nominal value " + format_value(p.start) + ": " + r.scan.front().eval.why;
    return r;
  }
  std::size_t fi = 0;
  for (std::size_t i = 1; i < r.scan.size() && fi == 0; ++i)
    if (!r.scan[i].eval.pass) fi = i;
  if (fi == 0) {
    r.status = EdgeStatus::kNoEdge;
    r.value = r.passing = p.limit;
    r.failing = kNaN;
    r.tolerance = kNaN;
    r.message = "the spec holds on the whole scan up to " + format_value(p.limit) + ": the margin lies beyond";
    return r;
  }
  double good = r.scan[fi - 1].value, bad = r.scan[fi].value;
  std::string why = r.scan[fi].eval.why;
  bool refined_bracket = false;  // the bracket is one step of the refinement grid
  if (p.resolution > 0) refined_bracket = refine_first_failure(f, p, fi, r, good, bad, why);
  for (std::size_t i = fi + 1; i < r.scan.size(); ++i)
    if (r.scan[i].eval.pass) r.passes_again.push_back(r.scan[i].value);
  std::sort(r.passes_again.begin(), r.passes_again.end(), [&](double a, double b) {
    return (a - p.start) * (p.limit - p.start) < (b - p.start) * (p.limit - p.start);
  });
  const bool geo = !refined_bracket && p.spacing == ScanSpacing::kGeometric && good > 0 && bad > 0;
  auto done = [&] { return std::abs(bad - good) <= p.rtol * std::abs(good) + p.atol; };
  for (int k = 0; k < p.max_bisections && !done(); ++k) {
    const double mid = geo ? std::sqrt(good * bad) : 0.5 * (good + bad);
    const Evaluation e = f(mid);
    r.bisection.push_back({mid, e});
    ++r.evaluations;
    if (e.pass) {
      good = mid;
    } else {
      bad = mid;
      why = e.why;
    }
  }
  r.passing = r.value = good;
  r.failing = bad;
  r.tolerance = std::abs(bad - good);
  r.message = "fails at " + format_value(bad) + " (" + why + ")";
  const std::string refined =
      p.resolution > 0 ? "; first failure searched on a grid of step " + format_value(p.resolution) +
                             " wherever the metric came within " + format_value(p.near) + " of the spec (" +
                             std::to_string(r.refinement.size()) + " evaluations)"
                       : std::string();
  if (r.refinement_truncated)
    r.message += "; the refinement stopped at max_refinement = " + std::to_string(p.max_refinement) +
                 " evaluations: the intervals beyond were not refined";
  if (!r.passes_again.empty()) {
    r.status = EdgeStatus::kNonMonotone;
    r.message = "non-monotone: the first failing value is " + format_value(bad) + " (" + why +
                "), but the spec holds again at " + std::to_string(r.passes_again.size()) + " later point(s), from " +
                format_value(r.passes_again.front());
  }
  r.message += refined;
  if (!done()) r.message += "; bisection stopped at max_bisections before the tolerance";
  return r;
}

}  // namespace quadcert::analysis
