#include "analysis/roa_proved.h"

#include <chrono>
#include <cmath>
#include <deque>
#include <fmt/format.h>

#include "common/thread_map.h"
#include "model/reference.h"
#include "common/validate.h"

namespace quadcert::analysis::roa {

namespace {

double mag(const Interval& a) { return std::max(std::fabs(a.lo), std::fabs(a.hi)); }

bool failed(Outcome o) { return o == Outcome::kDiverged || o == Outcome::kSingular; }

/// The tube from every start of `cell` (the slice's base off its axes): certified, or why not.
bool certify_cell(const QuadrotorSystem& sys, const Slice& slice, const ProvedCell& cell, double horizon, double band,
                  double dwell, const ProvedCellsParams& p, const std::shared_ptr<const ObserverErrorBound>& observer,
                  std::string& why) {
  std::vector<double> centre = slice.base;
  ReachStudyParams rp = p.reach;
  rp.start_attitude = Vec3d::Zero();
  rp.start_rates = Vec3d::Zero();
  std::array<double, 2> hw{};
  for (int k = 0; k < 2; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    centre[static_cast<std::size_t>(slice.axis[kk])] = 0.5 * (cell.lo[kk] + cell.hi[kk]);
    hw[kk] = std::nextafter(0.5 * (cell.hi[kk] - cell.lo[kk]), INFINITY);  // the half-width rounded up
  }
  controllers::ClosedLoopParams loop = sys.loop();
  std::vector<double> x(static_cast<std::size_t>(sys.dim()));
  sys.initial_state(centre.data(), x.data());
  for (int j = 0; j < 3; ++j) {
    loop.initial.x1[j] = x[static_cast<std::size_t>(controllers::slot::kX1 + j)];
    loop.initial.x2[j] = x[static_cast<std::size_t>(controllers::slot::kX2 + j)];
  }
  // The centre was rounded twice (the midpoint, then x1d(t0) + e in initial_state): widen the
  // half-width by a few ulps of the numbers involved, so that the tube's box (formed outward in
  // reach_study) holds the cell's closed box.
  for (int k = 0; k < 2; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const int a = slice.axis[kk];
    const double value = a < 3 ? loop.initial.x1[a] : loop.initial.x2[a - 3];
    const double slack = 4.0 * std::numeric_limits<double>::epsilon() *
                         (std::fabs(value) + std::fabs(cell.lo[kk]) + std::fabs(cell.hi[kk]));
    const double h = std::nextafter(hw[kk] + slack, INFINITY);
    if (a < 3) rp.start_attitude[a] = h;
    else rp.start_rates[a - 3] = h;
  }
  rp.t0 = sys.t0();
  rp.horizon = horizon;
  rp.attack = false;
  // only the tube and its bands are used; the sampled runs are checked against the certified cells
  // instead (a failed member in a certified cell is a contradiction)
  rp.own_run.reset();
  rp.band = Vec3d::Constant(band);
  rp.settle_by = 0.0;
  ReachStudyResult r;
  try {
    r = reach_study(loop, rp, observer);
  } catch (const InputError& e) {
    why = std::string("the tube refuses this cell: ") + e.what();
    return false;
  }
  if (r.tube.status != ReachStatus::kComplete) {
    why = "the tube stopped: " + r.tube.message;
    return false;
  }
  double pitch = 0.0, run_start = std::numeric_limits<double>::quiet_NaN(), longest = 0.0;
  for (const ReachBand& b : r.bands) {
    pitch = std::max(pitch, mag(b.pitch));
    double e = 0.0;
    for (int j = 0; j < 3; ++j) e = std::max(e, mag(b.attitude_error[j]));
    if (e < band) {
      if (std::isnan(run_start)) run_start = b.t_lo;
      longest = std::max(longest, b.t_hi - run_start);
    } else {
      run_start = std::numeric_limits<double>::quiet_NaN();
    }
  }
  if (!(pitch <= p.reach.theta_max)) {
    why = fmt::format("the tube reaches |θ| = {:.4g} > θ̄ = {:.4g} rad", pitch, p.reach.theta_max);
    return false;
  }
  if (!(longest >= dwell)) {
    why = fmt::format("the tube is inside the band |x1 − x1d| < {:.3g} rad for at most {:.3g} s of the {:.3g}-s dwell", band, longest, dwell);
    return false;
  }
  return true;
}

}  // namespace

std::string_view to_string(CellVerdict v) {
  switch (v) {
    case CellVerdict::kCertified: return "certified";
    case CellVerdict::kRefuted: return "refuted";
    case CellVerdict::kUndecided: return "undecided";
  }
  return "?";
}

std::string_view to_string(ProvedCellsStatus s) {
  switch (s) {
    case ProvedCellsStatus::kOk: return "ok";
    case ProvedCellsStatus::kNotApplicable: return "not_applicable";
  }
  return "ok";
}

std::optional<ProvedCellsStatus> parse_proved_cells_status(std::string_view s) {
  for (ProvedCellsStatus v : {ProvedCellsStatus::kOk, ProvedCellsStatus::kNotApplicable})
    if (s == to_string(v)) return v;
  return std::nullopt;
}

Problems ProvedCellsParams::validate(std::string_view prefix) const {
  Problems out;
  ReachStudyParams r = reach;
  r.settle_by = 0.0;  // set per cell
  const Problems rp = r.validate("reach");
  out.insert(out.end(), rp.begin(), rp.end());
  if (max_tubes < 1) out.push_back({join_field(prefix, "max_tubes"), std::to_string(max_tubes), "must be a whole number >= 1"});
  if (!(min_width > 0.0 && min_width <= 1.0))
    out.push_back({join_field(prefix, "min_width"), fmt::format("{}", min_width), "must be in (0, 1] (a fraction of the slice's side)"});
  check_positive(out, join_field(prefix, "time_limit"), time_limit);
  if (jobs < 1 || jobs > 64) out.push_back({join_field(prefix, "jobs"), std::to_string(jobs), "must be in [1, 64]"});
  return out;
}

ProvedCellsResult prove_slice_cells(const QuadrotorSystem& sys, const Slice& slice, const SampledResult& samples,
                                    double horizon, double settle_band, double dwell, const ProvedCellsParams& p) {
  throw_if_any(p.validate());
  const auto wall0 = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); };
  ProvedCellsResult out;
  const controllers::ClosedLoopParams& loop = sys.loop();
  out.comparable = disturbance_in_class(loop.disturbance, p.reach.disturbance, sys.t0(), sys.t0() + horizon, out.class_note);
  // The observer's bound depends on the class and the start of z = (x2 − x̂2, d − d̂): with x̂2(0)
  // following x2(0) (the default) it is the same for every cell, computed once.
  std::shared_ptr<const ObserverErrorBound> observer;
  if (!loop.initial.xhat2) {
    ReachStudyParams rp = p.reach;
    rp.t0 = sys.t0();
    rp.horizon = horizon;
    try {
      observer = reach_observer_bound(loop, rp);
    } catch (const InputError& e) {
      out.status = ProvedCellsStatus::kNotApplicable;
      out.message = std::string("the tube does not cover this loop: ") + e.what();
      return out;
    }
  }
  const double wx = slice.hi[0] - slice.lo[0], wy = slice.hi[1] - slice.lo[1];
  auto has_failed_sample = [&](const ProvedCell& c, std::string& which) {
    for (std::size_t i = 0; i < samples.outcome.size(); ++i) {
      const double sx = samples.points[2 * i], sy = samples.points[2 * i + 1];
      if (failed(samples.outcome[i]) && sx >= c.lo[0] && sx <= c.hi[0] && sy >= c.lo[1] && sy <= c.hi[1]) {
        which = fmt::format("the sample ({:.4g}, {:.4g}) of the slice's design {}", sx, sy,
                            samples.outcome[i] == Outcome::kDiverged ? "diverged" : "became singular");
        return true;
      }
    }
    return false;
  };
  std::deque<ProvedCell> queue;
  ProvedCell whole;
  whole.lo = slice.lo;
  whole.hi = slice.hi;
  queue.push_back(whole);
  // A cell whose tube ran (or could not run) is split, or becomes a leaf (refuted when a failed
  // sample lies in it).
  auto settle = [&](ProvedCell c) {
    if (c.tube_run && c.verdict != CellVerdict::kCertified) {
      const double rx = (c.hi[0] - c.lo[0]) / wx, ry = (c.hi[1] - c.lo[1]) / wy;
      if (std::max(rx, ry) > p.min_width) {  // split along the relatively wider side
        const int k = rx >= ry ? 0 : 1;
        const double mid = 0.5 * (c.lo[static_cast<std::size_t>(k)] + c.hi[static_cast<std::size_t>(k)]);
        ProvedCell a = c, b = c;
        a.hi[static_cast<std::size_t>(k)] = mid;
        b.lo[static_cast<std::size_t>(k)] = mid;
        a.tube_run = b.tube_run = false;
        a.why.clear();
        b.why.clear();
        queue.push_back(a);
        queue.push_back(b);
        return;
      }
    }
    if (c.verdict != CellVerdict::kCertified) {
      if (!c.tube_run && c.why.empty()) c.why = "not tried: the budget (max_tubes, time_limit) ran out";
      std::string which;
      if (has_failed_sample(c, which)) {
        c.verdict = CellVerdict::kRefuted;
        c.why = which + (c.why.empty() ? "" : "; " + c.why);
      }
    }
    out.cells.push_back(c);
  };
  // Breadth first, in batches of up to `jobs` cells whose tubes run on threads: the children go
  // to the back of the queue either way, so the partition does not depend on `jobs` (only the
  // time limit, checked between batches, does).
  while (!queue.empty()) {
    const bool budget = out.tubes < p.max_tubes && seconds() < p.time_limit;
    if (!budget) {
      out.budget_exhausted = true;
      ProvedCell c = queue.front();
      queue.pop_front();
      settle(c);
      continue;
    }
    const std::size_t k = std::min<std::size_t>({queue.size(), static_cast<std::size_t>(std::max(p.jobs, 1)),
                                                 static_cast<std::size_t>(p.max_tubes - out.tubes)});
    std::vector<ProvedCell> batch(queue.begin(), queue.begin() + static_cast<std::ptrdiff_t>(k));
    queue.erase(queue.begin(), queue.begin() + static_cast<std::ptrdiff_t>(k));
    const std::vector<std::string> whys = thread_map(static_cast<int>(k), p.jobs, [&](int i) {
      std::string why;
      return certify_cell(sys, slice, batch[static_cast<std::size_t>(i)], horizon, settle_band, dwell, p, observer, why)
                 ? std::string()
                 : (why.empty() ? std::string("not certified") : why);
    });
    out.tubes += static_cast<int>(k);
    for (std::size_t i = 0; i < k; ++i) {
      ProvedCell c = batch[i];
      c.tube_run = true;
      c.why = whys[i];
      if (c.why.empty()) c.verdict = CellVerdict::kCertified;
      settle(c);
    }
  }
  // Areas, and the design's samples against the verdicts.
  const double area = wx * wy;
  for (const ProvedCell& c : out.cells) {
    const double a = (c.hi[0] - c.lo[0]) * (c.hi[1] - c.lo[1]) / area;
    (c.verdict == CellVerdict::kCertified ? out.certified : c.verdict == CellVerdict::kRefuted ? out.refuted : out.undecided) += a;
  }
  long converged = 0;
  for (std::size_t i = 0; i < samples.outcome.size(); ++i) {
    converged += samples.outcome[i] == Outcome::kConverged;
    const double sx = samples.points[2 * i], sy = samples.points[2 * i + 1];
    for (const ProvedCell& c : out.cells) {
      if (!(sx >= c.lo[0] && sx <= c.hi[0] && sy >= c.lo[1] && sy <= c.hi[1])) continue;
      if (c.verdict == CellVerdict::kCertified && failed(samples.outcome[i])) ++(out.comparable ? out.contradictions : out.conflicts);
      if (c.verdict == CellVerdict::kRefuted && samples.outcome[i] == Outcome::kConverged) ++out.converged_in_refuted;
      break;
    }
  }
  out.sampled_converged = samples.outcome.empty() ? 0.0 : static_cast<double>(converged) / static_cast<double>(samples.outcome.size());
  out.seconds = seconds();
  out.message = fmt::format("{:.1f} % of the slice certified, {:.1f} % refuted, {:.1f} % undecided ({} tubes, {:.1f} s{}); the "
                            "design's converged share is {:.1f} %",
                            100 * out.certified, 100 * out.refuted, 100 * out.undecided, out.tubes, out.seconds,
                            out.budget_exhausted ? ", the budget ran out" : "", 100 * out.sampled_converged);
  if (out.contradictions > 0)
    out.message += fmt::format("; CONTRADICTION (a bug): {} failed sample(s) of a member of the class in certified cells",
                               out.contradictions);
  return out;
}

}  // namespace quadcert::analysis::roa
