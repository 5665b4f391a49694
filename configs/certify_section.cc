#include "configs/certify_section.h"

#include <algorithm>

#include "configs/yaml_reader.h"

namespace quadcert::config {
namespace {

const std::string kPos = "finite, > 0";

// `require:` (Policy::require), printed as a YAML flow list.
Field<proofs::CertifyParams> require_field() {
  using P = proofs::CertifyParams;
  Field<P> f = documented_field<P>(
      {"require", "", "", "", "non-empty tokens: printed | optimised | sound | all | none | an id | id prefix* | id:channel, '-' excludes",
       "the policy: the checks that must hold (flag --require replaces it)"});
  f.read = [](YamlMap& m, P& p) { return m.get("require", p.policy.require); };
  f.show = [](const P& p) {
    std::string s;
    for (const std::string& t : p.policy.require) s += (s.empty() ? "" : ", ") + t;
    return "[" + s + "]";
  };
  return f;
}

}  // namespace

const std::vector<Field<proofs::CertifyParams>>& certify_fields() {
  using P = proofs::CertifyParams;
  static const std::vector<Field<P>> f = {
      require_field(),
      member_field(&P::run, {"run", "", "", "the first FACM/FDOACM run", "facm | fdoacm", "the run whose trajectory gives Δ of Theorem 1"}),
      member_field(&P::d31, {"d31", "1", "d31 (Lemma 3, (23))", "", kPos, "d31 of the printed Theorem-1 form"}),
      member_field(&P::d32, {"d32", "1", "d32 (Lemma 3, (24))", "", kPos, "d32 of the printed Theorem-1 form"}),
      member_field(&P::lemma4_theta, {"lemma4_theta", "1", "θ (Lemma 4)", "", "in (0, 1)", "θ of the Lemma-4 settling bound"}),
      member_field(&P::theta_max, {"theta_max", "rad", "θ̄", "", "in (0, 1.5)",
                                   "domain |θ| ≤ θ̄ of the sound Theorem 1 (A(x1) is singular at π/2)"}),
      member_field(&P::p11_min, {"p11_min", "1", "P11 (35)", "", "≥ 0", "lower end of the P11 search (raised to just above a1²/2)"}),
      member_field(&P::p11_max_factor, {"p11_max_factor", "1", "", "", "> 0.5", "upper end of the P11 search = p11_max_factor·a1²"}),
      member_field(&P::z2_target, {"z2_target", "rad/s²", "", "0 (none)", "≥ 0",
                                   "required ultimate bound on |d − d̂| (T2s.residual, T2s.residual_levels)"}),
      member_field(&P::t2_start_factor, {"t2_start_factor", "1", "", "", "in (1, 1e6]",
                                         "T2s.*_z0: the observer error simulated from V(0) = t2_start_factor·V_b"}),
      documented_field<P>({"box", "", "", "see certify.box", "see certify.box", "the sets the direct checks search"}),
      documented_field<P>({"direct", "", "", "see certify.direct", "see certify.direct", "the budget of the direct checks (falsifiers)"}),
      documented_field<P>({"t1_proof", "", "", "see certify.t1_proof", "see certify.t1_proof", "the interval proof of T1s.direct's premise"}),
  };
  return f;
}

const std::vector<Field<proofs::T1ProofParams>>& certify_t1_proof_fields() {
  using P = proofs::T1ProofParams;
  static const std::vector<Field<P>> f = {
      member_field(&P::eta, {"eta", "1", "η", "", "in (0, 0.5)",
                             "proof margin: the proved premise has h1ᵖ = (1 − 1.5η)h1ˢ (smaller: tighter, more boxes)"}),
      member_field(&P::max_boxes, {"max_boxes", "1", "", "", "whole number ≥ 1", "budget per channel: boxes evaluated (beyond it: undecided)"}),
      member_field(&P::max_depth, {"max_depth", "1", "", "", "whole number in [1, 2000]", "bisections of one box before it is left undecided"}),
  };
  return f;
}

const std::vector<Field<proofs::CertifyParams>>& certify_box_fields() {
  using P = proofs::CertifyParams;
  static const std::vector<Field<P>> f = {
      member_field(&P::box_phi, {"phi", "rad", "φ", "", kPos, "|φ| ≤ phi"}),
      member_field(&P::box_theta, {"theta", "rad", "θ", "", "in (0, 1.5)", "|θ| ≤ theta (the sound check uses min(theta, theta_max))"}),
      member_field(&P::box_psi, {"psi", "rad", "ψ", "", kPos, "|ψ| ≤ psi"}),
      member_field(&P::box_e2, {"e2", "rad/s", "e2 (11)", "", kPos, "|e2_j| ≤ e2"}),
      member_field(&P::box_lambda1, {"lambda1", "rad", "λ1 (13)", "", "≥ 0", "|λ1_j| ≤ lambda1"}),
      member_field(&P::box_lambda2, {"lambda2", "rad/s", "λ2 (15)", "", "≥ 0", "|λ2_j| ≤ lambda2"}),
      member_field(&P::box_z1, {"z1", "rad/s", "z1 (32)", "", "> 1e-9", "|z1| ≤ z1 in the Theorem-2 checks and proofs"}),
      member_field(&P::box_z2, {"z2", "rad/s²", "z2 (33)", "", kPos, "|z2| ≤ z2 in the Theorem-2 checks and proofs"}),
  };
  return f;
}

const std::vector<Field<proofs::DirectCheckParams>>& certify_direct_fields() {
  using P = proofs::DirectCheckParams;
  static const std::vector<Field<P>> f = {
      member_field(&P::samples, {"samples", "1", "", "", "whole number ≥ 1", "random samples of the box (flag --samples replaces it)"}),
      member_field(&P::starts, {"starts", "1", "", "", "whole number in [0, samples]", "Ipopt starts from the worst samples"}),
      member_field(&P::max_iter, {"max_iter", "1", "", "", "whole number ≥ 1", "Ipopt iterations per start"}),
      seed_field<P>({"seed", "1", "", "", "whole number ≥ 0", "RNG seed (results are reproducible)"},
                    [](auto& p) -> auto& { return p.seed; }),
      member_field(&P::tolerance, {"tolerance", "1", "", "", kPos, "a point violates when the normalised excess is above this"}),
  };
  return f;
}

proofs::CertifyParams read_certify(const YAML::Node& node, const std::string& source) {
  proofs::CertifyParams s;
  YamlReader reader("{}", source);
  {
    YamlMap m(reader, node, "certify");
    read_fields(certify_fields(), m, s);
    {
      YamlMap b = m.map("box");
      read_fields(certify_box_fields(), b, s);
      b.finish();
    }
    {
      YamlMap d = m.map("direct");
      read_fields(certify_direct_fields(), d, s.direct);
      d.finish();
    }
    {
      YamlMap t = m.map("t1_proof");
      read_fields(certify_t1_proof_fields(), t, s.t1_proof);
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

void add_certify_schema(std::vector<SectionDoc>& s) {
  s.push_back({"certify", "settings of `quadcert certify` (proofs_numeric/certify.h)", "optional (numerical settings)",
               key_docs(certify_fields()), {}});
  s.push_back({"certify.t1_proof", "the interval branch-and-bound proof of the sound Theorem-1 premise (docs/proofs/theorem1.md §8)",
               "optional", key_docs(certify_t1_proof_fields()), {}});
  s.push_back({"certify.box", "the sets searched by the direct checks T1*.direct (x1, e2, λ) and T2*.direct (z)", "optional",
               key_docs(certify_box_fields()), {}});
  s.push_back({"certify.direct", "the falsifier of the direct checks: random samples, then Ipopt from the worst", "optional",
               key_docs(certify_direct_fields()), {}});
}

}  // namespace quadcert::config
