// The cheap global stage of the worst-case search: a derivative-free search over a
// low-dimensional family of the class, before the SLP/NLP refinement.
//
// The family: trapezoid waves at the rate limit, every channel with the same shape at its own
// bound and rate and a fixed sign pattern s ∈ {±1}³ (bit j set: s_j = −1),
//   d_j(t) = s_j · trap(t − t0; A_j = a D_j, H_j = η R_j, φ),   R_j = 2 A_j / ϑ_j (rise time),
// where trap rises from −A to +A at slope ϑ_j, holds +A for H_j, falls at −ϑ_j, holds −A for H_j
// (period 2R + 2H), shifted by the fraction φ of its period. η = 0 is the triangle wave of
// amplitude A; large η a square wave with rate-limited edges; a ramp is its first rise.
// Sampled at the knots each member lies in the class (analysis/class_samples.h explains why).
//
// The problem restated: maximise (sense s: s·E) over x = (a, η, φ) with a ∈ [0.05, 1], η ∈ [0, 4],
// φ ∈ ℝ (periodic) of E(member(x)) — E non-smooth and multi-modal in x (peaks switch, and every
// period of the response has its own phase optimum). Two steps:
//   1. a coarse grid: a = 1, η ∈ {0, 1}, φ ∈ {0, 1/16, …, 15/16} (32 simulations) — global in the
//      phase at the grid's resolution; x0 is evaluated too;
//   2. Nelder–Mead (common/nelder_mead.h; on the box by clamping) from the best grid point
//      with the remaining budget — the local refinement in (a, η, φ).
#pragma once

#include <functional>

#include <Eigen/Core>

#include "analysis/disturbance_class.h"

namespace quadcert::analysis {

struct GlobalStageParams {
  /// Objective evaluations (simulations) at most, 1.
  int max_evals = 80;
  /// An extra candidate (a, η, φ) evaluated with the grid: amplitude fraction, hold relative to the
  /// rise time, phase fraction.
  Eigen::Vector3d x0{1.0, 0.0, 0.0};
  /// Sign pattern across channels (bit j set: channel j negated), 0..7.
  int pattern = 0;
};

struct GlobalStageResult {
  Eigen::VectorXd z;        ///< the best member found
  double best = 0;          ///< its E
  Eigen::Vector3d x{0, 0, 0};  ///< its (a, η, φ ∈ [0, 1))
  long evaluations = 0;
};

/// The member (a, η, φ) with sign pattern `pattern` (a clamped to [0.05, 1], η to [0, 4]).
Eigen::VectorXd trapezoid_member(const DisturbanceClass& cls, int pattern, double a, double eta, double phase);

/// Maximises sense·E over the family. `E` returns the objective of a member (NaN: failed; such
/// members are never chosen). Deterministic.
GlobalStageResult global_stage(const std::function<double(const Eigen::VectorXd&)>& E, const DisturbanceClass& cls,
                               double sense, const GlobalStageParams& p);

}  // namespace quadcert::analysis
