#include "analysis/worst_case_objective.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/validate.h"

namespace quadcert::analysis {

const std::vector<std::string>& objective_names() {
  static const std::vector<std::string> names = {"peak_error", "ise", "peak_observer_error", "time_saturated",
                                                 "min_saturation_margin"};
  return names;
}

ObjectiveKind parse_objective_kind(std::string_view s, std::string_view field) {
  if (s == "peak_error") return ObjectiveKind::kPeakError;
  if (s == "ise") return ObjectiveKind::kIse;
  if (s == "peak_observer_error") return ObjectiveKind::kPeakObserverError;
  if (s == "time_saturated") return ObjectiveKind::kTimeSaturated;
  if (s == "min_saturation_margin") return ObjectiveKind::kMinSaturationMargin;
  throw InputError(std::string(field), std::string(s),
                   "must be one of peak_error, ise, peak_observer_error, time_saturated, min_saturation_margin");
}

std::string_view to_string(ObjectiveKind k) {
  switch (k) {
    case ObjectiveKind::kPeakError: return "peak_error";
    case ObjectiveKind::kIse: return "ise";
    case ObjectiveKind::kPeakObserverError: return "peak_observer_error";
    case ObjectiveKind::kTimeSaturated: return "time_saturated";
    case ObjectiveKind::kMinSaturationMargin: return "min_saturation_margin";
  }
  return "?";
}

PeakMethod parse_peak_method(std::string_view s, std::string_view field) {
  if (s == "target") return PeakMethod::kTarget;
  if (s == "softmax") return PeakMethod::kSoftmax;
  throw InputError(std::string(field), std::string(s), "must be one of target, softmax");
}

std::string_view to_string(PeakMethod m) { return m == PeakMethod::kTarget ? "target" : "softmax"; }

double objective_sense(ObjectiveKind k) { return k == ObjectiveKind::kMinSaturationMargin ? -1.0 : 1.0; }

std::string_view objective_unit(ObjectiveKind k) {
  switch (k) {
    case ObjectiveKind::kPeakError: return "rad";
    case ObjectiveKind::kIse: return "rad^2 s";
    case ObjectiveKind::kPeakObserverError: return "rad/s^2";
    case ObjectiveKind::kTimeSaturated: return "s";
    case ObjectiveKind::kMinSaturationMargin: return "ratio (1 - |u|/u_max)";
  }
  return "";
}

double ObjectiveParams::beta_for(double scale) const {
  if (beta > 0) return beta;
  return sharpness / std::max(std::abs(scale), 1e-12);
}

double ObjectiveParams::scale_of(double exact) const {
  return kind == ObjectiveKind::kMinSaturationMargin ? 1.0 - exact : exact;
}

Problems ObjectiveParams::validate(std::string_view prefix) const {
  Problems out;
  check_range(out, join_field(prefix, "after"), after, 0.0, 1e6);
  check_range(out, join_field(prefix, "sharpness"), sharpness, 1e-3, 1e9);
  check_range(out, join_field(prefix, "beta"), beta, 0.0, 1e12);
  check_range(out, join_field(prefix, "saturation_width"), saturation_width, 1e-6, 1.0);
  return out;
}

namespace {

// Trapezoid weights over the points with t_k >= after (the window starts at the first such point).
std::vector<double> trapezoid(const std::vector<double>& t, double after) {
  std::vector<double> w(t.size(), 0.0);
  long first = -1;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= after - 1e-12) { first = static_cast<long>(k); break; }
  if (first < 0) return w;
  for (std::size_t k = static_cast<std::size_t>(first); k + 1 < t.size(); ++k) {
    const double h = t[k + 1] - t[k];
    w[k] += 0.5 * h;
    w[k + 1] += 0.5 * h;
  }
  return w;
}

}  // namespace

