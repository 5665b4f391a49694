#include "studies/tune.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "analysis/margins.h"
#include "analysis/metrics.h"
#include "analysis/tune_problem.h"
#include "analysis/tune_solver.h"
#include "configs/margins_section.h"
#include "configs/param_path.h"
#include "model/disturbance.h"
#include "proofs_numeric/certify.h"
#include "proofs_numeric/certify_conditions.h"
#include "reports/formats/build_info.h"
#include "studies/tune_simulated.h"

namespace quadcert::studies {
namespace {

using analysis::TuneConstraint;
using analysis::TuneObjective;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string g6(double v) { return fmt::format("{:.6g}", v); }

/// What Stage 2 measures on one candidate file.
struct Measured {
  bool parsed = false, simulated = false, certified = false, spec_ok = true;
  std::string error;  ///< the parse / simulation error
  double ise = kNaN, peak_u = kNaN, spec_metric = kNaN;
  std::vector<proofs::Check> checks;
  std::vector<controllers::Record> records;
};

double total_ise(const analysis::RunMetrics& m) {
  double s = 0;
  for (const auto& c : m.channel) s += c.ise;
  return s;
}
double peak_ratio(const analysis::RunMetrics& m) {
  double s = 0;
  for (const auto& c : m.channel) s = std::max(s, c.peak_u_ratio);
  return s;
}

/// Simulates the file's first run (full-rate metrics) and, when `certify` is set, certifies it.
Measured measure(const config::Config& pc, bool with_spec, bool certify) {
  Measured m;
  m.parsed = true;
  const controllers::RunSpec& run = pc.runs.front();
  const auto loop = pc.loop_for(run);
  const auto sim = pc.simulation_for(run);
  const analysis::MetricsRun mr = analysis::simulate_with_metrics(loop, sim, pc.metrics);
  if (!mr.result.ok) {
    m.error = "the simulation stopped: " + mr.result.message;
    return m;
  }
  m.simulated = true;
  m.ise = total_ise(mr.metrics);
  m.peak_u = peak_ratio(mr.metrics);
  m.records = mr.result.records;
  if (with_spec) {
    const config::MarginsConfig mc = config::read_margins(pc);
    const analysis::Evaluation e = analysis::evaluate_spec(loop, sim, mc.params.spec);
    m.spec_ok = e.pass;
    m.spec_metric = e.metric;
  }
  if (certify) {
    const proofs::CertifyResult r = proofs::certify(pc, pc.certify);
    m.checks = r.checks;
    m.certified = r.certified;
  }
  return m;
}

reports::TuneTrajectory trajectory_of(const std::vector<controllers::Record>& recs) {
  reports::TuneTrajectory t;
  for (const auto& r : recs) {
    t.t.push_back(r.t);
    for (int j = 0; j < 3; ++j) {
      t.error[static_cast<std::size_t>(j)].push_back(r.x1[j] - r.x1d[j]);
      t.u[static_cast<std::size_t>(j)].push_back(r.u[j]);
    }
  }
  return t;
}

/// The acceptance tests of Stage 2 on one measured candidate: (name, normalised margin) of each
/// failing one (empty: accepted). Margins >= 0 hold; they are normalised (divided by the limit or
/// by max(1, |value|)) so that "closest to holding" can compare them.
std::vector<std::pair<std::string, double>> failures(const Measured& m, const analysis::TuneParams& p,
                                                     double ise_file) {
  std::vector<std::pair<std::string, double>> f;
  if (!m.parsed) return {{"file: " + m.error, -1.0}};
  if (!m.simulated) return {{m.error, -1.0}};
  const double peak_limit = 1.0 - p.u_margin;
  if (m.peak_u > peak_limit) f.emplace_back(fmt::format("peak |u|/u_max = {} > {}", g6(m.peak_u), g6(peak_limit)),
                                            (peak_limit - m.peak_u) / peak_limit);
  const double ise_limit = p.max_ise_ratio * ise_file;
  if (!(m.ise <= ise_limit))
    f.emplace_back(fmt::format("ISE = {} > {}·{} = {} rad²·s", g6(m.ise), g6(p.max_ise_ratio), g6(ise_file), g6(ise_limit)),
                   (ise_limit - m.ise) / ise_limit);
  if (!m.spec_ok) f.emplace_back(fmt::format("margins.spec fails (metric {})", g6(m.spec_metric)), -1.0);
  for (const proofs::Check& c : m.checks) {
    if (!c.required || c.holds) continue;
    const double scale = std::max(1.0, std::isfinite(c.value) ? std::abs(c.value) : 1.0);
    const double margin = !std::isfinite(c.margin) ? -1.0 : c.margin / scale;
    f.emplace_back(fmt::format("{}[{}] fails (margin {})", c.id, c.channel, g6(c.margin)), margin);
  }
  return f;
}

/// The tuned file: a header saying what was tuned, then the original tree with the new values.
std::string tuned_text(const config::Config& cfg, const YAML::Node& root, const std::vector<config::ParamPath>& paths,
                       const analysis::TuneParams& p, const std::vector<double>& before, const std::vector<double>& after) {
  std::string h = fmt::format("# Tuned by `quadcert tune` (quadcert {}) from {} (sha256 {}).\n", reports::tool_version(), cfg.path,
                              cfg.sha256);
  h += fmt::format("# Objective: {}; accepted when certified (policy of certify:), peak |u| <= {}·u_max and ISE <= {}x the file's.\n",
                   analysis::to_string(p.objective), g6(1.0 - p.u_margin), g6(p.max_ise_ratio));
  h += "# Gains changed (file -> tuned):\n";
  for (std::size_t i = 0; i < paths.size(); ++i)
    h += fmt::format("#   {}: {} -> {}\n", paths[i].text, g6(before[i]), g6(after[i]));
  h += "# Every other key is the original's; tune.json beside this file has each constraint before and after.\n";
  return h + config::with_values(root, paths, after) + "\n";
}

/// The free gains' paths in the file's tree; a path that is not in the file is an InputError.
std::vector<config::ParamPath> resolve_free_paths(const YAML::Node& root, const analysis::TuneParams& params) {
  std::vector<config::ParamPath> paths;
  Problems pr;
  for (const auto& v : params.free) {
    paths.push_back(config::parse_param_path(v.path, "tune.free", pr));
    if (pr.empty()) (void)config::numeric_values(root, paths.back(), pr);
  }
  if (!pr.empty()) throw InputError(pr);
  return paths;
}

/// The "before" numbers and trajectory of the result: the file's own measurement.
void record_before(const config::Config& cfg, const Measured& before, TuneResult& out) {
  analysis::TuneResult& r = out.result;
  r.certificate_before = before.checks;
  r.ise_before = before.ise;
  r.peak_u_before = before.peak_u;
  out.trajectories.before = trajectory_of(before.records);
  out.trajectories.run = cfg.runs.front().label;
  for (int j = 0; j < 3; ++j) out.trajectories.u_max[static_cast<std::size_t>(j)] = cfg.loop.plant.u_max[j];
}

/// Stage 1's inputs: the gains and observer of the runs certify checks the theorems on.
analysis::tune::SmoothInputs stage1_inputs(const config::Config& cfg, const analysis::TuneParams& params) {
  const proofs::CertifiedRuns runs = proofs::select_certified_runs(cfg, cfg.certify);
  const controllers::RunSpec& run1 = runs.t1 >= 0 ? cfg.runs[static_cast<std::size_t>(runs.t1)] : runs.synth1;
  const controllers::RunSpec& run2 = runs.t2 >= 0 ? cfg.runs[static_cast<std::size_t>(runs.t2)] : runs.synth2;
  analysis::tune::SmoothInputs in;
  in.gains = cfg.loop_for(run1).gains;
  in.fdo = cfg.loop_for(run2).fdo;
  in.vartheta = model::Disturbance(cfg.loop.disturbance)
                    .rate_bound(cfg.simulation.t0, cfg.simulation.t0 + cfg.simulation.horizon);
  in.a = proofs::a_norm(cfg.certify.theta_max);
  in.with_z = run1.dhat != controllers::DisturbanceEstimate::kKnown;
  in.variables = params.free;
  in.objective = params.objective == TuneObjective::kIse ? TuneObjective::kMargin : params.objective;
  in.margin = params.margin;
  in.p11_min = cfg.certify.p11_min;
  in.p11_max_factor = cfg.certify.p11_max_factor;
  return in;
}

/// The file's own point: its gains with the certificate's constants at their best for them (the
/// same problem with every gain fixed), so "before" is the certificate's margin, not that of
/// the printed constants (with which the paper's T1s.h1 fails).
std::vector<double> file_own_point(const analysis::tune::CertificateProblem& cp, const analysis::tune::SmoothInputs& in,
                                   const analysis::TuneParams& params) {
  std::vector<double> y_before = cp.file_point();
  {
    analysis::tune::SmoothInputs fixed = in;
    for (auto& v : fixed.variables) v.lo = v.hi = v.file_value;
    const analysis::tune::CertificateProblem cpf(fixed);
    const auto sf = analysis::tune::solve_smooth(cpf.problem(), cpf.file_point(), {params.max_iter, 1e-8});
    y_before = sf.y;
  }
  return y_before;
}

/// Stage 1's solves: Ipopt from every start (each a row of r.starts), then random search on the
/// same number of evaluations.
std::vector<analysis::tune::SmoothSolution> solve_stage1(const analysis::tune::CertificateProblem& cp,
                                                        const std::vector<double>& y_before,
                                                        const analysis::TuneParams& params, analysis::TuneResult& r) {
  const auto& sp = cp.problem();
  const auto starts = analysis::tune::tune_starts(sp, y_before, params.starts, params.seed);
  const auto sols = analysis::tune::solve_multistart(sp, starts, {params.max_iter, 1e-8}, params.jobs);
  int evaluations = 0;
  for (std::size_t i = 0; i < sols.size(); ++i) {
    const auto& s = sols[i];
    evaluations += s.evaluations;
    r.starts.push_back({static_cast<int>(i), s.status, s.iterations, s.evaluations,
                        s.feasible ? cp.objective_at(s.y) : kNaN, s.feasible});
  }
  const auto rs = analysis::tune::random_search(sp, evaluations, params.seed + 1);
  r.random_search_evaluations = rs.evaluations;
  r.random_search_best = rs.feasible ? cp.objective_at(rs.y) : kNaN;
  return sols;
}

/// Candidates in order of the objective (Ipopt's f; ties by start), near-duplicates dropped.
std::vector<std::vector<double>> select_candidates(const std::vector<analysis::tune::SmoothSolution>& sols,
                                                   const analysis::tune::CertificateProblem& cp,
                                                   const analysis::TuneParams& params) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < sols.size(); ++i)
    if (sols[i].feasible) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return sols[a].f < sols[b].f; });
  std::vector<std::vector<double>> candidates;
  for (std::size_t i : order) {
    // the same gains (to 0.1 %) are one candidate, whatever the certificate's constants
    const std::vector<double> gi = cp.gains_of(sols[i].y);
    const bool dup = std::any_of(candidates.begin(), candidates.end(), [&](const std::vector<double>& c) {
      const std::vector<double> gc = cp.gains_of(c);
      double d = 0;
      for (std::size_t k = 0; k < gc.size(); ++k) d = std::max(d, std::abs(std::log(gc[k] / gi[k])));
      return d < 1e-3;
    });
    if (!dup) candidates.push_back(sols[i].y);
    if (static_cast<int>(candidates.size()) >= params.candidates) break;
  }
  return candidates;
}

