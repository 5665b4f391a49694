#include "studies/sweep.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <algorithm>
#include <set>

#include "analysis/binomial.h"
#include "analysis/margins.h"
#include "analysis/metrics.h"
#include "analysis/worst_case.h"
#include "studies/certify.h"
#include "configs/margins_section.h"
#include "configs/param_path.h"
#include "configs/worst_case_section.h"
#include "proofs_numeric/certify_conditions.h"
#include "common/interruption.h"
#include "reports/formats/csv_number.h"
#include "reports/formats/csv_table.h"
#include "reports/formats/run_json.h"

namespace quadcert::studies {
namespace {

using nlohmann::json;
namespace sw = analysis::sweep;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Column {
  std::string name, unit, description;
  bool boolean = false;        ///< 0/1: a probability is estimated
  bool smaller_is_worse = false;
};

/// The file with the point's values, parsed and validated.
config::Config point_config(const config::Config& cfg, const YAML::Node& root, const std::vector<config::ParamPath>& paths,
                            const std::vector<double>& values, long i) {
  return config::parse_config(config::with_values(root, paths, values), fmt::format("{} (sweep point {})", cfg.path, i));
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string cell(double v) { return std::isfinite(v) ? reports::csv_number(v) : std::string(); }

/// "T2s.Pi[p]": the key of a certificate row in the sweep's column names.
std::string row_key(const proofs::Check& c) { return c.id + "[" + c.channel + "]"; }

/// The rows of the cheap certificate (proofs::certify_conditions) of the base file, in order: the
/// columns every point fills (a point's row set is the same — it depends on the runs, not on
/// the values; a key a point lacks stays empty).
std::vector<std::string> condition_keys(const config::Config& cfg) {
  std::vector<std::string> keys;
  for (const auto& c : proofs::certify_conditions(cfg, cfg.certify).checks) keys.push_back(row_key(c));
  return keys;
}

/// The quantities of one point (in `columns` order); throws on failure.
std::vector<double> evaluate(const config::Config& pc, const SweepOptions& o, const std::vector<std::string>& keys) {
  std::vector<double> out;
  const auto& run = pc.run(o.run.empty() ? std::string(controllers::to_string(pc.runs.front().controller)) : o.run);
  const auto loop = pc.loop_for(run);
  const auto sim = pc.simulation_for(run);
  const std::set<std::string> what(o.what.begin(), o.what.end());
  if (what.count("metrics")) {
    const analysis::MetricsRun mr = analysis::simulate_with_metrics(loop, sim, pc.metrics);
    if (!mr.result.ok) throw NumericalError(mr.result.message, mr.result.t_end, mr.result.variable);
    for (int c = 0; c < 3; ++c) {
      const auto& m = mr.metrics.channel[static_cast<std::size_t>(c)];
      for (double v : {m.settling_time, m.overshoot, m.iae, m.ise, m.peak_u_ratio, m.time_saturated}) out.push_back(v);
    }
  }
  if (what.count("spec")) {
    const config::MarginsConfig mc = config::read_margins(pc);
    const analysis::Evaluation e = analysis::evaluate_spec(loop, sim, mc.params.spec);
    out.push_back(e.pass ? 1.0 : 0.0);
    out.push_back(e.metric);
  }
  if (what.count("certificate")) {
    const proofs::ConditionsResult r = proofs::certify_conditions(pc, pc.certify);
    int failing = 0;
    for (const auto& c : r.checks) failing += c.required && !c.holds;
    out.push_back(r.hold ? 1.0 : 0.0);
    out.push_back(failing);
    for (const std::string& k : keys) {
      const auto it = std::find_if(r.checks.begin(), r.checks.end(), [&](const proofs::Check& c) { return row_key(c) == k; });
      out.push_back(it == r.checks.end() ? kNaN : it->holds ? 1.0 : 0.0);
      out.push_back(it == r.checks.end() ? kNaN : it->margin);
    }
  }
  if (what.count("certificate_all")) {
    const proofs::CertifyResult r = run_certify(pc).result;
    int failing = 0;
    for (const auto& c : r.checks) failing += c.required && !c.holds;
    out.push_back(r.certified ? 1.0 : 0.0);
    out.push_back(failing);
  }
  if (what.count("margins")) {
    config::MarginsConfig mc = config::read_margins(pc);
    mc.params.jobs = 1;
    mc.params.proved.reset();  // the columns are the simulated edges (a proved side costs tens of tubes per point)
    const analysis::MarginsResult r = analysis::compute_margins(loop, sim, mc.params);
    for (const auto& m : r.margins) out.push_back(m.edge.value);
  }
  if (what.count("worst_case")) {
    config::WorstCaseConfig wc = config::read_worst_case(pc);
    wc.params.jobs = 1;
    const analysis::WorstCaseResult r = analysis::worst_case(loop, wc.params);
    out.push_back(r.objective);
  }
  return out;
}

std::vector<Column> columns_of(const config::Config& cfg, const SweepOptions& o) {
  std::vector<Column> cols;
  const std::set<std::string> what(o.what.begin(), o.what.end());
  if (what.count("metrics"))
    for (const char* ch : {"p", "q", "r"}) {
      const std::string c(ch);
      cols.push_back({"settling_time_" + c, "s", "settling time of channel " + c + " (metrics.settle_band)"});
      cols.push_back({"overshoot_" + c, "rad", "overshoot of channel " + c});
      cols.push_back({"iae_" + c, "rad·s", "∫|ε| dt of channel " + c});
      cols.push_back({"ise_" + c, "rad²·s", "∫ε² dt of channel " + c});
      cols.push_back({"peak_u_ratio_" + c, "1", "max |u| / u_max of channel " + c});
      cols.push_back({"time_saturated_" + c, "s", "time with |u| > u_max on channel " + c});
    }
  if (what.count("spec")) {
    cols.push_back({"spec_pass", "0/1", "the margins.spec performance spec holds", true});
    cols.push_back({"spec_metric", "rad", "the spec's metric (largest error after margins.spec.error_after)"});
  }
  if (what.count("certificate")) {
    const proofs::ConditionsResult base = proofs::certify_conditions(cfg, cfg.certify);
    std::string missing;
    for (const auto& id : base.not_evaluated) missing += (missing.empty() ? "" : ", ") + id;
    cols.push_back({"conditions_hold", "0/1",
                    "every required certificate row on the gains alone holds (NOT a certificate: " +
                        (missing.empty() ? std::string("no required row is left out") : "not evaluated: " + missing) +
                        "; --what certificate_all runs them)",
                    true});
    cols.push_back({"conditions_failing", "count", "required rows on the gains alone that fail"});
    for (const auto& c : base.checks) {
      cols.push_back({row_key(c) + ".holds", "0/1", c.id + " (" + std::string(proofs::to_string(c.form)) + ", " + c.ref + ") holds", true});
      cols.push_back({row_key(c) + ".margin", "row's unit", "margin of " + c.id + " (> 0 when it holds)", false, true});
    }
  }
  if (what.count("certificate_all")) {
    cols.push_back({"certified", "0/1", "every required row of the full certificate holds (quadcert certify)", true});
    cols.push_back({"required_failing", "count", "required certificate rows that fail"});
  }
  if (what.count("margins")) {
    const config::MarginsConfig mc = config::read_margins(cfg);
    std::vector<analysis::MarginKind> kinds = mc.params.margins;
    if (kinds.empty())
      for (int k = 0; k < analysis::kMarginKinds; ++k) kinds.push_back(static_cast<analysis::MarginKind>(k));
    for (auto k : kinds)
      cols.push_back({"M." + std::string(analysis::to_string(k)), std::string(analysis::margin_unit(k)),
                      std::string(analysis::margin_description(k)), false, true});
  }
  if (what.count("worst_case")) cols.push_back({"worst_objective", "", "the worst case's objective (worst_case.objective)"});
  return cols;
}

}  // namespace

namespace {

/// The design with what a point needs to build its file: the file's YAML tree and the parsed paths.
struct Resolved {
  sw::Design design;
  YAML::Node root;
  std::vector<config::ParamPath> paths;
  /// Ranges that cross a rule of the file (an end point invalid, the other valid): the points
  /// beyond the rule become rows with status invalid (README), and this says so once.
  std::vector<std::string> notes;
};

Resolved resolve(const config::Config& cfg, const SweepOptions& o) {
  Problems ps = o.validate();
  config::require_attitude_loop(cfg, "sweep");
  if (!o.run.empty()) (void)cfg.run(o.run);
  const YAML::Node root = YAML::Load(cfg.text);
  sw::DesignParams dp;
  dp.samples = o.samples;
  dp.seed = o.seed;
  dp.sampler = o.sampler;
  std::vector<config::ParamPath> paths;
  std::vector<char> parsed;  ///< the parameter's own text and path have no problem
  for (const std::string& arg : o.params) {
    const std::size_t before = ps.size();
    sw::ParamSpec s = sw::parse_param(arg, "--param", ps);
    if (s.path.empty()) continue;
    const config::ParamPath path = config::parse_param_path(s.path, "--param " + s.path, ps);
    const auto values = config::numeric_values(root, path, ps);
    if (values) s.resolve_nominal((*values)[0]);
    if (values && values->size() > 1 && s.kind == sw::SpecKind::kRel)
      for (double v : *values)
        if (v != (*values)[0])
          ps.push_back({"--param " + s.path, s.spec,
                        "rel() of a list whose entries differ needs one entry: name it, e.g. " + s.path + "[0]"});
    paths.push_back(path);
    dp.params.push_back(s);
    parsed.push_back(ps.size() == before);
  }
  for (const auto& p : dp.validate("sweep")) ps.push_back(p);
  // Every grid's end points (and distribution bounds where they exist) parsed as complete files:
  // a range wholly outside a rule (both ends invalid) is refused now, not run as thousands of
  // invalid rows; a range that crosses a rule (one end valid) runs, its points past the rule are
  // rows with status invalid (e.g. C1[0]=-1:5:4 runs rather than refusing the whole sweep), and a note says so.
  std::vector<std::string> notes;
  for (std::size_t i = 0; i < dp.params.size(); ++i) {
    const sw::ParamSpec& s = dp.params[i];
    if (!parsed[i]) continue;
    std::vector<double> ends;
    if (s.is_grid()) ends = {*std::min_element(s.values.begin(), s.values.end()), *std::max_element(s.values.begin(), s.values.end())};
    if (s.kind == sw::SpecKind::kUniform || s.kind == sw::SpecKind::kRel) ends = {s.lo, s.hi};
    Problems at_ends;
    std::size_t bad_ends = 0;
    for (double v : ends) {
      std::vector<config::ParamPath> one = {paths[i]};
      try {
        (void)config::parse_config(config::with_values(root, one, {v}), cfg.path);
      } catch (const InputError& e) {
        ++bad_ends;
        for (const auto& p : e.problems())
          at_ends.push_back({"--param " + s.path, s.spec, fmt::format("at {} = {}: {} {}", s.path, v, p.field, p.rule)});
      }
    }
    if (bad_ends == ends.size()) {
      ps.insert(ps.end(), at_ends.begin(), at_ends.end());
    } else {
      for (const Problem& p : at_ends)
        notes.push_back(fmt::format("{} crosses a rule of the file ({}): its points past it are rows with status "
                                    "invalid",
                                    s.path, p.rule));
    }
  }
  throw_if_any(ps);
  return {sw::Design(dp), root, paths, notes};
}

}  // namespace

analysis::sweep::Design sweep_design(const config::Config& cfg, const SweepOptions& o) { return resolve(cfg, o).design; }

SweepResult run_sweep(const config::Config& cfg, const SweepOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const Resolved rs = resolve(cfg, o);
  const sw::Design& design = rs.design;
  const YAML::Node& root = rs.root;
  const std::vector<config::ParamPath>& paths = rs.paths;
  const std::vector<Column> cols = columns_of(cfg, o);
  const std::vector<std::string> cert_keys =
      std::find(o.what.begin(), o.what.end(), "certificate") != o.what.end() ? condition_keys(cfg) : std::vector<std::string>{};

  // The key of the checkpoint: what determines every row.
  std::string key_text = cfg.text;
  for (const auto& a : o.params) key_text += "\n" + a;
  key_text += fmt::format("\n{} {} {}", o.samples, o.seed, to_string(o.sampler));
  for (const auto& w : o.what) key_text += " " + w;
  key_text += " " + o.run + fmt::format(" {}", o.time_limit);
  sw::RunnerParams rp = o.runner;
  rp.key = config::sha256_hex(key_text).substr(0, 16);

  const sw::PointFn fn = [&](long i) {
    const std::vector<double> v = design.point(i);
    std::string status = "ok", message;
    std::vector<double> q(cols.size(), kNaN);
    try {
      const config::Config pc = point_config(cfg, root, paths, v, i);
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.time_limit);
      std::optional<InterruptionScope> limit;
      if (o.time_limit > 0) limit.emplace([deadline] { return std::chrono::steady_clock::now() > deadline; });
      q = evaluate(pc, o, cert_keys);
    } catch (const Interrupted&) {
      status = "timeout";
      message = fmt::format("over the per-point time limit of {} s", o.time_limit);
      q.assign(cols.size(), kNaN);
    } catch (const InputError& e) {
      status = "invalid";
      message = e.problems().empty() ? e.what() : e.problems().front().str();
      q.assign(cols.size(), kNaN);
    } catch (const std::exception& e) {
      status = "failed";
      message = e.what();
      q.assign(cols.size(), kNaN);
    }
    std::string row = std::to_string(i);
    for (double x : v) row += "," + cell(x);
    row += "," + status + "," + csv_cell(one_line(message));
    for (double x : q) row += "," + cell(x);
    return row;
  };
  SweepResult res;
  res.run = sw::run_points(design.size(), fn, rp);
  res.root = res.run.root;
  if (!res.root) return res;

