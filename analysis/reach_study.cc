#include "analysis/reach_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>

#include "analysis/worst_case.h"
#include "model/disturbance.h"
#include "common/validate.h"

namespace quadcert::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* const kAxis[3] = {"roll", "pitch", "yaw"};

double mag(const Interval& a) { return std::max(std::fabs(a.lo), std::fabs(a.hi)); }

/// d − d̂ over the step's span (the tube state d for d̂ = 0, the observer's tube for the FDO).
Interval observer_error(const controllers::ClosedLoopParams& loop, const ReachStudyResult& r, const ReachStep& s, int j) {
  switch (loop.dhat) {
    case controllers::DisturbanceEstimate::kKnown: return Interval(0.0);
    case controllers::DisturbanceEstimate::kZero: return s.over[reach_slot::kD + j];
    case controllers::DisturbanceEstimate::kObserver:
      return r.observer ? r.observer->over(j, s.t_lo, s.t_hi) : Interval::entire();
  }
  return Interval::entire();
}

ReachRow row(std::string id, std::string claim, double value, double limit, bool complete, std::string note) {
  ReachRow r;
  r.id = std::move(id);
  r.claim = std::move(claim);
  r.evidence = complete ? ReachVerdict::kProved : ReachVerdict::kUndecided;
  r.value = complete ? value : kNaN;
  r.limit = limit;
  r.holds = complete && value <= limit;
  r.note = std::move(note);
  return r;
}
/// The worst-case search in the study's class and, on its confirmed trajectory, the same
/// quantities the rows bound: a lower bound beside each proved upper bound.
void attack_rows(const controllers::ClosedLoopParams& loop, const ReachStudyParams& p, ReachStudyResult& r) {
  WorstCaseParams wp;
  wp.disturbance_class.knots = p.attack_knots;
  wp.disturbance_class.bound = p.disturbance.D;
  wp.disturbance_class.rate = p.disturbance.L;
  // Smooth members only: the search's steps are added on top of |d| <= D (disturbance_class.h),
  // which would leave this class; a smooth member is still one of its solutions (a lower bound).
  wp.disturbance_class.steps = 0;
  wp.class_from_file = false;
  wp.objective.kind = ObjectiveKind::kPeakError;
  wp.objective.after = p.t0 + p.settle_by;
  wp.t0 = p.t0;
  wp.horizon = p.horizon;
  const WorstCaseResult w = worst_case(loop, wp);
  if (!w.ok || w.resim.records.empty()) {
    r.attack_message = "the worst-case search gave no trajectory: " + w.message;
    return;
  }
  r.attack_objective = w.objective_true;
  r.attack_run = w.resim.records;
  const double t_spec = p.t0 + p.settle_by;
  std::array<double, 3> peak{}, torque{}, obs{}, settle{};
  double pitch = 0.0;
  for (int j = 0; j < 3; ++j) settle[j] = p.t0;
  for (const controllers::Record& rec : w.resim.records) {
    pitch = std::max(pitch, std::fabs(rec.x1[1]));
    for (int j = 0; j < 3; ++j) {
      const double e = std::fabs(rec.x1[j] - rec.x1d[j]);
      torque[j] = std::max(torque[j], std::fabs(rec.u[j]) / loop.plant.u_max[j]);
      if (rec.t >= t_spec) {
        peak[j] = std::max(peak[j], e);
        obs[j] = std::max(obs[j], std::fabs(rec.d[j] - rec.dhat[j]));
      }
      if (e > p.band[j]) settle[j] = rec.t;
    }
  }
  std::vector<std::string> contradictions;
  for (ReachRow& row : r.rows) {
    const std::size_t br = row.id.find('[');
    const int j = br == std::string::npos ? -1 : row.id[br + 1] - '0';
    const std::string fam = row.id.substr(0, br);
    double a = kNaN;
    if (fam == "R.peak_error") a = peak[static_cast<std::size_t>(j)];
    else if (fam == "R.settle") a = settle[static_cast<std::size_t>(j)] - p.t0;
    else if (fam == "R.attitude_domain") a = pitch;
    else if (fam == "R.torque") a = torque[static_cast<std::size_t>(j)];
    else if (fam == "R.observer") a = loop.dhat == controllers::DisturbanceEstimate::kKnown ? 0.0 : obs[static_cast<std::size_t>(j)];
    row.attack = a;
    row.ratio_to_attack = a > 0.0 && std::isfinite(row.value) ? row.value / a : kNaN;
    // The attack's trajectory is one solution of the class: a proved bound below it is a bug (the
    // settling row's grid is the tube's recorded steps: allow one of them).
    const double slack = fam == "R.settle" ? p.step * p.record_every : 1e-9 * (1.0 + std::fabs(a));
    if (row.evidence == ReachVerdict::kProved && std::isfinite(a) && a > row.value + slack) {
      contradictions.push_back(fmt::format("{}: attack {:.6g} > proved {:.6g}", row.id, a, row.value));
      row.holds = false;
    }
    // A confirmed attack that breaks a required row's rule is a verified counterexample: the
    // statement "for every disturbance of the class" is false (reach_attack.csv is the run).
    const bool required = fam == "R.peak_error" || fam == "R.settle" || fam == "R.attitude_domain";
    if (required && w.confirmed && std::isfinite(a) && std::isfinite(row.limit) && a > row.limit) {
      row.evidence = ReachVerdict::kRefuted;
      row.holds = false;
      row.note += fmt::format("; REFUTED by the worst-case attack in the class: {:.6g} > {:.6g}", a, row.limit);
      r.refuted.push_back(row.id);
    }
  }
  r.attack_message = fmt::format("worst-case search in the class ({} knots per channel, {}): peak error after {:.3g} s = {:.4g} rad ({})",
                                 p.attack_knots, w.confirmed ? "confirmed by re-simulation" : "NOT confirmed: " + w.inconclusive_reason,
                                 t_spec, w.objective_true, w.optimality);
  if (!p.disturbance.steps_in(p.t0, p.t0 + p.horizon).empty())
    r.attack_message += "; the search explores the class's smooth members (no step), so the attack is a lower bound on them";
  if (!contradictions.empty()) {
    r.contradiction = true;
    std::string all;
    for (const std::string& c : contradictions) all += (all.empty() ? "" : "; ") + c;
    r.attack_message += "; CONTRADICTION (a solution of the class outside the tube — a bug): " + all;
  }
}

