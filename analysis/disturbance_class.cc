#include "analysis/disturbance_class.h"

#include <algorithm>
#include <cmath>

#include "common/validate.h"

namespace quadcert::analysis {

Problems DisturbanceClassParams::validate(std::string_view prefix) const {
  Problems out;
  if (knots < 2 || knots > 100000)
    out.push_back({join_field(prefix, "knots"), std::to_string(knots), "must be an integer in [2, 100000]"});
  check_positive(out, join_field(prefix, "D"), bound);
  check_positive(out, join_field(prefix, "rate"), rate);
  if (steps < 0 || steps > 1000)
    out.push_back({join_field(prefix, "steps"), std::to_string(steps), "must be an integer in [0, 1000]"});
  check_nonnegative(out, join_field(prefix, "step_height"), step_height);
  if (!step_times.empty() && static_cast<int>(step_times.size()) != steps)
    out.push_back({join_field(prefix, "step_times"), std::to_string(step_times.size()) + " times",
                   "must list exactly `steps` = " + std::to_string(steps) + " times (or be left out)"});
  for (std::size_t i = 0; i < step_times.size(); ++i) check_finite(out, index_field(join_field(prefix, "step_times"), static_cast<int>(i)), step_times[i]);
  if (!(inertia_rel >= 0.0 && inertia_rel <= 0.9))
    out.push_back({join_field(prefix, "inertia_rel"), format_value(inertia_rel), "must be in [0, 0.9]"});
  if (!(attitude_box >= 0.0 && attitude_box <= 1.0))
    out.push_back({join_field(prefix, "attitude_box"), format_value(attitude_box), "must be in [0, 1]"});
  return out;
}

long steps_per_interval(double horizon, int knots, double dt_max) {
  const double dt = horizon / static_cast<double>(knots - 1);
  return std::max(1L, static_cast<long>(std::ceil(dt / dt_max - 1e-9)));
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

DisturbanceClass::DisturbanceClass(DisturbanceClassParams p, double t0, double horizon, double grid_h)
    : p_(std::move(p)), t0_(t0), T_(horizon) {
  throw_if_any(p_.validate());
  if (!(horizon > 0) || !(grid_h > 0)) throw InputError("worst_case.horizon", format_value(horizon), "must be > 0");
  dt_ = T_ / static_cast<double>(p_.knots - 1);
  m_ = std::max(1L, std::lround(dt_ / grid_h));
  h_ = dt_ / static_cast<double>(m_);
  if (std::abs(h_ - grid_h) > 1e-9 * grid_h)
    throw InputError("worst_case.dt", format_value(grid_h),
                     "the knot spacing " + format_value(dt_) + " s must be a whole multiple of the grid step");
  tk_.resize(static_cast<std::size_t>(p_.knots));
  for (int i = 0; i < p_.knots; ++i) tk_[static_cast<std::size_t>(i)] = t0_ + static_cast<double>(i) * dt_;
  tk_.back() = t0_ + T_;
  const long K = m_ * (p_.knots - 1);
  for (int s = 0; s < p_.steps; ++s) {
    const double tau = p_.step_times.empty() ? t0_ + T_ * (s + 1.0) / (p_.steps + 1.0)
                                             : p_.step_times[static_cast<std::size_t>(s)];
    const long k = std::lround((tau - t0_) / h_);
    if (k < 1 || k > K - 1)
      throw InputError(index_field("worst_case.class.step_times", s), format_value(tau),
                       "must lie strictly inside the horizon (" + format_value(t0_) + ", " + format_value(t0_ + T_) + ")");
    ks_.push_back(k);
    ts_.push_back(t0_ + static_cast<double>(k) * h_);
  }
  for (std::size_t i = 1; i < ks_.size(); ++i)
    if (ks_[i] < ks_[i - 1])
      throw InputError("worst_case.class.step_times", format_value(p_.step_times[i]), "must be increasing");
}

bool DisturbanceClass::breaks_assumption1() const { return p_.steps > 0 && p_.step_height.maxCoeff() > 0; }

Eigen::VectorXd DisturbanceClass::lower() const { return -upper(); }

Eigen::VectorXd DisturbanceClass::upper() const {
  Eigen::VectorXd u(size());
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < p_.knots; ++i) u[knot_index(j, i)] = p_.bound[j];
    for (int s = 0; s < p_.steps; ++s) u[step_index(s, j)] = p_.step_height[j];
    if (has_inertia()) u[inertia_index(j)] = 1.0;
    if (has_attitude()) u[attitude_index(j)] = 1.0;
  }
  return u;
}

