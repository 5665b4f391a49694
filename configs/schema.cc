#include "configs/schema.h"

#include <algorithm>
#include <sstream>

#include "analysis/margin_checks.h"
#include "analysis/margins.h"
#include "configs/fields.h"
#include "common/validate.h"

namespace quadcert::config {
namespace {

const std::string pos = "finite, > 0";
const std::string fin = "finite";
const std::string v3 = " (a list of 3 numbers [p, q, r], or one number for all three)";

// The sections of the scenario: the plant, the reference, the disturbance, the loop and its runs.
void add_scenario_sections(std::vector<SectionDoc>& s) {
  s.push_back({"plant", "the rigid body and its torque limits (MODEL.md §2)", "required", key_docs(plant_fields()), {}});
  s.push_back({"reference", "the desired attitude x1d = [φd, θd, ψd] (Section 4)", "required (it decides the certified attitude domain)",
               {{"kind", "", "", "channels", "channels | log", "per-channel shapes, or a flight log's attitude setpoint replayed"},
                {"scale", "1", "", "1", "in [0, 1e3]", "factor on sinusoid amplitudes and step heights (log: on the deviation from the first sample)"}},
               {{"channels", "one shape per channel", {{"channels", "", "", "the paper's", "exactly 3 mappings (φd, θd, ψd)", "one mapping per channel, see reference.channels[]"}}},
                {"log", "the attitude setpoint of a PX4 log (ZYX Euler angles of vehicle_attitude_setpoint) as a C² cubic B-spline "
                        "with control points every log.reference_dt (docs/log.md); t = 0 is `from`",
                 {{"file", "", "", "required", "a readable ULog file (relative to this file)", "the flight log"},
                  {"from", "s", "", "required", "≥ 0, inside the logged span", "start of the replay, s since the log's start"},
                  {"to", "s", "", "required", "> from, inside the logged span", "end of the replay"}}}}});
  s.push_back({"reference.channels[]", "one channel of the reference; the pitch channel θd must stay below π/2 − 0.05 rad (Euler singularity)", "3 entries when `channels` is given",
               {{"kind", "", "", "required", "sinusoid | constant | smooth_step", "the shape of the channel"}},
               {{"sinusoid", "a sin(ω t + φ) + c",
                 {{"amplitude", "rad", "a", "0", fin, "amplitude"},
                  {"omega", "rad/s", "ω", "0", "in [0, 1e4]", "angular frequency"},
                  {"phase", "rad", "φ", "0", fin, "phase"},
                  {"offset", "rad", "c", "0", fin, "offset"}}},
                {"constant", "the value `offset`", {{"offset", "rad", "c", "0", fin, "the constant value"}}},
                {"smooth_step", "from v0 to v1 over [t0, t0 + T] (quintic, C²)",
                 {{"from", "rad", "v0", "0", fin, "value before the step"},
                  {"to", "rad", "v1", "0", fin, "value after the step"},
                  {"start", "s", "t0", "0", "≥ 0", "start of the ramp"},
                  {"duration", "s", "T", "1", pos, "ramp duration"}}}}});
  s.push_back({"disturbance", "the lumped disturbance d(t) of (2), per unit inertia unless `units: torque`", "required",
               {{"kind", "", "", "required", "zero | constant | table1 | knots | sines | log", "the family of d(t)"},
                {"units", "", "", "acceleration", "acceleration | torque",
                 "acceleration: values in rad/s² (MODEL.md); torque: values in N·m, converted with J⁻¹ at load"},
                {"scale", "1", "", "1", "in [0, 1e6]", "factor on the whole disturbance"},
                {"steps", "", "", "none", "list of {time, height}", "steps added to any kind (see disturbance.steps[])"}},
               {{"zero", "d ≡ 0", {}},
                {"constant", "d ≡ constant", {{"constant", "rad/s² (N·m with units: torque)", "d", "[0, 0, 0]", fin + v3, "the value"}}},
                {"table1", "Table 1 of the paper", {{"table1_sign", "1", "", "-1", "-1 or +1", "sign of the operator lost in d_p, d_r (MODEL.md §7)"}}},
                {"knots", "piecewise linear through knots, held beyond the ends",
                 {{"knot_times", "s", "t_i", "required", "strictly increasing", "knot times"},
                  {"knot_values", "rad/s² (N·m with units: torque)", "d(t_i)", "required", "one [d_p, d_q, d_r] row per knot time", "knot values"}}},
                {"sines", "offset + Σ a sin(ω t + φ) per channel",
                 {{"sine_offset", "rad/s² (N·m with units: torque)", "", "[0, 0, 0]", fin + v3, "constant offset"},
                  {"sines", "", "", "required", "list of {channel, amplitude, omega, phase}", "the terms (see disturbance.sines[])"}}},
                {"log", "d̂(t) identified from a PX4 log (analysis/flight_log.h, the `log:` section's settings, plant.J): "
                        "piecewise linear through the grid values, t = 0 is `from`",
                 {{"file", "", "", "required", "a readable ULog file (relative to this file)", "the flight log"},
                  {"from", "s", "", "required", "≥ 0, inside the logged span", "start of the replay, s since the log's start"},
                  {"to", "s", "", "required", "> from, inside the logged span", "end of the replay"}}}}});
  s.push_back({"disturbance.sines[]", "one sine term (kind sines)", "one entry per term",
               {{"channel", "", "", "required", "p | q | r", "the channel"},
                {"amplitude", "rad/s² (N·m with units: torque)", "", "required", fin, "amplitude"},
                {"omega", "rad/s", "", "required", fin, "angular frequency"},
                {"phase", "rad", "", "0", fin, "phase"}},
               {}});
  s.push_back({"disturbance.steps[]", "one step added to d", "optional",
               {{"time", "s", "", "required", fin, "time of the step"},
                {"height", "rad/s² (N·m with units: torque)", "", "required", fin + v3, "jump d(t+) − d(t−)"}},
               {}});
  s.push_back({"controller", "the gains of the NDI + anti-saturation law (12)–(16), diagonal [p, q, r]", "required",
               key_docs(controller_fields()), {}});
  s.push_back({"controller.command_filter", "second-order command filter for x2d", "optional",
               key_docs(command_filter_fields()), {}});
  s.push_back({"observer", "the finite-time disturbance observer FDO (30)–(31)",
               "required when a run uses controller fdoacm with dhat: observer", key_docs(observer_fields()), {}});
  s.push_back({"ccfntsm", "the CCFNTSM baseline of [46] (MODEL.md §6)", "optional (used by ccfntsm runs)",
               key_docs(ccfntsm_fields()), {}});
  s.push_back({"initial", "the initial state (MODEL.md §3)", "required", key_docs(initial_fields()), {}});
  s.push_back({"simulation", "horizon, output grid, integrator", "optional (numerical settings)",
               key_docs(simulation_fields()), {}});
  s.push_back({"simulation.integrator", "the ODE integrator (also runs[].integrator, which starts from this one)", "optional",
               key_docs(integrator_fields()),
               {{"dopri5", "Dormand–Prince 5(4), error-controlled", key_docs(integrator_fields(), "dopri5")},
                {"rk4", "classical Runge–Kutta, fixed step dt (required for ccfntsm runs)", {}}}});
  s.push_back({"simulation.sampled", "sampled-data control (zero-order hold)", "optional", key_docs(sampled_fields()), {}});
  s.push_back({"metrics", "how runs are scored", "optional (numerical settings)", key_docs(metrics_fields()), {}});
  s.push_back({"runs[]", "the loops simulated (each controller at most once)", "required, at least one",
               {{"controller", "", "", "required", "ndi | facm | fdoacm | ccfntsm", "the control law"},
                {"dhat", "", "", "observer (fdoacm, ccfntsm), known (ndi, facm)", "known | zero | observer", "the disturbance estimate used"},
                {"label", "", "", "the controller's name", "", "name in plots and tables"},
                {"integrator", "", "", "simulation.integrator", "see simulation.integrator", "this run's own integrator"}},
               {}});
}

// The sections of `quadcert certify`.
void add_certify_sections(std::vector<SectionDoc>& s) {
  // certify: proofs_numeric/certify.h (CertifyParams), read by configs/certify_section.cc
  s.push_back({"certify", "settings of `quadcert certify` (proofs_numeric/certify.h)", "optional (numerical settings)",
               {{"require", "", "", "[sound, -T2s.time_bound, -T1s.invariant_domain]",
                 "non-empty tokens: printed | optimised | sound | all | none | an id | id prefix* | id:channel, '-' excludes",
                 "the policy: the checks that must hold (flag --require replaces it)"},
                {"run", "", "", "the first FACM/FDOACM run", "facm | fdoacm", "the run whose trajectory gives Δ of Theorem 1"},
                {"d31", "1", "d31 (Lemma 3, (23))", "1", pos, "d31 of the printed Theorem-1 form"},
                {"d32", "1", "d32 (Lemma 3, (24))", "1", pos, "d32 of the printed Theorem-1 form"},
                {"lemma4_theta", "1", "θ (Lemma 4)", "0.5", "in (0, 1)", "θ of the Lemma-4 settling bound"},
                {"theta_max", "rad", "θ̄", "1", "in (0, 1.5)", "domain |θ| ≤ θ̄ of the sound Theorem 1 (A(x1) is singular at π/2)"},
                {"p11_min", "1", "P11 (35)", "0", "≥ 0", "lower end of the P11 search (raised to just above a1²/2)"},
                {"p11_max_factor", "1", "", "100", "> 0.5", "upper end of the P11 search = p11_max_factor·a1²"},
                {"z2_target", "rad/s²", "", "0 (none)", "≥ 0", "required ultimate bound on |d − d̂| (T2s.residual, T2s.residual_levels)"},
                {"t2_start_factor", "1", "", "4", "in (1, 1e6]", "T2s.*_z0: the observer error simulated from V(0) = t2_start_factor·V_b"},
                {"box", "", "", "see certify.box", "see certify.box", "the sets the direct checks search"},
                {"direct", "", "", "see certify.direct", "see certify.direct", "the budget of the direct checks (falsifiers)"},
                {"t1_proof", "", "", "see certify.t1_proof", "see certify.t1_proof", "the interval proof of T1s.direct's premise"}},
               {}});
  s.push_back({"certify.t1_proof", "the interval branch-and-bound proof of the sound Theorem-1 premise (docs/proofs/theorem1.md §8)", "optional",
               {{"eta", "1", "η", "0.01", "in (0, 0.5)", "proof margin: the proved premise has h1ᵖ = (1 − 1.5η)h1ˢ (smaller: tighter, more boxes)"},
                {"max_boxes", "1", "", "4000000", "whole number ≥ 1", "budget per channel: boxes evaluated (beyond it: undecided)"},
                {"max_depth", "1", "", "60", "whole number in [1, 2000]", "bisections of one box before it is left undecided"}},
               {}});
  s.push_back({"certify.box", "the sets searched by the direct checks T1*.direct (x1, e2, λ) and T2*.direct (z)", "optional",
               {{"phi", "rad", "φ", "0.8", pos, "|φ| ≤ phi"},
                {"theta", "rad", "θ", "1", "in (0, 1.5)", "|θ| ≤ theta (the sound check uses min(theta, theta_max))"},
                {"psi", "rad", "ψ", "3.1416", pos, "|ψ| ≤ psi"},
                {"e2", "rad/s", "e2 (11)", "3", pos, "|e2_j| ≤ e2"},
                {"lambda1", "rad", "λ1 (13)", "0.2", "≥ 0", "|λ1_j| ≤ lambda1"},
                {"lambda2", "rad/s", "λ2 (15)", "2", "≥ 0", "|λ2_j| ≤ lambda2"},
                {"z1", "rad/s", "z1 (32)", "0.5", "> 1e-9", "|z1| ≤ z1 in the Theorem-2 checks and proofs"},
                {"z2", "rad/s²", "z2 (33)", "50", pos, "|z2| ≤ z2 in the Theorem-2 checks and proofs"}},
               {}});
  s.push_back({"certify.direct", "the falsifier of the direct checks: random samples, then Ipopt from the worst", "optional",
               {{"samples", "1", "", "20000", "whole number ≥ 1", "random samples of the box (flag --samples replaces it)"},
                {"starts", "1", "", "6", "whole number in [0, samples]", "Ipopt starts from the worst samples"},
                {"max_iter", "1", "", "150", "whole number ≥ 1", "Ipopt iterations per start"},
                {"seed", "1", "", "1", "whole number ≥ 0", "RNG seed (results are reproducible)"},
                {"tolerance", "1", "", "1e-9", pos, "a point violates when the normalised excess is above this"}},
               {}});
}

// The sections of `quadcert worst-case`.
void add_worst_case_sections(std::vector<SectionDoc>& s) {
  // worst_case: analysis/worst_case.h (WorstCaseParams), read by configs/worst_case_section.cc
  s.push_back({"worst_case", "settings of `quadcert worst-case` (analysis/worst_case.h, docs/worst_case.md)",
               "optional (numerical settings)",
               {{"controller", "", "", "the first run of the file", "ndi | facm | fdoacm | ccfntsm", "the run stressed (flag --controller)"},
                {"objective", "", "", "peak_error", "peak_error | ise | peak_observer_error | time_saturated | min_saturation_margin",
                 "what is maximised (min_saturation_margin: minimised)"},
                {"method", "", "", "slp", "slp | nlp", "slp: sequential LPs (Frank–Wolfe steps); nlp: Ipopt on the whole NLP"},
                {"peak_method", "", "", "target", "target | softmax", "peaks: the error at the start's peak time, or log-sum-exp"},
                {"after", "s", "", "2", "before the end of the horizon", "only t ≥ after counts"},
                {"sharpness", "1", "κ", "100", pos, "the soft maximum uses β = κ / (objective at the start)"},
                {"beta", "1", "β", "0 (from sharpness)", "≥ 0", "fixed β of the soft maximum"},
                {"saturation_width", "1 (ratio to u_max)", "δ", "0.02", pos, "logistic width of time_saturated"},
                {"horizon", "s", "T", "simulation.horizon", "in [1e-3, 1e4]", "horizon of the search"},
                {"dt", "s", "", "1e-3", "in [1e-6, 1], horizon/dt < 1e7", "largest RK4 step inside the optimiser"},
                {"starts", "1", "", "4", "whole number in [1, 10000]", "Ipopt starts (the best screened samples)"},
                {"screen", "1", "", "32", "whole number in [0, 1e6]", "class samples simulated to choose the starts"},
                {"structured", "", "", "true", "true | false", "also screen ramps, triangle/trapezoid waves, sinusoids at the rate bound"},
                {"global_evals", "1", "", "80", "whole number in [0, 100000]", "simulations of the global stage (0: none)"},
                {"jobs", "1", "", "1", "whole number in [1, 1024]", "worker processes (the result does not depend on it)"},
                {"seed", "1", "", "1", "whole number ≥ 0", "seed of every random choice"},
                {"max_iter", "1", "", "60", "whole number in [0, 100000]", "SLP (slp) or Ipopt (nlp) iterations per start"},
                {"tol", "1", "", "1e-6", "in [1e-14, 1]", "Ipopt tol (objective scaled to largest partial 1)"},
                {"random_samples", "1", "", "0", "whole number ≥ -1", "random-search baseline: 0 = as many simulations as Ipopt used"},
                {"confirm_rtol", "1", "", "1e-3", "in [0, 1]", "|E_dopri5 − E_rk4| ≤ confirm_rtol·|E_rk4| + confirm_atol, else inconclusive"},
                {"confirm_atol", "objective unit", "", "1e-9", "in [0, 1e6]", "see confirm_rtol"},
                {"threshold", "objective unit", "", "absent (no gate)", fin, "CI gate: exit 1 when the worst case exceeds it (flag --fail-above)"},
                {"class", "", "", "see worst_case.class", "see worst_case.class", "the disturbance class searched"},
                {"resim", "", "", "see worst_case.resim", "see worst_case.resim", "the confirmation run (dopri5)"},
                {"inertia", "", "", "absent (nominal plant)", "see worst_case.inertia", "joint worst case over the plant's inertia"},
                {"initial_attitude", "", "", "absent (the file's x1(t0))", "see worst_case.initial_attitude", "joint worst case over the initial attitude"},
                {"ipopt", "", "", "none", "a mapping of Ipopt option names to scalars", "extra Ipopt options"}},
               {}});
  s.push_back({"worst_case.class", "the class of Assumption 1 per channel: |d_j| ≤ D_j, |ḋ_j| ≤ ϑ_j, piecewise linear on N knots; "
               "a key left out is derived from the file's own disturbance over the horizon (analysis/class_from_file.h)",
               "optional",
               {{"knots", "1", "N", "50", "whole number in [2, 100000]", "knots per channel, evenly over the horizon"},
                {"D", "rad/s²", "D_j", "derived: sup |d_j| of `disturbance`", pos + v3, "bound on |d_j(t)| (a derived 0 is refused: give it)"},
                {"rate", "rad/s³", "ϑ_j (Assumption 1)", "derived: sup |ḋ_j| of `disturbance`", pos + v3,
                 "bound on |ḋ_j(t)| (a derived 0, e.g. a constant disturbance, is refused: give it)"},
                {"steps", "1", "S", "derived: the jumps of `disturbance`", "whole number in [0, 1000]",
                 "optional steps (they break Assumption 1; reported as such); the three step keys are derived together or not at all"},
                {"step_height", "rad/s²", "H̄_j", "derived: largest jump per axis (else [0, 0, 0])", "≥ 0" + v3, "bound on each step's height"},
                {"step_times", "s", "τ_s", "derived: the jump times (else S times spread evenly)", "S times inside the horizon",
                 "step times (snapped onto the grid)"}},
               {}});
  s.push_back({"worst_case.inertia", "the plant's inertia as decision variables beside the disturbance: J_p,j ∈ J_j(1 ± rel); the controller and observer keep J",
               "optional",
               {{"rel", "1", "ρ", "0 (nominal plant)", "in [0, 0.9]", "relative half-width of the box per axis (0.1: ±10 %)"}},
               {}});
  s.push_back({"worst_case.initial_attitude", "the initial attitude as decision variables: x1_j(t0) ∈ initial.x1_j ± box (not with the command filter)",
               "optional",
               {{"box", "rad", "", "0 (the file's x1(t0))", "in [0, 1]", "half-width of the box per axis"}},
               {}});
  s.push_back({"worst_case.resim", "the dopri5 re-simulation confirming the worst case", "optional",
               {{"rtol", "1", "", "1e-10", "in [1e-14, 0.1]", "relative tolerance"},
                {"atol", "state units", "", "1e-12", "in [1e-16, 0.1]", "absolute tolerance"},
                {"max_step", "s", "", "0.01", "in [0, 1e3]", "largest step"},
                {"dt", "s", "", "1e-5", "in [1e-9, 1]", "first trial step"}},
               {}});
}

// The sections of `quadcert margins` and the margin rows (and the rotor layout).
void add_margins_sections(std::vector<SectionDoc>& s) {
  // margins, motors: analysis/margins.h, analysis/attainable_moments.h, read by configs/margins_section.cc
  s.push_back({"margins", "settings of `quadcert margins` (analysis/margins.h, docs/PERFORMANCE.md) and of the margin rows M.* of `quadcert certify`", "optional",
               {{"controller", "", "", "the first run", "ndi | facm | fdoacm | ccfntsm (a run of the file)", "the run whose margins are measured (flag --run)"},
                {"margins", "", "", "all 15", "list of margin names (margins.thresholds lists them)", "which margins `quadcert margins` measures"},
                {"scan_points", "1", "N", "16", "whole number in [2, 1000]", "points of the coarse scan before bisection"},
                {"rtol", "1", "", "0.002", "in [1e-8, 0.5]", "bisection tolerance, relative to the margin"},
                {"jobs", "1", "", "1", "whole number in [1, 256]", "worker processes over margins (flag --jobs; the result does not depend on it)"},
                {"spec", "", "", "see margins.spec", "a mapping", "the performance spec every margin is measured against"},
                {"resolution", "", "h", "see margins.resolution", "a mapping", "first-failure search grid per margin (analysis/bisection.h step 3)"},
                {"refine_near", "1", "", "0.35", "in [0, 1]", "a scan interval is refined to the resolution where the metric comes within this of the spec (metric >= 1 − refine_near at an end)"},
                {"thresholds", "", "", "none", "a mapping, see margins.thresholds", "gateable rows M.<margin> of `quadcert certify`"},
                {"proved", "", "", "false", "true | false (true needs a reach: section)", "also the proved side of every bracket: the largest (torque_limit: smallest) factor at which the reachable tube proves the spec for every disturbance of reach.class and every start of reach.start, by bisection over tubes (analysis/margin_proof.h); disturbance, manoeuvre and torque_limit only, the others say not_supported"},
                {"proved_rtol", "1", "", "0.01", "in (0, 1) (only with proved or evidence: proved)", "bisection tolerance of the proved edge, relative to the margin"},
                {"proved_max_proofs", "1", "", "10", "whole number >= 2 (only with proved or evidence: proved)", "tubes per margin (each as long as `quadcert reach` on the file without its attack)"},
                {"evidence", "", "", "simulated", "simulated | proved (proved needs a reach: section and thresholds on disturbance, manoeuvre, torque_limit only)", "what the rows M.* of `quadcert certify` rest on: the simulated edge, or the tube's proved edge (evidence proved)"}},
               {}});
  {
    // one key per margin: the grid step of the first-failure refinement (analysis/margins.h)
    std::vector<KeyDoc> res;
    for (int i = 0; i < analysis::kMarginKinds; ++i) {
      const auto k = static_cast<analysis::MarginKind>(i);
      const analysis::BisectionParams b = analysis::default_scan(k);
      res.push_back({std::string(analysis::to_string(k)), std::string(analysis::margin_unit(k)), "h",
                     format_value(analysis::default_resolution(k)),
                     "in [0, " + format_value(std::abs(b.limit - b.start)) + ") (0: no refinement)",
                     "grid step of the first-failure search of " + std::string(analysis::margin_description(k))});
    }
    s.push_back({"margins.resolution", "the first-failure refinement per margin: every scan interval up to the first failure whose metric comes within margins.refine_near of the spec is scanned on a grid of this step, so a narrow failing spike between scan points is found (Scenario 2's input delay first fails at 18.75 ms, below the 21.1 ms a coarse scan and bisection find); up to 100 grid points past the first failure are run too, and a pass after it marks the margin non_monotone", "optional", res, {}});
  }
  s.push_back({"margins.spec", "the performance spec: error bound after a time and/or settling by a time, and no divergence", "optional",
               {{"error", "", "", "true", "true | false", "check the error bound (at least one of error and settle)"},
                {"error_bound", "rad", "E", "0.05", pos, "bound on |x1 − x1d| from error_after on"},
                {"error_after", "s", "t_e", "2", "≥ 0", "start of the error bound"},
                {"settle", "", "", "false", "true | false", "check settling"},
                {"settle_band", "rad", "b", "0.01", pos, "settling band on |x1 − x1d|"},
                {"settle_by", "s", "t_s", "5", "≥ 0", "the error stays in the band from this time on"},
                {"divergence_bound", "rad", "ε_div", "π/2", pos + ", > error_bound", "|x1 − x1d| beyond this anywhere = diverged (the run stops)"},
                {"max_steps", "1", "", "500000", "whole number in [100, 2e9]", "step budget per simulation (exhausted = fails)"}},
               {}});
  {
    // one key per margin (analysis/margins.h), its rule the range its default scan explores
    std::vector<KeyDoc> th;
    for (int i = 0; i < analysis::kMarginKinds; ++i) {
      const auto k = static_cast<analysis::MarginKind>(i);
      const analysis::BisectionParams b = analysis::default_scan(k);
      const double lo = std::min(b.start, b.limit), hi = std::max(b.start, b.limit);
      th.push_back({std::string(analysis::to_string(k)), std::string(analysis::margin_unit(k)), "τ", "none (no row)",
                    "in [" + format_value(lo) + ", " + format_value(hi) + "] (the scan's range); " +
                        (analysis::smaller_is_better(k) ? "holds iff margin ≤ τ" : "holds iff margin ≥ τ"),
                    std::string(analysis::margin_description(k))});
    }
    s.push_back({"margins.thresholds", "thresholds of the certificate rows M.<margin> (measured with margins.spec, evidence simulated); a row exists for each margin given here and is required when certify.require (or --require) names it, e.g. M.disturbance or M.*", "optional", th, {}});
  }
}

// The sections of the flight-log identification and the rotor layout.
void add_log_sections(std::vector<SectionDoc>& s) {
  // log: analysis/flight_log.h (FlightLogParams), read by configs/log_section.cc
  s.push_back({"log", "identification of a PX4 flight log (`quadcert log`, reference/disturbance kind log; docs/log.md)", "optional",
               {{"torque_source", "", "", "auto", "auto | vehicle_torque_setpoint | actuator_controls_0 | actuator_motors",
                 "where the torque command comes from (auto: actuator_motors with thrust_max, else the setpoints with torque_scale)"},
                {"torque_scale", "N·m", "", "none", pos + v3, "N·m per unit of the normalized torque setpoint (vehicle_torque_setpoint, actuator_controls_0)"},
                {"thrust_max", "N", "T_max", "motors.thrust_max", pos, "thrust of one rotor at actuator_motors = 1 (rotor geometry from the log's CA_ROTORi_PX/PY/KM)"},
                {"rate_hz", "Hz", "", "250", "in [1, 1e4]", "rate of the uniform grid every signal is resampled on"},
                {"window", "s", "", "0.02", "in [2/rate_hz, 1]", "Savitzky–Golay window of the differentiator for ω̇ and ḋ"},
                {"torque_delay", "s", "", "0", "in [0, 0.5]", "delay of the applied torque behind the logged command"},
                {"reference_dt", "s", "h", "0.02", "in [1e-4, 1]", "spacing of the replayed setpoint's B-spline control points"},
                {"quantiles", "1", "", "[0.5, 0.9, 0.99]", "each in (0, 1)", "quantiles of |d̂| and |ḋ̂| reported"},
                {"step_factor", "1", "", "20", "in [1, 1e6]", "a step: |ḋ̂_j| above this × its median"},
                {"start_tolerance", "rad, rad/s", "", "[0.01, 0.05]", "2 numbers ≥ 0", "envelope check: a flight start this close to initial.x1, x2 is the certified start"}},
               {}});
  s.push_back({"motors", "rotor layout for the attainable moment set of `quadcert margins` (configs/airframes/)", "optional",
               {{"mixer", "", "", "required", "quad_x | quad_plus", "rotor layout"},
                {"arm_length", "m", "l", "required", pos, "centre to rotor axis"},
                {"yaw_coefficient", "m", "c_τ", "required", "finite, ≥ 0", "yaw reaction torque per unit thrust"},
                {"thrust_min", "N", "T_min", "0", "≥ 0, ≤ thrust_max", "smallest thrust per rotor"},
                {"thrust_max", "N", "T_max", "required", pos, "largest thrust per rotor"},
                {"mass", "kg", "m", "required", pos + ", hover thrust m g in [4 T_min, 4 T_max]", "mass, for the hover collective thrust"},
                {"gravity", "m/s²", "g", "9.81", pos, "gravitational acceleration"},
                {"source", "", "", "\"\"", "", "where the numbers come from"}},
               {}});
}

// The sections of `quadcert roa`, `quadcert sweep`, `quadcert tune`.
void add_roa_sweep_tune_sections(std::vector<SectionDoc>& s) {
  // roa: analysis/roa_study.h (QuadrotorRoaStudyParams), read by configs/roa_section.cc
  s.push_back({"roa", "settings of `quadcert roa` (analysis/roa_study.h): the region of attraction of one run, sampled and by cell mapping",
               "optional (numerical settings)",
               {{"controller", "", "", "the first run", "ndi | facm | fdoacm | ccfntsm (a run of the file)", "the run analysed (flag --run)"},
                {"samples", "1", "N", "4096", "whole number > 0", "Sobol samples of the 6-D box (flag --samples)"},
                {"slice_samples", "1", "", "2048", "whole number > 0", "Sobol samples of each slice"},
                {"seed", "1", "", "1", "whole number ≥ 0", "seed of the designs and of the cell maps' random points (flag --seed)"},
                {"jobs", "1", "", "2", "whole number > 0", "worker processes (flag --jobs; the result does not depend on it)"},
                {"horizon", "s", "", "6", pos, "largest duration of one run (early termination decides most sooner)"},
                {"dwell", "s", "", "1", "≥ 0", "time in the settle band (metrics.settle_band) before a run counts as converged"},
                {"divergence_bound", "state units", "", "1000", pos, "max-norm of the state beyond which a run is diverged"},
                {"rtol", "1", "", "1e-6", pos, "dopri5 relative tolerance"},
                {"atol", "state units", "", "1e-8", pos, "dopri5 absolute tolerance"},
                {"max_step", "s", "", "0.01", pos, "dopri5 largest step"},
                {"alpha", "sample units²", "α", "2 × CGAL's optimal α", pos, "alpha-shape parameter (squared radius) of the hulls"},
                {"disturbance", "", "d", "file", "file | zero",
                 "the disturbance of every estimate: the file's d(t), or d ≡ 0 (the certified Theorem-1 estimate needs z = d − d̂ ≡ 0)"},
                {"box", "", "", "see roa.box", "see roa.box", "the 6-D box of initial errors"},
                {"slices", "", "", "roll (e_phi × p), pitch (e_theta × q), roll_pitch (e_phi × e_theta)",
                 "list of {name, x, y, x_range, y_range}; x, y in e_phi, e_theta, e_psi, p, q, r; names unique, [A-Za-z0-9_-]",
                 "the 2-D slices (other coordinates at the file's initial state)"},
                {"cells", "", "", "see roa.cells", "see roa.cells", "the cell mapping of each slice"},
                {"certified", "", "", "see roa.certified", "see roa.certified",
                 "the certified estimate with Theorem 1's V (docs/proofs/roa_certified.md)"},
                {"proved", "", "", "none", "see roa.proved (needs a reach: section)",
                 "proved cells of each slice: branch and bound with the reachable tube of reach:'s class (analysis/roa_proved.h)"}},
               {}});
  s.push_back({"roa.proved", "proved cells per slice (analysis/roa_proved.h): each cell's reachable tube, for every disturbance of reach.class and every start of the cell, certifies it when it converges (inside metrics.settle_band for the dwell, |θ| <= reach.theta_max); a failed sample of the slice's design refutes a cell; the rest is split until the budget", "optional",
               {{"max_tubes", "1", "", "48", "whole number >= 1", "tubes per slice"},
                {"min_width", "1", "", "1/32", "in (0, 1]", "smallest cell side, as a fraction of the slice's side"},
                {"time_limit", "s", "", "100", pos, "wall time per slice"}},
               {}});
  s.push_back({"roa.certified", "the certified inner estimate {V <= c} with Theorem 1's V (analysis/roa_quadrotor_certified.h)", "optional",
               {{"theta_max", "rad", "θ̄", "1", "in (0, π/2)", "attitude domain |θ| <= θ̄ on which ‖A(x1)‖ <= a; larger: a larger c_θ, a smaller h1"},
                {"directions", "1", "", "64", "whole number ≥ 1", "Sobol directions of the torque search (each used with its e1 entries zeroed too: 8 rays)"},
                {"times", "1", "", "16", "whole number ≥ 1", "time points of the torque search on [t0, t0 + horizon]"},
                {"confirm_samples", "1", "", "48", "whole number ≥ 0", "confirmation runs uniform in {V <= c}; one that fails is a soundness failure (exit 1)"},
                {"grid", "1", "", "48", "whole number in [2, 1000]", "cells per axis of the {V <= c} mask drawn on each slice"}},
               {}});
  // sweep: configs/sweep_section.h (SweepSettings), read by `quadcert sweep` (studies/sweep.h)
  s.push_back({"sweep", "settings of `quadcert sweep` (studies/sweep.h): a parameter sweep or Monte Carlo of the file; the flags override them",
               "optional (numerical settings)",
               {{"params", "", "", "none (give --param)", "list of PATH=SPEC: PATH a numeric parameter of the file, SPEC lo:hi:n, lo:hi:n:log, a,b,c, uniform(lo,hi), normal(mu,sigma) or rel(±x%)",
                 "the swept parameters (flag --param, which replaces the list)"},
                {"samples", "1", "", "0", "whole number ≥ 0; ≥ 1 when a SPEC is a distribution", "draws per grid point (flag --samples)"},
                {"seed", "1", "", "1", "whole number ≥ 0", "seed of the draws (flag --seed)"},
                {"sampler", "", "", "sobol", "sobol | random", "scrambled Sobol or pseudo-random draws (flag --sampler)"},
                {"what", "", "", "[metrics]", "list of metrics, spec, certificate, certificate_all, margins, worst_case", "the quantities of every point (flag --what)"},
                {"run", "", "", "the first run", "ndi | facm | fdoacm | ccfntsm (a run of the file)", "the run evaluated (flag --run)"},
                {"chunk", "1", "", "0", "whole number ≥ 0", "points per chunk, the unit of scheduling and checkpointing (0: automatic; flag --chunk)"},
                {"time_limit", "s", "", "0", "≥ 0", "per-point wall-time limit; a point over it is a timeout row (0: none; flag --time-limit)"},
                {"jobs", "1", "", "1", "whole number in [1, 256]", "local worker processes (flag --jobs; under mpirun one per rank)"}},
               {}});
  // tune: configs/tune_section.h (analysis::TuneParams), read by `quadcert tune` (studies/tune.h)
  s.push_back({"tune", "settings of `quadcert tune` (analysis/tune.h): the gains searched so that the sound certificate holds with a margin; the flags override them",
               "optional (numerical settings)",
               {{"free", "", "", "every gain of the run's controller (see per_channel)",
                 "list of PATH or {path, lo, hi}: PATH controller.{C1..C4, K1..K4, b1}, observer.{A1, A2, k} or a numeric ccfntsm key, optionally [channel]; "
                 "no path twice or overlapping; 0 < lo < hi, the file's value in [lo, hi]; entries under a shared path equal",
                 "the free gains; bounds default to [v/4, 4v] of the file's value v (flag --free)"},
                {"per_channel", "", "", "false", "true | false; only without free", "default free list: shared paths (controller.C1) or one per channel (controller.C1[0], [1], [2])"},
                {"objective", "", "", "margin", "margin | residual | ise", "maximise the smallest relative row margin, minimise T2s's residual bound, or minimise the ISE (flag --objective)"},
                {"margin", "1", "μ", "0.05", "in [0, 1)", "every smooth certificate entry >= μ · max(1, |its value at the file's gains|)"},
                {"u_margin", "1", "", "0", "in [0, 1)", "accepted only when peak |u_j| <= (1 − u_margin) · u_max_j"},
                {"max_ise_ratio", "1", "", "2", "≥ 1", "accepted only when the ISE <= this × the ISE of the file's gains"},
                {"starts", "1", "", "8", "whole number in [1, 256]", "Ipopt multi-starts (start 0 = the file's gains)"},
                {"max_iter", "1", "", "200", "whole number ≥ 1", "Ipopt iterations per start"},
                {"backtracks", "1", "", "6", "whole number ≥ 0", "pull-backs towards the file's gains per rejected candidate"},
                {"refine", "1", "", "2", "whole number in [0, 20]", "bisections between the first accepted pull-back and the rejected one before it"},
                {"candidates", "1", "", "3", "whole number ≥ 1", "Stage-1 solutions re-certified by Stage 2"},
                {"ise_evaluations", "1", "", "400", "whole number ≥ 10", "Nelder–Mead simulations of objective ise"},
                {"seed", "1", "", "1", "whole number ≥ 0", "seed of the multi-starts and of random search"},
                {"jobs", "1", "", "1", "whole number ≥ 1", "parallel multi-starts (flag --jobs; the result does not depend on it)"}},
               {}});
  s.push_back({"roa.box", "the 6-D box of initial tracking errors e_phi, e_theta, e_psi (rad) and body rates p, q, r (rad/s)", "optional",
               {{"lo", "rad, rad/s", "", "[-1.5, -1.5, -1.5, -20, -20, -20]", "6 numbers, each < hi", "lower corner"},
                {"hi", "rad, rad/s", "", "[1.5, 1.5, 1.5, 20, 20, 20]", "6 numbers, each > lo", "upper corner"}},
               {}});
  s.push_back({"roa.cells", "cell mapping of each slice (CXSparse for the graph, UMFPACK for the capture probabilities)", "optional",
               {{"nx", "1", "", "200", "whole number ≥ 2, nx·ny ≤ 4e6", "cells along the slice's x"},
                {"ny", "1", "", "200", "whole number ≥ 2", "cells along the slice's y"},
                {"tau", "s", "τ", "0.1", pos, "the cell map's time step"},
                {"gcm_samples", "1", "", "0 (simple cell mapping only)", "whole number ≥ 0", "random points per cell of the generalised cell map"},
                {"gcm_amplitude", "rad/s²", "", "0", "≥ 0", "amplitude of the random constant disturbance of the generalised cell map"}},
               {}});
}

// The sections of `quadcert reach` and the Fig. 3 comparison.
void add_reach_fig3_sections(std::vector<SectionDoc>& s) {
  // fig3: controllers/homogeneous_observer.h (ScalarExampleParams), read by configs/config.cc
  // reach: analysis/reach_study.h (ReachStudyParams), read by configs/reach_section.cc
  s.push_back({"reach", "settings of `quadcert reach` (analysis/reach_study.h, docs/proofs/reach.md): the validated tube of one run for every start in a box and every disturbance of a class",
               "optional (numerical settings)",
               {{"run", "", "", "the first run", "ndi | facm | fdoacm (a run of the file; ccfntsm is not supported)", "the run analysed (flag --run)"},
                {"certify", "", "", "true", "true | false", "`quadcert certify` (and reproduce, sweep, Python) adds the tube's rows R.*: R.peak_error, R.settle, R.attitude_domain required (unless the policy is none), R.torque, R.observer informative"},
                {"horizon", "s", "T", "simulation.horizon", pos, "length of the tube"},
                {"step", "s", "h", "0.001", pos + ", <= horizon", "grid step of the attitude tube"},
                {"observer_bound", "", "", "cells", "cells | levels | tube", "how d − d̂ is bounded for fdoacm (analysis/reach_observer.h): Theorem 2's proved level sets then a validated cell iteration below them, the level sets alone, or the observer's own tube (tight, lasts ~30 ms)"},
                {"observer_step", "s", "", "0.0001", pos, "step of the FDO error tube (observer_bound: tube)"},
                {"observer_cells", "", "", "see reach.observer_cells", "see reach.observer_cells", "the cell iteration (observer_bound: cells)"},
                {"record_every", "1", "", "10", "whole number >= 1", "grid steps per recorded box of reach.json/reach.csv"},
                {"time_limit", "s", "", "600", pos, "wall-time budget; a tube that runs out is undecided"},
                {"band", "rad", "", "metrics.settle_band on every axis", "3 numbers > 0", "spec band on |x1 − x1d| after settle_by (rows R.peak_error, R.settle)"},
                {"settle_by", "s", "", "horizon / 2", "in [0, horizon)", "the spec time after t0"},
                {"theta_max", "rad", "θ̄", "1.4", "in (0, π/2)", "attitude domain |θ| <= θ̄ (row R.attitude_domain)"},
                {"attack", "", "", "true", "true | false", "also run the worst-case search in the same class: each row gets `attack` (a lower bound on the truth) and `ratio_to_attack`"},
                {"attack_knots", "1", "", "50", "whole number >= 2", "knots per channel of the attack's piecewise-linear class"},
                {"class", "", "", "see reach.class", "see reach.class", "the disturbance class"},
                {"start", "", "", "see reach.start", "see reach.start", "the box of starts"}},
               {}});
  s.push_back({"reach.observer_cells", "the cell iteration that continues Theorem 2's level sets below their residual level (analysis/reach_observer.h, docs/proofs/reach.md §5)",
               "optional (numerical settings)",
               {{"cells", "1", "", "32", "whole number in [2, 2000]", "cells per axis of each grid"},
                {"tau", "s", "τ", "0.004", pos, "period of the time-τ map"},
                {"substeps", "1", "", "8", "whole number >= 1", "box-method steps per period"},
                {"max_periods", "1", "", "400", "whole number >= 0", "periods iterated at most"},
                {"max_grids", "1", "", "40", "whole number >= 1", "grids at most (each the hull of the last invariant set)"},
                {"shrink", "1", "", "0.8", "in (0, 1)", "regrid once the set spans at most this fraction of its grid on an axis"},
                {"time_limit", "s", "", "120", pos, "wall-time budget per channel"}},
               {}});
  s.push_back({"reach.class", "the disturbance class of the tube: every d with |d_j| <= D_j and |ḋ_j| <= L_j between the declared steps (Assumption 1 with a magnitude bound), and a jump of at most the step height at each declared step",
               "optional (absent: the file's disturbance's own bounds over the horizon, its jumps as the declared steps)",
               {{"D", "rad/s²", "D", "the file's disturbance's bound over the horizon", "3 numbers >= 0", "magnitude bound per axis, at every time"},
                {"L", "rad/s³", "ϑ", "the file's disturbance's rate bound over the horizon", "3 numbers >= 0", "rate bound per axis, between the steps"},
                {"steps", "", "", "see reach.class.steps", "see reach.class.steps", "declared jumps (Table 1's kind)"}},
               {}});
  s.push_back({"reach.class.steps", "declared jumps of d (docs/proofs/reach.md §11): at each time d_j may jump by at most height_j (|d| <= D still holds); the tube restarts there with d and the observer's error widened by the height",
               "optional (absent with reach.class given: no jump; both keys when present)",
               {{"times", "s", "τ_s", "the file's jump times", "strictly increasing, finite", "the jump times (those in (t0, t0 + horizon) count)"},
                {"height", "rad/s²", "H", "the file's largest jump per axis", "3 numbers >= 0", "bound on each jump's height per axis"}},
               {}});
  s.push_back({"reach.start", "half-widths of the box of starts around initial.x1 and initial.x2 (λ, d̂ and x̂2 start as the file says)", "optional",
               {{"attitude", "rad", "", "[0, 0, 0]", "3 numbers >= 0", "around initial.x1"},
                {"rates", "rad/s", "", "[0, 0, 0]", "3 numbers >= 0", "around initial.x2"}},
               {}});
  s.push_back({"fig3", "the Fig. 3 scalar observer comparison (controllers/homogeneous_observer.h, configs/paper_fig3.yaml); "
                       "a file with fig3 uses no attitude section",
               "optional (a Fig.-3 file)",
               {{"x_coeff", "1/s", "", "-1", fin, "the plant ẋ = x_coeff·x + d"},
                {"x0", "1", "x(0)", "0", fin, "initial state"},
                {"d_sin", "1/s", "", "2", fin, "d(t) = d_sin·sin(d_sin_omega·t) + d_cos·cos(d_cos_omega·t)"},
                {"d_sin_omega", "rad/s", "", "1", fin, "see d_sin"},
                {"d_cos", "1/s", "", "1", fin, "see d_sin"},
                {"d_cos_omega", "rad/s", "", "2", fin, "see d_sin"},
                {"a1", "1", "a1 (46)", "5", pos, "FDO gain"},
                {"a2", "1", "a2 (46)", "20", pos, "FDO gain"},
                {"k", "1", "k (46)", "200", pos, "FDO gain"},
                {"sqrt_in_dhat", "", "", "false", "true | false", "(46) as printed, or with |x − x̂|^{1/2} in the d̂ law"},
                {"tau", "1", "τ [31]", "-0.1", "in [-0.24, 0] (r5 = 1 + 4τ > 0)", "homogeneity degree of the observer of [31]"},
                {"c", "1", "c1..c4 [31]", "[4, 6, 4, 1]", "4 numbers, each > 0", "gains of the observer of [31]"},
                {"L", "1", "L [31]", "5", pos, "gain of the observer of [31]"},
                {"B", "1", "B [31]", "50", pos, "saturation level Sat_B of its last line"},
                {"horizon", "s", "", "10", "in [1e-3, 1e4]", "length of the run"},
                {"output_dt", "s", "", "0.001", "in [1e-6, 10]", "output grid"},
                {"integrator", "", "", "dopri5", "see simulation.integrator", "the integrator"}},
               {}});
}

std::vector<SectionDoc> build() {
  std::vector<SectionDoc> s;
  add_scenario_sections(s);
  add_certify_sections(s);
  add_worst_case_sections(s);
  add_margins_sections(s);
  add_log_sections(s);
  add_roa_sweep_tune_sections(s);
  add_reach_fig3_sections(s);
  return s;
}

// A Markdown table cell: "–" when empty, '|' escaped (choices are written "a | b").
std::string cell(const std::string& v) {
  if (v.empty()) return "–";
  std::string out;
  for (char ch : v) {
    if (ch == '|') out += '\\';
    out += ch;
  }
  return out;
}

}  // namespace

const std::vector<SectionDoc>& schema() {
  static const std::vector<SectionDoc> s = build();
  return s;
}

const SectionDoc& section_doc(const std::string& path) {
  for (const SectionDoc& d : schema())
    if (d.path == path) return d;
  throw InternalError("section_doc: the section \"" + path + "\" is not in the schema");
}

void check_kind_keys(YamlReader& r, YamlMap& m, const std::string& section, const std::string& kind) {
  if (!m.present()) return;
  const SectionDoc& s = section_doc(section);
  const KindDoc* mine = nullptr;
  for (const KindDoc& k : s.kinds)
    if (k.name == kind) mine = &k;
  if (!mine) return;  // an unknown kind is reported by the kind's own choice check
  auto in = [](const std::vector<KeyDoc>& keys, const std::string& key) {
    for (const KeyDoc& k : keys)
      if (k.key == key) return true;
    return false;
  };
  std::string accepts;
  for (const KeyDoc& k : s.keys) accepts += (accepts.empty() ? "" : ", ") + k.key;
  for (const KeyDoc& k : mine->keys) accepts += ", " + k.key;
  for (const KindDoc& other : s.kinds) {
    if (&other == mine) continue;
    for (const KeyDoc& k : other.keys) {
      if (in(s.keys, k.key) || in(mine->keys, k.key) || !m.has(k.key)) continue;
      const YAML::Node n = m.raw(k.key);
      r.add(n, join_field(m.path(), k.key), describe(n),
            "is a key of kind " + other.name + ", not of kind " + kind + " (kind " + kind + " accepts: " + accepts + ")");
    }
  }
}

std::string config_markdown() {
  std::ostringstream o;
  o << "# The parameter file (generated)\n\n"
       "<!-- Generated from configs/schema.cc by `quadcert check --markdown > docs/CONFIG.md`; do not edit by hand.\n"
       "     tests/configs/schema_test.cc fails when this file and the schema disagree. -->\n\n"
       "A parameter file is YAML. Every key below is checked: an unknown key, a key of another kind, a\n"
       "missing required key or a value breaking its rule is refused (exit 2, every problem at once).\n"
       "What is certified (plant, controller, observer, initial state, disturbance) has no defaults;\n"
       "numerical settings do, and every default applied is listed in `Config::defaults_applied`.\n"
       "`quadcert check CONFIG` validates a file; `quadcert init FILE` writes a starter file.\n"
       "Top-level keys: `name` (required, 1–64 characters from A-Z a-z 0-9 _ - .), `title`, `description`, `report`.\n";
  auto table = [&](const std::vector<KeyDoc>& keys) {
    o << "\n| key | unit | paper symbol | default | rule | meaning |\n|---|---|---|---|---|---|\n";
    for (const KeyDoc& k : keys)
      o << "| `" << k.key << "` | " << cell(k.unit) << " | " << cell(k.symbol) << " | " << cell(k.def) << " | "
        << cell(k.rule) << " | " << cell(k.doc) << " |\n";
  };
  for (const SectionDoc& s : schema()) {
    o << "\n## `" << s.path << "`\n\n" << s.doc << ". Presence: " << s.presence << ".\n";
    if (!s.keys.empty()) table(s.keys);
    for (const KindDoc& k : s.kinds) {
      o << "\n### kind `" << k.name << "`\n\n" << k.doc << ".";
      if (k.keys.empty()) o << " No keys of its own.\n";
      else { o << "\n"; table(k.keys); }
    }
  }
  return o.str();
}

}  // namespace quadcert::config
