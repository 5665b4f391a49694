// The parameter file (YAML) shared by every subcommand: one scenario with its runs.
// See configs/paper_s2.yaml for a commented example of every section.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "analysis/metrics.h"
#include "apps/yaml_reader.h"
#include "controllers/homogeneous_observer.h"
#include "controllers/simulation.h"

namespace quadcert::config {

/// One closed loop the scenario runs: a controller and what it uses as d̂.
struct RunSpec {
  controllers::ControllerKind controller = controllers::ControllerKind::kFdoacm;
  controllers::DisturbanceEstimate dhat = controllers::DisturbanceEstimate::kObserver;
  std::string label;  ///< shown in reports, e.g. "FACM (no observer)"
  /// This run's integrator when it differs from simulation.integrator (the CCFNTSM observer's
  /// sign() chatters, which an error-controlled method resolves only with vanishing steps).
  std::optional<model::IntegratorParams> integrator;
};

struct Config {
  std::string path;     ///< where it was read from
  std::string text;     ///< the file's bytes
  std::string sha256;   ///< hex SHA-256 of `text`
  std::string name;     ///< short scenario name, e.g. "paper_s2"
  std::string title;    ///< one-line description
  controllers::ClosedLoopParams loop;  ///< every constant (controller/dhat: those of runs[0])
  controllers::SimulationParams simulation;
  analysis::MetricsParams metrics;
  std::vector<RunSpec> runs;           ///< at least one
  std::optional<controllers::ScalarExampleParams> fig3;  ///< the Fig. 3 scalar comparison
  YAML::Node certify;     ///< raw `certify:` section (parsed by the certify command)
  YAML::Node worst_case;  ///< raw `worst_case:` section (parsed by the worst-case command)
  YAML::Node roa;         ///< raw `roa:` section (parsed by the roa command, apps/roa_config.h)

  /// The closed loop of one run.
  controllers::ClosedLoopParams loop_for(const RunSpec& r) const;
  /// The simulation settings of one run (its integrator override applied).
  controllers::SimulationParams simulation_for(const RunSpec& r) const;
  /// The run whose controller is `name` ("" : the first). Throws InputError naming the choices.
  const RunSpec& run(const std::string& name) const;
};

/// Parses and validates `text`. Throws InputError carrying every problem found (with lines).
Config parse_config(const std::string& text, const std::string& source);
/// Reads `path` and parses it. Throws InputError when it cannot be read.
Config load_config(const std::string& path);

/// Hex SHA-256 of `bytes` (OpenSSL).
std::string sha256_hex(const std::string& bytes);

}  // namespace quadcert::config
