#include "analysis/adjoint.h"

#include "analysis/closed_loop_vjp.h"
#include "analysis/plant_inertia_sensitivity.h"

#include "common/interruption.h"

// Eigen's AutoDiff module needs Eigen/Core first.
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <stdexcept>
#include <string>

namespace quadcert::analysis {
namespace {

using controllers::ClosedLoopParams;
using controllers::State;
constexpr int kNx = controllers::kStateDim;
constexpr int kNfull = kNx + 3;  // ∂/∂x (24 slots), then ∂/∂d_p, ∂/∂d_q, ∂/∂d_r
using Der = Rk4Adjoint::Der;

// The state slots the loop actually uses (the rest stay 0 and are constants for AD): x1, x2
// always; λ with the auxiliary system; x̂2, d̂ with an observer; the command filter's slots.
std::vector<int> active_slots(const ClosedLoopParams& p) {
  std::vector<int> s;
  auto add = [&](int from, int to) { for (int i = from; i < to; ++i) s.push_back(i); };
  add(controllers::slot::kX1, controllers::slot::kLambda1);
  if (p.has_aux()) add(controllers::slot::kLambda1, controllers::slot::kXhat2);
  if (p.dhat == controllers::DisturbanceEstimate::kObserver) add(controllers::slot::kXhat2, controllers::slot::kX2df);
  if (p.command_filter.enabled && p.controller != controllers::ControllerKind::kCcfntsm) add(controllers::slot::kX2df, kNx);
  return s;
}

// out = abarᵀ ∂f/∂(x, d) (+ seedᵀ ∂r/∂(x, d) when seed is given), at (x, d): a vector-Jacobian
// product from one forward-mode AD evaluation of closed_loop_rhs with W directions (the active
// slots, then the 3 disturbance channels; W even so that Eigen vectorises the derivative
// vectors; a spare direction stays 0).
template <int W>
Der vjp_w(const ClosedLoopParams& p, const std::vector<int>& active, const model::ReferenceSample& ref,
          const State& x, const Vec3d& d, const double* abar, const Vec3d* seed, ObjectiveKind kind) {
  using D = Eigen::Matrix<double, W, 1>;
  using AD = Eigen::AutoDiffScalar<D>;
  const int na = static_cast<int>(active.size());
  std::array<AD, kNx> xa, fa;
  for (int i = 0; i < kNx; ++i) xa[static_cast<std::size_t>(i)] = AD(x[static_cast<std::size_t>(i)]);
  for (int a = 0; a < na; ++a) {
    const auto iu = static_cast<std::size_t>(active[static_cast<std::size_t>(a)]);
    xa[iu] = AD(x[iu], W, a);
  }
  Vec3<AD> da;
  for (int j = 0; j < 3; ++j) da[j] = AD(d[j], W, na + j);
  controllers::Signals<AD> sig;
  controllers::closed_loop_rhs(p, ref, xa.data(), da, fa.data(), seed ? &sig : nullptr);
  D acc = D::Zero();
  for (int i = 0; i < kNx; ++i) {
    const double w = abar[i];
    if (w != 0.0 && fa[static_cast<std::size_t>(i)].derivatives().size() == W)
      acc.noalias() += w * fa[static_cast<std::size_t>(i)].derivatives();
  }
  if (seed) {
    const Vec3<AD> r = objective_signal(kind, sig, xa.data(), ref, da);
    for (int j = 0; j < 3; ++j)
      if ((*seed)[j] != 0.0 && r[j].derivatives().size() == W) acc.noalias() += (*seed)[j] * r[j].derivatives();
  }
  Der out = Der::Zero();
  for (int a = 0; a < na; ++a) out[active[static_cast<std::size_t>(a)]] = acc[a];
  for (int j = 0; j < 3; ++j) out[kNx + j] = acc[na + j];
  return out;
}

Der vjp_forward(const ClosedLoopParams& p, const std::vector<int>& active, const model::ReferenceSample& ref, const State& x,
                const Vec3d& d, const double* abar, const Vec3d* seed, ObjectiveKind kind) {
  switch (active.size()) {
    case 6: return vjp_w<10>(p, active, ref, x, d, abar, seed, kind);    // ndi / facm without λ
    case 12: return vjp_w<16>(p, active, ref, x, d, abar, seed, kind);   // λ or observer
    case 18: return vjp_w<22>(p, active, ref, x, d, abar, seed, kind);   // fdoacm
    default: return vjp_w<28>(p, active, ref, x, d, abar, seed, kind);   // with the command filter
  }
}

// The same product by reverse mode (analysis/reverse_ad.h): one taped evaluation of
// closed_loop_rhs (and of the objective's signal r when seeded), the outputs' adjoints seeded
// with abar (and seed), one backward sweep; the inputs are the active slots (tape nodes 1..na)
// then d (nodes na+1..na+3).
Der vjp_reverse(const ClosedLoopParams& p, const std::vector<int>& active, const model::ReferenceSample& ref, const State& x,
                const Vec3d& d, const double* abar, const Vec3d* seed, ObjectiveKind kind, rev::Tape& tape,
                std::vector<double>& adj) {
  using rev::Var;
  rev::Scope scope(tape);
  const int na = static_cast<int>(active.size());
  std::array<Var, kNx> xa, fa;
  for (int i = 0; i < kNx; ++i) xa[static_cast<std::size_t>(i)] = Var(x[static_cast<std::size_t>(i)]);
  for (int a = 0; a < na; ++a) {
    const auto iu = static_cast<std::size_t>(active[static_cast<std::size_t>(a)]);
    xa[iu] = Var::input(x[iu]);
  }
  Vec3<Var> da;
  for (int j = 0; j < 3; ++j) da[j] = Var::input(d[j]);
  controllers::Signals<Var> sig;
  controllers::closed_loop_rhs(p, ref, xa.data(), da, fa.data(), seed ? &sig : nullptr);
  const Vec3<Var> r = seed ? objective_signal(kind, sig, xa.data(), ref, da) : Vec3<Var>::Zero();  // taped too
  adj.assign(static_cast<std::size_t>(tape.size()), 0.0);
  for (int i = 0; i < kNx; ++i)
    if (abar[i] != 0.0) adj[static_cast<std::size_t>(fa[static_cast<std::size_t>(i)].i)] += abar[i];
  if (seed)
    for (int j = 0; j < 3; ++j)
      if ((*seed)[j] != 0.0) adj[static_cast<std::size_t>(r[j].i)] += (*seed)[j];
  adj[0] = 0.0;  // the sink collects constants' seeds: not an input
  tape.sweep(adj);
  Der out = Der::Zero();
  for (int a = 0; a < na; ++a) out[active[static_cast<std::size_t>(a)]] = adj[static_cast<std::size_t>(1 + a)];
  for (int j = 0; j < 3; ++j) out[kNx + j] = adj[static_cast<std::size_t>(1 + na + j)];
  return out;
}

}  // namespace

void Rk4Adjoint::set_vjp_method(VjpMethod m) {
  if (m == VjpMethod::kHand && !closed_loop_vjp_supported(loop_))
    throw std::invalid_argument("Rk4Adjoint: the hand-derived product does not cover controller " +
                                std::string(controllers::to_string(loop_.controller)));
  vjp_method_ = m;
}

VjpMethod Rk4Adjoint::effective_vjp_method() const {
  if (vjp_method_ != VjpMethod::kAuto) return vjp_method_;
  return closed_loop_vjp_supported(loop_) ? VjpMethod::kHand : VjpMethod::kReverse;
}

Der Rk4Adjoint::vjp(const model::ReferenceSample& ref, const State& x, const Vec3d& d, const double* abar,
                    const Vec3d* seed) const {
  switch (effective_vjp_method()) {
    case VjpMethod::kHand: {
      Der out;
      closed_loop_vjp(loop_, ref, x.data(), d, abar, seed, obj_.kind, out.data());
      return out;
    }
    case VjpMethod::kForward: return vjp_forward(loop_, active_, ref, x, d, abar, seed, obj_.kind);
    default: return vjp_reverse(loop_, active_, ref, x, d, abar, seed, obj_.kind, tape_, tape_adj_);
  }
}

Rk4Adjoint::Rk4Adjoint(controllers::ClosedLoopParams loop, DisturbanceClass cls, ObjectiveParams obj)
    : loop_(std::move(loop)), cls_(std::move(cls)), obj_(obj) {
  configured_beta_ = obj_.beta;
  active_ = active_slots(loop_);
  loop_.disturbance = model::DisturbanceParams{};
  throw_if_any(loop_.validate());
  throw_if_any(obj_.validate());
  x1_file_ = loop_.initial.x1;
  if (cls_.has_attitude() && loop_.command_filter.enabled && loop_.controller != controllers::ControllerKind::kCcfntsm)
    throw InputError("worst_case.initial_attitude.box", format_value(cls_.params().attitude_box),
                     "the initial attitude cannot be searched with the command filter on (its start depends on x1(t0))");
  if (loop_.sampled.enabled)
    throw InputError("simulation.sampled.enabled", "true",
                     "the worst-case search differentiates the continuous loop only; switch sampled-data mode off");
  h_ = cls_.grid_h();
  K_ = std::lround(cls_.horizon() / h_);
  t_.resize(static_cast<std::size_t>(K_) + 1);
  ref_grid_.resize(t_.size());
  ref_mid_.resize(static_cast<std::size_t>(K_));
  for (long k = 0; k <= K_; ++k) {
    t_[static_cast<std::size_t>(k)] = cls_.t0() + static_cast<double>(k) * h_;
    ref_grid_[static_cast<std::size_t>(k)] = model::evaluate(loop_.reference, t_[static_cast<std::size_t>(k)]);
    if (k < K_) ref_mid_[static_cast<std::size_t>(k)] = model::evaluate(loop_.reference, cls_.t0() + (static_cast<double>(k) + 0.5) * h_);
  }
}

bool Rk4Adjoint::forward(const Eigen::VectorXd& z, std::string& message) {
  ++sims_;
  const std::size_t n = t_.size();
  x_.resize(n);
  y2_.resize(n - 1);
  y3_.resize(n - 1);
  y4_.resize(n - 1);
  r_.assign(n, Vec3d::Zero());
  State x = controllers::initial_state(loop_, cls_.t0());
  State k1, k2, k3, k4;
  controllers::Signals<double> sig;
  const ObjectiveKind kind = obj_.kind;
  for (long k = 0; k < K_; ++k) {
    interruption_point();  // common/interruption.h (Ctrl-C from Python)
    const auto ku = static_cast<std::size_t>(k);
    const double t = t_[ku];
    x_[ku] = x;
    const Vec3d d1 = cls_.value(z, t, k);
    const Vec3d d2 = cls_.value(z, cls_.t0() + (static_cast<double>(k) + 0.5) * h_, k);
    const Vec3d d4 = cls_.value(z, t_[ku + 1], k);
    controllers::closed_loop_rhs(loop_, ref_grid_[ku], x.data(), d1, k1.data(), &sig);
    r_[ku] = objective_signal(kind, sig, x.data(), ref_grid_[ku], d1);
    State& y2 = y2_[ku];
    for (int i = 0; i < kNx; ++i) y2[static_cast<std::size_t>(i)] = x[static_cast<std::size_t>(i)] + 0.5 * h_ * k1[static_cast<std::size_t>(i)];
    controllers::closed_loop_rhs(loop_, ref_mid_[ku], y2.data(), d2, k2.data());
    State& y3 = y3_[ku];
    for (int i = 0; i < kNx; ++i) y3[static_cast<std::size_t>(i)] = x[static_cast<std::size_t>(i)] + 0.5 * h_ * k2[static_cast<std::size_t>(i)];
    controllers::closed_loop_rhs(loop_, ref_mid_[ku], y3.data(), d2, k3.data());
    State& y4 = y4_[ku];
    for (int i = 0; i < kNx; ++i) y4[static_cast<std::size_t>(i)] = x[static_cast<std::size_t>(i)] + h_ * k3[static_cast<std::size_t>(i)];
    controllers::closed_loop_rhs(loop_, ref_grid_[ku + 1], y4.data(), d4, k4.data());
    for (int i = 0; i < kNx; ++i) {
      const auto iu = static_cast<std::size_t>(i);
      x[iu] += h_ / 6.0 * (k1[iu] + 2.0 * k2[iu] + 2.0 * k3[iu] + k4[iu]);
      if (!std::isfinite(x[iu])) {
        message = "RK4: non-finite state " + std::string(controllers::state_name(i)) + " at t = " + format_value(t_[ku + 1]) + " s";
        return false;
      }
    }
    if (std::abs(std::cos(x[1])) < loop_.plant.cos_theta_min) {
      message = "RK4: Euler singularity |cos(theta)| < " + format_value(loop_.plant.cos_theta_min) + " at t = " +
                format_value(t_[ku + 1]) + " s";
      return false;
    }
  }
  x_[n - 1] = x;
  const Vec3d dK = cls_.value(z, t_[n - 1], K_ - 1);
  controllers::closed_loop_rhs(loop_, ref_grid_[n - 1], x.data(), dK, k1.data(), &sig);
  r_[n - 1] = objective_signal(kind, sig, x.data(), ref_grid_[n - 1], dK);
  return true;
}

void Rk4Adjoint::backward(const Eigen::VectorXd& z, const std::vector<Vec3d>& seed, Eigen::VectorXd& grad, Vec3d& grad_J) const {
  ++const_cast<Rk4Adjoint*>(this)->adjoints_;
  grad = Eigen::VectorXd::Zero(cls_.size());
  // ∂Σ/∂J_p += ā_iᵀ ∂f/∂J_p(Y_i) per stage, with the applied torque u1 at the stage
  grad_J = Vec3d::Zero();
  const Vec3d Jp = loop_.perturbation.plant_J(loop_.plant.J);
  auto add_J = [&](const double* abar, const model::ReferenceSample& ref, const State& y, const Vec3d& d) {
    if (!inertia_gradient_ && !cls_.has_inertia()) return;
    State f;
    controllers::Signals<double> sig;
    controllers::closed_loop_rhs(loop_, ref, y.data(), d, f.data(), &sig);
    constexpr int x2 = controllers::slot::kX2;
    grad_J += plant_inertia_vjp(Jp, loop_.perturbation.effectiveness, Vec3d(y[x2], y[x2 + 1], y[x2 + 2]), sig.u1,
                                Vec3d(abar[x2], abar[x2 + 1], abar[x2 + 2]));
  };
  std::vector<std::pair<int, double>> basis;
  auto add_d = [&](const Der& g, double t, long k) {
    for (int j = 0; j < 3; ++j) {
      const double gj = g[kNx + j];
      if (gj == 0.0) continue;
      cls_.basis(t, k, j, basis);
      for (const auto& [idx, w] : basis) grad[idx] += gj * w;
    }
  };
  const std::size_t n = t_.size();
  std::array<double, kNx> zero{};
  static_assert(kNfull == Der::RowsAtCompileTime);
  std::array<double, kNx> a{}, ab{};
  // a = ∂Σ/∂x_K from the last grid point's signal
  {
    const Vec3d dK = cls_.value(z, t_[n - 1], K_ - 1);
    const Der g = vjp(ref_grid_[n - 1], x_[n - 1], dK, zero.data(), &seed[n - 1]);
    for (int i = 0; i < kNx; ++i) a[static_cast<std::size_t>(i)] = g[i];
    add_d(g, t_[n - 1], K_ - 1);
  }
  for (long k = K_ - 1; k >= 0; --k) {
    interruption_point();
    const auto ku = static_cast<std::size_t>(k);
    const double t = t_[ku], tm = cls_.t0() + (static_cast<double>(k) + 0.5) * h_, te = t_[ku + 1];
    const Vec3d d1 = cls_.value(z, t, k), d2 = cls_.value(z, tm, k), d4 = cls_.value(z, te, k);
    // stage 4
    for (int i = 0; i < kNx; ++i) ab[static_cast<std::size_t>(i)] = h_ / 6.0 * a[static_cast<std::size_t>(i)];
    const Der m4 = vjp(ref_grid_[ku + 1], y4_[ku], d4, ab.data(), nullptr);
    add_J(ab.data(), ref_grid_[ku + 1], y4_[ku], d4);
    add_d(m4, te, k);
    // stage 3
    for (int i = 0; i < kNx; ++i) ab[static_cast<std::size_t>(i)] = h_ / 3.0 * a[static_cast<std::size_t>(i)] + h_ * m4[i];
    const Der m3 = vjp(ref_mid_[ku], y3_[ku], d2, ab.data(), nullptr);
    add_J(ab.data(), ref_mid_[ku], y3_[ku], d2);
    add_d(m3, tm, k);
    // stage 2
    for (int i = 0; i < kNx; ++i) ab[static_cast<std::size_t>(i)] = h_ / 3.0 * a[static_cast<std::size_t>(i)] + 0.5 * h_ * m3[i];
    const Der m2 = vjp(ref_mid_[ku], y2_[ku], d2, ab.data(), nullptr);
    add_J(ab.data(), ref_mid_[ku], y2_[ku], d2);
    add_d(m2, tm, k);
    // stage 1, together with the objective's signal r_k = r(x_k, d(t_k))
    for (int i = 0; i < kNx; ++i) ab[static_cast<std::size_t>(i)] = h_ / 6.0 * a[static_cast<std::size_t>(i)] + 0.5 * h_ * m2[i];
    const bool seeded = seed[ku].squaredNorm() > 0.0;
    const Der m1 = vjp(ref_grid_[ku], x_[ku], d1, ab.data(), seeded ? &seed[ku] : nullptr);
    add_J(ab.data(), ref_grid_[ku], x_[ku], d1);
    add_d(m1, t, k);
    for (int i = 0; i < kNx; ++i) a[static_cast<std::size_t>(i)] += m1[i] + m2[i] + m3[i] + m4[i];
  }
  // a = ∂Σ/∂x_0 now. x_0 depends on z only through the initial attitude x1(t0) = x1_file + a ψ
  // (attitude variables; the command filter, whose start depends on x1(t0), is refused with them).
  if (cls_.has_attitude())
    for (int j = 0; j < 3; ++j)
      grad[cls_.attitude_index(j)] += a[static_cast<std::size_t>(controllers::slot::kX1 + j)] * cls_.params().attitude_box;
}

DiscreteEvaluation Rk4Adjoint::evaluate(const Eigen::VectorXd& z, bool gradient) {
  DiscreteEvaluation ev;
  if (z.size() != cls_.size()) throw std::invalid_argument("Rk4Adjoint::evaluate: z has the wrong size");
  const bool same = have_forward_ && z_last_.size() == z.size() && (z_last_.array() == z.array()).all();
  if (!same) {
    if (cls_.has_inertia()) loop_.perturbation.inertia_factor = cls_.inertia_factor(z);  // the plant's J_p at z
    if (cls_.has_attitude()) loop_.initial.x1 = x1_file_ + cls_.attitude_offset(z);      // x1(t0) at z
    fail_message_.clear();
    const bool ok = forward(z, fail_message_);
    z_last_ = z;
    have_forward_ = true;
    if (!ok) r_.clear();
  }
  if (r_.empty()) {
    ev.ok = false;
    ev.message = fail_message_;
    return ev;
  }
  const Aggregate agg = aggregate(obj_, loop_.plant.u_max, t_, r_, gradient);
  ev.ok = true;
  ev.exact = agg.exact;
  ev.smooth = agg.smooth;
  ev.argmax = agg.argmax;
  if (gradient) {
    backward(z, agg.d_smooth, ev.gradient, ev.inertia_gradient);
    // θ_j of the class: J_p,j = J_j (1 + ρ θ_j), so ∂Σ/∂θ_j = ∂Σ/∂J_p,j · J_j ρ
    if (cls_.has_inertia())
      for (int j = 0; j < 3; ++j)
        ev.gradient[cls_.inertia_index(j)] = ev.inertia_gradient[j] * loop_.plant.J[j] * cls_.params().inertia_rel;
  }
  return ev;
}

}  // namespace quadcert::analysis
