#include "apps/config.h"

#include <openssl/evp.h>

#include <fstream>
#include <sstream>

#include "model/validate.h"

namespace quadcert::config {
namespace {

using controllers::ClosedLoopParams;

void read_plant(YamlMap m, model::PlantParams& p) {
  m.get("J", p.J, true);
  m.get("u_max", p.u_max, true);
  m.get("cos_theta_min", p.cos_theta_min);
}

void read_reference(YamlMap m, model::ReferenceParams& p) {
  m.get("scale", p.scale);
  auto chans = m.list("channels");
  if (m.has("channels") && chans.size() != 3) {
    m.allow("channels");
    // reported below via the size check
  }
  if (!chans.empty() && chans.size() != 3) {
    Problem pr{join_field(m.path(), "channels"), std::to_string(chans.size()) + " entries",
               "must list exactly 3 channels (phi_d, theta_d, psi_d)"};
    throw InputError({pr});
  }
  for (std::size_t j = 0; j < chans.size(); ++j) {
    auto& c = p.channel[j];
    std::string kind = std::string(model::to_string(c.kind));
    if (chans[j].get_choice("kind", kind, {"sinusoid", "constant", "smooth_step"}, true))
      c.kind = model::parse_reference_kind(kind, "kind");
    chans[j].get("amplitude", c.amplitude);
    chans[j].get("omega", c.omega);
    chans[j].get("phase", c.phase);
    chans[j].get("offset", c.offset);
    chans[j].get("from", c.from);
    chans[j].get("to", c.to);
    chans[j].get("start", c.start);
    chans[j].get("duration", c.duration);
  }
}

void read_disturbance(YamlReader& r, YamlMap m, model::DisturbanceParams& p) {
  std::string kind = std::string(model::to_string(p.kind));
  if (m.get_choice("kind", kind, {"zero", "constant", "table1", "knots", "sines"}, m.present()))
    p.kind = model::parse_disturbance_kind(kind, "disturbance.kind");
  m.get("scale", p.scale);
  m.get("constant", p.constant);
  m.get("table1_sign", p.table1_sign);
  m.get("knot_times", p.knot_times);
  if (YAML::Node kv = m.raw("knot_values"); kv.IsDefined() && !kv.IsNull()) {
    const std::string f = join_field(m.path(), "knot_values");
    if (!kv.IsSequence()) {
      r.add(kv, f, "", "must be a list of [d_p, d_q, d_r] rows");
    } else {
      p.knot_values.clear();
      for (std::size_t i = 0; i < kv.size(); ++i) {
        YAML::Node row = kv[i];
        Vec3d v = Vec3d::Zero();
        if (!row.IsSequence() || row.size() != 3) {
          r.add(row, index_field(f, static_cast<int>(i)), "", "must be a list of 3 numbers [d_p, d_q, d_r]");
          continue;
        }
        bool ok = true;
        for (int j = 0; j < 3; ++j) {
          try {
            v[j] = row[static_cast<std::size_t>(j)].as<double>();
            if (!std::isfinite(v[j])) throw std::invalid_argument("nf");
          } catch (const std::exception&) {
            r.add(row[static_cast<std::size_t>(j)], index_field(index_field(f, static_cast<int>(i)), j),
                  row[static_cast<std::size_t>(j)].IsScalar() ? row[static_cast<std::size_t>(j)].Scalar() : "",
                  "must be a finite number");
            ok = false;
          }
        }
        if (ok) p.knot_values.push_back(v);
      }
    }
  }
  m.get("sine_offset", p.sine_offset);
  auto sines = m.list("sines");
  if (!sines.empty()) p.sines.clear();
  for (auto& s : sines) {
    model::SineTerm t;
    std::string ch = "p";
    if (s.get_choice("channel", ch, {"p", "q", "r"}, true)) t.channel = ch == "p" ? 0 : (ch == "q" ? 1 : 2);
    s.get("amplitude", t.amplitude, true);
    s.get("omega", t.omega, true);
    s.get("phase", t.phase);
    p.sines.push_back(t);
  }
  auto steps = m.list("steps");
  if (!steps.empty()) p.steps.clear();
  for (auto& s : steps) {
    model::DisturbanceStep st;
    s.get("time", st.time, true);
    s.get("height", st.height, true);
    p.steps.push_back(st);
  }
}

void read_gains(YamlMap m, ClosedLoopParams& p) {
  auto& g = p.gains;
  m.get("C1", g.C1); m.get("C2", g.C2); m.get("C3", g.C3); m.get("C4", g.C4);
  m.get("K1", g.K1); m.get("K2", g.K2); m.get("K3", g.K3); m.get("K4", g.K4);
  m.get("b1", g.b1);
  m.get("m", g.m);
  m.get("n", g.n);
  std::string s = std::string(controllers::to_string(g.aux_sign));
  if (m.get_choice("aux_sign", s, {"error", "self"})) g.aux_sign = controllers::parse_aux_sign(s, "aux_sign");
  m.get("guard_eps", g.guard_eps);
  auto f = m.map("command_filter");
  f.get("enabled", p.command_filter.enabled);
  f.get("omega", p.command_filter.omega);
  f.get("zeta", p.command_filter.zeta);
}

void read_fdo(YamlMap m, controllers::FdoParams& p) {
  m.get("A1", p.A1);
  m.get("A2", p.A2);
  m.get("k", p.k);
  m.get("sqrt_in_dhat", p.sqrt_in_dhat);
}

void read_ccfntsm(YamlMap m, controllers::CcfntsmParams& p) {
  m.get("beta1", p.beta1); m.get("beta2", p.beta2);
  m.get("gamma1", p.gamma1); m.get("gamma2", p.gamma2);
  m.get("k1", p.k1); m.get("k2", p.k2);
  m.get("rho", p.rho);
  m.get("l1", p.l1); m.get("l2", p.l2);
  m.get("L", p.L);
}

void read_initial(YamlMap m, controllers::InitialState& p) {
  m.get("x1", p.x1);
  m.get("x2", p.x2);
  m.get("lambda1", p.lambda1);
  m.get("lambda2", p.lambda2);
  Vec3d xh;
  if (m.get("xhat2", xh)) p.xhat2 = xh;
  m.get("dhat", p.dhat);
}

void read_integrator(YamlMap m, model::IntegratorParams& p) {
  std::string k = std::string(model::to_string(p.kind));
  if (m.get_choice("kind", k, {"dopri5", "rk4"})) p.kind = model::parse_integrator_kind(k, "kind");
  m.get("rtol", p.rtol);
  m.get("atol", p.atol);
  m.get("dt", p.dt);
  m.get("max_step", p.max_step);
  m.get("max_steps", p.max_steps);
}

void read_simulation(YamlMap m, controllers::SimulationParams& s, controllers::SampledParams& sp) {
  m.get("t0", s.t0);
  m.get("horizon", s.horizon);
  m.get("output_dt", s.output_dt);
  read_integrator(m.map("integrator"), s.integrator);
  auto smp = m.map("sampled");
  smp.get("enabled", sp.enabled);
  smp.get("rate_hz", sp.rate_hz);
}

void read_fig3(YamlMap m, controllers::ScalarExampleParams& p) {
  m.get("x_coeff", p.x_coeff);
  m.get("x0", p.x0);
  m.get("d_sin", p.d_sin); m.get("d_sin_omega", p.d_sin_omega);
  m.get("d_cos", p.d_cos); m.get("d_cos_omega", p.d_cos_omega);
  m.get("a1", p.a1); m.get("a2", p.a2); m.get("k", p.k);
  m.get("sqrt_in_dhat", p.sqrt_in_dhat);
  m.get("tau", p.tau);
  std::vector<double> c;
  if (m.get("c", c)) {
    if (c.size() == 4) std::copy(c.begin(), c.end(), p.c.begin());
    else throw InputError(join_field(m.path(), "c"), std::to_string(c.size()) + " numbers", "must list 4 numbers c1..c4");
  }
  m.get("L", p.L);
  m.get("B", p.B);
  m.get("horizon", p.horizon);
  m.get("output_dt", p.output_dt);
  read_integrator(m.map("integrator"), p.integrator);
}

}  // namespace

std::string sha256_hex(const std::string& bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(bytes.data(), bytes.size(), md, &len, EVP_sha256(), nullptr);
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < len; ++i) {
    out += hex[md[i] >> 4];
    out += hex[md[i] & 15];
  }
  return out;
}

