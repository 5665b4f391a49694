// `quadcert certify` end to end (owned by the certify helper): the exit codes 0 / 1 / 2 / 3, the
// certificate.json and JUnit XML parsed back and checked against each other, the policy (file and
// --require), and vacuous checks failing visibly. Runs use a copy of paper_s2.yaml with a small
// direct-check budget (samples, Ipopt starts and iterations) so that each run takes a few seconds;
// the verdicts asserted here do not depend on that budget (they are conditions evaluated in
// closed form, or the vacuity of a bound).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "configs/config.h"
#include "proofs_numeric/certify.h"
#include "proofs_numeric/certify_conditions.h"
#include "test_process.h"

namespace quadcert {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::files_under;
using testing::read_file;
using testing::run_quadcert;
using testing::write_file;

const fs::path kConfigs = fs::path(QUADCERT_SOURCE_DIR) / "configs";

class CertifyCli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(testing::quadcert_binary())) << "build the quadcert target first";
    dir_ = testing::scratch_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// paper_<s>.yaml plus a `certify:` section (`extra` lines inside it) with a small budget.
  fs::path fast_config(const std::string& s, const std::string& extra = "") {
    std::string text = read_file(kConfigs / ("paper_" + s + ".yaml"));
    EXPECT_EQ(text.find("\ncertify:"), std::string::npos) << "the shipped config has a certify section now";
    text += "\ncertify:\n  direct: {samples: 400, starts: 1, max_iter: 15}\n" + extra;
    // the theorems' rows only: the reachable tube's rows R.* are tested in reach_cli_test.cc
    if (const auto at = text.find("\n  certify: true "); at != std::string::npos) text.replace(at, 16, "\n  certify: false");
    const fs::path p = dir_ / ("fast_" + s + "_" + std::to_string(++configs_) + ".yaml");
    write_file(p, text);
    return p;
  }
  testing::ProcessResult certify(const std::vector<std::string>& extra) {
    std::vector<std::string> a{"certify"};
    a.insert(a.end(), extra.begin(), extra.end());
    return run_quadcert(a, dir_);
  }
  fs::path dir_;
  int configs_ = 0;
};

