#include "configs/sweep_section.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "configs/yaml_reader.h"
#include "common/validate.h"

namespace quadcert::config {

const std::vector<std::string>& sweep_quantities() {
  static const std::vector<std::string> q = {"metrics", "spec", "certificate", "certificate_all", "margins", "worst_case"};
  return q;
}

Problems SweepSettings::validate() const {
  Problems ps;
  if (params.empty()) ps.push_back({"--param", "", "name at least one parameter: --param PATH=SPEC (or sweep.params)"});
  if (what.empty()) ps.push_back({"--what", "", "must list at least one of metrics, spec, certificate, certificate_all, margins, worst_case"});
  for (const auto& w : what)
    if (std::find(sweep_quantities().begin(), sweep_quantities().end(), w) == sweep_quantities().end())
      ps.push_back({"--what", w, "must be one of metrics, spec, certificate, certificate_all, margins, worst_case"});
  if (!(time_limit >= 0) || !std::isfinite(time_limit))
    ps.push_back({"--time-limit", fmt::format("{}", time_limit), "must be >= 0 s (0: none)"});
  for (const auto& p : runner.validate()) ps.push_back(p);
  return ps;
}

SweepSettings read_sweep(const Config& cfg) {
  SweepSettings out;
  YamlReader reader(cfg.text, cfg.path);
  {
    YamlMap m(reader, cfg.sweep, "sweep");
    if (m.present()) {
      m.get("params", out.params);
      m.get("samples", out.samples);
      long seed = 1;
      if (m.get("seed", seed)) {
        if (seed < 0) reader.add({"sweep.seed", std::to_string(seed), "must be >= 0"});
        out.seed = static_cast<std::uint64_t>(std::max(seed, 0L));
      }
      std::string sampler = "sobol";
      if (m.get_choice("sampler", sampler, {"sobol", "random"}))
        out.sampler = sampler == "random" ? analysis::sweep::Sampler::kRandom : analysis::sweep::Sampler::kSobol;
      if (m.has("what")) {
        out.what.clear();
        m.get("what", out.what);
      }
      m.get_choice("run", out.run, {"ndi", "facm", "fdoacm", "ccfntsm"});
      m.get("chunk", out.runner.chunk_size);
      m.get("time_limit", out.time_limit);
      m.get("jobs", out.runner.jobs);
    }
    m.finish();
  }
  Problems ps = reader.problems();
  // value rules, named as the section's keys
  for (std::size_t i = 0; i < out.params.size(); ++i)
    (void)analysis::sweep::parse_param(out.params[i], index_field("sweep.params", static_cast<int>(i)), ps);
  for (const auto& w : out.what)
    if (std::find(sweep_quantities().begin(), sweep_quantities().end(), w) == sweep_quantities().end())
      ps.push_back({"sweep.what", w, "must be one of metrics, spec, certificate, certificate_all, margins, worst_case"});
  if (out.samples < 0) ps.push_back({"sweep.samples", std::to_string(out.samples), "must be >= 0"});
  if (!(out.time_limit >= 0)) ps.push_back({"sweep.time_limit", format_value(out.time_limit), "must be >= 0 s (0: none)"});
  if (out.runner.chunk_size < 0) ps.push_back({"sweep.chunk", std::to_string(out.runner.chunk_size), "must be >= 0 (0: automatic)"});
  if (out.runner.jobs < 1 || out.runner.jobs > 256) ps.push_back({"sweep.jobs", std::to_string(out.runner.jobs), "must be in [1, 256]"});
  reader.locate(ps);
  throw_if_any(ps);
  return out;
}

}  // namespace quadcert::config