Vec3d DisturbanceClass::attitude_offset(const Eigen::VectorXd& z) const {
  Vec3d a = Vec3d::Zero();
  if (has_attitude())
    for (int j = 0; j < 3; ++j) a[j] = p_.attitude_box * z[attitude_index(j)];
  return a;
}

Vec3d DisturbanceClass::inertia_factor(const Eigen::VectorXd& z) const {
  Vec3d f(1.0, 1.0, 1.0);
  if (has_inertia())
    for (int j = 0; j < 3; ++j) f[j] = 1.0 + p_.inertia_rel * z[inertia_index(j)];
  return f;
}

Eigen::VectorXd DisturbanceClass::constraints(const Eigen::VectorXd& z) const {
  Eigen::VectorXd g(num_constraints());
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i + 1 < p_.knots; ++i) g[j * (p_.knots - 1) + i] = z[knot_index(j, i + 1)] - z[knot_index(j, i)];
  return g;
}

double DisturbanceClass::constraint_bound(int row) const { return p_.rate[row / (p_.knots - 1)] * dt_; }

double DisturbanceClass::max_violation(const Eigen::VectorXd& z) const {
  double v = 0;
  const Eigen::VectorXd u = upper();
  for (int i = 0; i < size(); ++i) v = std::max(v, std::abs(z[i]) - u[i]);
  const Eigen::VectorXd g = constraints(z);
  for (int r = 0; r < num_constraints(); ++r) v = std::max(v, std::abs(g[r]) - constraint_bound(r));
  return v;
}

Vec3d DisturbanceClass::value(const Eigen::VectorXd& z, double t, long k) const {
  const long i = std::min<long>(k / m_, p_.knots - 2);
  const double w = (t - tk_[static_cast<std::size_t>(i)]) / dt_;
  Vec3d d;
  for (int j = 0; j < 3; ++j)
    d[j] = (1.0 - w) * z[knot_index(j, static_cast<int>(i))] + w * z[knot_index(j, static_cast<int>(i) + 1)];
  for (int s = 0; s < p_.steps; ++s)
    if (ks_[static_cast<std::size_t>(s)] <= k)
      for (int j = 0; j < 3; ++j) d[j] += z[step_index(s, j)];
  return d;
}

void DisturbanceClass::basis(double t, long k, int j, std::vector<std::pair<int, double>>& out) const {
  out.clear();
  const long i = std::min<long>(k / m_, p_.knots - 2);
  const double w = (t - tk_[static_cast<std::size_t>(i)]) / dt_;
  out.emplace_back(knot_index(j, static_cast<int>(i)), 1.0 - w);
  out.emplace_back(knot_index(j, static_cast<int>(i) + 1), w);
  for (int s = 0; s < p_.steps; ++s)
    if (ks_[static_cast<std::size_t>(s)] <= k) out.emplace_back(step_index(s, j), 1.0);
}

model::DisturbanceParams DisturbanceClass::to_params(const Eigen::VectorXd& z) const {
  model::DisturbanceParams d;
  d.kind = model::DisturbanceKind::kKnots;
  d.knot_times = tk_;
  d.knot_values.resize(tk_.size());
  for (int i = 0; i < p_.knots; ++i)
    for (int j = 0; j < 3; ++j) d.knot_values[static_cast<std::size_t>(i)][j] = z[knot_index(j, i)];
  for (int s = 0; s < p_.steps; ++s) {
    model::DisturbanceStep st;
    st.time = ts_[static_cast<std::size_t>(s)];
    for (int j = 0; j < 3; ++j) st.height[j] = z[step_index(s, j)];
    d.steps.push_back(st);
  }
  return d;
}