/// The JUnit file's test cases: "form/name" → failure type ("" when it passes, "skipped" when advisory).
std::map<std::string, std::string> junit_cases(const std::string& xml) {
  std::map<std::string, std::string> out;
  const std::regex tc(R"re(<testcase classname="quadcert\.certify\.(\w+)" name="([^"]+)" time="0">([\s\S]*?)</testcase>)re");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), tc); it != std::sregex_iterator(); ++it) {
    const std::string body = (*it)[3];
    std::string kind;
    std::smatch m;
    if (std::regex_search(body, m, std::regex(R"re(<failure message="[^"]*" type="(\w+)"/>)re"))) kind = m[1];
    else if (body.find("<skipped") != std::string::npos) kind = "skipped";
    out[std::string((*it)[1]) + "/" + std::string((*it)[2])] = kind;
  }
  return out;
}

int attr(const std::string& xml, const std::string& tag, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(xml, m, std::regex("<" + tag + R"( [^>]*)" + name + R"re(="(\d+)")re"))) return -1;
  return std::stoi(m[1]);
}

TEST_F(CertifyCli, SoundPolicyExits1OnTheGuaranteeNotOnVacuousBoundsAndJsonJunitAgree) {
  const fs::path cfg = fast_config("s2");
  const fs::path junit = dir_ / "cert.xml";
  const auto r =
      certify({cfg.string(), "--out", (dir_ / "out").string(), "--junit", junit.string(), "--require", "sound"});
  // Policy = every sound form. The run-based T2s.time_bound is vacuous (the FDO error starts
  // inside V <= V_b in each segment): the best case, so it holds. What fails: the
  // closed-form T1s.invariant_domain (required by "sound", not by the default policy), and
  // G.attitude_band — without the tube (reach rows off here) the guarantee is Theorem 1's 2.97 rad
  // against a 0.01-rad band. stderr says so in one line.
  ASSERT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("NOT CERTIFIED"));
  EXPECT_THAT(r.err, HasSubstr("T1s.invariant_domain"));
  EXPECT_THAT(r.err, HasSubstr("G.attitude_band[all]"));
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("T2s.time_bound[p]")));
  EXPECT_THAT(r.out, HasSubstr("holds(vac)*"));

  const nlohmann::json j = nlohmann::json::parse(read_file(dir_ / "out/certificate.json"));
  EXPECT_EQ(j["config"], cfg.string());
  EXPECT_EQ(j["config_sha256"].get<std::string>().size(), 64u);
  EXPECT_FALSE(j["version"].get<std::string>().empty());
  EXPECT_EQ(j["certified"], false);
  EXPECT_EQ(j["policy"], nlohmann::json::array({"sound"}));
  std::set<std::string> ids;
  const std::set<std::string> forms{"printed", "optimised", "sound"}, channels{"p", "q", "r", "all"};
  const auto known = proofs::known_check_ids();
  int required_failing = 0, required_vacuous = 0;
  for (const auto& c : j["checks"]) {
    const std::string id = c["id"], ch = c["channel"], form = c["form"], ref = c["ref"];
    ids.insert(id + ":" + ch);
    EXPECT_TRUE(forms.count(form)) << id << " form " << form;
    EXPECT_TRUE(channels.count(ch)) << id << " channel " << ch;
    // proofs::certify throws on its own rows whose id is missing from known_check_ids(), but
    // studies/certify.cc appends G.attitude_band (and S.producible with motors:) after that
    // check; --require validates its tokens against known_check_ids(), so an appended row
    // missing there could be printed yet not be required by name. This guards those rows.
    EXPECT_NE(std::find(known.begin(), known.end(), id), known.end()) << id;
    // every verdict traces back to the paper: a theorem or assumption, with an equation where one exists
    EXPECT_TRUE(ref.rfind("Theorem 1", 0) == 0 || ref.rfind("Theorem 2", 0) == 0 || ref == "Assumption 1") << id << ": " << ref;
    if (id.rfind("T1.", 0) == 0 || id == "T2.Pi" || id == "T2.P" || id == "T2.direct") { EXPECT_THAT(ref, HasSubstr("eq. (")); }
    EXPECT_EQ(c["required"], form == "sound") << id;
    if (c["vacuous"] == true) { EXPECT_EQ(c["holds"], true) << id << ": a vacuous check holds (trivially)"; }
    if (c["required"] == true && (c["holds"] == false)) ++required_failing;
    if (c["required"] == true && c["vacuous"] == true) ++required_vacuous;
    EXPECT_FALSE(c["note"].get<std::string>().empty()) << id;
    // every row states its evidence; Theorem 1's bounds rest on the run's Δ, θ̄ and box, so no
    // Theorem-1 bound row may say proved: only the premise (T1s.direct, by the interval proof whose
    // note says so) and the closed-form domain row can
    const std::string ev = c["evidence"];
    EXPECT_TRUE(proofs::parse_check_evidence(ev).has_value()) << id << ": " << ev;
    if (id.rfind("T1", 0) == 0 && id != "T1s.direct" && id != "T1s.invariant_domain") { EXPECT_NE(ev, "proved") << id; }
    if (id == "T1s.direct" && ev == "proved") { EXPECT_THAT(c["note"].get<std::string>(), HasSubstr("): proved (")); }
    if (id == "T1s.invariant_domain") {
      // the paper's pitch reference reaches 0.82 rad of θ̄ = 1: no sublevel set fits (theorem1.md §8)
      EXPECT_EQ(c["holds"], false) << c["note"];
      EXPECT_LT(c["value"].get<double>(), 0.02) << c["note"];
    }
    if (c["holds"] == true && id.find("direct") != std::string::npos) {
      EXPECT_TRUE(ev == "sampled" || ev == "proved") << id << ": " << ev;
    }
  }
  for (const char* ch : {"p", "q", "r"})
    for (const char* id : {"T1.h1", "T1.h2", "T1.settling_bound", "T1.direct", "T2.P", "T2.Pi", "T2.time_bound",
                           "T2.direct", "A1.rate_bound", "T2s.P", "T2s.Pi", "T2s.residual", "T2s.time_bound",
                           "T2s.time_bound_z0", "T2s.direct", "T2s.residual_levels", "T2s.time_bound_levels",
                           "T2s.time_bound_levels_z0"})
      EXPECT_TRUE(ids.count(std::string(id) + ":" + ch)) << id << "[" << ch << "] missing";
  for (const char* ch : {"p", "q", "r"}) EXPECT_TRUE(ids.count(std::string("S.authority:") + ch));
  for (const char* id : {"T1s.domain", "T1s.h1", "T1s.h2", "T1s.residual", "T1s.settling_bound",
                         "T1s.settling_comparison", "T1s.exponential_phase", "T1s.direct", "S.sampled_data",
                         "S.command_filter", "S.other_law", "G.attitude_band"})
    EXPECT_TRUE(ids.count(std::string(id) + ":all")) << id << " missing";
  EXPECT_EQ(required_vacuous, 3);  // T2s.time_bound of p, q, r: they hold
  EXPECT_EQ(required_failing, 2);  // T1s.invariant_domain (a finding) and G.attitude_band, nothing else

  // Printed-form findings that hold for any budget (closed form): h1 < 0, Π never PD, steps break A1.
  // T1.h1 with the printed constants is a polynomial in them equal to −17.5025 up to round-off
  // (|h1| ~ 20, a few ulps); certificate.json writes round-trip digits
  constexpr double kPrintedH1Tol = 1e-9;
  int printed_h1 = 0;
  for (const auto& c : j["checks"]) {
    if (c["id"] == "T1.h1" && c["form"] == "printed") {
      ++printed_h1;
      EXPECT_NEAR(c["value"].get<double>(), -17.5025, kPrintedH1Tol);
    }
    if (c["id"] == "T2.Pi") { EXPECT_EQ(c["holds"], false); }
    if (c["id"] == "A1.rate_bound") { EXPECT_EQ(c["holds"], false); }
    if (c["id"] == "T2s.time_bound_z0") { EXPECT_EQ(c["holds"], true) << c["note"]; }
    // the optimised T1 rows: where their own T1.direct refutes (27), they say not applicable
    if (c["id"] == "T1.direct" && c["evidence"] == "refuted")
      for (const auto& d : j["checks"])
        if ((d["id"] == "T1.residual" || d["id"] == "T1.settling_bound") && d["form"] == c["form"] &&
            d["channel"] == c["channel"]) {
          EXPECT_EQ(d["evidence"], "not_applicable") << d["note"];
          EXPECT_EQ(d["holds"], false);
          EXPECT_THAT(d["note"].get<std::string>(), HasSubstr("not applicable: premise refuted"));
        }
  }
  EXPECT_EQ(printed_h1, 3);  // one per channel: the closed-form value above was checked

  // JUnit: one test case per check, the same verdicts.
  const std::string xml = read_file(junit);
  const auto cases = junit_cases(xml);
  EXPECT_EQ(cases.size(), j["checks"].size());
  EXPECT_EQ(attr(xml, "testsuite", "tests"), static_cast<int>(j["checks"].size()));
  EXPECT_EQ(attr(xml, "testsuite", "failures"), required_failing);
  int vac = 0, failed = 0;
  for (const auto& c : j["checks"]) {
    const std::string name = c["form"].get<std::string>() + "/" + c["id"].get<std::string>() + "[" +
                             c["channel"].get<std::string>() + "]";
    ASSERT_TRUE(cases.count(name)) << name;
    const std::string kind = cases.at(name);
    if (c["required"] == true && c["vacuous"] == true) {
      EXPECT_EQ(kind, "") << name;  // holds trivially: a passing test case
      ++vac;
    } else if (c["required"] == true && c["holds"] == false) {
      EXPECT_EQ(kind, "ConditionFailed") << name;
      ++failed;
    } else if (c["holds"] == false) {
      EXPECT_EQ(kind, "skipped") << name;
    } else {
      EXPECT_EQ(kind, "") << name;
    }
  }
  EXPECT_EQ(vac, 3);
  EXPECT_EQ(failed, 2);  // T1s.invariant_domain, required by "sound", and G.attitude_band
}

