// A downstream project using the installed headers and libraries only:
//  1. one short Scenario-2 FDOACM simulation through quadcert::quadcert_controllers;
//  2. the certificate of the installed configs/paper_s2.yaml through the library alone
//     (config::load_config + studies::run_certify: the theorems' rows and the reachable tube's
//     R.* rows of its reach: section), compared field by field with the certificate.json
//     that the installed `quadcert certify` writes for the same file and settings: the library and
//     the command are one code path, so every number must be identical (JSON doubles round-trip).
#include <quadcert/controllers/simulation.h>  // the installed path …
#include "controllers/simulation.h"           // … and the include-root form both resolve
#include "configs/config.h"
#include "studies/certify.h"
#include "proofs_numeric/certify.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

namespace {

// The JSON writer stores NaN and infinities as null.
bool same_number(const nlohmann::json& j, double v) {
  if (j.is_null()) return !std::isfinite(v);
  return j.is_number() && j.get<double>() == v;
}

}  // namespace

int main() {
  namespace fs = std::filesystem;
  quadcert::controllers::ClosedLoopParams p;
  p.disturbance.kind = quadcert::model::DisturbanceKind::kTable1;
  quadcert::controllers::SimulationParams s;
  s.horizon = 1.0;
  s.output_dt = 0.0;
  const auto res = quadcert::controllers::simulate(p, s);
  std::printf("ok=%d rhs_evals=%ld\n", res.ok ? 1 : 0, res.stats.rhs_evals);
  if (!res.ok) return 1;

  const fs::path prefix = QUADCERT_PREFIX;
  const fs::path config = prefix / "share/quadcert/configs/paper_s2.yaml";
  const auto cfg = quadcert::config::load_config(config.string());
  quadcert::proofs::CertifyOptions opts;
  opts.samples = 2000;
  const auto lib = quadcert::studies::run_certify(cfg, opts).result;

  const fs::path out = fs::temp_directory_path() / ("quadcert_consumer_" + std::to_string(::getpid()));
  const std::string cmd = (prefix / "bin/quadcert").string() + " certify " + config.string() +
                          " --samples 2000 --out " + out.string() + " >/dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(out / "certificate.json");
  if (!in) {
    std::printf("the CLI wrote no certificate.json (exit status %d)\n", rc);
    return 1;
  }
  const nlohmann::json cli = nlohmann::json::parse(in);
  fs::remove_all(out);
  int mismatches = 0;
  if (cli.at("certified").get<bool>() != lib.certified) ++mismatches;
  const auto& rows = cli.at("checks");
  if (rows.size() != lib.checks.size()) {
    std::printf("row count: CLI %zu, library %zu\n", rows.size(), lib.checks.size());
    return 1;
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& a = rows[i];
    const auto& b = lib.checks[i];
    const bool same = a.at("id") == b.id && a.at("channel") == b.channel && a.at("form").get<std::string>() == quadcert::proofs::to_string(b.form) &&
                      same_number(a.at("value"), b.value) && same_number(a.at("margin"), b.margin) &&
                      a.at("holds").get<bool>() == b.holds && a.at("required").get<bool>() == b.required;
    if (!same) {
      ++mismatches;
      std::printf("row %zu differs: CLI %s[%s] vs library %s[%s]\n", i, a.at("id").get<std::string>().c_str(),
                  a.at("channel").get<std::string>().c_str(), b.id.c_str(), b.channel.c_str());
    }
  }
  std::printf("certificate: %zu rows, certified=%d, %d mismatches between library and CLI\n", rows.size(),
              lib.certified ? 1 : 0, mismatches);
  return mismatches == 0 ? 0 : 1;
}
