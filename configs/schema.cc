#include "configs/schema.h"

#include <algorithm>
#include <sstream>

#include "analysis/margin_checks_params.h"
#include "analysis/margins_params.h"
#include "configs/certify_section.h"
#include "configs/fields.h"
#include "configs/log_section.h"
#include "configs/margins_section.h"
#include "configs/reach_section.h"
#include "configs/roa_section.h"
#include "configs/sweep_section.h"
#include "configs/tune_section.h"
#include "configs/worst_case_section.h"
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

// The Fig. 3 comparison: controllers/homogeneous_observer.h (ScalarExampleParams), read by configs/config.cc.
void add_fig3_sections(std::vector<SectionDoc>& s) {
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
  // the analysis sections: each section's table and docs live beside its reader
  add_certify_schema(s);
  add_worst_case_schema(s);
  add_margins_schema(s);
  add_log_schema(s);
  add_roa_schema(s);
  add_roa_box_cells_schema(s);
  add_sweep_schema(s);
  add_tune_schema(s);
  add_reach_schema(s);
  add_fig3_sections(s);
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
