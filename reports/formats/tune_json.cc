#include "reports/formats/tune_json.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "common/errors.h"
#include "reports/formats/certificate_json.h"

namespace quadcert::reports {

namespace {

using nlohmann::json;
using analysis::TuneResult;

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

const char* status_name(TuneResult::Status s) { return s == TuneResult::Status::kTuned ? "tuned" : "not_certifiable"; }

json certificate(const std::vector<proofs::Check>& checks) {
  return {{"certified", proofs::certified(checks)}, {"checks", checks_json(checks)}};
}

/// Typed access to the members of one object of tune.json; every error names the key's path.
class Reader {
 public:
  Reader(const json& j, std::string at) : j_(j), at_(std::move(at)) {
    if (!j_.is_object()) throw InputError(at_, j_.dump().substr(0, 80), "must be an object");
  }
  const json& get(const char* k) const {
    if (!j_.contains(k)) throw InputError(field(k), "", "is missing");
    return j_[k];
  }
  std::string field(const std::string& k) const { return at_ + "." + k; }
  std::string str(const char* k) const {
    const json& v = get(k);
    if (!v.is_string()) throw InputError(field(k), v.dump().substr(0, 80), "must be a string");
    return v.get<std::string>();
  }
  /// A number; null is NaN (a value that was not finite when written).
  double number(const char* k) const {
    const json& v = get(k);
    if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!v.is_number()) throw InputError(field(k), v.dump().substr(0, 80), "must be a number or null");
    return v.get<double>();
  }
  int integer(const char* k) const {
    const json& v = get(k);
    if (!v.is_number_integer()) throw InputError(field(k), v.dump().substr(0, 80), "must be a whole number");
    return v.get<int>();
  }
  bool boolean(const char* k) const {
    const json& v = get(k);
    if (!v.is_boolean()) throw InputError(field(k), v.dump().substr(0, 80), "must be true or false");
    return v.get<bool>();
  }
  const json& array(const char* k) const {
    const json& v = get(k);
    if (!v.is_array()) throw InputError(field(k), v.dump().substr(0, 80), "must be an array");
    return v;
  }
  Reader object(const char* k) const { return Reader(get(k), field(k)); }

 private:
  const json& j_;
  std::string at_;
};

std::vector<proofs::Check> read_certificate(const Reader& parent, const char* k) {
  const Reader r = parent.object(k);
  (void)r.array("checks");
  try {
    return checks_from_json(parent.get(k));
  } catch (const InputError& e) {  // name the key inside tune.json
    Problems ps = e.problems();
    for (Problem& p : ps) p.field = r.field(p.field);
    throw InputError(ps);
  }
}

}  // namespace

json tune_json(const TuneResult& r) {
  json vars = json::array();
  for (std::size_t i = 0; i < r.variables.size(); ++i) {
    const analysis::TuneVariable& v = r.variables[i];
    vars.push_back({{"path", v.path},
                    {"lo", num(v.lo)},
                    {"hi", num(v.hi)},
                    {"file_value", num(v.file_value)},
                    {"before", i < r.gains_before.size() ? num(r.gains_before[i]) : json(nullptr)},
                    {"after", i < r.gains_after.size() ? num(r.gains_after[i]) : json(nullptr)}});
  }
  json cons = json::array();
  for (const analysis::TuneConstraint& c : r.constraints)
    cons.push_back({{"id", c.id},
                    {"channel", c.channel},
                    {"entry", c.entry},
                    {"before", num(c.before)},
                    {"after", num(c.after)},
                    {"smooth", c.smooth},
                    {"evidence", std::string(proofs::to_string(c.evidence))},
                    {"holds_before", c.holds_before},
                    {"holds_after", c.holds_after}});
  json starts = json::array();
  for (const analysis::TuneStart& s : r.starts)
    starts.push_back({{"index", s.index},
                      {"status", s.status},
                      {"iterations", s.iterations},
                      {"evaluations", s.evaluations},
                      {"objective", num(s.objective)},
                      {"feasible", s.feasible}});
  json trials = json::array();
  for (const analysis::TuneTrial& t : r.trials)
    trials.push_back({{"candidate", t.candidate}, {"t", num(t.t)}, {"accepted", t.accepted}, {"reason", t.reason}});
  return {{"status", status_name(r.status)},
          {"message", r.message},
          {"objective", analysis::to_string(r.objective)},
          {"objective_before", num(r.objective_before)},
          {"objective_after", num(r.objective_after)},
          {"variables", vars},
          {"constraints", cons},
          {"closest", r.closest},
          {"starts", starts},
          {"trials", trials},
          {"random_search", {{"best", num(r.random_search_best)}, {"evaluations", r.random_search_evaluations}}},
          {"wall_seconds", num(r.wall_seconds)},
          {"ise", {{"before", num(r.ise_before)}, {"after", num(r.ise_after)}}},
          {"peak_u", {{"before", num(r.peak_u_before)}, {"after", num(r.peak_u_after)}}},
          {"certificate_before", certificate(r.certificate_before)},
          // null when no candidate was accepted: an empty row list is not a certificate
          {"certificate_after", r.certificate_after.empty() ? json(nullptr) : certificate(r.certificate_after)},
          {"tuned_yaml", r.tuned_yaml},
          {"source_file", r.source_file}};
}