/// Stage 2: what its trials need of the earlier steps, and what they found (the accepted trial,
/// or the failing test closest to holding).
struct Stage2 {
  const config::Config& cfg;
  const YAML::Node& root;
  const std::vector<config::ParamPath>& paths;
  const analysis::TuneParams& params;
  const analysis::tune::CertificateProblem& cp;
  const std::vector<double>& y_before;
  const std::vector<std::vector<double>>& candidates;
  std::vector<std::vector<double>>& cand_gains;
  SimulatedSearchInputs& si;
  const Measured& before;
  const bool with_spec;
  analysis::TuneResult& r;
  const int offset;  ///< 1 when cand_gains starts with the Nelder–Mead candidate of "ise", else 0

  double best_closeness = -std::numeric_limits<double>::infinity();
  std::string closest{};
  Measured accepted{};
  std::string accepted_text{};
  std::vector<double> accepted_gains{};
  int accepted_candidate = -2;  // −2: none; −1: the file's gains
  double accepted_t = 0;

  std::vector<double> between(const std::vector<double>& y, double tau) const {
    std::vector<double> o(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) o[i] = y_before[i] + tau * (y[i] - y_before[i]);
    return o;
  }
  std::vector<double> gains_at_t(std::size_t c, double t) const {
    std::vector<double> g(cand_gains[c].size());
    for (std::size_t i = 0; i < g.size(); ++i)
      g[i] = std::clamp(std::exp(std::log(r.gains_before[i]) + t * (std::log(cand_gains[c][i]) - std::log(r.gains_before[i]))),
                        params.free[i].lo, params.free[i].hi);  // the rounding of exp(ln) stays inside the bounds
    return g;
  }
  // Stage 1's point of a trial's gains: the pulled-back Stage-1 solution, the file's point, or for
  // a Nelder–Mead candidate its gains with the certificate constants that search used.
  std::vector<double> stage1_point(int c, double t, const std::vector<double>& g) const {
    if (c < 0) return y_before;
    if (c >= offset && c - offset < static_cast<int>(candidates.size()))
      return between(candidates[static_cast<std::size_t>(c - offset)], t);
    std::vector<double> y = si.y_constants;
    std::size_t slot = 0;
    for (std::size_t v = 0; v < params.free.size(); ++v)
      if (analysis::tune::gain_slot(params.free[v].path)) y[slot++] = std::log(g[v]);
    return y;
  }
  bool trial(int c, double t, const std::vector<double>& g);
  void try_candidates();
  void search_when_none_passed();
};

