#include "analysis/roa_quadrotor_certified.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "controllers/ndi.h"
#include "model/disturbance.h"
#include "common/validate.h"
#include "proofs_numeric/theorem1.h"

namespace quadcert::analysis::roa {
namespace {

using controllers::slot::kDhat;
using controllers::slot::kLambda1;
using controllers::slot::kX1;
using controllers::slot::kX2;
using controllers::slot::kXhat2;

// x2d of (14) at λ = 0 (it does not depend on x2).
Vec3d x2d_at(const controllers::ClosedLoopParams& loop, const model::ReferenceSample& ref, const Vec3d& x1) {
  controllers::NdiTerms<double> t;
  controllers::virtual_control(loop.gains, x1, Vec3d::Zero().eval(), Vec3d::Zero().eval(), Vec3d::Zero().eval(),
                               loop.has_aux(), ref, t);
  return t.x2d;
}

bool disturbance_is_zero(const model::DisturbanceParams& d) {
  return d.scale == 0.0 || (d.kind == model::DisturbanceKind::kZero && d.steps.empty());
}

// Unit vectors on S^5 from a Sobol design by Box–Muller on the three coordinate pairs.
std::vector<std::array<double, 6>> sphere_points(int n, std::uint64_t seed) {
  const auto u = sobol_design(n, 6, seed);
  std::vector<std::array<double, 6>> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    auto& w = out[static_cast<std::size_t>(i)];
    double norm = 0;
    for (int k = 0; k < 3; ++k) {
      const double u1 = u[static_cast<std::size_t>(6 * i + 2 * k)], u2 = u[static_cast<std::size_t>(6 * i + 2 * k + 1)];
      const double r = std::sqrt(-2.0 * std::log(std::max(u1, 1e-300)));
      w[static_cast<std::size_t>(2 * k)] = r * std::cos(2 * std::numbers::pi * u2);
      w[static_cast<std::size_t>(2 * k + 1)] = r * std::sin(2 * std::numbers::pi * u2);
    }
    for (double x : w) norm += x * x;
    norm = std::sqrt(norm);
    for (double& x : w) x /= norm;
  }
  return out;
}

}  // namespace

Problems QuadCertifiedParams::validate(std::string_view prefix) const {
  Problems out;
  if (!(theta_max > 0 && theta_max < std::numbers::pi / 2))
    out.push_back({join_field(prefix, "theta_max"), format_value(theta_max), "must be in (0, pi/2)"});
  for (const auto& [k, v] : {std::pair<const char*, int>{"directions", directions}, {"times", times},
                             {"radial_steps", radial_steps}, {"theta_times", theta_times}})
    if (v < 1) out.push_back({join_field(prefix, k), std::to_string(v), "must be >= 1"});
  if (refine < 0) out.push_back({join_field(prefix, "refine"), std::to_string(refine), "must be >= 0"});
  if (confirm_samples < 0) out.push_back({join_field(prefix, "confirm_samples"), std::to_string(confirm_samples), "must be >= 0"});
  check_positive(out, join_field(prefix, "level_factor"), level_factor);
  return out;
}

double theorem_v_of_sample(const controllers::ClosedLoopParams& loop, double t0, const double* s) {
  const auto ref = model::evaluate(loop.reference, t0);
  const Vec3d e1(s[0], s[1], s[2]);
  const Vec3d e2 = Vec3d(s[3], s[4], s[5]) - x2d_at(loop, ref, ref.x1d + e1);
  return 0.5 * (e1.squaredNorm() + e2.squaredNorm());
}

namespace {

// (16) at (t, e1, e2) with λ = 0 and z = 0, the disturbance constructed once.
Vec3d torque_with(const controllers::ClosedLoopParams& loop, const model::Disturbance& dist, double t, const Vec3d& e1,
                  const Vec3d& e2) {
  const auto ref = model::evaluate(loop.reference, t);
  const Vec3d x1 = ref.x1d + e1;
  const Vec3d x2 = x2d_at(loop, ref, x1) + e2;
  const Vec3d d = dist.value(t);
  controllers::State x{};
  for (int j = 0; j < 3; ++j) {
    x[static_cast<std::size_t>(kX1 + j)] = x1[j];
    x[static_cast<std::size_t>(kX2 + j)] = x2[j];
    x[static_cast<std::size_t>(kXhat2 + j)] = x2[j];  // z1 = 0
    x[static_cast<std::size_t>(kDhat + j)] = d[j];    // z = d − d̂ = 0
  }
  controllers::Signals<double> sig;
  std::array<double, controllers::kStateDim> dx{};
  controllers::closed_loop_rhs(loop, ref, x.data(), d, dx.data(), &sig);
  return sig.u;
}

}  // namespace

