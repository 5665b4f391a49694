#include "model/sampled_reference.h"

#include <unsupported/Eigen/Splines>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/validate.h"

namespace quadcert::model {

Problems SampledReferenceParams::validate(std::string_view prefix) const {
  Problems out;
  check_finite(out, join_field(prefix, "t0"), t0);
  check_positive(out, join_field(prefix, "h"), h);
  if (points.size() < 2)
    out.push_back({join_field(prefix, "points"), std::to_string(points.size()) + " samples", "needs at least 2 samples"});
  for (std::size_t k = 0; k < points.size(); ++k)
    if (!points[k].allFinite()) {
      out.push_back({index_field(join_field(prefix, "points"), static_cast<int>(k)), "non-finite", "every sample must be finite"});
      break;
    }
  return out;
}

struct SampledReference::Impl {
  Eigen::Spline<double, 3, 3> spline;
};

namespace {
// End control points repeated three times beyond each end: for t <= t0 − h (t >= t_end + h) the
// four active control points are equal, so x1d is the end value with ẋ1d = ẍ1d = 0 there and the
// signal is C² on the whole line.
constexpr int kPad = 3;
}  // namespace

// The evaluated spline is a convex combination of four control points up to the rounding of
// Eigen's de Boor recursion (a few ulps; the test's step of 0.3 evaluates to 0.30000000000000004):
// the bound is widened by 16 ulps of its own size.
const double kHullRounding = 1.0 + 16 * std::numeric_limits<double>::epsilon();

SampledReference::SampledReference(SampledReferenceParams params) : p_(std::move(params)) {
  throw_if_any(p_.validate());
  const int n = static_cast<int>(p_.points.size());
  const int m = n + 2 * kPad;  // padded control points
  Eigen::Matrix<double, 3, Eigen::Dynamic> ctrl(3, m);
  for (int j = 0; j < m; ++j) ctrl.col(j) = p_.points[static_cast<std::size_t>(std::clamp(j - kPad, 0, n - 1))];
  // Control point j (padded) is centred at τ_j = t0 + (j − kPad) h; B_3 centred at τ_j spans the
  // knots τ_j − 2h … τ_j + 2h, so the knot vector is u_i = t0 + (i − kPad − 2) h, i = 0 … m + 3
  // (evaluable on [u_3, u_m] = [t0 − 2h, t0 + (n + 1) h], which contains [t0 − h, t_end + h]).
  Eigen::Array<double, 1, Eigen::Dynamic> knots(m + 4);
  for (int i = 0; i < m + 4; ++i) knots(i) = p_.t0 + static_cast<double>(i - kPad - 2) * p_.h;
  impl_ = std::make_unique<Impl>(Impl{Eigen::Spline<double, 3, 3>(knots, ctrl)});
}

SampledReference::~SampledReference() = default;

double SampledReference::t_end() const { return p_.t0 + static_cast<double>(p_.points.size() - 1) * p_.h; }

void SampledReference::evaluate(double t, Vec3d& x, Vec3d& xd, Vec3d& xdd) const {
  const double u = std::clamp(t, p_.t0 - p_.h, t_end() + p_.h);
  const auto d = impl_->spline.derivatives(u, 2);
  x = d.col(0);
  if (u != t) {  // beyond the ends the value is held; the spline's own derivatives there are 0 up to rounding
    xd.setZero();
    xdd.setZero();
  } else {
    xd = d.col(1);
    xdd = d.col(2);
  }
}

double SampledReference::peak_abs(int j) const {
  double m = 0;
  for (const Vec3d& c : p_.points) m = std::max(m, std::abs(c[j]));
  return m * kHullRounding;
}

}  // namespace quadcert::model
