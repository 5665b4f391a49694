// The design of a parameter sweep as data (analysis/sweep_design.h): the parameters' SPECs, the
// sampler, the draws (`sweep.params`, `sweep.sampler`, --param). Data only, so that the config
// layer can carry them.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/errors.h"

namespace quadcert::analysis::sweep {

enum class SpecKind { kGrid, kLogGrid, kList, kUniform, kNormal, kRel };
std::string_view to_string(SpecKind k);

struct ParamSpec {
  std::string path;  ///< the parameter's path in the file, e.g. "controller.C1[0]" (configs/param_path.h)
  std::string spec;  ///< SPEC as written
  SpecKind kind = SpecKind::kGrid;
  std::vector<double> values;  ///< grid, log_grid, list: every value
  double lo = 0, hi = 0;       ///< grid/log_grid/uniform/rel: the range
  double mu = 0, sigma = 0;    ///< normal
  double rel = 0;              ///< rel: the half-width as a fraction (0.1 for ±10 %)
  double nominal = 0;          ///< the file's value (set by the caller; rel needs it)
  bool is_grid() const { return kind == SpecKind::kGrid || kind == SpecKind::kLogGrid || kind == SpecKind::kList; }
  /// rel: lo, hi from nominal (call after setting nominal).
  void resolve_nominal(double v);
};

/// Parses "PATH=SPEC"; problems name `field` (e.g. "--param" or "sweep.params[1]").
ParamSpec parse_param(const std::string& arg, const std::string& field, Problems& problems);

enum class Sampler { kSobol, kRandom };
std::string_view to_string(Sampler s);

/// Upper bound on the number of points of one design (a typo such as 1:2:1e9 is refused).
inline constexpr long kMaxPoints = 100'000'000;

struct DesignParams {
  std::vector<ParamSpec> params;
  /// Draws per grid point when any parameter is a distribution (0: none allowed).
  long samples = 0;
  std::uint64_t seed = 1;
  Sampler sampler = Sampler::kSobol;
  Problems validate(std::string_view prefix = "sweep") const;
};

}  // namespace quadcert::analysis::sweep
