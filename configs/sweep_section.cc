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

namespace {

std::string show_list(const std::vector<std::string>& v) {
  std::string t;
  for (const auto& x : v) t += (t.empty() ? "" : ", ") + x;
  return "[" + t + "]";
}

// A key read with YamlMap::get into the (nested) member `ref(p)`; `ref` is a generic lambda
// returning a reference, so it serves the reader and, on a const P, the printer.
template <class Ref>
Field<SweepSettings> nested_field(Ref ref, KeyDoc doc) {
  Field<SweepSettings> f = documented_field<SweepSettings>(std::move(doc));
  const std::string key = f.doc.key;
  f.read = [key, ref](YamlMap& m, SweepSettings& p) { return m.get(key, ref(p)); };
  f.show = [ref](const SweepSettings& p) { return show_value(ref(p)); };
  return f;
}

}  // namespace

const std::vector<Field<SweepSettings>>& sweep_fields() {
  using P = SweepSettings;
  // built once: the fields with their own readers, then the table
  static const std::vector<Field<P>> f = [] {
    Field<P> params = documented_field<P>(
        {"params", "", "", "none (give --param)", "list of PATH=SPEC: PATH a numeric parameter of the file, SPEC lo:hi:n, lo:hi:n:log, a,b,c, uniform(lo,hi), normal(mu,sigma) or rel(±x%)",
         "the swept parameters (flag --param, which replaces the list)"});
    params.read = [](YamlMap& m, P& p) { return m.get("params", p.params); };
    params.show = [](const P& p) { return show_list(p.params); };
    const Field<P> seed = seed_field<P>({"seed", "1", "", "", "whole number ≥ 0", "seed of the draws (flag --seed)"}, [](auto& p) -> auto& { return p.seed; });
    Field<P> sampler = documented_field<P>(
        {"sampler", "", "", "", "sobol | random", "scrambled Sobol or pseudo-random draws (flag --sampler)"});
    sampler.read = [](YamlMap& m, P& p) {
      std::string s = p.sampler == analysis::sweep::Sampler::kRandom ? "random" : "sobol";
      if (!m.get_choice("sampler", s, {"sobol", "random"})) return false;
      p.sampler = s == "random" ? analysis::sweep::Sampler::kRandom : analysis::sweep::Sampler::kSobol;
      return true;
    };
    sampler.show = [](const P& p) { return std::string(p.sampler == analysis::sweep::Sampler::kRandom ? "random" : "sobol"); };
    // a given list replaces the default (an unreadable one leaves it empty)
    Field<P> what = documented_field<P>({"what", "", "", "", "list of metrics, spec, certificate, certificate_all, margins, worst_case",
                                         "the quantities of every point (flag --what)"});
    what.read = [](YamlMap& m, P& p) {
      if (!m.has("what")) return false;
      p.what.clear();
      return m.get("what", p.what);
    };
    what.show = [](const P& p) { return show_list(p.what); };
    Field<P> run = documented_field<P>(
        {"run", "", "", "the first run", "ndi | facm | fdoacm | ccfntsm (a run of the file)", "the run evaluated (flag --run)"});
    run.read = [](YamlMap& m, P& p) { return m.get_choice("run", p.run, {"ndi", "facm", "fdoacm", "ccfntsm"}); };
    run.show = [](const P& p) { return p.run; };
    return std::vector<Field<P>>{
        params,
        member_field(&P::samples, {"samples", "1", "", "", "whole number ≥ 0; ≥ 1 when a SPEC is a distribution", "draws per grid point (flag --samples)"}),
        seed,
        sampler,
        what,
        run,
        nested_field([](auto& p) -> auto& { return p.runner.chunk_size; },
                     {"chunk", "1", "", "", "whole number ≥ 0", "points per chunk, the unit of scheduling and checkpointing (0: automatic; flag --chunk)"}),
        member_field(&P::time_limit, {"time_limit", "s", "", "", "≥ 0", "per-point wall-time limit; a point over it is a timeout row (0: none; flag --time-limit)"}),
        nested_field([](auto& p) -> auto& { return p.runner.jobs; },
                     {"jobs", "1", "", "", "whole number in [1, 256]", "local worker processes (flag --jobs; under mpirun one per rank)"}),
    };
  }();
  return f;
}

void add_sweep_schema(std::vector<SectionDoc>& s) {
  s.push_back({"sweep", "settings of `quadcert sweep` (studies/sweep.h): a parameter sweep or Monte Carlo of the file; the flags override them",
               "optional (numerical settings)", key_docs(sweep_fields()), {}});
}

SweepSettings read_sweep(const Config& cfg) {
  SweepSettings out;
  YamlReader reader(cfg.text, cfg.path);
  {
    YamlMap m(reader, cfg.sweep, "sweep");
    if (m.present()) {
      read_fields(sweep_fields(), m, out);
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