TEST_F(CertifyCli, DefaultPolicyRestsOnTheProvedLevelSetRowsAndS2sOnlyFailingRowIsTheGuarantee) {
  // Default policy = sound minus the Lemma-style T2s.time_bound (vacuous: the runs start inside
  // V <= V_b). The observer's verdict rests on the level-set rows, proved by interval arithmetic
  // (their budget is the prover's, not the falsifier's, so the small budget here does not matter).
  // Every theorem row holds; without the reachable tube (its rows are off here, reach_cli_test.cc
  // certifies the shipped S2 with them) the only failing required row is G.attitude_band:
  // Theorem 1 alone guarantees 2.97 rad against the 0.01-rad band, and its hint says no gain fixes it.
  const fs::path cfg = fast_config("s2");
  const auto r = certify({cfg.string(), "--out", (dir_ / "out").string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("NOT CERTIFIED — required checks fail: G.attitude_band[all]\n"));
  EXPECT_THAT(r.err, HasSubstr("no gain can fix this from Theorem 1 alone"));
  EXPECT_THAT(r.err, HasSubstr("Theorem 1 on the run 'FDOACM' (from the file)"));
  const nlohmann::json j = nlohmann::json::parse(read_file(dir_ / "out/certificate.json"));
  EXPECT_EQ(j["policy"], nlohmann::json::array({"sound", "-T2s.time_bound", "-T1s.invariant_domain"}));
  int levels = 0;
  for (const auto& c : j["checks"]) {
    const std::string id = c["id"];
    if (id == "T2s.time_bound") { EXPECT_EQ(c["required"], false); }
    if (id == "T2s.direct") { EXPECT_EQ(c["evidence"], "proved") << c["note"]; }
    if (id == "T2s.residual_levels") {
      // the level-set proof's target: guaranteed observer residual <= 10 rad/s² on Scenario 2
      EXPECT_EQ(c["evidence"], "proved") << c["note"];
      EXPECT_LE(c["value"].get<double>(), 10.0) << c["note"];
      ++levels;
    }
    if (id == "T2s.time_bound_levels") {
      EXPECT_EQ(c["required"], true);
      EXPECT_EQ(c["vacuous"], false) << c["note"];  // c_res is below the run's observer error
      EXPECT_EQ(c["holds"], true) << c["note"];
      EXPECT_EQ(c["evidence"], "proved");
    }
    if (id == "T2s.time_bound_levels_z0") {
      // the level-set proof's target: sound T2 time bound <= 10× simulation (the Lemma-style one is ~4e5×)
      EXPECT_EQ(c["holds"], true) << c["note"];
      EXPECT_LE(c["ratio_to_simulation"].get<double>(), 10.0) << c["note"];
      EXPECT_GE(c["ratio_to_simulation"].get<double>(), 1.0) << c["note"];
    }
    if (id == "T1s.direct") {
      // the premise is proved by the interval proof (theorem1_proof.h) on S2
      EXPECT_EQ(c["evidence"], "proved") << c["note"];
      // the value is what is proved (the prover's bound, <= 0), not the falsifier's
      // sampled maximum, and the note names what the proof excludes (the guard slabs)
      EXPECT_LE(c["value"].get<double>(), 0.0);
      const std::string note = c["note"];
      EXPECT_THAT(note, HasSubstr("value = the proved bound: max_j (G_j − ε) <="));
      EXPECT_THAT(note, HasSubstr("is a lower bound on the truth, not a maximum"));
      EXPECT_THAT(note, HasSubstr("proved off the slabs |e1,j| < gains.guard_eps = 1e-09 rad"));
    }
    if (id == "T2s.direct") {
      // S2's disturbance steps (Table 1): the proof holds between the jumps, and says so
      EXPECT_THAT(c["note"].get<std::string>(), HasSubstr("BETWEEN the disturbance's")) << c["note"];
      EXPECT_THAT(c["note"].get<std::string>(), HasSubstr("value = the proved bound")) << c["note"];
      EXPECT_LE(c["value"].get<double>(), 0.0);
    }
    if (id == "T2s.time_bound_z0") {
      // {V <= 4 V_b} reaches |z1| ≈ 0.7 rad/s, outside T2s.direct's box |z1| <= 0.5: the premise
      // covers part of the trajectory only, so the row is not graded proved
      EXPECT_NE(c["evidence"], "proved") << c["note"];
      EXPECT_THAT(c["note"].get<std::string>(), HasSubstr("outside that box")) << c["note"];
    }
    if (id == "S.authority") {
      // the row is a necessary condition; the run's own clipping is stated beside it
      EXPECT_THAT(c["note"].get<std::string>(), HasSubstr("the runs' own commanded |u| peaks at")) << c["note"];
    }
    if (id == "T1s.settling_comparison") {
      // premise proved, but Δ, θ̄ and the box come from the run: simulated, not proved
      EXPECT_EQ(c["evidence"], "simulated") << c["note"];
      EXPECT_THAT(c["note"].get<std::string>(), HasSubstr("premise PROVED")) << c["note"];
      EXPECT_GE(c["ratio_to_simulation"].get<double>(), 1.0) << c["note"];
      EXPECT_LE(c["ratio_to_simulation"].get<double>(), 10.0) << c["note"];
    }
  }
  EXPECT_EQ(levels, 3);

  // The cheap certificate of `quadcert sweep --what certificate` (proofs::certify_conditions) has
  // the same rows as this full one: same value, margin, verdict and requirement, built by the
  // same functions; only T2s.residual's evidence differs (its premise T2s.direct is proved here,
  // not checked there).
  const config::Config loaded = config::load_config(cfg.string());
  const proofs::ConditionsResult cond = proofs::certify_conditions(loaded, loaded.certify);
  ASSERT_GE(cond.checks.size(), 20u);
  for (const auto& k : cond.checks) {
    const auto it = std::find_if(j["checks"].begin(), j["checks"].end(), [&](const nlohmann::json& c) {
      return c["id"] == k.id && c["channel"] == k.channel && c["form"] == std::string(proofs::to_string(k.form));
    });
    ASSERT_NE(it, j["checks"].end()) << k.id << "[" << k.channel << "] " << k.form;
    EXPECT_DOUBLE_EQ((*it)["value"].get<double>(), k.value) << k.id << "[" << k.channel << "]";
    if (!(*it)["margin"].is_null()) {
      EXPECT_DOUBLE_EQ((*it)["margin"].get<double>(), k.margin) << k.id;
    }
    EXPECT_EQ((*it)["holds"].get<bool>(), k.holds) << k.id << "[" << k.channel << "]";
    EXPECT_EQ((*it)["required"].get<bool>(), k.required) << k.id << "[" << k.channel << "]";
    if (k.id == "T2s.residual") {
      EXPECT_EQ((*it)["evidence"], "proved");
      EXPECT_EQ(k.evidence, proofs::CheckEvidence::kComputed);
    } else {
      EXPECT_EQ((*it)["evidence"], std::string(proofs::to_string(k.evidence))) << k.id;
    }
  }
}

TEST_F(CertifyCli, TorqueAuthorityFailsWhenTheLimitCannotRejectTheDisturbance) {
  // Known answer: yaw needs J_z·D_z = 0.006564 N·m·s²·8.4 rad/s² = 0.0551 N·m to reject
  // the worst disturbance of Scenario 2 (ẍ1d,ψ = 0, B_r = 0 since Jx = Jy); roll and pitch need
  // ≈ 0.04 N·m. With u_max = 0.045 N·m only S.authority[r] fails — required by default: exit 1.
  // the row's value is the closed-form product J_z·D_z (~0.055 N·m): only round-off separates it
  // from the same product here
  constexpr double kAuthorityTol = 1e-9;
  std::string text = read_file(fast_config("s2"));
  const std::string from = "u_max: [0.5, 0.5, 0.5]";
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "u_max: [0.045, 0.045, 0.045]");
  write_file(dir_ / "weak.yaml", text);
  const auto r = certify({(dir_ / "weak.yaml").string(), "--out", (dir_ / "out").string()});
  ASSERT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("S.authority[r]"));
  const nlohmann::json j = nlohmann::json::parse(read_file(dir_ / "out/certificate.json"));
  int seen = 0;
  for (const auto& c : j["checks"])
    if (c["id"] == "S.authority") {
      ++seen;
      EXPECT_EQ(c["required"], true);
      if (c["channel"] == "r") {
        EXPECT_EQ(c["holds"], false) << c["note"];
        EXPECT_EQ(c["evidence"], "refuted");
        EXPECT_NEAR(c["value"].get<double>(), 0.006564 * 8.4, kAuthorityTol) << c["note"];
      }
    }
  EXPECT_EQ(seen, 3);
}

