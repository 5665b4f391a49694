// One local search of the worst-case disturbance search (a "start"): its result, and its
// encoding for common/process_pool.h. The two local
// methods that produce it are in analysis/worst_case_slp.h and analysis/worst_case_nlp.h.
#pragma once

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/adjoint.h"

namespace quadcert::analysis {

/// One Ipopt start.
struct StartResult {
  int index = 0;
  std::string kind;        ///< "bang_bang" or "random_walk"
  long sample = 0;         ///< index of the class sample it started from
  bool ok = false;         ///< usable: a feasible point with a finite objective came back
  bool succeeded = false;  ///< Ipopt Solve_Succeeded / Solved_To_Acceptable_Level (kNlp), SLP_CONVERGED (kSlp)
  std::string status;      ///< raw: Ipopt's ApplicationReturnStatus name (kNlp), SLP_* (kSlp), or why it failed
  std::string status_message;  ///< the same as a sentence
  int iterations = 0;
  long simulations = 0;    ///< forward RK4 runs
  long gradients = 0;      ///< adjoint sweeps
  double start_exact = 0;  ///< E at the start point
  double exact = 0;        ///< E at the final point (RK4 grid)
  double smooth = 0;       ///< Σ at the final point
  double sim_seconds = 0;  ///< time in forward runs
  double grad_seconds = 0; ///< time in adjoint sweeps
  double wall_s = 0;
  Eigen::VectorXd z;       ///< the final point (feasible)
  std::vector<double> progress;  ///< Σ per Ipopt iteration (objective units)
  double target_time = std::nan("");  ///< PeakMethod::kTarget: the start's peak time t_{k*}, s (NaN: softmax)
  int target_channel = -1;      ///< and its channel j* (−1: softmax)
};

/// The result as bytes (common/wire.h; doubles bit-exact) and back.
std::string encode_start(const StartResult& r);
StartResult decode_start(const std::string& bytes);

namespace detail {
using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace detail

}  // namespace quadcert::analysis
