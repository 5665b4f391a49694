#include "analysis/margins.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/margin_proof.h"
#include "common/process_for.h"
#include "common/thread_map.h"
#include "common/wire.h"
#include "common/validate.h"

namespace quadcert::analysis {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct KindInfo {
  MarginKind kind;
  const char* name;
  const char* unit;
  const char* description;
};
constexpr KindInfo kKinds[kMarginKinds] = {
    {MarginKind::kDisturbance, "disturbance", "1", "largest factor on the file's disturbance d(t)"},
    {MarginKind::kManoeuvre, "manoeuvre", "1", "largest factor on the reference amplitudes and step heights"},
    {MarginKind::kTorqueLimit, "torque_limit", "1", "smallest factor on u_max that still meets the spec"},
    {MarginKind::kEffectivenessLo, "effectiveness_lo", "1", "smallest actuator effectiveness k (plant applies k u1)"},
    {MarginKind::kEffectivenessHi, "effectiveness_hi", "1", "largest actuator effectiveness k"},
    {MarginKind::kInputDelay, "input_delay", "s", "largest pure delay on the applied torque"},
    {MarginKind::kSamplingPeriod, "sampling_period", "s", "longest controller period (zero-order hold)"},
    {MarginKind::kInertiaXLo, "inertia_x_lo", "1", "smallest 1+delta on the plant's Jx (controller keeps Jx)"},
    {MarginKind::kInertiaXHi, "inertia_x_hi", "1", "largest 1+delta on the plant's Jx"},
    {MarginKind::kInertiaYLo, "inertia_y_lo", "1", "smallest 1+delta on the plant's Jy"},
    {MarginKind::kInertiaYHi, "inertia_y_hi", "1", "largest 1+delta on the plant's Jy"},
    {MarginKind::kInertiaZLo, "inertia_z_lo", "1", "smallest 1+delta on the plant's Jz"},
    {MarginKind::kInertiaZHi, "inertia_z_hi", "1", "largest 1+delta on the plant's Jz"},
    {MarginKind::kInertiaJointLo, "inertia_joint_lo", "1", "smallest 1+delta on all three axes at once"},
    {MarginKind::kInertiaJointHi, "inertia_joint_hi", "1", "largest 1+delta on all three axes at once"},
};
const KindInfo& info(MarginKind k) { return kKinds[static_cast<int>(k)]; }

// The spec, accumulated over the accepted steps; stops the run on divergence.
class SpecObserver final : public controllers::StepObserver {
 public:
  explicit SpecObserver(const MarginSpec& s) : s_(s) {}
  bool on_step(const controllers::StepSample& st) override {
    double e = 0;
    for (int j = 0; j < 3; ++j) e = std::max(e, std::abs((*st.x)[static_cast<std::size_t>(j)] - st.x1d[j]));
    if (!(e <= s_.divergence_bound)) {  // NaN counts as divergence
      diverged_at = st.t;
      return false;
    }
    if (st.t >= s_.error_after) peak_error = std::max(peak_error, e);
    if (st.t >= s_.settle_by) peak_settle = std::max(peak_settle, e);
    return true;
  }
  double peak_error = 0, peak_settle = 0, diverged_at = -1;

 private:
  const MarginSpec& s_;
};

}  // namespace

std::string_view to_string(MarginKind k) { return info(k).name; }
std::string_view margin_unit(MarginKind k) { return info(k).unit; }
std::string_view margin_description(MarginKind k) { return info(k).description; }

MarginKind parse_margin_kind(std::string_view s, std::string_view field) {
  for (const auto& k : kKinds)
    if (s == k.name) return k.kind;
  std::string names;
  for (const auto& k : kKinds) names += (names.empty() ? "" : ", ") + std::string(k.name);
  throw InputError(std::string(field), std::string(s), "must be one of " + names);
}