TEST_F(CertifyCli, RequireSelectsTheChecksExit0And1) {
  const fs::path cfg = fast_config("s2");
  // The closed-form sound conditions hold: exit 0, every line of the verdict on stderr.
  auto r = certify({cfg.string(), "--out", (dir_ / "a").string(), "--require", "T2s.P,T2s.Pi,T1s.h1,T1s.h2"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("CERTIFIED — every required check holds; required rows: "));
  // the table's first line says the verdict and how the required rows know it (their evidence)
  EXPECT_EQ(r.out.rfind("certificate of ", 0), 0u) << r.out.substr(0, 200);
  // (the table wraps at spaces, where the path's length puts the breaks: compare unwrapped)
  std::string head = r.out.substr(0, r.out.find("gains and limits:"));
  std::replace(head.begin(), head.end(), '\n', ' ');
  EXPECT_THAT(head, HasSubstr("): CERTIFIED;"));
  EXPECT_THAT(head, HasSubstr("required rows: "));
  // and what it guarantees, in radians of attitude error against the file's settle band
  EXPECT_THAT(head, HasSubstr("guaranteed attitude error: |x1 − x1d| <= "));
  EXPECT_THAT(head, HasSubstr("the settle band 0.01 rad"));
  {
    const nlohmann::json a = nlohmann::json::parse(read_file(dir_ / "a/certificate.json"));
    const auto& e = a["evidence_summary"];
    int required = 0;
    for (const auto& c : a["checks"]) required += c["required"] == true;
    EXPECT_EQ(e["required"], required);
    EXPECT_EQ(e["proved"].get<int>() + e["sampled"].get<int>() + e["simulated"].get<int>() + e["computed"].get<int>() +
                  e["not_applicable"].get<int>() + e["refuted"].get<int>(),
              required);
    EXPECT_THAT(r.err, HasSubstr(e["text"].get<std::string>()));
  }
  // The printed Π (34) is never positive definite: requiring it fails, and stderr names it.
  r = certify({cfg.string(), "--out", (dir_ / "b").string(), "--require", "T2.Pi:q"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("required checks fail: T2.Pi[q]"));
  const nlohmann::json j = nlohmann::json::parse(read_file(dir_ / "b/certificate.json"));
  EXPECT_EQ(j["policy"], nlohmann::json::array({"T2.Pi:q"}));
  int req = 0;
  for (const auto& c : j["checks"]) req += c["required"] == true;
  EXPECT_EQ(req, 1);
}

TEST_F(CertifyCli, PolicyInTheConfigAndExclusions) {
  // The file's policy: the sound forms minus the run-based T2 time bounds and the guarantee row
  // (a user who accepts Theorem 1's residual as it is, and says so in the file) → exit 0.
  const fs::path cfg =
      fast_config("s2", "  require: [sound, -T2s.time_bound, -T1s.invariant_domain, -G.attitude_band]\n");
  const auto r = certify({cfg.string(), "--out", (dir_ / "out").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(read_file(dir_ / "out/certificate.json"));
  EXPECT_EQ(j["policy"],
            nlohmann::json::array({"sound", "-T2s.time_bound", "-T1s.invariant_domain", "-G.attitude_band"}));
  int seen = 0;
  for (const auto& c : j["checks"]) {
    if (c["id"] == "T2s.time_bound") {
      EXPECT_EQ(c["required"], false);
      EXPECT_EQ(c["vacuous"], true);  // still reported as vacuous
    }
    if (c["id"] == "G.attitude_band") {
      ++seen;
      EXPECT_EQ(c["required"], false);
      EXPECT_EQ(c["holds"], false);  // still reported: the guarantee does not fit the band
      EXPECT_TRUE(c["hint"].is_null());  // a row that is not required gets no hint
    }
  }
  EXPECT_EQ(seen, 1);
}

TEST_F(CertifyCli, BadInputExits2AtOnceWithNothingWritten) {
  const fs::path cfg = fast_config("s2");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases{
      {{cfg.string(), "--require", "T9.nothing"}, "--require = T9.nothing: names no check"},
      {{cfg.string(), "--require", "T2.Pi:x"}, "names no check"},
      {{cfg.string(), "--require", ""}, "--require: is empty"},
      {{fast_config("s1", "  lemma4_theta: 1.5\n").string()}, "certify.lemma4_theta"},
      {{fast_config("s1", "  no_such_key: 1\n").string()}, "no_such_key"},
      {{(kConfigs / "paper_fig3.yaml").string()}, "Fig. 3 scalar observer comparison"},
      {{(dir_ / "missing.yaml").string()}, "missing.yaml"},
  };
  for (const auto& c : cases) {
    auto a = c.args;
    a.insert(a.end(), {"--out", (dir_ / "out").string(), "--junit", (dir_ / "j.xml").string()});
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = certify(a);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.exit_code, 2) << c.message << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("error: "));
    EXPECT_THAT(r.err, HasSubstr(c.message));
    EXPECT_LT(secs, 5.0) << c.message << ": bad input must be refused before any computation";
    EXPECT_TRUE(files_under(dir_ / "out").empty()) << c.message;
    EXPECT_FALSE(fs::exists(dir_ / "j.xml")) << c.message;
  }
}

TEST_F(CertifyCli, NumericalFailureExits3) {
  // As in cli_test's EulerSingularityExits3: a fast initial pitch rate with almost no torque
  // drives θ to π/2 in the simulated run that certify needs for Δ of Theorem 1.
  std::string text = read_file(fast_config("s2"));
  auto rep = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  rep("  x2: [0.0, 0.0, 0.0]", "  x2: [0.0, 40.0, 0.0]");
  rep("u_max: [0.5, 0.5, 0.5]", "u_max: [0.001, 0.001, 0.001]");
  rep("cos_theta_min: 1.0e-6", "cos_theta_min: 1.0e-3");
  write_file(dir_ / "euler.yaml", text);
  const auto r = certify({(dir_ / "euler.yaml").string(), "--out", (dir_ / "out").string(), "--junit",
                          (dir_ / "j.xml").string()});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("error: numerical failure"));
  EXPECT_THAT(r.err, HasSubstr("Euler singularity"));
  EXPECT_TRUE(files_under(dir_ / "out").empty());
  EXPECT_FALSE(fs::exists(dir_ / "j.xml"));
}

}  // namespace
}  // namespace quadcert