  std::string csv = "index";
  for (const auto& s : design.params().params) csv += "," + csv_cell(s.path);
  csv += ",status,message";
  for (const auto& c : cols) csv += "," + c.name;
  csv += "\n";
  for (const auto& row : res.run.rows) csv += row + "\n";
  res.csv = std::move(csv);

  // Statistics from the CSV as written (what the file says is what is counted), read back by the
  // report's own reader.
  const std::size_t np = design.params().params.size();
  const reports::CsvTable table = reports::CsvTable::parse(
      res.csv, "sweep.csv", {.allow_infinite = true, .text_columns = {"status", "message"}, .empty_is_nan = true, .quoted = true});
  const std::vector<std::string>& statuses = table.text_column("status");
  std::map<std::string, long> counts = {{"ok", 0}, {"failed", 0}, {"timeout", 0}, {"invalid", 0}};
  for (const auto& st : statuses) ++counts[st];
  const long trials = design.size() - counts["invalid"];
  std::vector<long> successes(cols.size(), 0);
  std::vector<long> worst_index(cols.size(), -1);
  std::vector<double> worst_value(cols.size(), kNaN);
  for (std::size_t c = 0; c < cols.size(); ++c) {
    const std::vector<double>& col = table.column(cols[c].name);
    for (long i = 0; i < design.size(); ++i) {
      const double v = col[static_cast<std::size_t>(i)];
      if (std::isnan(v)) continue;
      if (cols[c].boolean && statuses[static_cast<std::size_t>(i)] == "ok" && v == 1.0) ++successes[c];
      if (std::isnan(worst_value[c]) || (cols[c].smaller_is_worse ? v < worst_value[c] : v > worst_value[c])) {
        worst_value[c] = v;
        worst_index[c] = i;
      }
    }
  }
  json params = json::array();
  for (const auto& s : design.params().params) {
    json p = {{"path", s.path}, {"spec", s.spec}, {"kind", std::string(sw::to_string(s.kind))}, {"nominal", s.nominal},
              {"lo", nullptr}, {"hi", nullptr}, {"mu", nullptr}, {"sigma", nullptr}};
    if (s.is_grid()) p["values"] = s.values;
    if (s.kind != sw::SpecKind::kNormal && s.kind != sw::SpecKind::kList) p["lo"] = s.lo, p["hi"] = s.hi;
    if (s.kind == sw::SpecKind::kNormal) p["mu"] = s.mu, p["sigma"] = s.sigma;
    params.push_back(p);
  }
  json columns = json::array(), probabilities = json::array(), worst = json::array();
  for (std::size_t c = 0; c < cols.size(); ++c) {
    columns.push_back({{"name", cols[c].name}, {"unit", cols[c].unit}, {"description", cols[c].description}});
    if (cols[c].boolean && trials > 0) {
      const analysis::BinomialInterval b = analysis::clopper_pearson(successes[c], trials, 0.95);
      probabilities.push_back({{"name", cols[c].name}, {"description", cols[c].description}, {"successes", successes[c]},
                               {"trials", trials}, {"p", b.p}, {"ci95", {b.lo, b.hi}}, {"method", "Clopper-Pearson"}});
    }
    if (!cols[c].boolean && worst_index[c] >= 0) {
      json at = json::object();
      const auto v = design.point(worst_index[c]);
      for (std::size_t k = 0; k < np; ++k) at[design.params().params[k].path] = v[k];
      worst.push_back({{"quantity", cols[c].name}, {"index", worst_index[c]}, {"value", worst_value[c]}, {"params", at}});
    }
  }
  std::vector<std::string> what = o.what;
  res.json = {{"command", "quadcert sweep"},
              {"version", reports::version()},
              {"config", {{"path", cfg.path}, {"name", cfg.name}, {"sha256", cfg.sha256}}},
              {"run", o.run.empty() ? std::string(controllers::to_string(cfg.runs.front().controller)) : o.run},
              {"what", what},
              {"design",
               {{"kind", design.kind()},
                {"points", design.size()},
                {"samples", o.samples},
                {"seed", o.seed},
                {"sampler", std::string(sw::to_string(o.sampler))},
                {"params", params}}},
              {"columns", columns},
              {"counts", counts},
              {"probabilities", probabilities},
              {"worst", worst},
              {"time_limit", o.time_limit},
              {"ranks", res.run.ranks},
              {"jobs", res.run.ranks > 1 ? 1 : o.runner.jobs},
              {"chunks", res.run.chunks},
              {"resumed_chunks", res.run.resumed_chunks},
              {"computed_points", res.run.computed_points},
              {"wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()},
              {"evidence", "simulated"},
              {"notes", rs.notes}};
  return res;
}

}  // namespace quadcert::studies