BisectionParams default_scan(MarginKind k) {
  BisectionParams b;
  b.spacing = ScanSpacing::kGeometric;
  b.start = 1.0;
  switch (k) {
    case MarginKind::kDisturbance: b.limit = 100.0; break;
    case MarginKind::kManoeuvre: b.limit = 20.0; break;
    case MarginKind::kTorqueLimit:
    case MarginKind::kEffectivenessLo: b.limit = 0.01; break;
    case MarginKind::kEffectivenessHi: b.limit = 100.0; break;
    case MarginKind::kInputDelay:
    case MarginKind::kSamplingPeriod:
      // from the file's loop (no delay / its own control mode) to 0.5 s, scanned from 1 ms: a
      // margin below 1 ms is bisected on [0, 1 ms] with arithmetic midpoints
      b.start = 0.0;
      b.first = 1e-3;
      b.limit = 0.5;
      break;
    case MarginKind::kInertiaXLo:
    case MarginKind::kInertiaYLo:
    case MarginKind::kInertiaZLo:
    case MarginKind::kInertiaJointLo: b.limit = 0.05; break;
    case MarginKind::kInertiaXHi:
    case MarginKind::kInertiaYHi:
    case MarginKind::kInertiaZHi:
    case MarginKind::kInertiaJointHi: b.limit = 20.0; break;
  }
  return b;
}

double default_resolution(MarginKind k) {
  switch (k) {
    case MarginKind::kInputDelay: return 5e-5;
    case MarginKind::kSamplingPeriod: return 1e-6;
    default: return 0.0;
  }
}

std::array<double, kMarginKinds> default_resolutions() {
  std::array<double, kMarginKinds> h{};
  for (int i = 0; i < kMarginKinds; ++i) h[static_cast<std::size_t>(i)] = default_resolution(static_cast<MarginKind>(i));
  return h;
}

