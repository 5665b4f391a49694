#include "analysis/margin_proof.h"

#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "common/validate.h"

namespace quadcert::analysis {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double mag(const Interval& a) { return std::max(std::fabs(a.lo), std::fabs(a.hi)); }

/// The class the tube carries at v for margin k.
ReachDisturbanceClass class_at(const ReachDisturbanceClass& cls, MarginKind k, double v) {
  ReachDisturbanceClass c = cls;
  if (k == MarginKind::kDisturbance) {
    c.D = cls.D * v;
    c.L = cls.L * v;
    c.step_height = cls.step_height * v;  // the step times stay
  }
  return c;
}

}  // namespace

Problems ProvedMarginParams::validate(std::string_view prefix) const {
  Problems out = reach.validate("reach");
  if (!(rtol > 0.0 && rtol < 1.0))
    out.push_back({join_field(prefix, "proved_rtol"), fmt::format("{}", rtol), "must be in (0, 1)"});
  if (max_proofs < 2)
    out.push_back({join_field(prefix, "proved_max_proofs"), std::to_string(max_proofs), "must be a whole number >= 2"});
  if (jobs < 0 || jobs > 64) out.push_back({join_field(prefix, "jobs"), std::to_string(jobs), "must be in [0, 64] (0: the margins' jobs)"});
  return out;
}

std::string_view to_string(ProvedEdgeStatus s) {
  switch (s) {
    case ProvedEdgeStatus::kFound: return "found";
    case ProvedEdgeStatus::kAtSimulated: return "at_simulated";
    case ProvedEdgeStatus::kBeyondSimulated: return "beyond_simulated";
    case ProvedEdgeStatus::kContradiction: return "contradiction";
    case ProvedEdgeStatus::kNominalNotProved: return "nominal_not_proved";
    case ProvedEdgeStatus::kNotSupported: return "not_supported";
    case ProvedEdgeStatus::kNoSimulatedEdge: return "no_simulated_edge";
  }
  return "?";
}

bool decided(ProvedEdgeStatus s) {
  return s == ProvedEdgeStatus::kFound || s == ProvedEdgeStatus::kAtSimulated || s == ProvedEdgeStatus::kBeyondSimulated ||
         s == ProvedEdgeStatus::kNoSimulatedEdge;
}

std::string proved_margin_unsupported(MarginKind k) {
  switch (k) {
    case MarginKind::kDisturbance:
    case MarginKind::kManoeuvre:
    case MarginKind::kTorqueLimit: return "";
    case MarginKind::kInputDelay:
      return "the tube has no delayed input yet (a delay as a bounded input perturbation, reach.md §5)";
    case MarginKind::kSamplingPeriod:
      return "the tube has no sampled-data step yet (a hybrid step per control period, reach.md §5)";
    default: return "the tube covers the nominal plant only (the controller's own J and full effectiveness, reach.md §5)";
  }
}

