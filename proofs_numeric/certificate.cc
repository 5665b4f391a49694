#include "proofs_numeric/certificate.h"

#include <algorithm>

namespace quadcert::proofs {

namespace {
bool is_form(const std::string& t) { return t == "printed" || t == "optimised" || t == "sound"; }

bool matches(const Check& c, const std::string& token) {
  if (token == "all") return true;
  if (token == "none") return false;
  if (is_form(token)) return c.form == token;
  std::string id = token, channel;
  if (const auto colon = token.find(':'); colon != std::string::npos) {
    id = token.substr(0, colon);
    channel = token.substr(colon + 1);
  }
  if (!channel.empty() && channel != c.channel) return false;
  if (!id.empty() && id.back() == '*') return c.id.rfind(id.substr(0, id.size() - 1), 0) == 0;
  return c.id == id;
}
}  // namespace

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : s + ",") {
    if (ch == ',') {
      const auto b = cur.find_first_not_of(" \t"), e = cur.find_last_not_of(" \t");
      if (b != std::string::npos) out.push_back(cur.substr(b, e - b + 1));
      cur.clear();
    } else {
      cur += ch;
    }
  }
  return out;
}

Problems Policy::validate(const std::string& prefix) const {
  Problems out;
  for (std::size_t i = 0; i < require.size(); ++i) {
    std::string t = require[i];
    if (!t.empty() && t[0] == '-') t = t.substr(1);
    if (t.empty()) out.push_back({prefix + "[" + std::to_string(i) + "]", require[i], "must not be empty"});
    else if (!is_form(t) && t != "all" && t != "none" && t.find_first_of(" \t") != std::string::npos)
      out.push_back({prefix + "[" + std::to_string(i) + "]", require[i], "an id must not contain spaces"});
  }
  return out;
}

void apply_policy(std::vector<Check>& checks, const Policy& policy) {
  for (Check& c : checks) c.required = false;
  for (const std::string& raw : policy.require) {
    const bool remove = !raw.empty() && raw[0] == '-';
    const std::string t = remove ? raw.substr(1) : raw;
    if (t == "none") {
      if (!remove)
        for (Check& c : checks) c.required = false;
      continue;
    }
    for (Check& c : checks)
      if (matches(c, t)) c.required = !remove;
  }
}

bool is_evidence_name(const std::string& e) {
  return e == "proved" || e == "refuted" || e == "sampled" || e == "simulated" || e == "computed" ||
         e == "not_applicable";
}

EvidenceSummary evidence_summary(const std::vector<Check>& checks) {
  EvidenceSummary s;
  for (const Check& c : checks) {
    if (!c.required) continue;
    ++s.required;
    if (c.evidence == "proved") ++s.proved;
    else if (c.evidence == "refuted") ++s.refuted;
    else if (c.evidence == "sampled") ++s.sampled;
    else if (c.evidence == "simulated") ++s.simulated;
    else if (c.evidence == "not_applicable") ++s.not_applicable;
    else ++s.computed;
  }
  if (s.required == 0) {
    s.text = "no required rows";
    return s;
  }
  std::string parts;
  auto part = [&](int n, const char* what) {
    if (n > 0) parts += (parts.empty() ? "" : ", ") + std::to_string(n) + " " + what;
  };
  part(s.proved, "proved");
  part(s.sampled, "sampled (no counterexample found)");
  part(s.simulated, "simulated (one run)");
  part(s.computed, "computed (evaluated in floating point)");
  part(s.not_applicable, "not applicable");
  part(s.refuted, "refuted");
  s.text = "required rows: " + parts + " of " + std::to_string(s.required) + (s.all_proved() ? " — all proved" : " — NOT all proved");
  return s;
}

bool certified(const std::vector<Check>& checks) {
  return std::all_of(checks.begin(), checks.end(), [](const Check& c) { return !c.required || c.holds; });
}

}  // namespace quadcert::proofs
