#include "analysis/roa_quadrotor.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/validate.h"

namespace quadcert::analysis::roa {

using controllers::slot::kX1;
using controllers::slot::kX2;
using controllers::slot::kXhat2;

Problems QuadrotorRoaParams::validate(std::string_view prefix) const {
  Problems out;
  check_positive(out, join_field(prefix, "settle_band"), settle_band);
  check_positive(out, join_field(prefix, "divergence_bound"), divergence_bound);
  check_nonnegative(out, join_field(prefix, "t0"), t0);
  check_positive(out, join_field(prefix, "horizon"), horizon);
  return out;
}

const std::array<std::string_view, 6>& quadrotor_sample_names() {
  static const std::array<std::string_view, 6> names = {"e_phi", "e_theta", "e_psi", "p", "q", "r"};
  return names;
}

int quadrotor_sample_index(std::string_view name) {
  const auto& n = quadrotor_sample_names();
  for (int i = 0; i < 6; ++i)
    if (n[static_cast<std::size_t>(i)] == name) return i;
  return -1;
}

QuadrotorSystem::QuadrotorSystem(const controllers::ClosedLoopParams& loop, bool sampled_data,
                                 const QuadrotorRoaParams& p)
    : loop_(loop), p_(p) {
  Problems problems = loop_.validate();
  const Problems more = p_.validate();
  problems.insert(problems.end(), more.begin(), more.end());
  if (sampled_data || loop_.sampled.enabled)
    problems.push_back({"simulation.sampled.enabled", "true", "roa supports continuous control only"});
  throw_if_any(problems);
  dist_ = model::Disturbance(loop_.disturbance);
  breaks_ = dist_.breakpoints(p_.t0, p_.t0 + p_.horizon);
  base_ = controllers::initial_state(loop_, p_.t0);
}

void QuadrotorSystem::initial_state(const double* s, double* x) const {
  std::copy(base_.begin(), base_.end(), x);
  const auto ref = model::evaluate(loop_.reference, p_.t0);
  Vec3d x1, x2;
  for (int j = 0; j < 3; ++j) {
    x1[j] = ref.x1d[j] + s[j];
    x2[j] = s[3 + j];
    x[kX1 + j] = x1[j];
    x[kX2 + j] = x2[j];
  }
  if (loop_.dhat == controllers::DisturbanceEstimate::kObserver && !loop_.initial.xhat2)
    for (int j = 0; j < 3; ++j) x[kXhat2 + j] = x2[j];
  if (loop_.command_filter.enabled && loop_.controller != controllers::ControllerKind::kCcfntsm) {
    controllers::NdiTerms<double> t;
    const bool aux = loop_.has_aux();
    const Vec3d l1(x[controllers::slot::kLambda1], x[controllers::slot::kLambda1 + 1], x[controllers::slot::kLambda1 + 2]);
    const Vec3d l2(x[controllers::slot::kLambda2], x[controllers::slot::kLambda2 + 1], x[controllers::slot::kLambda2 + 2]);
    controllers::virtual_control(loop_.gains, x1, x2, l1, l2, aux, ref, t);
    for (int j = 0; j < 3; ++j) {
      x[controllers::slot::kX2df + j] = t.x2d[j];
      x[controllers::slot::kX2dfDot + j] = 0.0;
    }
  }
}

void QuadrotorSystem::sample_of(double t, const double* x, double* s) const {
  const auto ref = model::evaluate(loop_.reference, t);
  for (int j = 0; j < 3; ++j) {
    s[j] = x[kX1 + j] - ref.x1d[j];
    s[3 + j] = x[kX2 + j];
  }
}

void QuadrotorSystem::rhs_on(double t, double hint, const double* x, const double* w, double* dx) const {
  Vec3d d = dist_.value(t, hint);
  if (w) d += Vec3d(w[0], w[1], w[2]);
  controllers::closed_loop_rhs(loop_, model::evaluate(loop_.reference, t), x, d, dx);
}

bool QuadrotorSystem::converged(double t, const double* x) const {
  const auto ref = model::evaluate(loop_.reference, t);
  for (int j = 0; j < 3; ++j)
    if (!(std::fabs(x[kX1 + j] - ref.x1d[j]) < p_.settle_band)) return false;
  return true;
}

bool QuadrotorSystem::singular(double, const double* x) const {
  return !(std::cos(x[kX1 + 1]) >= loop_.plant.cos_theta_min);
}

double QuadrotorSystem::next_breakpoint(double t) const {
  const auto it = std::upper_bound(breaks_.begin(), breaks_.end(), t + 1e-12 * std::max(1.0, std::fabs(t)));
  return it == breaks_.end() ? std::numeric_limits<double>::infinity() : *it;
}

std::vector<double> QuadrotorSystem::file_sample() const {
  const auto ref = model::evaluate(loop_.reference, p_.t0);
  std::vector<double> s(6);
  for (int j = 0; j < 3; ++j) {
    s[static_cast<std::size_t>(j)] = loop_.initial.x1[j] - ref.x1d[j];
    s[static_cast<std::size_t>(3 + j)] = loop_.initial.x2[j];
  }
  return s;
}

}  // namespace quadcert::analysis::roa
