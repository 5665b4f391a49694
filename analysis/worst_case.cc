#include "analysis/worst_case.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "analysis/class_samples.h"
#include "common/wire.h"
#include "model/disturbance.h"
#include "common/validate.h"

namespace quadcert::analysis {
namespace {

using detail::Clock;
using detail::seconds_since;

template <typename... A>
std::string fmt_reason(const char* f, A... a) {
  char buf[320];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

// A better value in the search's sense (strict: ties keep the earlier, lower-index one).
bool better(double a, double b, double sense) { return sense * a > sense * b; }

}  // namespace

std::string random_search_verdict(double objective, double random_best, double sense) {
  if (!std::isfinite(objective) || !std::isfinite(random_best) || random_best == 0) return "";
  const double rel = sense * (objective - random_best) / std::abs(random_best);
  if (std::abs(rel) < kRandomSearchTie) return "tie";
  return rel > 0 ? "win" : "loss";
}

std::vector<std::string> authority_warnings(const DisturbanceClassParams& cls, const Vec3d& J, const Vec3d& u_max) {
  std::vector<std::string> out;
  for (int j = 0; j < 3; ++j) {
    const double need = J[j] * cls.bound[j];
    if (need >= u_max[j]) {
      char line[320];
      std::snprintf(line, sizeof line,
                    "axis %s: J*D = %.4g kg m^2 x %.4g rad/s^2 = %.4g N m >= u_max = %.4g N m: the class exceeds the "
                    "airframe's torque authority (S.authority fails); the worst case is then bounded only by saturation",
                    kChannel[j], J[j], cls.bound[j], need, u_max[j]);
      out.emplace_back(line);
    }
  }
  return out;
}

Problems WorstCaseParams::validate(std::string_view prefix) const {
  Problems out = disturbance_class.validate(join_field(prefix, "class"));
  const Problems more = objective.validate(prefix);
  out.insert(out.end(), more.begin(), more.end());
  check_range(out, join_field(prefix, "t0"), t0, 0.0, 1e6);
  check_range(out, join_field(prefix, "horizon"), horizon, 1e-3, 1e4);
  check_range(out, join_field(prefix, "dt"), dt, 1e-6, 1.0);
  if (screen < 0 || screen > 1000000) out.push_back({join_field(prefix, "screen"), std::to_string(screen), "must be in [0, 1000000]"});
  if (global_evals < 0 || global_evals > 100000)
    out.push_back({join_field(prefix, "global_evals"), std::to_string(global_evals), "must be in [0, 100000]"});
  if (starts < 1 || starts > 10000) out.push_back({join_field(prefix, "starts"), std::to_string(starts), "must be in [1, 10000]"});
  if (jobs < 1 || jobs > 1024) out.push_back({join_field(prefix, "jobs"), std::to_string(jobs), "must be in [1, 1024]"});
  if (max_iter < 0 || max_iter > 100000) out.push_back({join_field(prefix, "max_iter"), std::to_string(max_iter), "must be in [0, 100000]"});
  check_range(out, join_field(prefix, "tol"), tol, 1e-14, 1.0);
  if (random_samples < -1) out.push_back({join_field(prefix, "random_samples"), std::to_string(random_samples), "must be >= -1"});
  check_range(out, join_field(prefix, "confirm_rtol"), confirm_rtol, 0.0, 1.0);
  check_range(out, join_field(prefix, "confirm_atol"), confirm_atol, 0.0, 1e6);
  const Problems ip = resim.validate(join_field(prefix, "resim"));
  out.insert(out.end(), ip.begin(), ip.end());
  if (resim.kind != model::IntegratorKind::kDopri5)
    out.push_back({join_field(prefix, "resim.kind"), std::string(model::to_string(resim.kind)),
                   "the confirmation run must use the error-controlled dopri5"});
  if (std::isfinite(horizon) && std::isfinite(dt) && dt > 0 && horizon / dt > 1e7)
    out.push_back({join_field(prefix, "dt"), format_value(dt), "horizon / dt must stay below 1e7 grid steps"});
  if (!std::isnan(threshold) && !std::isfinite(threshold))
    out.push_back({join_field(prefix, "threshold"), format_value(threshold), "must be a finite number (or absent)"});
  if (!(inertia_rel >= 0.0 && inertia_rel <= 0.9))
    out.push_back({join_field(prefix, "inertia.rel"), format_value(inertia_rel),
                   "must be in [0, 0.9] (the plant's inertia J_j(1 ± rel) stays positive; 0 = nominal plant)"});
  if (!(attitude_box >= 0.0 && attitude_box <= 1.0))
    out.push_back({join_field(prefix, "initial_attitude.box"), format_value(attitude_box),
                   "must be in [0, 1] rad (x1(t0) in the file's x1(t0) +- box; 0 = the file's)"});
  if (objective.after >= t0 + horizon)
    out.push_back({join_field(prefix, "after"), format_value(objective.after), "must lie before the end of the horizon"});
  const Problems opts = validate_ipopt_options(ipopt_options, prefix);
  out.insert(out.end(), opts.begin(), opts.end());
  return out;
}

double objective_of_records(const ObjectiveParams& obj, const Vec3d& u_max, const std::vector<controllers::Record>& records) {
  std::vector<double> t;
  std::vector<Vec3d> r;
  t.reserve(records.size());
  r.reserve(records.size());
  for (const auto& rec : records) {
    t.push_back(rec.t);
    switch (obj.kind) {
      case ObjectiveKind::kPeakError:
      case ObjectiveKind::kIse: r.push_back(rec.x1 - rec.x1d); break;
      case ObjectiveKind::kPeakObserverError: r.push_back(rec.d - rec.dhat_obs); break;
      case ObjectiveKind::kTimeSaturated:
      case ObjectiveKind::kMinSaturationMargin: r.push_back(rec.u); break;
    }
  }
  return aggregate(obj, u_max, t, r, false).exact;
}

namespace {

// The stages of worst_case() share these read-only inputs.
struct Search {
  const controllers::ClosedLoopParams& loop;
  const WorstCaseParams& p;  // with the resolved class
  const DisturbanceClass& cls;
  double sense;              // +1 maximise, −1 minimise (objective_sense)
  std::string unit;          // the objective's unit, for the progress lines
  const ProgressFn& progress;
  void say(const std::string& s) const {
    if (progress) progress(s);
  }
};

// The class searched: the file's own disturbance where no key is given (class_from_file), with
// the search's inertia interval and attitude box; validated.
WorstCaseParams resolve_class(const controllers::ClosedLoopParams& loop, const WorstCaseParams& given,
                              WorstCaseResult& res) {
  WorstCaseParams p = given;
  const ResolvedClass rc = p.class_from_file
                               ? class_from_file(loop.disturbance, p.t0, p.horizon, p.disturbance_class, p.class_given)
                               : class_as_given(p.disturbance_class);
  p.disturbance_class = rc.params;
  p.disturbance_class.inertia_rel = p.inertia_rel;
  p.disturbance_class.attitude_box = p.attitude_box;
  throw_if_any(p.disturbance_class.validate("worst_case.class"));
  res.disturbance_class = p.disturbance_class;
  res.class_source = rc.source;
  return p;
}

// The class against the file's own disturbance, the authority warnings and the joint search
// dimensions, stated before the search.
void describe_class(const Search& w, WorstCaseResult& res) {
  const WorstCaseParams& p = w.p;
  const controllers::ClosedLoopParams& loop = w.loop;
  const model::Disturbance file_d(loop.disturbance);
  res.file_bound = file_d.magnitude_bound(p.t0, p.t0 + p.horizon);
  res.file_rate = file_d.rate_bound(p.t0, p.t0 + p.horizon);
  res.file_jumps = static_cast<int>(file_d.jumps(p.t0, p.t0 + p.horizon).size());
  char line[400];
  std::snprintf(line, sizeof line,
                "worst-case: class |d| <= (%.4g, %.4g, %.4g) rad/s^2, |d'| <= (%.4g, %.4g, %.4g) rad/s^3, %d steps%s; "
                "the file's own disturbance: |d| <= (%.4g, %.4g, %.4g), |d'| <= (%.4g, %.4g, %.4g)%s",
                p.disturbance_class.bound[0], p.disturbance_class.bound[1], p.disturbance_class.bound[2],
                p.disturbance_class.rate[0], p.disturbance_class.rate[1], p.disturbance_class.rate[2], p.disturbance_class.steps,
                res.breaks_assumption1 ? " (breaks Assumption 1)" : "", res.file_bound[0], res.file_bound[1], res.file_bound[2],
                res.file_rate[0], res.file_rate[1], res.file_rate[2],
                res.file_jumps > 0 ? (", " + std::to_string(res.file_jumps) + " step(s): breaks Assumption 1").c_str() : "");
  w.say(line);
  const ClassSources& src = res.class_source;
  w.say("worst-case: class from: D " + src.D + "; rate " + src.rate + "; steps " + src.steps + "; step_height " + src.step_height +
      "; step_times " + src.step_times + "; knots " + src.knots);
  res.warnings = authority_warnings(p.disturbance_class, loop.plant.J, loop.plant.u_max);
  for (int j = 0; j < 3; ++j)
    if (res.file_bound[j] > p.disturbance_class.bound[j] * (1 + 1e-12) || res.file_rate[j] > p.disturbance_class.rate[j] * (1 + 1e-12)) {
      res.warnings.push_back(std::string("axis ") + kChannel[j] +
                             ": the file's own disturbance is not a member of the class searched (its bound or rate is larger)");
    }
  for (const auto& warning : res.warnings) w.say("worst-case: WARNING: " + warning);
  if (w.cls.has_attitude())
    w.say(fmt_reason("worst-case: joint search over the initial attitude x1(t0) in (%.4g, %.4g, %.4g) +- %.4g rad", loop.initial.x1[0],
                   loop.initial.x1[1], loop.initial.x1[2], p.attitude_box));
  if (w.cls.has_inertia()) {
    const Vec3d& J = loop.plant.J;
    w.say(fmt_reason("worst-case: joint search over the plant's inertia J_p in J(1 +- %.4g) = [%.4g, %.4g] x [%.4g, %.4g] x [%.4g, %.4g] "
                   "kg m^2 (the controller and observer keep J)",
                   p.inertia_rel, J[0] * (1 - p.inertia_rel), J[0] * (1 + p.inertia_rel), J[1] * (1 - p.inertia_rel),
                   J[1] * (1 + p.inertia_rel), J[2] * (1 - p.inertia_rel), J[2] * (1 + p.inertia_rel)));
  }
}

// Screen index i < n_rand: random class sample i (bang-bang / random walk); i ≥ n_rand:
// structured member i − n_rand (analysis/class_samples.h); −1: the global stage's best member.
struct ScreenPlan {
  const DisturbanceClass& cls;
  std::uint64_t seed;
  int n_rand = 0, n_struct = 0;
  GlobalStageResult global;
  Eigen::VectorXd point(long i) const {
    if (i < 0) return global.z;
    return i < n_rand ? class_sample(cls, seed, kStartStream, static_cast<std::uint64_t>(i))
                      : structured_member(cls, static_cast<int>(i - n_rand)).z;
  }
  std::string family(long i) const {
    if (i < 0) return "global_stage";
    return i < n_rand ? class_sample_kind(static_cast<std::uint64_t>(i)) : structured_family(static_cast<int>(i - n_rand));
  }
};

// What the screen hands on: the start points (best first) and the best member per family.
struct ScreenOutcome {
  std::vector<FamilyBest> families;
  std::vector<long> start_samples;
  std::string first_failure;  // when no sample simulated: the first failure
};

// The cheap global stage (Nelder–Mead over trapezoid waves) from the sign pattern of the best
// structured member `best_struct`; its best member becomes one more start.
void global_stage_start(const Search& w, long best_struct, ScreenPlan& plan, ScreenOutcome& out, WorstCaseResult& res) {
  GlobalStageParams gp;
  gp.max_evals = w.p.global_evals;
  gp.pattern = structured_pattern(static_cast<int>(best_struct - plan.n_rand));
  Rk4Adjoint local(w.loop, w.cls, w.p.objective);
  plan.global = global_stage(
      [&](const Eigen::VectorXd& z) {
        const auto ev = local.evaluate(z, false);
        return ev.ok ? ev.exact : std::nan("");
      },
      w.cls, w.sense, gp);
  const GlobalStageResult& global = plan.global;
  res.global_simulations = global.evaluations;
  FamilyBest& gf = out.families.emplace_back(FamilyBest{"global_stage"});
  gf.members = global.evaluations;
  gf.best = global.best;
  if (global.z.size() == w.cls.size()) out.start_samples.push_back(-1);
  char gl[240];
  std::snprintf(gl, sizeof gl,
                "worst-case: global stage (Nelder-Mead over trapezoid waves, sign pattern %d): best %.6g %s at "
                "amplitude %.3g D, hold %.3g rise times, phase %.3f, %ld simulations",
                gp.pattern, global.best, w.unit.c_str(), global.x[0], global.x[1], global.x[2], global.evaluations);
  w.say(gl);
}

// Screening: every class sample simulated once (in `jobs` processes); the best `starts` become
// the start points, then the global stage adds its own.
ScreenOutcome screen(const Search& w, ScreenPlan& plan, WorstCaseResult& res) {
  const WorstCaseParams& p = w.p;
  const controllers::ClosedLoopParams& loop = w.loop;
  const DisturbanceClass& cls = w.cls;
  const double sense = w.sense;
  const int n_rand = plan.n_rand, n_struct = plan.n_struct;
  ScreenOutcome out;
  std::vector<FamilyBest>& screen_families = out.families;
  for (const char* f : {"bang_bang", "random_walk", "ramp", "triangle", "trapezoid", "sine"}) screen_families.push_back({f});
  auto family_slot = [&](const std::string& f) -> FamilyBest& {
    for (auto& fb : screen_families)
      if (fb.family == f) return fb;
    return screen_families.front();  // unreachable: every family is listed above
  };
  if (p.screen <= 0) {
    for (int s = 0; s < p.starts; ++s) out.start_samples.push_back(s);
    return out;
  }
  const int n = n_rand + n_struct;
  const int chunks = std::max(1, std::min(n, 4 * p.jobs));
  auto screen_task = [&](int c) {
    wire::Writer wr;
    Rk4Adjoint local(loop, cls, p.objective);
    const auto [a, b] = chunk_bounds(n, chunks, c);
    for (long i = a; i < b; ++i) {
      const auto ev = local.evaluate(plan.point(i), false);
      wr.l(i); wr.l(ev.ok ? 1 : 0); wr.d(ev.exact); wr.s(ev.ok ? std::string() : ev.message);
    }
    return wr.buf;
  };
  std::vector<std::pair<double, long>> ranked;  // (−sense·E, index): ascending = best first
  std::string screen_failure;
  for (const std::string& blob : process_map(chunks, p.jobs, screen_task)) {
    wire::Reader rd{blob};
    while (rd.pos < blob.size()) {
      const long i = rd.l();
      const bool ok = rd.l() != 0;
      const double e = rd.d();
      const std::string why = rd.s();
      if (!(ok && std::isfinite(e)) && screen_failure.empty())
        screen_failure = "sample " + std::to_string(i) + ": " + (why.empty() ? "non-finite objective" : why);
      ++res.screen_simulations;
      FamilyBest& fb = family_slot(plan.family(i));
      ++fb.members;
      if (ok && std::isfinite(e)) {
        ranked.emplace_back(-sense * e, i);
        if (fb.best_sample < 0 || better(e, fb.best, sense)) {
          fb.best = e;
          fb.best_sample = i;
        }
      }
    }
  }
  std::sort(ranked.begin(), ranked.end());
  for (std::size_t k = 0; k < ranked.size() && static_cast<int>(k) < p.starts; ++k) out.start_samples.push_back(ranked[k].second);
  if (ranked.empty()) out.first_failure = screen_failure;
  char line[160];
  std::snprintf(line, sizeof line, "worst-case: screened %ld class samples (%d structured), best %.6g %s", res.screen_simulations,
                n_struct, ranked.empty() ? std::nan("") : -sense * ranked.front().first, w.unit.c_str());
  std::string per_family;
  for (const auto& fb : screen_families)
    if (fb.members > 0) {
      char f[96];
      std::snprintf(f, sizeof f, "%s%s %.6g (%ld)", per_family.empty() ? "" : ", ", fb.family.c_str(), fb.best, fb.members);
      per_family += f;
    }
  w.say(std::string(line) + "; per family: " + per_family);
  long best_struct = -1;
  for (const auto& [v, i] : ranked)
    if (i >= n_rand) {
      best_struct = i;
      break;
    }
  if (p.global_evals > 0 && best_struct >= 0) global_stage_start(w, best_struct, plan, out, res);
  return out;
}

// The local searches (Ipopt or SLP), one per start point, in `jobs` processes.
void run_starts(const Search& w, Rk4Adjoint& adj, const ScreenPlan& plan, const std::vector<long>& start_samples,
                WorstCaseResult& res) {
  const WorstCaseParams& p = w.p;
  const int n_starts = static_cast<int>(start_samples.size());
  auto start_task = [&](int s) {
    const long sample = start_samples[static_cast<std::size_t>(s)];
    // 1 % inside the class: an interior-point method starting on its bounds (bang-bang samples
    // sit on |d| = D and |ḋ| = ϑ) spends its first iterations being pushed off them
    const Eigen::VectorXd z0 = 0.99 * plan.point(sample);
    StartResult r = p.method == WorstCaseParams::Method::kSlp
                        ? run_slp_start(adj, z0, p.max_iter, p.tol, s, plan.family(sample),
                                        p.ipopt_options)
                        : run_ipopt_start(adj, z0, p.max_iter, p.tol, s, plan.family(sample),
                                          p.ipopt_options);
    r.sample = sample;
    char line[512];
    std::snprintf(line, sizeof line,
                  "worst-case: start %d (%s sample %ld): %s %.6g -> %.6g %s, %d iterations, %ld simulations, %ld gradients, %.1f s",
                  s, r.kind.c_str(), sample, std::string(to_string(p.objective.kind)).c_str(), r.start_exact, r.exact,
                  w.unit.c_str(), r.iterations, r.simulations, r.gradients, r.wall_s);
    w.say(std::string(line) + "; " + r.status + ": " + r.status_message);
    return encode_start(r);
  };
  for (const std::string& blob : process_map(n_starts, p.jobs, start_task)) res.starts.push_back(decode_start(blob));
}

// The totals over the starts and the winner (false: no start gave a usable result; the message
// says why).
bool pick_winner(const Search& w, const std::string& first_screen_failure, WorstCaseResult& res) {
  const double sense = w.sense;
  res.simulations = res.screen_simulations + res.global_simulations;
  for (const StartResult& s : res.starts) {
    res.simulations += s.simulations;
    res.gradients += s.gradients;
    res.iterations_total += s.iterations;
    res.sim_seconds += s.sim_seconds;
    res.grad_seconds += s.grad_seconds;
    if (s.ok && (res.winner < 0 || better(s.exact, res.starts[static_cast<std::size_t>(res.winner)].exact, sense)))
      res.winner = s.index;
    if (s.ok && s.succeeded) res.any_succeeded = true;
  }
  if (res.winner < 0) {
    res.ok = false;
    res.message = res.starts.empty() ? "no start point: every screened class sample failed to simulate (first: " +
                                           first_screen_failure + ")"
                                     : "no start produced a usable result (a feasible point with a finite objective):";
    for (const StartResult& s : res.starts)
      res.message += " [start " + std::to_string(s.index) + ": " + s.status + ": " + s.status_message + "]";
    return false;
  }
  return true;
}

// The winner's point, with its worst plant inertia and initial attitude when searched jointly.
void record_winner(const Search& w, WorstCaseResult& res) {
  const DisturbanceClass& cls = w.cls;
  const WorstCaseParams& p = w.p;
  const StartResult& win = res.starts[static_cast<std::size_t>(res.winner)];
  res.ok = true;
  res.z = win.z;
  res.objective = win.exact;
  res.objective_smooth = win.smooth;
  res.start_objective = win.start_exact;
  res.ipopt_status = win.status;
  res.ipopt_status_message = win.status_message;
  res.iterations = win.iterations;
  res.progress = win.progress;
  res.worst_inertia_factor = cls.inertia_factor(res.z);
  res.worst_inertia = w.loop.plant.J.cwiseProduct(res.worst_inertia_factor);
  res.worst_initial_attitude = w.loop.initial.x1 + cls.attitude_offset(res.z);
  if (cls.has_attitude()) {
    for (int j = 0; j < 3; ++j) res.attitude_at_bound[static_cast<std::size_t>(j)] = std::abs(res.z[cls.attitude_index(j)]) >= 1 - 1e-9;
    w.say(fmt_reason("worst-case: worst initial attitude x1(t0) = (%.6g, %.6g, %.6g) rad (the file's +- %.4g)", res.worst_initial_attitude[0],
                   res.worst_initial_attitude[1], res.worst_initial_attitude[2], p.attitude_box));
  }
  if (cls.has_inertia()) {
    for (int j = 0; j < 3; ++j) res.inertia_at_bound[static_cast<std::size_t>(j)] = std::abs(res.z[cls.inertia_index(j)]) >= 1 - 1e-9;
    w.say(fmt_reason("worst-case: worst plant inertia J_p = (%.6g, %.6g, %.6g) kg m^2 = J x (%.6g, %.6g, %.6g)%s",
                   res.worst_inertia[0], res.worst_inertia[1], res.worst_inertia[2], res.worst_inertia_factor[0],
                   res.worst_inertia_factor[1], res.worst_inertia_factor[2],
                   res.inertia_at_bound[0] && res.inertia_at_bound[1] && res.inertia_at_bound[2] ? " (every axis on a bound)" : ""));
  }
}

// Confirmation with the error-controlled integrator on the same grid (`h`): the winner
// re-simulated; confirmed when the two agree and some start succeeded.
void confirm(const Search& w, double h, WorstCaseResult& res) {
  const WorstCaseParams& p = w.p;
  const DisturbanceClass& cls = w.cls;
  const controllers::ClosedLoopParams& loop = w.loop;
  controllers::ClosedLoopParams l = loop;
  l.disturbance = cls.to_params(res.z);
  if (cls.has_inertia()) l.perturbation.inertia_factor = cls.inertia_factor(res.z);  // the winner's plant
  if (cls.has_attitude()) l.initial.x1 = res.worst_initial_attitude;                   // and initial attitude
  controllers::SimulationParams sp;
  sp.t0 = p.t0;
  sp.horizon = p.horizon;
  sp.output_dt = h;
  sp.integrator = p.resim;
  res.resim = controllers::simulate(l, sp);
  std::string why;
  if (!res.resim.ok) {
    res.resim_agrees = false;
    res.message = "re-simulation failed: " + res.resim.message;
    why = "the dopri5 re-simulation of the worst case failed (" + res.resim.message + ")";
  } else {
    res.objective_true = objective_of_records(p.objective, loop.plant.u_max, res.resim.records);
    const double diff = std::abs(res.objective_true - res.objective);
    const double allowed = p.confirm_rtol * std::abs(res.objective) + p.confirm_atol;
    res.resim_agrees = diff <= allowed;
    char line[320];
    std::snprintf(line, sizeof line, "re-simulated with dopri5: %.9g vs RK4 %.9g (|diff| %.2e, allowed %.2e = confirm_rtol %.3g x |E| + confirm_atol %.3g) — %s",
                  res.objective_true, res.objective, diff, allowed, p.confirm_rtol, p.confirm_atol,
                  res.resim_agrees ? "agrees" : "DISAGREES");
    res.message = line;
    if (!res.resim_agrees)
      why = fmt_reason("the dopri5 re-simulation (%.9g) disagrees with the optimiser's value (%.9g) by %.2e > %.2e", res.objective_true,
                       res.objective, diff, allowed);
  }
  if (!res.any_succeeded) {
    std::string st;
    for (const StartResult& s : res.starts) st += (st.empty() ? "" : ", ") + s.status;
    why += std::string(why.empty() ? "" : "; and ") + "no start succeeded (" + st +
           "): the worst case is the best point reached, not a local optimum, and may lie far below the true worst case";
  }
  res.confirmed = why.empty();
  res.inconclusive_reason = why;
  w.say(std::string("worst-case: ") + res.message + (res.confirmed ? " — confirmed" : " — INCONCLUSIVE: " + why));
}

// Random search with the same number of simulations, over the same class: the independent
// strategy the local optimum is compared with.
void random_search(const Search& w, WorstCaseResult& res) {
  const WorstCaseParams& p = w.p;
  const DisturbanceClass& cls = w.cls;
  const controllers::ClosedLoopParams& loop = w.loop;
  const double sense = w.sense;
  res.random_search_best = std::numeric_limits<double>::quiet_NaN();
  if (p.random_samples < 0) return;
  const auto rs0 = Clock::now();
  const long n = p.random_samples > 0 ? p.random_samples : res.simulations;
  const int chunks = std::max(1, std::min<int>(static_cast<int>(n), 8 * p.jobs));
  auto chunk_task = [&](int c) {
    const long a = n * c / chunks, b = n * (c + 1) / chunks;
    long best_i = -1, done = 0;
    double best = 0;
    Rk4Adjoint local(loop, cls, p.objective);
    for (long i = a; i < b; ++i) {
      const auto ev = local.evaluate(class_sample(cls, p.seed, kRandomStream, static_cast<std::uint64_t>(i)), false);
      ++done;
      if (ev.ok && (best_i < 0 || better(ev.exact, best, sense))) { best = ev.exact; best_i = i; }
    }
    wire::Writer w;
    w.l(best_i); w.d(best); w.l(done);
    return w.buf;
  };
  long best_i = -1;
  double best = 0;
  for (const std::string& blob : process_map(chunks, p.jobs, chunk_task)) {
    wire::Reader rd{blob};
    const long i = rd.l();
    const double v = rd.d();
    res.random_search_simulations += rd.l();
    if (i >= 0 && (best_i < 0 || better(v, best, sense))) { best = v; best_i = i; }
  }
  if (best_i >= 0) {
    res.random_search_best = best;
    res.random_search_z = class_sample(cls, p.seed, kRandomStream, static_cast<std::uint64_t>(best_i));
  }
  res.random_wall_s = seconds_since(rs0);
  char line[256];
  std::snprintf(line, sizeof line, "worst-case: random search, %ld simulations: best %.6g %s (Ipopt: %.6g %s), %.1f s",
                res.random_search_simulations, res.random_search_best, w.unit.c_str(), res.objective, w.unit.c_str(),
                res.random_wall_s);
  w.say(line);
}

// The CI gate: the worse of the optimiser's and the re-simulated value against the threshold.
void threshold_gate(const Search& w, WorstCaseResult& res) {
  const WorstCaseParams& p = w.p;
  const double sense = w.sense;
  if (std::isnan(p.threshold)) return;
  res.threshold_value = res.resim.ok && better(res.objective_true, res.objective, sense) ? res.objective_true : res.objective;
  res.threshold_exceeded = better(res.threshold_value, p.threshold, sense);
  char line[200];
  std::snprintf(line, sizeof line, "worst-case: threshold %.6g %s: worst case %.6g %s — %s", p.threshold, w.unit.c_str(),
                res.threshold_value, w.unit.c_str(), res.threshold_exceeded ? "EXCEEDED" : "holds");
  w.say(line);
}

// Where the worst case lives (the best member per family and per strategy), and whether two
// independent strategies agree.
void summarise_families(const Search& w, const std::vector<FamilyBest>& screen_families, WorstCaseResult& res) {
  const double sense = w.sense;
  for (const auto& fb : screen_families)
    if (fb.members > 0) res.families.push_back(fb);
  {
    FamilyBest local{"local_search"};
    local.members = static_cast<long>(res.starts.size());
    local.best = res.objective;
    local.best_sample = res.starts[static_cast<std::size_t>(res.winner)].sample;
    res.families.push_back(local);
    FamilyBest rnd{"random_search"};
    rnd.members = res.random_search_simulations;
    rnd.best = res.random_search_best;
    res.families.push_back(rnd);
  }
  res.strategies_agree = random_search_verdict(res.objective, res.random_search_best, sense) == "tie";
  res.optimality = res.strategies_agree ? "two strategies agree" : "local optimum";
  w.say("worst-case: " + res.optimality +
      (res.strategies_agree ? " (local search and random search tie within 1 %)"
                            : " (no independent strategy reached the same value; the true worst case may be larger)"));
}

}  // namespace

WorstCaseResult worst_case(const controllers::ClosedLoopParams& loop, const WorstCaseParams& given, const ProgressFn& progress) {
  throw_if_any(given.validate());
  const auto wall0 = Clock::now();
  WorstCaseResult res;
  const WorstCaseParams p = resolve_class(loop, given, res);
  res.kind = p.objective.kind;
  const double sense = objective_sense(p.objective.kind);
  const long m = steps_per_interval(p.horizon, p.disturbance_class.knots, p.dt);
  const double h = p.horizon / static_cast<double>(p.disturbance_class.knots - 1) / static_cast<double>(m);
  const DisturbanceClass cls(p.disturbance_class, p.t0, p.horizon, h);
  Rk4Adjoint adj(loop, cls, p.objective);  // validates the loop
  res.grid_h = h;
  res.grid_steps = adj.grid_steps();
  res.breaks_assumption1 = cls.breaks_assumption1();
  const Search w{loop, p, cls, sense, std::string(objective_unit(p.objective.kind)), progress};
  describe_class(w, res);

  const auto ipopt0 = Clock::now();
  ScreenPlan plan{cls, p.seed, std::max(p.screen, p.starts), p.screen > 0 && p.structured ? structured_count() : 0, {}};
  const ScreenOutcome screened = screen(w, plan, res);
  run_starts(w, adj, plan, screened.start_samples, res);
  res.ipopt_wall_s = seconds_since(ipopt0);
  if (!pick_winner(w, screened.first_failure, res)) {
    res.wall_s = seconds_since(wall0);
    return res;
  }
  record_winner(w, res);
  confirm(w, h, res);
  random_search(w, res);
  threshold_gate(w, res);
  summarise_families(w, screened.families, res);
  res.wall_s = seconds_since(wall0);
  return res;
}

}  // namespace quadcert::analysis