// The loop's own run from the box's centre (ReachStudyParams::own_run): when its disturbance is a
// member of the class it is one solution the tube covers, so its attitude error must lie in the
// proved band at every recorded time, beyond the simulator's own error.
void own_run_check(const controllers::ClosedLoopParams& loop, const ReachStudyParams& p, ReachStudyResult& r) {
  ReachOwnRun& o = r.own_run;
  controllers::SimulationParams sp = *p.own_run;
  sp.t0 = p.t0;
  sp.horizon = p.horizon;
  controllers::SimulationResult sim = controllers::simulate(loop, sp);
  o.simulated = true;
  o.ok = sim.ok;
  o.records = std::move(sim.records);
  o.member = disturbance_in_class(loop.disturbance, p.disturbance, p.t0, p.t0 + p.horizon, o.member_note);
  const model::IntegratorParams& ip = sp.integrator;
  if (!o.member) o.not_checked = "its disturbance is not a member of the class";
  else if (!o.ok) o.not_checked = "the simulation stopped before the horizon: " + sim.message;
  else if (ip.kind != model::IntegratorKind::kDopri5 || !(ip.rtol <= 1e-6))
    o.not_checked = fmt::format("the simulation's integrator ({}, rtol {:.3g}) is not tight enough to compare with the tube "
                                "(dopri5 with rtol <= 1e-6 is)", model::to_string(ip.kind), ip.rtol);
  if (!o.not_checked.empty()) return;
  o.checked = true;
  o.allowance = std::max(1e-6, 100.0 * (ip.atol + ip.rtol * std::numbers::pi));
  const BandExcursion ex = outside_band(o.records, r.bands, o.allowance);
  o.outside = ex.outside;
  o.first_outside = ex.first;
  if (o.outside > 0) {
    r.contradiction = true;
    for (ReachRow& row : r.rows) {
      row.holds = false;
      if (row.evidence == ReachVerdict::kProved) row.evidence = ReachVerdict::kUndecided;
      row.note += fmt::format("; CONTRADICTION: the loop's own run, a member of the class, leaves the band at t = {:.6g} s",
                              o.first_outside);
    }
  }
}
}  // namespace