// One trial: true when every acceptance test passes (then `accepted*` hold it).
bool Stage2::trial(int c, double t, const std::vector<double>& g) {
  const std::string text = tuned_text(cfg, root, paths, params, r.gains_before, g);
  // the stated margin μ on every smooth row, at this trial's Stage-1 point
  std::vector<std::pair<std::string, double>> smooth_f;
  for (const auto& [name, margin] : cp.margins_at(stage1_point(c, t, g)))
    if (!(margin >= params.margin - analysis::tune::kFeasibilityTol))
      smooth_f.emplace_back(fmt::format("{} relative margin {} < μ = {}", name, g6(margin), g6(params.margin)),
                            (margin - params.margin) / std::max(params.margin, 1e-3));
  Measured m;
  try {
    const config::Config pc = config::parse_config(text, cfg.path + " (tuned)");
    // the cheap tests first (a simulation), the certificate only for a candidate that passes them
    m = measure(pc, with_spec, false);
    if (smooth_f.empty() && failures(m, params, r.ise_before).empty()) m = c < 0 ? before : measure(pc, with_spec, true);
  } catch (const InputError& e) {
    m.parsed = false;
    m.error = e.what();
  } catch (const NumericalError& e) {
    m.parsed = true;
    m.error = e.what();
  }
  auto f = failures(m, params, r.ise_before);
  f.insert(f.end(), smooth_f.begin(), smooth_f.end());
  analysis::TuneTrial meta{c, t, f.empty(), f.empty() ? "" : f.front().first};
  r.trials.push_back(meta);
  if (f.empty()) {
    accepted = std::move(m);
    accepted_text = text;
    accepted_gains = g;
    accepted_candidate = c;
    accepted_t = t;
    return true;
  }
  double worst = 0;
  for (const auto& [name, margin] : f) worst = std::min(worst, margin);
  if (worst > best_closeness) {
    best_closeness = worst;
    // the failing test of this trial that is closest to holding
    const auto it = std::max_element(f.begin(), f.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
    closest = c < 0 ? fmt::format("{} (normalised margin {}; {} test(s) failing on the file's own gains)", it->first,
                                  g6(it->second), f.size())
                    : fmt::format("{} (normalised margin {}; {} test(s) failing at file + {}·(candidate {} − file))",
                                  it->first, g6(it->second), f.size(), g6(t), c);
  }
  return false;
}

// Each candidate pulled back towards the file's gains (t halved), then bisected between the first
// accepted t and the rejected 2t `refine` times; the file's gains themselves come last.
void Stage2::try_candidates() {
  for (std::size_t c = 0; c < cand_gains.size() && accepted_candidate == -2; ++c) {
    double t = 1.0;
    for (int b = 0; b <= params.backtracks; ++b, t *= 0.5) {
      if (!trial(static_cast<int>(c), t, gains_at_t(c, t))) continue;
      double lo = t, hi = 2 * t;  // accepted, rejected
      for (int k = 0; k < params.refine && b > 0; ++k) {
        const double mid = 0.5 * (lo + hi);
        (trial(static_cast<int>(c), mid, gains_at_t(c, mid)) ? lo : hi) = mid;  // a rejected trial keeps `accepted`
      }
      break;
    }
  }
  if (accepted_candidate == -2) trial(-1, 0.0, r.gains_before);
}

void Stage2::search_when_none_passed() {
  if (accepted_candidate == -2) {
    // Nothing passed, the file's gains included: search for gains that pass the simulated tests
    // (derivative-free, from the file's gains, with the file's certificate constants), and
    // re-certify the best point found.
    si.y_constants = y_before;
    const SimulatedSearch ss = simulated_search(si, params, r.gains_before, SimulatedGoal::kFeasibility);
    r.starts.push_back({static_cast<int>(r.starts.size()), "nelder_mead_feasibility", 0, ss.evaluations,
                        ss.violation, ss.violation == 0});
    cand_gains.push_back(ss.gains);
    if (ss.violation == 0) trial(static_cast<int>(cand_gains.size()) - 1, 1.0, ss.gains);
    else if (std::isfinite(ss.violation))
      closest += fmt::format("; the derivative-free search for gains that pass the simulated tests ended at violation {} "
                             "after {} simulations in {} evaluations",
                             g6(ss.violation), ss.simulations, ss.evaluations);
    else
      closest += fmt::format("; the derivative-free search found no gains whose smooth rows hold with μ = {} "
                             "({} evaluations)", g6(params.margin), ss.evaluations);
  }
}

/// The smooth rows (Stage 1's model) before and after, as constraints of the result.
void add_smooth_constraints(const analysis::tune::CertificateProblem& cp, const std::vector<double>& y_before,
                            const std::vector<double>& y_after, bool tuned, const analysis::TuneParams& params,
                            analysis::TuneResult& r) {
  const auto mb = cp.margins_at(y_before), ma = cp.margins_at(y_after);
  for (std::size_t i = 0; i < mb.size(); ++i) {
    const std::string& n = mb[i].first;
    const auto b = n.find('['), e = n.find(']');
    TuneConstraint tc;
    tc.id = n.substr(0, b);
    tc.channel = n.substr(b + 1, e - b - 1);
    tc.entry = e + 1 < n.size() ? n.substr(e + 2) : "";
    tc.before = mb[i].second - params.margin;
    tc.after = tuned ? ma[i].second - params.margin : kNaN;
    tc.smooth = true;
    tc.evidence = proofs::CheckEvidence::kComputed;
    tc.holds_before = tc.before >= 0;
    tc.holds_after = tc.after >= 0;
    r.constraints.push_back(tc);
  }
}

/// The result of an accepted trial: the tuned gains, file, numbers and trajectory.
void record_tuned(const Stage2& s, const std::vector<double>& y_after, TuneResult& out) {
  analysis::TuneResult& r = out.result;
  const analysis::TuneParams& params = s.params;
  r.status = analysis::TuneResult::Status::kTuned;
  r.gains_after = s.accepted_gains;
  r.certificate_after = s.accepted.checks;
  r.ise_after = s.accepted.ise;
  r.peak_u_after = s.accepted.peak_u;
  r.tuned_yaml = s.accepted_text;
  r.objective_after = params.objective == TuneObjective::kIse ? s.accepted.ise : s.cp.objective_at(y_after);
  out.trajectories.after = trajectory_of(s.accepted.records);
  r.message = s.accepted_candidate < 0
                  ? "no candidate moved the gains and passed; the file's own gains are returned (they certify)"
                  : fmt::format("tuned: candidate {} at {} of the way from the file's gains; certified under the "
                                "policy ({} trial(s))",
                                s.accepted_candidate, g6(s.accepted_t), r.trials.size());
}

/// The result when nothing was accepted: the closest failure, and what the file's own gains fail.
void record_not_certifiable(const Stage2& s, analysis::TuneResult& r) {
  const analysis::TuneParams& params = s.params;
  const std::string& closest = s.closest;
  r.status = analysis::TuneResult::Status::kNotCertifiable;
  r.closest = closest;
  r.objective_after = kNaN;
  std::string file_fails;
  for (const proofs::Check& c : r.certificate_before)
    if (c.required && !c.holds)
      file_fails += fmt::format("{}{}[{}]", file_fails.empty() ? "" : ", ", c.id, c.channel);
  // the file's own gains: what of tune's acceptance they fail (so that "the file's own gains
  // certify" does not read as a contradiction when their simulation saturates past tune's peak limit)
  std::string file_tests;
  for (const auto& [what, margin] : failures(s.before, params, r.ise_before))
    file_tests += (file_tests.empty() ? "" : ", ") + what;
  r.message = "no certifiable gains found within the bounds; closest: " + closest +
              (file_fails.empty() ? "; the file's own gains certify (the theorems' rows; quadcert certify adds the G, M "
                                    "and R rows)" +
                                        (file_tests.empty() ? std::string()
                                                            : ", but fail tune's acceptance tests: " + file_tests +
                                                                  " (docs/tune.md: accepted = certified AND the "
                                                                  "simulated tests)")
                                  : "; the file's own certificate fails " + file_fails);
}

/// Appends to the message the free variables no closed-form row depends on (only Nelder–Mead moves them).
void note_not_in_stage1(const analysis::tune::CertificateProblem& cp, analysis::TuneResult& r) {
  if (!cp.not_in_stage1().empty()) {
    std::string names;
    for (const auto& n : cp.not_in_stage1()) names += (names.empty() ? "" : ", ") + n;
    r.message += "; Ipopt's stage does not move " + names +
                 " (no closed-form row depends on them): only the derivative-free search does";
  }
}

/// Stage 2's tests before and after, as constraints of the result: peak |u|, ISE, then the
/// certificate's required rows.
void add_stage2_constraints(const analysis::TuneParams& params, bool tuned, analysis::TuneResult& r) {
  const double peak_limit = 1.0 - params.u_margin, ise_limit = params.max_ise_ratio * r.ise_before;
  r.constraints.push_back({"peak_u", "all", "", peak_limit - r.peak_u_before,
                           tuned ? peak_limit - r.peak_u_after : kNaN, false, proofs::CheckEvidence::kSimulated,
                           r.peak_u_before <= peak_limit, tuned && r.peak_u_after <= peak_limit});
  r.constraints.push_back({"ise", "all", "", ise_limit - r.ise_before, tuned ? ise_limit - r.ise_after : kNaN,
                           false, proofs::CheckEvidence::kSimulated, true, tuned && r.ise_after <= ise_limit});
  for (const proofs::Check& c : r.certificate_before) {
    if (!c.required) continue;
    double after = kNaN;
    bool holds_after = false;
    for (const proofs::Check& a : r.certificate_after)
      if (a.id == c.id && a.channel == c.channel && a.form == c.form) {
        after = a.margin;
        holds_after = a.holds;
      }
    r.constraints.push_back({c.id, c.channel, "", c.margin, after, false, c.evidence, c.holds, holds_after});
  }
}

}  // namespace