Problems MarginSpec::validate(std::string_view prefix) const {
  Problems out;
  if (!error_enabled && !settle_enabled)
    out.push_back({join_field(prefix, "error_enabled"), "false", "at least one of the error bound and settling must be on"});
  check_positive(out, join_field(prefix, "error_bound"), error_bound);
  check_nonnegative(out, join_field(prefix, "error_after"), error_after);
  check_positive(out, join_field(prefix, "settle_band"), settle_band);
  check_nonnegative(out, join_field(prefix, "settle_by"), settle_by);
  check_positive(out, join_field(prefix, "divergence_bound"), divergence_bound);
  if (error_enabled && std::isfinite(divergence_bound) && std::isfinite(error_bound) && divergence_bound <= error_bound)
    out.push_back({join_field(prefix, "divergence_bound"), format_value(divergence_bound), "must exceed error_bound"});
  if (max_steps < 100 || max_steps > 2'000'000'000L)
    out.push_back({join_field(prefix, "max_steps"), std::to_string(max_steps), "must lie in [100, 2e9]"});
  return out;
}

Problems MarginsParams::validate(std::string_view prefix) const {
  Problems out = spec.validate(join_field(prefix, "spec"));
  if (scan_points < 2 || scan_points > 1000)
    out.push_back({join_field(prefix, "scan_points"), std::to_string(scan_points), "must lie in [2, 1000]"});
  check_range(out, join_field(prefix, "rtol"), rtol, 1e-8, 0.5);
  if (jobs < 1 || jobs > 256) out.push_back({join_field(prefix, "jobs"), std::to_string(jobs), "must lie in [1, 256]"});
  for (int i = 0; i < kMarginKinds; ++i) {
    const double h = resolution[static_cast<std::size_t>(i)];
    // an overridden scan (a library caller's) brings its own resolution, which find_edge checks
    // against its own range: resolution[i] is then unused and not judged against the default range
    if (scan[static_cast<std::size_t>(i)]) continue;
    const BisectionParams d = default_scan(static_cast<MarginKind>(i));
    const std::string field = join_field(join_field(prefix, "resolution"), to_string(static_cast<MarginKind>(i)));
    if (!std::isfinite(h) || h < 0 || h >= std::abs(d.limit - d.start))
      out.push_back({field, format_value(h), "must lie in [0, " + format_value(std::abs(d.limit - d.start)) +
                                                 ") (units of the margin; 0: no first-failure refinement)"});
  }
  check_range(out, join_field(prefix, "refine_near"), refine_near, 0.0, 1.0);
  if (proved) {
    const Problems pp = proved->validate(prefix);
    out.insert(out.end(), pp.begin(), pp.end());
  }
  for (std::size_t i = 0; i < margins.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (margins[i] == margins[k])
        out.push_back({index_field(join_field(prefix, "margins"), static_cast<int>(i)), std::string(to_string(margins[i])),
                       "is listed twice"});
  return out;
}

controllers::ClosedLoopParams apply_margin(const controllers::ClosedLoopParams& base, MarginKind k, double v) {
  controllers::ClosedLoopParams p = base;
  auto inertia = [&](int axis) {
    if (axis < 0)
      p.perturbation.inertia_factor = base.perturbation.inertia_factor * v;
    else
      p.perturbation.inertia_factor[axis] = base.perturbation.inertia_factor[axis] * v;
  };
  switch (k) {
    case MarginKind::kDisturbance: p.disturbance.scale = base.disturbance.scale * v; break;
    case MarginKind::kManoeuvre: p.reference.scale = base.reference.scale * v; break;
    case MarginKind::kTorqueLimit: p.plant.u_max = base.plant.u_max * v; break;
    case MarginKind::kEffectivenessLo:
    case MarginKind::kEffectivenessHi: p.perturbation.effectiveness = base.perturbation.effectiveness * v; break;
    case MarginKind::kInputDelay: p.perturbation.input_delay = base.perturbation.input_delay + v; break;
    case MarginKind::kSamplingPeriod:
      if (v > 0) {
        p.sampled.enabled = true;
        p.sampled.rate_hz = 1.0 / v;
      }
      break;
    case MarginKind::kInertiaXLo:
    case MarginKind::kInertiaXHi: inertia(0); break;
    case MarginKind::kInertiaYLo:
    case MarginKind::kInertiaYHi: inertia(1); break;
    case MarginKind::kInertiaZLo:
    case MarginKind::kInertiaZHi: inertia(2); break;
    case MarginKind::kInertiaJointLo:
    case MarginKind::kInertiaJointHi: inertia(-1); break;
  }
  return p;
}

Evaluation evaluate_spec(const controllers::ClosedLoopParams& p, const controllers::SimulationParams& s,
                         const MarginSpec& spec) {
  controllers::SimulationParams sim = s;
  sim.output_dt = 0.0;
  sim.integrator.max_steps = spec.max_steps;
  SpecObserver obs(spec);
  const auto res = controllers::simulate(p, sim, &obs);
  Evaluation e;
  if (!res.ok) {
    e.pass = false;
    e.metric = kInf;
    e.why = obs.diverged_at >= 0 ? "diverged: |x1 - x1d| > " + format_value(spec.divergence_bound) + " rad at t = " +
                                       format_value(obs.diverged_at) + " s"
                                 : res.message;
    return e;
  }
  double m = 0;
  std::string why;
  if (spec.error_enabled) {
    m = std::max(m, obs.peak_error / spec.error_bound);
    if (obs.peak_error > spec.error_bound)
      why = "error " + format_value(obs.peak_error) + " rad > " + format_value(spec.error_bound) + " after " +
            format_value(spec.error_after) + " s";
  }
  if (spec.settle_enabled) {
    m = std::max(m, obs.peak_settle / spec.settle_band);
    if (obs.peak_settle > spec.settle_band)
      why += (why.empty() ? "" : "; ") + std::string("not settled in ") + format_value(spec.settle_band) + " rad by " +
             format_value(spec.settle_by) + " s";
  }
  e.metric = m;
  e.pass = why.empty();
  e.why = why;
  return e;
}

MarginsResult compute_margins(const controllers::ClosedLoopParams& base, const controllers::SimulationParams& sim,
                              const MarginsParams& mp) {
  Problems pr = mp.validate();
  const Problems more = base.validate(), more2 = sim.validate();
  pr.insert(pr.end(), more.begin(), more.end());
  pr.insert(pr.end(), more2.begin(), more2.end());
  throw_if_any(pr);
  MarginsResult out;
  out.spec = mp.spec;
  out.nominal = evaluate_spec(base, sim, mp.spec);
  std::vector<MarginKind> kinds = mp.margins;
  if (kinds.empty())
    for (const auto& k : kKinds) kinds.push_back(k.kind);
  out.margins.resize(kinds.size());
  auto scan_of = [&](MarginKind k) {
    BisectionParams b = default_scan(k);
    b.scan_points = mp.scan_points;
    b.rtol = mp.rtol;
    if (b.start == 0.0) b.atol = 1e-3 * b.first * mp.rtol;  // margins below `first` stop on an absolute tolerance
    b.resolution = mp.resolution[static_cast<std::size_t>(k)];
    b.near = mp.refine_near;
    if (const auto& o = mp.scan[static_cast<std::size_t>(k)]) b = *o;
    return b;
  };
  // One margin per task on forked workers (common/process_for.h): each finds its edge with its
  // own serial scan, so the result does not depend on mp.jobs.
  process_for(
      static_cast<long>(kinds.size()), mp.jobs,
      [&](long i) {
        const MarginKind k = kinds[static_cast<std::size_t>(i)];
        MarginResult& r = out.margins[static_cast<std::size_t>(i)];
        r.kind = k;
        if (k == MarginKind::kInputDelay && base.sampled.enabled) {
          r.edge.status = EdgeStatus::kNominalFails;
          r.edge.value = r.edge.passing = r.edge.failing = std::numeric_limits<double>::quiet_NaN();
          r.edge.message = "not applicable: the input-delay margin needs continuous control (simulation.sampled is on)";
          return;
        }
        r.edge = find_edge(
            [&](double v) {
              try {
                return evaluate_spec(apply_margin(base, k, v), sim, mp.spec);
              } catch (const InputError& err) {
                return Evaluation{false, kInf, std::string("the loop is invalid at this value: ") + err.what()};
              }
            },
            scan_of(k), 1);
      },
      [&](long i, wire::Writer& w) { encode(out.margins[static_cast<std::size_t>(i)].edge, w); },
      [&](long i, wire::Reader& rd) { out.margins[static_cast<std::size_t>(i)].edge = decode_edge(rd); },
      static_cast<long>(kinds.size()));
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    MarginResult& r = out.margins[i];
    r.kind = kinds[i];
    const double start = scan_of(r.kind).start;
    if (r.kind == MarginKind::kInputDelay && base.sampled.enabled) {
      r.at_passing = r.at_failing = base;  // not applicable: nothing was simulated
      continue;
    }
    r.at_passing = apply_margin(base, r.kind, std::isfinite(r.edge.passing) ? r.edge.passing : start);
    r.at_failing = apply_margin(base, r.kind, std::isfinite(r.edge.failing) ? r.edge.failing : start);
  }
  out.simulations = 1;
  for (const auto& r : out.margins) out.simulations += r.edge.evaluations;
  // The proved side: one margin per thread, up to `jobs` (the tubes are whole structures, so
  // threads rather than forked workers; the result does not depend on `jobs`).
  if (mp.proved) {
    const int threads = mp.proved->jobs > 0 ? mp.proved->jobs : mp.jobs;
    std::vector<ProvedEdge> edges = thread_map(static_cast<int>(out.margins.size()), threads, [&](int i) {
      const MarginResult& r = out.margins[static_cast<std::size_t>(i)];
      return proved_edge(base, sim, mp.spec, r.kind, r.edge, *mp.proved);
    });
    for (std::size_t i = 0; i < edges.size(); ++i) out.margins[i].proved = std::move(edges[i]);
  }
  return out;
}

}  // namespace quadcert::analysis