BandExcursion outside_band(const std::vector<controllers::Record>& records, const std::vector<ReachBand>& bands,
                           double allowance) {
  BandExcursion out;
  std::size_t b = 0;
  for (const controllers::Record& rec : records) {
    while (b < bands.size() && bands[b].t_hi < rec.t) ++b;
    if (b == bands.size()) break;
    for (int a = 0; a < 3; ++a) {
      const Interval& e = bands[b].attitude_error[static_cast<std::size_t>(a)];
      const double v = rec.x1[a] - rec.x1d[a];
      if (v < e.lo - allowance || v > e.hi + allowance) {
        if (out.outside++ == 0) out.first = rec.t;
        break;
      }
    }
  }
  return out;
}

bool disturbance_in_class(const model::DisturbanceParams& file, const ReachDisturbanceClass& cls, double t0, double t1,
                   std::string& note) {
  const model::Disturbance d(file);
  const std::vector<model::DisturbanceJump> jumps = d.jumps(t0, t1);
  for (const model::DisturbanceJump& j : jumps) {
    // A jump is in the class only at a declared time and no higher than the declared height.
    const auto declared = std::find_if(cls.step_times.begin(), cls.step_times.end(), [&](double tau) {
      return std::fabs(tau - j.time) <= 1e-9 * std::max(1.0, std::fabs(tau));
    });
    if (declared == cls.step_times.end()) {
      std::string times;
      for (const model::DisturbanceJump& k : jumps) times += (times.empty() ? "" : ", ") + fmt::format("{:.4g} s", k.time);
      note = fmt::format("the file's disturbance jumps at {}{} (a step has an unbounded rate): it is not a member of the class, "
                         "so its simulated runs are not among the solutions the tube covers (a simulated edge or sample does not "
                         "bound the proved statement); declare the steps in reach.class.steps to cover them",
                         times, cls.step_times.empty() ? "" : fmt::format(", not all at the declared times (the one at {:.6g} s is not)", j.time));
      return false;
    }
    for (int c = 0; c < 3; ++c)
      if (!(std::fabs(j.size[c]) <= cls.step_height[c])) {
        note = fmt::format("the file's disturbance jumps by {:.6g} in d_{} at {:.4g} s, more than the class's step height "
                           "H = {:.6g}: it is not a member of the class",
                           j.size[c], c, j.time, cls.step_height[c]);
        return false;
      }
  }
  const Vec3d D = d.magnitude_bound(t0, t1), L = d.rate_bound(t0, t1);
  for (int j = 0; j < 3; ++j) {
    if (!(D[j] <= cls.D[j])) {
      note = fmt::format("sup |d_{}| of the file's disturbance = {:.6g} exceeds the class's D = {:.6g}: it is not shown to be a "
                         "member of the class",
                         j, D[j], cls.D[j]);
      return false;
    }
    if (!(L[j] <= cls.L[j])) {
      note = fmt::format("sup |d'_{}| of the file's disturbance = {:.6g} exceeds the class's L = {:.6g}: it is not shown to be a "
                         "member of the class",
                         j, L[j], cls.L[j]);
      return false;
    }
  }
  note = fmt::format("the file's disturbance is a member of the class (sup |d| = [{:.4g}, {:.4g}, {:.4g}], sup |d'| = [{:.4g}, "
                     "{:.4g}, {:.4g}] between jumps, {}): the simulated run at each v is one solution the tube covers",
                     D[0], D[1], D[2], L[0], L[1], L[2],
                     jumps.empty() ? std::string("no jump") : fmt::format("{} jump(s), all at declared steps within their heights", jumps.size()));
  return true;
}

Problems ReachStudyParams::validate(std::string_view prefix) const {
  Problems out = disturbance.validate(join_field(prefix, "class"));
  check_nonnegative(out, join_field(prefix, "start.attitude"), start_attitude);
  check_nonnegative(out, join_field(prefix, "start.rates"), start_rates);
  check_finite(out, join_field(prefix, "t0"), t0);
  check_positive(out, join_field(prefix, "horizon"), horizon);
  check_positive(out, join_field(prefix, "step"), step);
  if (std::isfinite(step) && std::isfinite(horizon) && step > horizon)
    out.push_back({join_field(prefix, "step"), fmt::format("{}", step), fmt::format("must be <= horizon = {}", horizon)});
  check_positive(out, join_field(prefix, "observer_step"), observer_step);
  if (observer_bound != "cells" && observer_bound != "levels" && observer_bound != "tube")
    out.push_back({join_field(prefix, "observer_bound"), observer_bound, "must be one of cells, levels, tube"});
  const Problems cells = observer_cells.validate(join_field(prefix, "observer_cells"));
  out.insert(out.end(), cells.begin(), cells.end());
  if (attack_knots < 2)
    out.push_back({join_field(prefix, "attack_knots"), std::to_string(attack_knots), "must be a whole number >= 2"});
  if (record_every < 1)
    out.push_back({join_field(prefix, "record_every"), std::to_string(record_every), "must be a whole number >= 1"});
  check_positive(out, join_field(prefix, "time_limit"), time_limit);
  check_positive(out, join_field(prefix, "band"), band);
  if (!(settle_by >= 0.0 && settle_by < horizon))
    out.push_back({join_field(prefix, "settle_by"), fmt::format("{}", settle_by), fmt::format("must be in [0, horizon = {})", horizon)});
  if (!(theta_max > 0.0 && theta_max < 0.5 * std::numbers::pi))
    out.push_back({join_field(prefix, "theta_max"), fmt::format("{}", theta_max), "must be in (0, pi/2) (the Euler singularity)"});
  if (own_run) {
    const Problems q = own_run->validate("simulation");
    out.insert(out.end(), q.begin(), q.end());
  }
  return out;
}