TuneResult run_tune(const config::Config& cfg, const analysis::TuneParams& params) {
  const auto wall0 = std::chrono::steady_clock::now();
  TuneResult out;
  analysis::TuneResult& r = out.result;
  r.objective = params.objective;
  r.variables = params.free;
  r.source_file = cfg.path;

  // TuneParams::validate leaves an empty list to the section reader (which refuses `free: []`);
  // a library caller gets the same rule here.
  if (params.free.empty()) throw InputError("tune.free", "[]", "must name at least one gain");
  if (Problems ps = params.validate("tune"); !ps.empty()) throw InputError(ps);
  const YAML::Node root = YAML::Load(cfg.text);
  std::vector<config::ParamPath> paths = resolve_free_paths(root, params);
  for (const auto& v : params.free) r.gains_before.push_back(v.file_value);
  const bool with_spec = cfg.margins && cfg.margins.IsMap() && cfg.margins["spec"];

  // Before: the file as `certify` and `simulate` see it.
  const Measured before = measure(cfg, with_spec, true);
  if (!before.simulated) throw NumericalError("tune: the file's own run fails: " + before.error);
  record_before(cfg, before, out);

  // Stage 1: the smooth problem on the runs certify checks the theorems on.
  analysis::tune::SmoothInputs in = stage1_inputs(cfg, params);
  const analysis::tune::CertificateProblem cp(in);
  std::vector<double> y_before = file_own_point(cp, in, params);
  const auto sols = solve_stage1(cp, y_before, params, r);
  std::vector<std::vector<double>> candidates = select_candidates(sols, cp, params);

  // The gains of each candidate: Stage 1's, or for "ise" a Nelder–Mead descent of the simulated
  // ISE from them (log gains of every free variable; the smooth rows, with the candidate's
  // certificate constants, as an exact penalty).
  std::vector<std::vector<double>> cand_gains;
  for (const auto& y : candidates) cand_gains.push_back(cp.gains_of(y));
  SimulatedSearchInputs si{&cfg, root, paths, &cp, candidates.empty() ? y_before : candidates.front(), r.ise_before};
  if (params.objective == TuneObjective::kIse && !candidates.empty()) {
    const SimulatedSearch ss = simulated_search(si, params, cand_gains.front(), SimulatedGoal::kIse);
    r.starts.push_back({static_cast<int>(r.starts.size()), "nelder_mead_ise", 0, ss.evaluations,
                        std::isfinite(ss.violation) ? ss.cost * r.ise_before : kNaN, ss.violation == 0});
    cand_gains.insert(cand_gains.begin(), ss.gains);
  }

  // Stage 2: re-certify, pulling each candidate back towards the file's gains (t halved), then
  // bisecting between the first accepted t and the rejected 2t `refine` times; the file's gains
  // themselves come last.
  const int offset = params.objective == TuneObjective::kIse && !candidates.empty() ? 1 : 0;
  Stage2 s{cfg, root, paths, params, cp, y_before, candidates, cand_gains, si, before, with_spec, r, offset};
  s.try_candidates();
  s.search_when_none_passed();

  // Constraints before/after: the smooth rows (Stage 1's model), then Stage 2's tests.
  const bool tuned = s.accepted_candidate != -2;
  const std::vector<double> y_after = tuned ? s.stage1_point(s.accepted_candidate, s.accepted_t, s.accepted_gains) : y_before;
  add_smooth_constraints(cp, y_before, y_after, tuned, params, r);
  r.objective_before = params.objective == TuneObjective::kIse ? r.ise_before : cp.objective_at(y_before);
  if (tuned)
    record_tuned(s, y_after, out);
  else
    record_not_certifiable(s, r);
  note_not_in_stage1(cp, r);
  add_stage2_constraints(params, tuned, r);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

}  // namespace quadcert::studies