TuneResult read_tune_json(const json& j) {
  const Reader top(j, "tune");
  TuneResult r;
  const std::string status = top.str("status");
  if (status == "tuned") {
    r.status = TuneResult::Status::kTuned;
  } else if (status == "not_certifiable") {
    r.status = TuneResult::Status::kNotCertifiable;
  } else {
    throw InputError(top.field("status"), status, "must be tuned or not_certifiable");
  }
  r.message = top.str("message");
  const std::string obj = top.str("objective");
  const auto o = analysis::parse_tune_objective(obj);
  if (!o) throw InputError(top.field("objective"), obj, "must be margin, residual or ise");
  r.objective = *o;
  r.objective_before = top.number("objective_before");
  r.objective_after = top.number("objective_after");
  const json& vars = top.array("variables");
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const Reader v(vars[i], fmt::format("{}[{}]", top.field("variables"), i));
    analysis::TuneVariable tv;
    tv.path = v.str("path");
    tv.lo = v.number("lo");
    tv.hi = v.number("hi");
    tv.file_value = v.number("file_value");
    r.variables.push_back(tv);
    r.gains_before.push_back(v.number("before"));
    r.gains_after.push_back(v.number("after"));
  }
  const json& cons = top.array("constraints");
  for (std::size_t i = 0; i < cons.size(); ++i) {
    const Reader c(cons[i], fmt::format("{}[{}]", top.field("constraints"), i));
    const std::string ev = c.str("evidence");
    const auto evidence = proofs::parse_check_evidence(ev);
    if (!evidence)
      throw InputError(c.field("evidence"), ev, "must be proved, refuted, sampled, simulated, computed or not_applicable");
    r.constraints.push_back({c.str("id"), c.str("channel"), c.str("entry"), c.number("before"), c.number("after"), c.boolean("smooth"),
                             *evidence, c.boolean("holds_before"), c.boolean("holds_after")});
  }
  r.closest = top.str("closest");
  const json& starts = top.array("starts");
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const Reader s(starts[i], fmt::format("{}[{}]", top.field("starts"), i));
    r.starts.push_back({s.integer("index"), s.str("status"), s.integer("iterations"), s.integer("evaluations"), s.number("objective"),
                        s.boolean("feasible")});
  }
  const json& trials = top.array("trials");
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const Reader t(trials[i], fmt::format("{}[{}]", top.field("trials"), i));
    r.trials.push_back({t.integer("candidate"), t.number("t"), t.boolean("accepted"), t.str("reason")});
  }
  const Reader rs = top.object("random_search");
  r.random_search_best = rs.number("best");
  r.random_search_evaluations = rs.integer("evaluations");
  r.wall_seconds = top.number("wall_seconds");
  const Reader ise = top.object("ise");
  r.ise_before = ise.number("before");
  r.ise_after = ise.number("after");
  const Reader pu = top.object("peak_u");
  r.peak_u_before = pu.number("before");
  r.peak_u_after = pu.number("after");
  r.certificate_before = read_certificate(top, "certificate_before");
  if (!top.get("certificate_after").is_null()) r.certificate_after = read_certificate(top, "certificate_after");
  r.tuned_yaml = top.str("tuned_yaml");
  r.source_file = top.str("source_file");
  return r;
}

}  // namespace quadcert::reports