controllers::ClosedLoopParams Config::loop_for(const RunSpec& r) const {
  controllers::ClosedLoopParams p = loop;
  p.controller = r.controller;
  p.dhat = r.dhat;
  return p;
}

controllers::SimulationParams Config::simulation_for(const RunSpec& r) const {
  controllers::SimulationParams s = simulation;
  if (r.integrator) s.integrator = *r.integrator;
  return s;
}

const RunSpec& Config::run(const std::string& name) const {
  if (name.empty()) return runs.front();
  std::string names;
  for (const RunSpec& r : runs) {
    if (controllers::to_string(r.controller) == name) return r;
    names += (names.empty() ? "" : ", ") + std::string(controllers::to_string(r.controller));
  }
  throw InputError("--controller", name, "is not a run of this parameter file (runs: " + names + ")");
}

Config parse_config(const std::string& text, const std::string& source) {
  Config c;
  c.path = source;
  c.text = text;
  c.sha256 = sha256_hex(text);
  YamlReader r(text, source);
  if (!r.ok_syntax()) throw InputError(r.problems());
  try {
    YamlMap root = r.root();
    root.get("name", c.name, true);
    root.get("title", c.title);
    root.allow("description");
    read_plant(root.map("plant", true), c.loop.plant);
    read_reference(root.map("reference"), c.loop.reference);
    read_disturbance(r, root.map("disturbance"), c.loop.disturbance);
    read_gains(root.map("controller"), c.loop);
    read_fdo(root.map("observer"), c.loop.fdo);
    read_ccfntsm(root.map("ccfntsm"), c.loop.ccfntsm);
    read_initial(root.map("initial"), c.loop.initial);
    read_simulation(root.map("simulation"), c.simulation, c.loop.sampled);
    {
      auto m = root.map("metrics");
      m.get("settle_band", c.metrics.settle_band);
      m.get("observer_after", c.metrics.observer_after);
    }
    auto runs = root.list("runs", true);
    for (auto& rm : runs) {
      RunSpec rs;
      std::string ctrl = "fdoacm";
      if (rm.get_choice("controller", ctrl, {"ndi", "facm", "fdoacm", "ccfntsm"}, true))
        rs.controller = controllers::parse_controller_kind(ctrl, "controller");
      // default d̂ per controller (MODEL.md §4): observer for fdoacm/ccfntsm, known otherwise
      std::string dh = (rs.controller == controllers::ControllerKind::kFdoacm ||
                        rs.controller == controllers::ControllerKind::kCcfntsm)
                           ? "observer"
                           : "known";
      rm.get_choice("dhat", dh, {"known", "zero", "observer"});
      rs.dhat = controllers::parse_disturbance_estimate(dh, "dhat");
      rs.label = std::string(controllers::to_string(rs.controller));
      rm.get("label", rs.label);
      if (rm.has("integrator")) {
        model::IntegratorParams ip = c.simulation.integrator;
        read_integrator(rm.map("integrator"), ip);
        rs.integrator = ip;
      }
      for (const RunSpec& other : c.runs)
        if (other.controller == rs.controller)
          r.add(YAML::Node(), join_field(rm.path(), "controller"), ctrl, "each controller may appear in runs only once");
      c.runs.push_back(rs);
    }
    if (root.has("runs") && runs.empty()) r.add(YAML::Node(), "runs", "[]", "must list at least one run");
    if (root.has("fig3")) {
      controllers::ScalarExampleParams f;
      read_fig3(root.map("fig3"), f);
      c.fig3 = f;
    } else {
      root.allow("fig3");
    }
    c.certify = root.raw("certify");
    c.worst_case = root.raw("worst_case");
    root.allow("report");
    root.finish();
  } catch (const InputError& e) {
    for (const Problem& p : e.problems()) r.add(p);
  } catch (const YAML::Exception& e) {
    r.add({"(file)", "", std::string("YAML error: ") + e.what()});
  }
  if (r.problems().empty()) {
    Problems ps;
    for (const RunSpec& rs : c.runs) {
      Problems more = c.loop_for(rs).validate();
      for (Problem& p : more) {
        if (p.field == "dhat") p.field = "runs[" + std::string(controllers::to_string(rs.controller)) + "].dhat";
        if (std::find_if(ps.begin(), ps.end(), [&](const Problem& q) { return q.field == p.field && q.rule == p.rule; }) == ps.end())
          ps.push_back(p);
      }
    }
    if (c.runs.empty()) c.runs.push_back({});
    for (std::size_t i = 0; i < c.runs.size(); ++i)
      if (c.runs[i].integrator) {
        Problems more = c.runs[i].integrator->validate("runs[" + std::to_string(i) + "].integrator");
        ps.insert(ps.end(), more.begin(), more.end());
      }
    Problems more = c.simulation.validate("simulation");
    ps.insert(ps.end(), more.begin(), more.end());
    more = c.metrics.validate("metrics");
    ps.insert(ps.end(), more.begin(), more.end());
    if (c.fig3) {
      more = c.fig3->validate("fig3");
      ps.insert(ps.end(), more.begin(), more.end());
    }
    r.locate(ps);
    for (Problem& p : ps) r.add(p);
  }
  throw_if_any(r.problems());
  c.loop.controller = c.runs.front().controller;
  c.loop.dhat = c.runs.front().dhat;
  return c;
}

Config load_config(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("CONFIG", path, "cannot be opened for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (ss.str().size() > 16 * 1024 * 1024) throw InputError("CONFIG", path, "is larger than 16 MiB");
  return parse_config(ss.str(), path);
}

}  // namespace quadcert::config
