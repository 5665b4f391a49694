// Region of attraction (ANALYSIS.md §D): the ODE system every estimator works on.
//
// The estimators (sampled, cell mapping, certified) are generic over this interface so that each
// is tested on systems with known basins (tests/analysis/roa_*_test.cc) before it is applied to
// the quadrotor loop (analysis/roa_quadrotor.h). Implementations must be safe to call from
// several threads at once through a const reference (all run-specific data lives in the caller's
// workspace; see analysis/roa_trajectory.h).
#pragma once

#include <cmath>
#include <limits>
#include <string_view>

namespace quadcert::analysis::roa {

/// How one trajectory ended.
enum class Outcome {
  kConverged,  ///< entered the target set and stayed there for the dwell time
  kDiverged,   ///< the norm bound was exceeded or the state became non-finite
  kSingular,   ///< the system's singular predicate fired (e.g. |cos θ| below the plant's limit)
  kUndecided,  ///< the horizon was reached (or the step control failed) without a verdict
};
inline constexpr int kOutcomeCount = 4;
std::string_view to_string(Outcome o);

/// ẋ = f(t, x, w) with a sample → initial-state map and the predicates that classify a run.
///  - x ∈ ℝ^dim() is the full state; a sample s ∈ ℝ^sample_dim() (the coordinates the ROA is drawn
///    in, e.g. attitude error and body rates) is mapped to x(t0) by initial_state().
///  - w ∈ ℝ^param_dim() is a per-run parameter (a random disturbance of generalised cell mapping);
///    nullptr means w = 0.
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  /// Dimension of the full state x.
  virtual int dim() const = 0;
  /// Dimension of the sample coordinates s (default: the full state).
  virtual int sample_dim() const { return dim(); }
  /// Dimension of the per-run parameter w (default: none).
  virtual int param_dim() const { return 0; }
  /// Start time t0 of every run, s.
  virtual double t0() const { return 0.0; }
  /// x(t0) for sample s (default: x = s).
  virtual void initial_state(const double* s, double* x) const {
    for (int i = 0; i < dim(); ++i) x[i] = s[i];
  }
  /// The sample coordinates of a state (the inverse of initial_state on its image; used by cell
  /// mapping to locate the image cell). Default: s = x.
  virtual void sample_of(double /*t*/, const double* x, double* s) const {
    for (int i = 0; i < sample_dim(); ++i) s[i] = x[i];
  }
  /// The vector field f(t, x, w) into dx.
  virtual void rhs(double t, const double* x, const double* w, double* dx) const = 0;
  /// f on the integration segment between two breakpoints that contains `segment_hint` strictly
  /// inside: at a breakpoint t the segment's own side of a discontinuity is used (the integrator
  /// passes the segment's midpoint). Default: rhs(t, x, w, dx).
  virtual void rhs_on(double t, double /*segment_hint*/, const double* x, const double* w, double* dx) const {
    rhs(t, x, w, dx);
  }
  /// True when (t, x) is inside the target set (e.g. the settle band).
  virtual bool converged(double t, const double* x) const = 0;
  /// The norm compared with divergence_bound() (default: max |x_i|).
  virtual double norm(const double* x) const {
    double m = 0.0;
    for (int i = 0; i < dim(); ++i) m = std::fmax(m, std::fabs(x[i]));
    return m;
  }
  /// A run whose norm exceeds this has diverged.
  virtual double divergence_bound() const = 0;
  /// True where the model is singular (default: never).
  virtual bool singular(double /*t*/, const double* /*x*/) const { return false; }
  /// The first time > t where f is discontinuous (the integrator steps onto it); +∞ if none.
  virtual double next_breakpoint(double /*t*/) const { return std::numeric_limits<double>::infinity(); }
};

}  // namespace quadcert::analysis::roa
