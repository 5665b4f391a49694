#include "configs/certify_section.h"

#include <algorithm>

#include "configs/yaml_reader.h"

namespace quadcert::config {

proofs::CertifyParams read_certify(const YAML::Node& node, const std::string& source) {
  proofs::CertifyParams s;
  YamlReader reader("{}", source);
  {
    YamlMap m(reader, node, "certify");
    m.get("require", s.policy.require);
    m.get("run", s.run);
    m.get("d31", s.d31);
    m.get("d32", s.d32);
    m.get("lemma4_theta", s.lemma4_theta);
    m.get("theta_max", s.theta_max);
    m.get("p11_min", s.p11_min);
    m.get("p11_max_factor", s.p11_max_factor);
    m.get("z2_target", s.z2_target);
    m.get("t2_start_factor", s.t2_start_factor);
    {
      YamlMap b = m.map("box");
      b.get("phi", s.box_phi);
      b.get("theta", s.box_theta);
      b.get("psi", s.box_psi);
      b.get("e2", s.box_e2);
      b.get("lambda1", s.box_lambda1);
      b.get("lambda2", s.box_lambda2);
      b.get("z1", s.box_z1);
      b.get("z2", s.box_z2);
      b.finish();
    }
    {
      YamlMap d = m.map("direct");
      d.get("samples", s.direct.samples);
      d.get("starts", s.direct.starts);
      d.get("max_iter", s.direct.max_iter);
      int seed = static_cast<int>(s.direct.seed);
      if (d.get("seed", seed)) {
        if (seed < 0) reader.add({"certify.direct.seed", std::to_string(seed), "must be >= 0"});
        s.direct.seed = static_cast<unsigned>(std::max(seed, 0));
      }
      d.get("tolerance", s.direct.tolerance);
      d.finish();
    }
    {
      YamlMap t = m.map("t1_proof");
      t.get("eta", s.t1_proof.eta);
      t.get("max_boxes", s.t1_proof.max_boxes);
      t.get("max_depth", s.t1_proof.max_depth);
      t.finish();
    }
    if (!s.run.empty() && s.run != "facm" && s.run != "fdoacm")
      reader.add({"certify.run", s.run, "must be facm or fdoacm (a law with the auxiliary system)"});
    m.finish();
  }
  Problems ps = reader.problems();
  if (ps.empty()) ps = s.validate("certify");
  throw_if_any(ps);
  return s;
}

}  // namespace quadcert::config
