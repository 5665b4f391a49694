// The settings of gain tuning (analysis/tune.h): the objective, the free gains and the `tune:`
// section of a parameter file (configs/tune_section.h reads it). Data only, so that the config layer
// can carry them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/errors.h"

namespace quadcert::analysis {

/// What tune optimises (tune.objective, --objective).
enum class TuneObjective {
  kMargin,    ///< "margin": maximise the smallest relative margin min_i g_i(x)/s_i (default)
  kResidual,  ///< "residual": minimise max_j of T2s's ultimate bound on |d − d̂| (rad/s²)
  kIse,       ///< "ise": minimise the tracking ISE of the file's first run (simulated, rad²·s)
};
std::string to_string(TuneObjective o);
/// The objective named `s` ("margin", "residual", "ise"); nothing for any other text.
std::optional<TuneObjective> parse_tune_objective(std::string_view s);
/// The names parse_tune_objective accepts, in enum order.
const std::vector<std::string>& tune_objective_names();

/// One free gain (tune.free[i]).
struct TuneVariable {
  std::string path;  ///< e.g. "controller.C1" (shared) or "controller.C1[0]" (channel p)
  double lo = 0, hi = 0;  ///< bounds; default [file/4, 4·file] (a zero file value needs both)
  double file_value = 0;  ///< the file's value (the mean of the entries for a shared path)
};

/// The `tune:` section (configs/tune_section.h reads and validates it).
struct TuneParams {
  std::vector<TuneVariable> free;  ///< default: every gain of the run's controller and observer
  TuneObjective objective = TuneObjective::kMargin;
  double margin = 0.05;        ///< μ: every smooth row entry >= μ·s_i, 1
  double u_margin = 0.0;       ///< m: peak |u_j| <= (1 − m)·u_max_j, 1 (0 <= m < 1)
  double max_ise_ratio = 2.0;  ///< accepted ISE <= this · ISE of the file's gains, 1 (>= 1)
  int starts = 8;              ///< Ipopt multi-starts (start 0 = the file's gains), >= 1
  int max_iter = 200;          ///< Ipopt iterations per start
  int backtracks = 6;          ///< Stage-2 pull-backs per candidate
  int refine = 2;              ///< bisections between the first accepted pull-back t and the rejected 2t
  int candidates = 3;          ///< Stage-1 solutions tried by Stage 2
  int ise_evaluations = 400;   ///< "ise": Nelder–Mead simulations
  std::uint64_t seed = 1;      ///< multi-start and random-search seed
  int jobs = 1;                ///< parallel multi-starts (--jobs); results do not depend on it
  Problems validate(const std::string& prefix = "tune") const;
};

}  // namespace quadcert::analysis