namespace {
/// The observer's bound from z1 ∈ z1b, z2 ∈ z2b at t_start (one segment, no declared step).
std::shared_ptr<const ObserverErrorBound> observer_bound_from(const controllers::FdoParams& fdo, const ReachStudyParams& p,
                                                              const std::array<Interval, 3>& z1b,
                                                              const std::array<Interval, 3>& z2b, double t_start) {
  for (int j = 0; j < 3; ++j)
    if (!std::isfinite(z1b[j].lo) || !std::isfinite(z1b[j].hi) || !std::isfinite(z2b[j].lo) || !std::isfinite(z2b[j].hi))
      return std::make_shared<ObserverLevelBound>(std::array<ObserverLevelChannel, 3>{});  // nothing proved from here on
  if (p.observer_bound == "tube") {
    ReachParams op;
    op.t0 = t_start;
    op.T = p.t0 + p.horizon;
    op.h = p.observer_step;
    op.record_every = std::max(1, static_cast<int>(std::floor(p.step / p.observer_step)));
    op.time_limit_s = 0.5 * p.time_limit;
    return std::make_shared<ObserverTubeBound>(observer_error_tubes(fdo, p.disturbance, z1b, z2b, op));
  }
  if (p.observer_bound == "levels")
    return std::make_shared<ObserverLevelBound>(observer_level_bound(fdo, p.disturbance, z1b, z2b, t_start));
  // at a declared step (t_start > t0) the cells start from the restart box at once (reach.md §11)
  return std::make_shared<ObserverCellBound>(
      observer_cell_bound(fdo, p.disturbance, z1b, z2b, t_start, p.observer_cells, t_start > p.t0));
}
}  // namespace

std::shared_ptr<const ObserverErrorBound> reach_observer_bound(const controllers::ClosedLoopParams& loop,
                                                               const ReachStudyParams& p) {
  if (loop.dhat != controllers::DisturbanceEstimate::kObserver || loop.controller == controllers::ControllerKind::kCcfntsm)
    return nullptr;
  const controllers::InitialState& in = loop.initial;
  std::array<Interval, 3> z1b, z2b;
  for (int j = 0; j < 3; ++j) {
    const Interval x2b = Interval(in.x2[j]) + Interval(-p.start_rates[j], p.start_rates[j]);  // outward
    const Interval db(-p.disturbance.D[j], p.disturbance.D[j]);
    // z1 = x2(0) − x̂2(0): 0 when x̂2(0) follows x2(0) (the default), else the start box minus it.
    z1b[j] = in.xhat2 ? x2b - Interval((*in.xhat2)[j]) : Interval(0.0);
    z2b[j] = db - Interval(in.dhat[j]);
  }
  std::shared_ptr<const ObserverErrorBound> first = observer_bound_from(loop.fdo, p, z1b, z2b, p.t0);
  const std::vector<double> taus = p.disturbance.steps_in(p.t0, p.t0 + p.horizon);
  if (taus.empty()) return first;
  // Declared steps (reach.md §11): at each τ the bound restarts from the previous segment's
  // enclosure at τ, z2 widened by the jump's height.
  std::vector<double> from{p.t0};
  std::vector<std::shared_ptr<const ObserverErrorBound>> segments{std::move(first)};
  for (double tau : taus) {
    for (int j = 0; j < 3; ++j) {
      z1b[j] = segments.back()->z1_over(j, tau, tau);
      z2b[j] = segments.back()->over(j, tau, tau) + Interval(-p.disturbance.step_height[j], p.disturbance.step_height[j]);
    }
    segments.push_back(observer_bound_from(loop.fdo, p, z1b, z2b, tau));
    from.push_back(tau);
  }
  return std::make_shared<SteppedObserverBound>(std::move(from), std::move(segments));
}

