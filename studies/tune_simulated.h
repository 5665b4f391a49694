// The derivative-free stage of `quadcert tune` (the method is stated in analysis/tune.h):
// Nelder–Mead in the log box of the free gains on quantities that only a simulation gives.
//
//   cost(g) = 10⁶(1 + Σ_i max(0, μ − m_i(g)))        when a smooth certificate row fails
//                                                    (m_i: analysis/tune_problem.h's relative
//                                                    margins, with the certificate constants of
//                                                    `y_constants`; no simulation is run),
//             10⁶                                    when the file is refused or the run fails,
//             goal term + 10²·v(g)                   otherwise, with the violation of the
//   v(g) = max(0, peak_u/((1 − m_u)) − 1) + max(0, ISE/(ρ·ISE_file) − 1)  acceptance tests,
//   goal term: ISE/ISE_file ("ise"), 0 (feasibility: the search stops mattering once v = 0).
// The ISE has no gain derivative here and peak |u| is a max over time, so neither is given to
// Ipopt; Nelder–Mead needs only values.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "analysis/tune.h"
#include "analysis/tune_problem.h"
#include "configs/config.h"
#include "configs/param_path.h"

namespace quadcert::studies {

enum class SimulatedGoal { kIse, kFeasibility };

struct SimulatedSearch {
  std::vector<double> gains;  ///< the best point, in TuneParams::free order (inside the bounds)
  double cost = 0;
  double violation = 0;       ///< v at the best point (0: the simulated tests pass there)
  int evaluations = 0;        ///< cost evaluations
  int simulations = 0;        ///< of which ran a simulation
};

struct SimulatedSearchInputs {
  const config::Config* cfg = nullptr;
  YAML::Node root;                          ///< the file's tree
  std::vector<config::ParamPath> paths;     ///< of TuneParams::free
  const analysis::tune::CertificateProblem* cp = nullptr;
  std::vector<double> y_constants;          ///< a point of cp whose certificate constants are used
  double ise_file = 0;                      ///< rad²·s
};

/// Minimises cost from `start` (gains in TuneParams::free order) with params.ise_evaluations
/// evaluations.
SimulatedSearch simulated_search(const SimulatedSearchInputs& in, const analysis::TuneParams& params,
                                 const std::vector<double>& start, SimulatedGoal goal);

}  // namespace quadcert::studies