Aggregate aggregate(const ObjectiveParams& p, const Vec3d& u_max, const std::vector<double>& t,
                    const std::vector<Vec3d>& r, bool with_gradient) {
  Aggregate a;
  const std::size_t n = r.size();
  if (with_gradient) a.d_smooth.assign(n, Vec3d::Zero());
  auto active = [&](std::size_t k) { return t[k] >= p.after - 1e-12; };
  const double beta = p.beta > 0 ? p.beta : p.sharpness;  // Rk4Adjoint sets p.beta per start
  switch (p.kind) {
    case ObjectiveKind::kPeakError:
    case ObjectiveKind::kPeakObserverError:
    case ObjectiveKind::kMinSaturationMargin: {
      // s = the quantity whose (soft) maximum is taken: |r| for peaks, |u|/ū − 1 = −margin for margins.
      const bool margin = p.kind == ObjectiveKind::kMinSaturationMargin;
      double smax = -std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < n; ++k) {
        if (!active(k)) continue;
        for (int j = 0; j < 3; ++j) {
          const double s = margin ? std::abs(r[k][j]) / u_max[j] - 1.0 : std::abs(r[k][j]);
          if (s > smax) { smax = s; a.argmax = static_cast<long>(k); }
        }
      }
      if (a.argmax < 0) return a;  // empty window: 0
      a.exact = margin ? -smax : smax;
      // The targeted form (PeakMethod::kTarget): Σ = s*·r_{k*,j*}, one grid point, one channel.
      if (!margin && p.peak_method == PeakMethod::kTarget && p.target_index >= 0 &&
          static_cast<std::size_t>(p.target_index) < n && active(static_cast<std::size_t>(p.target_index))) {
        const auto kt = static_cast<std::size_t>(p.target_index);
        const int jt = std::clamp(p.target_channel, 0, 2);
        a.smooth = p.target_sign * r[kt][jt];
        if (with_gradient) a.d_smooth[kt][jt] = p.target_sign;
        return a;
      }
      // log-sum-exp over (k, j, ±) for peaks (both signs make it smooth at r = 0); over (k, j) of
      // the smooth −margin for margins. Shifted by smax for stability.
      double sum = 0.0;
      for (std::size_t k = 0; k < n; ++k) {
        if (!active(k)) continue;
        for (int j = 0; j < 3; ++j) {
          if (margin) sum += std::exp(beta * (std::abs(r[k][j]) / u_max[j] - 1.0 - smax));
          else sum += std::exp(beta * (r[k][j] - smax)) + std::exp(beta * (-r[k][j] - smax));
        }
      }
      const double lse = smax + std::log(sum) / beta;
      if (with_gradient) {
        for (std::size_t k = 0; k < n; ++k) {
          if (!active(k)) continue;
          for (int j = 0; j < 3; ++j) {
            if (margin) {
              const double sg = r[k][j] > 0 ? 1.0 : (r[k][j] < 0 ? -1.0 : 0.0);
              // Σ = −lse, so ∂Σ/∂r = −softmax · sign(r)/ū
              a.d_smooth[k][j] = -std::exp(beta * (std::abs(r[k][j]) / u_max[j] - 1.0 - smax)) / sum * sg / u_max[j];
            } else {
              a.d_smooth[k][j] = (std::exp(beta * (r[k][j] - smax)) - std::exp(beta * (-r[k][j] - smax))) / sum;
            }
          }
        }
      }
      a.exact = margin ? -smax : smax;
      a.smooth = margin ? -lse : lse;
      return a;
    }
    case ObjectiveKind::kIse: {
      const auto w = trapezoid(t, p.after);
      for (std::size_t k = 0; k < n; ++k) {
        a.exact += w[k] * r[k].squaredNorm();
        if (with_gradient) a.d_smooth[k] = 2.0 * w[k] * r[k];
      }
      a.smooth = a.exact;
      return a;
    }
    case ObjectiveKind::kTimeSaturated: {
      const auto w = trapezoid(t, p.after);
      for (std::size_t k = 0; k < n; ++k) {
        if (w[k] == 0.0) continue;
        for (int j = 0; j < 3; ++j) {
          const double au = std::abs(r[k][j]);
          const double width = p.saturation_width * u_max[j];
          const double xi = (au - u_max[j]) / width;
          const double sgm = 1.0 / (1.0 + std::exp(-xi));
          a.exact += w[k] * (au > u_max[j] ? 1.0 : 0.0);
          a.smooth += w[k] * sgm;
          if (with_gradient) {
            const double sg = r[k][j] > 0 ? 1.0 : (r[k][j] < 0 ? -1.0 : 0.0);
            a.d_smooth[k][j] = w[k] * sgm * (1.0 - sgm) / width * sg;
          }
        }
      }
      return a;
    }
  }
  return a;
}

}  // namespace quadcert::analysis