ReachStudyResult reach_study(const controllers::ClosedLoopParams& loop, const ReachStudyParams& p,
                             std::shared_ptr<const ObserverErrorBound> observer) {
  throw_if_any(p.validate());
  // The box of starts must lie inside the attitude domain it is to be proved in.
  const double theta0 = std::fabs(loop.initial.x1[1]) + p.start_attitude[1];
  if (!(theta0 < p.theta_max))
    throw InputError("reach.start.attitude", fmt::format("{}", p.start_attitude[1]),
                     fmt::format("the box of starts reaches |θ| = {:.4g} (initial.x1[1] = {:.4g}): it must stay below "
                                 "reach.theta_max = {:.4g}",
                                 theta0, loop.initial.x1[1], p.theta_max));
  const auto wall0 = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); };
  ReachStudyResult r;
  const controllers::InitialState& in = loop.initial;
  std::array<Interval, 3> x1b, x2b, l1b, l2b, db;
  for (int j = 0; j < 3; ++j) {
    // x(0) ± the half-width, rounded outward so the closed box holds every start it names
    x1b[j] = Interval(in.x1[j]) + Interval(-p.start_attitude[j], p.start_attitude[j]);
    x2b[j] = Interval(in.x2[j]) + Interval(-p.start_rates[j], p.start_rates[j]);
    l1b[j] = Interval(in.lambda1[j]);
    l2b[j] = Interval(in.lambda2[j]);
    db[j] = Interval(-p.disturbance.D[j], p.disturbance.D[j]);
  }
  const bool uses_observer =
      loop.dhat == controllers::DisturbanceEstimate::kObserver && loop.controller != controllers::ControllerKind::kCcfntsm;
  if (uses_observer) r.observer = observer ? std::move(observer) : reach_observer_bound(loop, p);
  r.has_observer = r.observer != nullptr;
  const QuadrotorReachLoop sys(loop, p.disturbance, r.observer);
  const ReachSystem rs = sys.system();
  r.state_names = rs.names;
  ReachParams rp;
  rp.t0 = p.t0;
  rp.T = p.t0 + p.horizon;
  rp.h = p.step;
  rp.record_every = p.record_every;
  // One tube per stretch between declared steps (reach.md §11): the state is continuous across a
  // jump of d, so each stretch starts from the last one's end box with d widened by the jump's
  // height (and kept in |d| <= D).
  const std::vector<double> taus = p.disturbance.steps_in(p.t0, p.t0 + p.horizon);
  IBox X = sys.error_box(p.t0, x1b, x2b, l1b, l2b, db);
  for (std::size_t k = 0; k <= taus.size(); ++k) {
    rp.t0 = k == 0 ? p.t0 : taus[k - 1];
    rp.T = k < taus.size() ? taus[k] : p.t0 + p.horizon;
    rp.time_limit_s = std::max(1e-3, p.time_limit - seconds());
    ReachResult seg = reach(rs, X, rp);
    if (k == 0) {
      r.tube = std::move(seg);
    } else {
      r.tube.steps.insert(r.tube.steps.end(), seg.steps.begin(), seg.steps.end());
      r.tube.substeps += seg.substeps;
      r.tube.field_evaluations += seg.field_evaluations;
      r.tube.status = seg.status;
      r.tube.message = seg.message;
      r.tube.t_reached = seg.t_reached;
      r.tube.failed_component = seg.failed_component;
    }
    if (r.tube.status != ReachStatus::kComplete || r.tube.steps.empty() || k == taus.size()) break;
    X = r.tube.steps.back().end;
    for (int j = 0; j < 3; ++j) {
      const double H = p.disturbance.step_height[j], D = p.disturbance.D[j];
      const Interval d = X[reach_slot::kD + j] + Interval(-H, H);
      X[reach_slot::kD + j] = Interval(std::max(d.lo, -D), std::min(d.hi, D));
    }
  }

  // Bands per recorded step, and the rows.
  const bool complete = r.tube.status == ReachStatus::kComplete;
  const double t_spec = p.t0 + p.settle_by;
  std::array<double, 3> peak_after{}, torque{}, obs_after{}, settle{};
  double pitch = 0.0;
  for (int j = 0; j < 3; ++j) settle[j] = p.t0;
  for (const ReachStep& s : r.tube.steps) {
    const ReachLoopSignals sg = sys.signals(Interval(s.t_lo, s.t_hi), s.over);
    ReachBand b;
    b.t_lo = s.t_lo;
    b.t_hi = s.t_hi;
    b.pitch = sg.x1[1];
    pitch = std::max(pitch, mag(b.pitch));
    for (int j = 0; j < 3; ++j) {
      b.attitude_error[j] = sg.attitude_error[j];
      b.torque_ratio[j] = sg.u[j] / Interval(loop.plant.u_max[j]);
      b.observer_error[j] = observer_error(loop, r, s, j);
      torque[j] = std::max(torque[j], mag(b.torque_ratio[j]));
      if (s.t_hi > t_spec) {
        peak_after[j] = std::max(peak_after[j], mag(b.attitude_error[j]));
        obs_after[j] = std::max(obs_after[j], mag(b.observer_error[j]));
      }
      if (mag(b.attitude_error[j]) > p.band[j]) settle[j] = s.t_hi;  // the band is left (or not yet entered) here
    }
    r.bands.push_back(b);
  }
  const std::string why_not = complete ? "" : " (the tube stopped: " + r.tube.message + ")";
  for (int j = 0; j < 3; ++j)
    r.rows.push_back(row(fmt::format("R.peak_error[{}]", j),
                         fmt::format("sup |x1 − x1d| of the {} channel after t = {:.3g} s, over every start and disturbance of the class", kAxis[j], t_spec),
                         peak_after[j], p.band[j], complete, "rad; the limit is reach.band" + why_not));
  for (int j = 0; j < 3; ++j)
    r.rows.push_back(row(fmt::format("R.settle[{}]", j),
                         fmt::format("the {} error stays within the band from this time to the horizon", kAxis[j]),
                         settle[j] - p.t0, p.settle_by, complete, "s from t0; the limit is reach.settle_by" + why_not));
  r.rows.push_back(row("R.attitude_domain", "sup |θ| over the tube (the Euler singularity is at π/2)", pitch, p.theta_max, complete,
                       "rad; the limit is reach.theta_max" + why_not));
  for (int j = 0; j < 3; ++j)
    r.rows.push_back(row(fmt::format("R.torque[{}]", j), fmt::format("sup |u| / u_max of the {} channel over the tube", kAxis[j]),
                         torque[j], 1.0, complete, "above 1: the commanded torque can saturate" + why_not));
  for (int j = 0; j < 3; ++j)
    r.rows.push_back(row(fmt::format("R.observer[{}]", j),
                         fmt::format("sup |d − d̂| of the {} channel after t = {:.3g} s", kAxis[j], t_spec), obs_after[j],
                         std::numeric_limits<double>::infinity(), complete, "rad/s²; informative (no limit)" + why_not));

  if (p.attack) attack_rows(loop, p, r);
  if (p.own_run) own_run_check(loop, p, r);

  // The verdict rests on the error, settling and domain rows; torque and observer rows inform.
  r.status = ReachVerdict::kProved;
  for (const ReachRow& row : r.rows) {
    const bool required = row.id.rfind("R.peak_error", 0) == 0 || row.id.rfind("R.settle", 0) == 0 || row.id == "R.attitude_domain";
    if (required && !row.holds) {
      r.status = ReachVerdict::kUndecided;
      r.message = complete ? fmt::format("{} = {:.4g} exceeds {:.4g}", row.id, row.value, row.limit) : r.tube.message;
      break;
    }
  }
  if (!r.refuted.empty()) {
    r.status = ReachVerdict::kRefuted;
    std::string ids;
    for (const std::string& id : r.refuted) ids += (ids.empty() ? "" : ", ") + id;
    r.message = "refuted by a confirmed attack in the class (reach_attack.csv): " + ids;
  }
  if (r.contradiction) {
    r.status = ReachVerdict::kUndecided;
    r.message = r.own_run.outside > 0
                    ? fmt::format("CONTRADICTION (a bug): the loop's own run, a member of the class, leaves the proved band "
                                  "at t = {:.6g} s ({} recorded times)",
                                  r.own_run.first_outside, r.own_run.outside)
                    : r.attack_message;
  }
  r.seconds = seconds();
  return r;
}

}  // namespace quadcert::analysis