Vec3d certified_torque(const controllers::ClosedLoopParams& loop, double t, const Vec3d& e1, const Vec3d& e2) {
  return torque_with(loop, model::Disturbance(loop.disturbance), t, e1, e2);
}

QuadCertifiedResult quadrotor_certified(const QuadrotorSystem& sys, const QuadrotorRoaParams& sp,
                                        const TrajectoryParams& trajectory, int jobs, const QuadCertifiedParams& p) {
  throw_if_any(p.validate());
  const auto wall0 = std::chrono::steady_clock::now();
  const controllers::ClosedLoopParams& loop = sys.loop();
  QuadCertifiedResult r;
  r.theta_max = p.theta_max;
  r.settle_level = 0.5 * sp.settle_band * sp.settle_band;
  auto done = [&](QuadCertifiedResult& res) -> QuadCertifiedResult {
    res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return res;
  };
  auto not_applicable = [&](const std::string& why) {
    r.status = CertifiedStatus::kNotApplicable;
    r.reason = why;
    return done(r);
  };
  // --- applicability: the law and state for which V̇ <= −h1V − h2V^v was derived
  if (loop.controller == controllers::ControllerKind::kCcfntsm)
    return not_applicable("the ccfntsm law is not the NDI law (14)-(16) of Theorem 1: its V does not apply");
  if (loop.command_filter.enabled)
    return not_applicable("the command filter is on: x2d in (16) is filtered, so e2 of Theorem 1's V does not obey (17)");
  if (loop.perturbation.effectiveness != Vec3d::Ones() || loop.perturbation.inertia_factor != Vec3d::Ones() ||
      loop.perturbation.input_delay != 0.0)
    return not_applicable("the plant is perturbed (effectiveness, inertia or delay): the NDI cancellation behind (17) fails");
  if (loop.has_aux() && (loop.initial.lambda1 != Vec3d::Zero() || loop.initial.lambda2 != Vec3d::Zero()))
    return not_applicable("lambda(0) != 0 in the file: lambda is not identically 0, Xi^s > 0 (no convergence claim)");
  const bool d_zero = disturbance_is_zero(loop.disturbance);
  switch (loop.dhat) {
    case controllers::DisturbanceEstimate::kKnown: break;  // d̂ = d: z ≡ 0
    case controllers::DisturbanceEstimate::kZero:
      if (!d_zero)
        return not_applicable("d-hat = 0 with a nonzero d(t): z = d(t) != 0, so V-dot <= -h1 V - h2 V^v + |z|^2/(2 w_z) gives "
                              "only ultimate boundedness, not convergence into the settle band (use roa.disturbance: zero)");
      break;
    case controllers::DisturbanceEstimate::kObserver:
      if (!d_zero)
        return not_applicable(
            "the file's disturbance is nonzero and d-hat comes from the observer: z = d - d-hat has no a-priori bound on the set "
            "(it depends on the trajectory), so Xi^s = |z|^2/(2 w_z) > 0 is unbounded and no V_res inside the settle band can "
            "be claimed; set roa.disturbance: zero for the certified zero-disturbance estimate");
      if (loop.initial.dhat != Vec3d::Zero() || loop.initial.xhat2)
        return not_applicable("the observer does not start consistent (d-hat(0) != 0 or x-hat2(0) set in the file): z(0) != 0");
      break;
  }
  // --- coefficients (docs/proofs/roa_certified.md §1)
  const auto& g = loop.gains;
  const double c1 = g.C1.minCoeff(), c2 = g.C2.minCoeff(), c3 = g.C3.minCoeff(), c4 = g.C4.minCoeff();
  r.a = proofs::a_norm(p.theta_max);
  const double mu = 0.5 * (c1 + c3) - std::sqrt(0.25 * (c1 - c3) * (c1 - c3) + 0.25 * r.a * r.a);
  r.h1 = 2 * mu;
  r.v = 0.5 * (1 + g.alpha());
  r.h2 = std::pow(2.0, r.v) * std::min(c2, c4);
  if (!(r.h1 > 0))
    return not_applicable(fmt::format("h1 = 2 lambda_min([[c1, -a/2], [-a/2, c3]]) = {:.6g} <= 0 (c1 = {}, c3 = {}, a = {:.6g} at "
                                      "theta_max = {}): the cross term e1' A e2 is not dominated",
                                      r.h1, c1, c3, r.a, p.theta_max));
  // --- attitude level
  const double t0 = sp.t0, H = sp.horizon;
  r.theta_lim = std::min(p.theta_max, std::acos(std::clamp(loop.plant.cos_theta_min, -1.0, 1.0)));
  for (int k = 0; k < p.theta_times; ++k) {
    const double t = t0 + (p.theta_times == 1 ? 0.0 : H * k / (p.theta_times - 1));
    r.theta_d_max = std::max(r.theta_d_max, std::fabs(model::evaluate(loop.reference, t).x1d[1]));
  }
  if (!(r.theta_d_max < r.theta_lim))
    return not_applicable(fmt::format("the reference's pitch reaches {:.6g} rad >= theta_lim = {:.6g}: no attitude margin",
                                      r.theta_d_max, r.theta_lim));
  r.level_theta = 0.5 * (r.theta_lim - r.theta_d_max) * (r.theta_lim - r.theta_d_max);
  // --- torque level: rays at grid times
  const Vec3d umax = loop.plant.u_max;
  const model::Disturbance dist(loop.disturbance);
  auto violation = [&](double t, const std::array<double, 6>& w, double rad, int& channel) {
    ++r.evaluations;
    const Vec3d e1(rad * w[0], rad * w[1], rad * w[2]), e2(rad * w[3], rad * w[4], rad * w[5]);
    if (std::fabs(model::evaluate(loop.reference, t).x1d[1] + e1[1]) > r.theta_lim) {
      channel = -1;
      return true;
    }
    const Vec3d u = torque_with(loop, dist, t, e1, e2);
    for (int j = 0; j < 3; ++j)
      if (!(std::fabs(u[j]) < umax[j])) {
        channel = j;
        return true;
      }
    return false;
  };
  const double rmax = std::sqrt(2 * r.level_theta);
  // the smallest violating radius along a ray (rmax when none on the grid)
  auto ray = [&](double t, const std::array<double, 6>& w, int& channel) {
    double lo = 0, hi = -1;
    for (int k = 1; k <= p.radial_steps; ++k) {
      const double rad = rmax * k / p.radial_steps;
      if (violation(t, w, rad, channel)) {
        hi = rad;
        break;
      }
      lo = rad;
    }
    if (hi < 0) return rmax;
    for (int it = 0; it < 40 && hi - lo > 1e-9 * rmax; ++it) {
      const double mid = 0.5 * (lo + hi);
      int ch = channel;
      if (violation(t, w, mid, ch)) {
        hi = mid;
        channel = ch;
      } else {
        lo = mid;
      }
    }
    return hi;
  };
  {
    int ch = -1;
    const std::array<double, 6> zero{};
    for (int k = 0; k < p.times; ++k) {
      const double t = t0 + (p.times == 1 ? 0.0 : H * k / (p.times - 1));
      if (violation(t, zero, 0.0, ch))
        return not_applicable(fmt::format("at e = 0 and t = {:.6g} s the torque needed to track the reference already reaches "
                                          "u_max on channel {}: no level c > 0",
                                          t, ch));
    }
  }
  // Sobol directions, each also with every subset of its e1 entries set to 0: on e1_j = 0 the
  // implemented ẋ2d uses the guard's largest sig^α slope (model/math.h sig_and_dsig), a thin set
  // that random directions would miss.
  std::vector<std::array<double, 6>> dirs;
  for (const auto& w0 : sphere_points(p.directions, p.seed))
    for (int mask = 0; mask < 8; ++mask) {
      std::array<double, 6> w = w0;
      for (int j = 0; j < 3; ++j)
        if (mask & (1 << j)) w[static_cast<std::size_t>(j)] = 0.0;
      double norm = 0;
      for (double x : w) norm += x * x;
      for (double& x : w) x /= std::sqrt(norm);
      dirs.push_back(w);
    }
  double best = rmax, best_t = t0;
  std::array<double, 6> best_w = dirs[0];
  int best_ch = -2;
  for (int k = 0; k < p.times; ++k) {
    const double t = t0 + (p.times == 1 ? 0.0 : H * k / (p.times - 1));
    for (const auto& w : dirs) {
      int ch = -2;
      const double rad = ray(t, w, ch);
      if (rad < best) {
        best = rad;
        best_t = t;
        best_w = w;
        best_ch = ch;
      }
    }
  }
  if (best < rmax) {  // local random search around the worst ray (direction and time)
    std::mt19937_64 rng(p.seed ^ 0x9e3779b97f4a7c15ULL);
    std::normal_distribution<double> n01;
    double sigma = 0.2, sigma_t = 0.05 * H;
    int stale = 0;
    for (int it = 0; it < p.refine; ++it) {
      std::array<double, 6> w = best_w;
      double norm = 0;
      for (double& x : w) {
        x += sigma * n01(rng);
        norm += x * x;
      }
      for (double& x : w) x /= std::sqrt(norm);
      const double t = std::clamp(best_t + sigma_t * n01(rng), t0, t0 + H);
      int ch = -2;
      const double rad = ray(t, w, ch);
      if (rad < best) {
        best = rad, best_t = t, best_w = w, best_ch = ch;
        stale = 0;
      } else if (++stale >= 15) {
        sigma *= 0.5, sigma_t *= 0.5, stale = 0;
      }
    }
    r.counterexample = {best_t};
    for (double x : best_w) r.counterexample.push_back(best * x);
    r.counterexample.push_back(best_ch);
  }
  r.level_torque = 0.5 * best * best;
  r.limited_by = r.level_torque < r.level_theta ? "torque" : "attitude";
  r.level = std::min(r.level_theta, r.level_torque) * p.level_factor;
  // --- settling bound: v̇ = −h1 v − h2 v^v from c to ½band² (Yu et al. 2005, u = v^{1−v})
  if (r.level > r.settle_level) {
    const double q = 1 - r.v;
    r.t_settle = std::log((r.h1 * std::pow(r.level, q) + r.h2) / (r.h1 * std::pow(r.settle_level, q) + r.h2)) / (r.h1 * q);
  }
  // --- confirmation on the true loop: uniform in the 6-D ball {V <= c}
  if (p.confirm_samples > 0) {
    const auto ref0 = model::evaluate(loop.reference, t0);
    const auto dir = sphere_points(p.confirm_samples, p.seed + 7);
    const auto rad = sobol_design(p.confirm_samples, 1, p.seed + 11);
    std::vector<double> pts;
    for (int i = 0; i < p.confirm_samples; ++i) {
      const double R = std::sqrt(2 * r.level) * std::pow(rad[static_cast<std::size_t>(i)], 1.0 / 6.0);
      const auto& w = dir[static_cast<std::size_t>(i)];
      const Vec3d e1(R * w[0], R * w[1], R * w[2]);
      const Vec3d x2 = x2d_at(loop, ref0, ref0.x1d + e1) + Vec3d(R * w[3], R * w[4], R * w[5]);
      for (int j = 0; j < 3; ++j) pts.push_back(e1[j]);
      for (int j = 0; j < 3; ++j) pts.push_back(x2[j]);
    }
    SampledParams cp;
    cp.samples = p.confirm_samples;
    cp.seed = p.seed;
    cp.jobs = jobs;
    cp.trajectory = trajectory;
    const SampledResult cr = classify_points(sys, pts, cp);
    r.confirm_runs = static_cast<long>(cr.outcome.size());
    r.confirm_counts = cr.counts;
    const bool undecided_fails = r.t_settle + trajectory.dwell <= trajectory.horizon;
    for (std::size_t i = 0; i < cr.outcome.size(); ++i) {
      const Outcome o = cr.outcome[i];
      if (o == Outcome::kConverged || (o == Outcome::kUndecided && !undecided_fails)) continue;
      if (r.confirm_failures++ == 0) r.first_failure.assign(pts.begin() + static_cast<long>(6 * i), pts.begin() + static_cast<long>(6 * i + 6));
    }
  }
  if (r.confirm_failures > 0) {
    r.status = CertifiedStatus::kSoundnessFailure;
    r.reason = fmt::format("SOUNDNESS FAILURE: {} of {} confirmation runs inside {{V <= {:.6g}}} did not converge (a bug in the "
                           "certificate or its search)",
                           r.confirm_failures, r.confirm_runs, r.level);
  } else {
    r.status = CertifiedStatus::kCertified;
    r.reason = fmt::format("V <= c = {:.6g} (limited by {}); V-dot <= -{:.4g} V - {:.4g} V^{:.4g} there, V < {:.3g} within "
                           "{:.4g} s; {} confirmation runs: none failed",
                           r.level, r.limited_by, r.h1, r.h2, r.v, r.settle_level, r.t_settle, r.confirm_runs);
  }
  return done(r);
}

}  // namespace quadcert::analysis::roa
