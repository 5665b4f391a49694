#include "controllers/homogeneous_observer.h"

#include <algorithm>
#include <cmath>

#include "model/integrator.h"
#include "model/math.h"
#include "common/validate.h"

namespace quadcert::controllers {
namespace {

struct ScalarSystem {
  static constexpr int kDim = 7;  // x, x̂ (FDO), d̂ (FDO), x̂1..x̂4 ([31])
  using State = std::array<double, kDim>;
  const ScalarExampleParams& p;

  void operator()(const State& s, State& ds, double t) const {
    const double x = s[0], d = scalar_disturbance(p, t);
    ds[0] = p.x_coeff * x + d;
    const double z = x - s[1];
    const double th = std::tanh(p.k * z), root = std::sqrt(std::abs(z));
    ds[1] = p.x_coeff * x + s[2] + p.a1 * root * th;
    ds[2] = p.a2 * (p.sqrt_in_dhat ? root * th : th);
    const double e = x - s[3];
    auto r = [&](int i) { return 1.0 + (i - 1) * p.tau; };
    ds[3] = p.x_coeff * x + s[4] + p.L * p.c[0] * sig(e, r(2));
    ds[4] = s[5] + p.L * p.L * p.c[1] * sig(e, r(3));
    ds[5] = s[6] + std::pow(p.L, 3) * p.c[2] * sig(e, r(4));
    ds[6] = std::clamp(std::pow(p.L, 4) * p.c[3] * sig(e, r(5)), -p.B, p.B);
  }
  void begin_segment(double, double) {}
  void at_breakpoint(double, State&) {}
  void check(double, const State&) const {}
  std::string_view state_name(int i) const {
    static constexpr const char* n[kDim] = {"x", "xhat_fdo", "dhat_fdo", "xhat1", "xhat2", "xhat3", "xhat4"};
    return n[i];
  }
};

}  // namespace

Problems ScalarExampleParams::validate(std::string_view prefix) const {
  Problems out;
  check_finite(out, join_field(prefix, "x_coeff"), x_coeff);
  check_finite(out, join_field(prefix, "x0"), x0);
  check_finite(out, join_field(prefix, "d_sin"), d_sin);
  check_finite(out, join_field(prefix, "d_cos"), d_cos);
  check_finite(out, join_field(prefix, "d_sin_omega"), d_sin_omega);
  check_finite(out, join_field(prefix, "d_cos_omega"), d_cos_omega);
  check_positive(out, join_field(prefix, "a1"), a1);
  check_positive(out, join_field(prefix, "a2"), a2);
  check_positive(out, join_field(prefix, "k"), k);
  check_range(out, join_field(prefix, "tau"), tau, -0.24, 0.0);  // r5 = 1 + 4τ must stay > 0
  for (int i = 0; i < 4; ++i) check_positive(out, index_field(join_field(prefix, "c"), i), c[static_cast<std::size_t>(i)]);
  check_positive(out, join_field(prefix, "L"), L);
  check_positive(out, join_field(prefix, "B"), B);
  check_range(out, join_field(prefix, "horizon"), horizon, 1e-3, 1e4);
  check_range(out, join_field(prefix, "output_dt"), output_dt, 1e-6, 10.0);
  const auto more = integrator.validate(join_field(prefix, "integrator"));
  out.insert(out.end(), more.begin(), more.end());
  return out;
}

double scalar_disturbance(const ScalarExampleParams& p, double t) {
  return p.d_sin * std::sin(p.d_sin_omega * t) + p.d_cos * std::cos(p.d_cos_omega * t);
}

ScalarResult simulate_fig3(const ScalarExampleParams& p) {
  throw_if_any(p.validate());
  ScalarSystem sys{p};
  ScalarSystem::State x{p.x0, p.x0, 0.0, p.x0, 0.0, 0.0, 0.0};
  std::vector<double> outputs;
  const long n = static_cast<long>(std::floor(p.horizon / p.output_dt + 1e-9));
  for (long k = 0; k <= n; ++k) outputs.push_back(static_cast<double>(k) * p.output_dt);
  ScalarResult res;
  res.records.reserve(outputs.size());
  try {
    res.stats = model::integrate(sys, x, 0.0, p.horizon, {}, outputs, p.integrator,
                                 [&](double t, const ScalarSystem::State& s) {
                                   res.records.push_back({t, s[0], scalar_disturbance(p, t), s[2], s[4]});
                                 });
  } catch (const NumericalError& e) {
    res.ok = false;
    res.message = e.what();
  }
  return res;
}

}  // namespace quadcert::controllers