MarginProof prove_margin_at(const controllers::ClosedLoopParams& p, const ReachDisturbanceClass& cls,
                            const controllers::SimulationParams& sim, const MarginSpec& spec,
                            const ProvedMarginParams& pp, double v, std::shared_ptr<const ObserverErrorBound> observer) {
  const auto wall0 = std::chrono::steady_clock::now();
  MarginProof out;
  out.value = v;
  ReachStudyParams rp = pp.reach;
  rp.disturbance = cls;
  rp.t0 = sim.t0;
  rp.horizon = sim.horizon;
  rp.attack = false;
  // only the tube and its bands are used; the simulated edge is compared with the proved one instead
  rp.own_run.reset();
  // The rows of the study are not used: only its tube and bands. Its band and settle_by must be
  // valid; the spec below is evaluated on the bands directly.
  rp.band = Vec3d::Constant(spec.error_enabled ? spec.error_bound : spec.settle_band);
  rp.settle_by = std::clamp((spec.error_enabled ? spec.error_after : spec.settle_by) - sim.t0, 0.0, 0.999 * sim.horizon);
  ReachStudyResult r;
  try {
    r = reach_study(p, rp, std::move(observer));
  } catch (const InputError& e) {
    out.why = std::string("the tube refuses this loop: ") + e.what();
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return out;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (r.tube.status != ReachStatus::kComplete) {
    out.why = "the tube stopped: " + r.tube.message;
    return out;
  }
  double peak_error = 0.0, peak_settle = 0.0, peak_all = 0.0, pitch = 0.0;
  for (const ReachBand& b : r.bands) {
    pitch = std::max(pitch, mag(b.pitch));
    for (int j = 0; j < 3; ++j) {
      const double e = mag(b.attitude_error[j]);
      peak_all = std::max(peak_all, e);
      if (b.t_hi >= spec.error_after) peak_error = std::max(peak_error, e);
      if (b.t_hi >= spec.settle_by) peak_settle = std::max(peak_settle, e);
    }
  }
  double m = 0.0;
  std::string why;
  if (spec.error_enabled) {
    m = std::max(m, peak_error / spec.error_bound);
    if (!(peak_error <= spec.error_bound))
      why = fmt::format("proved error bound {:.4g} rad > {:.4g} after {:.4g} s", peak_error, spec.error_bound, spec.error_after);
  }
  if (spec.settle_enabled) {
    m = std::max(m, peak_settle / spec.settle_band);
    if (!(peak_settle <= spec.settle_band))
      why += (why.empty() ? "" : "; ") +
             fmt::format("proved band {:.4g} rad > {:.4g} after {:.4g} s", peak_settle, spec.settle_band, spec.settle_by);
  }
  if (!(peak_all <= spec.divergence_bound))
    why += (why.empty() ? "" : "; ") + fmt::format("the tube reaches |x1 − x1d| = {:.4g} > {:.4g} rad", peak_all, spec.divergence_bound);
  if (!(pitch <= pp.reach.theta_max))
    why += (why.empty() ? "" : "; ") + fmt::format("the tube reaches |θ| = {:.4g} > θ̄ = {:.4g} rad", pitch, pp.reach.theta_max);
  out.metric = m;
  out.proved = why.empty();
  out.why = why;
  return out;
}

ProvedEdge proved_edge(const controllers::ClosedLoopParams& base, const controllers::SimulationParams& sim,
                       const MarginSpec& spec, MarginKind k, const EdgeResult& simulated, const ProvedMarginParams& pp) {
  throw_if_any(pp.validate());
  const auto wall0 = std::chrono::steady_clock::now();
  ProvedEdge out;
  auto finish = [&] {
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return out;
  };
  if (const std::string why = proved_margin_unsupported(k); !why.empty()) {
    out.status = ProvedEdgeStatus::kNotSupported;
    out.message = why;
    return finish();
  }
  out.comparable = disturbance_in_class(base.disturbance, pp.reach.disturbance, sim.t0, sim.t0 + sim.horizon, out.class_note);
  // The observer's error bound depends on the class, the observer and the start only (not on
  // u_max or the reference): computed once for the margins that keep the class.
  std::shared_ptr<const ObserverErrorBound> shared_observer;
  if (k != MarginKind::kDisturbance) {
    ReachStudyParams rp = pp.reach;
    rp.t0 = sim.t0;
    rp.horizon = sim.horizon;
    try {
      shared_observer = reach_observer_bound(base, rp);
    } catch (const InputError&) {
      // the study refuses the loop: each proof below says why
    }
  }
  auto prove = [&](double v) {
    out.proofs.push_back(
        prove_margin_at(apply_margin(base, k, v), class_at(pp.reach.disturbance, k, v), sim, spec, pp, v, shared_observer));
    return out.proofs.back();
  };
  const double v0 = default_scan(k).start;
  const MarginProof nominal = prove(v0);
  if (!nominal.proved) {
    out.status = ProvedEdgeStatus::kNominalNotProved;
    out.not_proved = v0;
    out.message = fmt::format("the tube does not prove the spec at the file's value {:.6g}: {}", v0, nominal.why);
    return finish();
  }
  out.edge = v0;
  const bool has_edge = simulated.status == EdgeStatus::kFound || simulated.status == EdgeStatus::kNonMonotone ||
                        simulated.status == EdgeStatus::kNoEdge;
  if (!has_edge || !std::isfinite(simulated.passing)) {
    out.status = ProvedEdgeStatus::kNoSimulatedEdge;
    out.message = fmt::format("proved at the file's value {:.6g}; the simulated side has no passing end to search to ({})", v0,
                              to_string(simulated.status));
    return finish();
  }
  double lo = v0, hi = simulated.passing;
  if (hi == lo) {
    out.status = ProvedEdgeStatus::kAtSimulated;
    out.message = "the simulated edge is the file's value, and the tube proves it";
    return finish();
  }
  const MarginProof at_sim = prove(hi);
  if (at_sim.proved) {
    out.edge = hi;
    if (!std::isfinite(simulated.failing)) {
      out.status = ProvedEdgeStatus::kAtSimulated;
      out.message = fmt::format("proved at the simulated side's end {:.6g} (the simulation found no failure up to it)", hi);
      return finish();
    }
    const MarginProof at_fail = prove(simulated.failing);
    if (!at_fail.proved) {
      out.status = ProvedEdgeStatus::kAtSimulated;
      out.not_proved = simulated.failing;
      out.message = fmt::format("proved up to the simulated edge {:.6g}; not at the simulated failure {:.6g} ({}): the bracket "
                                "is closed to the simulated tolerance",
                                hi, simulated.failing, at_fail.why);
      return finish();
    }
    if (out.comparable) {
      out.edge = simulated.failing;
      out.status = ProvedEdgeStatus::kContradiction;
      out.message = fmt::format("CONTRADICTION (a bug): the tube proves the spec at {:.6g}, where the simulated run of a member "
                                "of the class fails",
                                simulated.failing);
      return finish();
    }
    // The file's disturbance is not in the class: the simulated failure says nothing about the
    // class. Expand geometrically towards the scan's limit until a tube fails, then bisect.
    out.status = ProvedEdgeStatus::kBeyondSimulated;
    lo = simulated.failing;
    const double limit = default_scan(k).limit;
    hi = kInf;
    while (static_cast<int>(out.proofs.size()) < pp.max_proofs) {
      const double v = lo < limit ? std::min(2.0 * lo, limit) : std::max(0.5 * lo, limit);
      if (v == lo) break;  // at the limit
      if (!prove(v).proved) {
        hi = v;
        break;
      }
      lo = v;
    }
    out.edge = lo;
    if (!std::isfinite(hi)) {
      out.message = fmt::format("proved up to {:.6g} ({}), beyond the simulated failure {:.6g}: {}", lo,
                                lo == limit ? "the scan's limit" : "max_proofs stopped the expansion", simulated.failing,
                                out.class_note);
      return finish();
    }
  } else {
    out.status = ProvedEdgeStatus::kFound;
  }
  // Bisection over proofs: lo proved, hi not (geometric midpoints: the scales are positive).
  while (static_cast<int>(out.proofs.size()) < pp.max_proofs && std::fabs(hi - lo) > pp.rtol * std::fabs(lo)) {
    const double mid = std::sqrt(lo * hi);
    if (prove(mid).proved)
      lo = mid;
    else
      hi = mid;
  }
  out.edge = lo;
  out.not_proved = hi;
  const bool converged = std::fabs(hi - lo) <= pp.rtol * std::fabs(lo);
  std::string why_hi;
  for (const MarginProof& q : out.proofs)
    if (q.value == hi) why_hi = q.why;
  out.message = fmt::format("proved at {:.6g}, not at {:.6g} ({}; {} tubes{})", lo, hi, why_hi, out.proofs.size(),
                            converged ? "" : fmt::format("; max_proofs = {} stopped the bisection before rtol", pp.max_proofs));
  if (out.status == ProvedEdgeStatus::kBeyondSimulated) out.message += "; beyond the simulated failure: " + out.class_note;
  return finish();
}

std::string bracket_text(MarginKind k, const EdgeResult& simulated, const ProvedEdge& proved) {
  if (!std::isfinite(proved.edge)) return "proved: " + std::string(to_string(proved.status));
  const std::string p = fmt::format("{:.4g} proved", proved.edge), s = fmt::format("{:.4g} simulated", simulated.value);
  const bool down = k == MarginKind::kTorqueLimit;
  std::string out = "bracket [" + (down ? s + ", " + p : p + ", " + s) + "]";
  if (proved.status != ProvedEdgeStatus::kFound && proved.status != ProvedEdgeStatus::kAtSimulated)
    out += " (" + std::string(to_string(proved.status)) + ")";
  if (!proved.comparable) out += " (the file's disturbance is outside the class)";
  return out;
}

}  // namespace quadcert::analysis
