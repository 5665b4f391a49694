// The parameter file (YAML) shared by every subcommand: one scenario with its runs.
// See configs/paper_s2.yaml for a commented example of every section.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "analysis/metrics_params.h"
#include "configs/log_section.h"
#include "configs/yaml_reader.h"
#include "controllers/homogeneous_observer.h"
#include "controllers/scenario.h"
#include "proofs_numeric/certify_params.h"

namespace quadcert::config {

using controllers::RunSpec;

/// A parameter file, loaded and validated: the scenario it configures plus its provenance and
/// the settings of each analysis.
struct Config : controllers::Scenario {
  std::string path;     ///< where it was read from
  std::string text;     ///< the file's bytes
  std::string sha256;   ///< hex SHA-256 of `text`
  std::string name;     ///< short scenario name, e.g. "paper_s2"
  std::string title;    ///< one-line description
  analysis::MetricsParams metrics;
  std::optional<controllers::ScalarExampleParams> fig3;  ///< the Fig. 3 scalar comparison
  proofs::CertifyParams certify;  ///< the `certify:` section (defaults when absent)
  LogSection log;                 ///< the `log:` section: how a flight log is identified (docs/log.md)
  /// The flight logs replayed (`kind: log`), resolved paths; "" when the kind is not log.
  std::string reference_log, disturbance_log;
  /// Every default the loader applied, as "field = value" (the schema's default, configs/schema.cc).
  /// What is certified — plant, controller gains, observer gains (when a run uses the FDO),
  /// initial x1/x2, disturbance kind — must be in the file; numerical settings and optional
  /// parts (λ(0), d̂(0), filters) may default and are listed here.
  std::vector<std::string> defaults_applied;
  /// Plausibility warnings (not errors): field, value and the rule of thumb it breaks
  /// (configs/plausibility.h; apps print them with apps::print_warnings).
  Problems warnings;
  YAML::Node worst_case;  ///< raw `worst_case:` section (validated at load; read by read_worst_case)
  YAML::Node margins;     ///< raw `margins:` section (validated at load; read by read_margins)
  YAML::Node motors;      ///< raw `motors:` section (validated at load; read by read_margins)
  YAML::Node roa;         ///< raw `roa:` section (validated at load; read by read_roa, configs/roa_section.h)
  YAML::Node sweep;       ///< raw `sweep:` section (validated at load; read by read_sweep, configs/sweep_section.h)
  YAML::Node tune;        ///< raw `tune:` section (validated at load; read by read_tune, configs/tune_section.h)
  YAML::Node reach;       ///< raw `reach:` section (validated at load; read by read_reach, configs/reach_section.h)
};

/// Parses and validates the whole of `text` — every section, also those a command does not use
/// (certify:, worst_case:, margins:, motors:) — then fills defaults_applied and warnings.
/// Throws InputError carrying every problem found (with lines).
Config parse_config(const std::string& text, const std::string& source);
/// Reads `path` and parses it. Throws InputError when it cannot be read.
Config load_config(const std::string& path);

/// Throws InputError when `cfg` does not configure the attitude loop (a Fig.-3 file) — the
/// theorems and analyses of `command` apply to the attitude loop only.
void require_attitude_loop(const Config& cfg, const std::string& command);

/// Hex SHA-256 of `bytes` (OpenSSL).
std::string sha256_hex(const std::string& bytes);

}  // namespace quadcert::config