Eigen::VectorXd DisturbanceClass::random_walk(std::mt19937_64& rng) const {
  Eigen::VectorXd z(size());
  for (int j = 0; j < 3; ++j) {
    const double D = p_.bound[j], r = p_.rate[j] * dt_;
    double v = uniform(rng, -D, D);
    for (int i = 0; i < p_.knots; ++i) {
      if (i > 0) {
        v += uniform(rng, -r, r);
        if (v > D) v = std::max(-D, 2 * D - v);   // reflect: the increment stays within ±r
        if (v < -D) v = std::min(D, -2 * D - v);
      }
      z[knot_index(j, i)] = v;
    }
    for (int s = 0; s < p_.steps; ++s) z[step_index(s, j)] = uniform(rng, -p_.step_height[j], p_.step_height[j]);
  }
  if (has_inertia())
    for (int j = 0; j < 3; ++j) z[inertia_index(j)] = uniform(rng, -1.0, 1.0);
  if (has_attitude())
    for (int j = 0; j < 3; ++j) z[attitude_index(j)] = uniform(rng, -1.0, 1.0);
  return z;
}

Eigen::VectorXd DisturbanceClass::bang_bang(std::mt19937_64& rng) const {
  Eigen::VectorXd z(size());
  const double p_switch = std::min(1.0, 4.0 / static_cast<double>(p_.knots - 1));  // mean dwell T/4
  for (int j = 0; j < 3; ++j) {
    const double D = p_.bound[j], r = p_.rate[j] * dt_;
    double v = uniform(rng, 0, 1) < 0.5 ? -D : D;
    if (uniform(rng, 0, 1) < 0.5) v = uniform(rng, -D, D);
    double dir = uniform(rng, 0, 1) < 0.5 ? -1.0 : 1.0;
    int hold = 0;
    for (int i = 0; i < p_.knots; ++i) {
      if (i > 0) {
        if (hold > 0) {
          --hold;
        } else {
          v += dir * r;
          if (v >= D || v <= -D) {
            v = std::clamp(v, -D, D);
            dir = -dir;
            hold = static_cast<int>(uniform(rng, 0, 1) * 0.25 * (p_.knots - 1));
          } else if (uniform(rng, 0, 1) < p_switch) {
            dir = -dir;
          }
        }
      }
      z[knot_index(j, i)] = v;
    }
    for (int s = 0; s < p_.steps; ++s) z[step_index(s, j)] = (uniform(rng, 0, 1) < 0.5 ? -1.0 : 1.0) * p_.step_height[j];
  }
  if (has_inertia())
    for (int j = 0; j < 3; ++j) z[inertia_index(j)] = uniform(rng, 0, 1) < 0.5 ? -1.0 : 1.0;
  if (has_attitude())
    for (int j = 0; j < 3; ++j) z[attitude_index(j)] = uniform(rng, 0, 1) < 0.5 ? -1.0 : 1.0;
  return z;
}

Eigen::VectorXd repair(const DisturbanceClass& cls, Eigen::VectorXd z) {
  const auto& p = cls.params();
  for (int j = 0; j < 3; ++j) {
    const double D = p.bound[j], r = p.rate[j] * cls.knot_spacing();
    for (int i = 0; i < cls.knots(); ++i) {
      double& c = z[cls.knot_index(j, i)];
      c = std::clamp(c, -D, D);
      if (i > 0) {
        const double prev = z[cls.knot_index(j, i - 1)];
        c = std::clamp(c, std::max(-D, prev - r), std::min(D, prev + r));
      }
    }
    for (int s = 0; s < cls.num_steps(); ++s) {
      double& hgt = z[cls.step_index(s, j)];
      hgt = std::clamp(hgt, -p.step_height[j], p.step_height[j]);
    }
    if (cls.has_inertia()) z[cls.inertia_index(j)] = std::clamp(z[cls.inertia_index(j)], -1.0, 1.0);
    if (cls.has_attitude()) z[cls.attitude_index(j)] = std::clamp(z[cls.attitude_index(j)], -1.0, 1.0);
  }
  return z;
}

}  // namespace quadcert::analysis
