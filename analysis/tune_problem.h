// The certificate's smooth problem for `quadcert tune` (Stage 1 of analysis/tune.h).
//
// Coordinates y (all bounded):
//   ln g_v          for every free gain v that a closed-form row depends on (controller C1..C4,
//                   K1..K4, b1; observer A1, A2, k), in [ln lo_v, ln hi_v];
//   ln ω1, ln ωb, ln ω3, ln ωc, ln ωl, ln ωz, ln d31, ln d32   Theorem 1's free constants
//                   (theorem1.h), in [ln 1e-3, ln 1e3] — when the certificate has Theorem 1;
//   ln P11_j, r0_j  Theorem 2's (theorem2.h) per channel, P11 in [1e-6, 1e9], r0 in [1e-3, 1 − 1e-6]
//                   — when the certificate has Theorem 2;
//   t               the objective's epigraph variable.
// Constraints (each g_i/s_i, s_i = max(1, |g_i at the file's point|), so a relative margin):
//   T1s.h1[j].e1 = 2c1 − k1²ω1 − b1²ωb − aωc − aωl,  T1s.h1[j].e2 = 2c3 − k3²ω3 − a/ωc − ωz
//   T1s.h2[j].e1 = c2 − k2 n/(m+n) d31^{−m/n},        T1s.h2[j].e2 = c4 − k4 n/(m+n) d32^{−m/n}
//   T2s.P[j]     = det P = 2P11 − a1²                                           (35)
//   T2s.Pi[j].(s,r) = λmin(M_s(r)), s = ±1, r ∈ {r0, 1}                          (34), sound form
// Objectives:
//   margin:   max t  s.t. g_i/s_i >= t,  t >= μ      (the smallest relative margin, maximised)
//   residual: min t  s.t. g_i/s_i >= μ,  t >= z2_j/z2_file for every j, where z2_j is the sound
//             ultimate bound on |d − d̂| of channel j at g = γλmax(P)^{1/2} → 0 (the bound's
//             rate-free limit: smaller than the certificate's own T2s.residual, which the
//             re-certification reports).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/tune.h"
#include "analysis/tune_solver.h"
#include "controllers/fdo.h"
#include "controllers/gains.h"

namespace quadcert::analysis::tune {

/// Which gain of the closed-form rows a free path sets.
struct GainSlot {
  enum class Gain { C1, C2, C3, C4, K1, K2, K3, K4, b1, A1, A2, k };
  Gain gain = Gain::C1;
  int channel = -1;  ///< 0..2, or −1: shared by the three channels
};

/// The slot of "controller.C1", "observer.k[2]", …; nothing for any other path (ccfntsm gains,
/// which only Stage 2 sees).
std::optional<GainSlot> gain_slot(const std::string& path);

struct SmoothInputs {
  controllers::FacmGains gains;  ///< the file's gains of the certified run (Theorem 1)
  controllers::FdoParams fdo;    ///< the file's observer (Theorem 2)
  Vec3d vartheta = Vec3d::Zero();  ///< ϑ_j of Assumption 1, rad/s³
  double a = 1.0;                ///< ‖A(x1)‖ bound on |θ| <= θ̄ (theorem1.h a_norm)
  bool with_z = true;            ///< Theorem 1's law uses d̂ ≠ d
  bool t1 = true, t2 = true;     ///< which theorems the certificate has rows of
  std::vector<TuneVariable> variables;  ///< every free variable (those without a slot are fixed here)
  TuneObjective objective = TuneObjective::kMargin;  ///< margin or residual (ise is not smooth)
  double margin = 0.05;          ///< μ
  double p11_min = 0.0, p11_max_factor = 100.0;  ///< the certificate's P11 range (start values)
};

class CertificateProblem {
 public:
  /// Asserts objective != kIse.
  explicit CertificateProblem(SmoothInputs in);
  CertificateProblem(const CertificateProblem&) = delete;  // problem() refers to this object
  CertificateProblem& operator=(const CertificateProblem&) = delete;
  const SmoothProblem& problem() const { return problem_; }
  /// y at the file's gains, Theorem 1's printed constants (all 1) and the certificate's own
  /// (P11, r0) of the file (theorem2.h t2_optimise_sound); t at its feasible value.
  const std::vector<double>& file_point() const { return y_file_; }
  /// The value of every free variable (in SmoothInputs::variables order) at y; those without a
  /// slot keep the file's value.
  std::vector<double> gains_of(const std::vector<double>& y) const;
  /// y_file + τ(y − y_file): log-linear in the gains (the Stage-2 pull-back).
  std::vector<double> toward_file(const std::vector<double>& y, double tau) const;
  /// Every constraint's relative margin g_i/s_i at y (t excluded), named.
  std::vector<std::pair<std::string, double>> margins_at(const std::vector<double>& y) const;
  /// The objective in its own units at y: margin → min_i g_i/s_i; residual → max_j z2_j (rad/s²).
  double objective_at(const std::vector<double>& y) const;
  /// Free variables that Stage 1 does not move (no closed-form row depends on them).
  const std::vector<std::string>& not_in_stage1() const { return fixed_; }

 private:
  struct Functor;  // f and g of problem(): the rows, scaled, with the epigraph variable
  template <class T>
  void rows(const std::vector<T>& y, std::vector<T>& g, std::vector<T>& z2) const;

  SmoothInputs in_;
  std::vector<int> var_of_slot_;  ///< y index of each free variable, −1 when it has no slot
  int first_t1_ = -1, first_t2_ = -1, t_index_ = -1, n_ = 0, m_ = 0;
  std::vector<double> scale_;
  double z2_scale_ = 1.0;
  std::vector<std::string> names_, fixed_;
  std::vector<double> y_file_;
  SmoothProblem problem_;
};

}  // namespace quadcert::analysis::tune
