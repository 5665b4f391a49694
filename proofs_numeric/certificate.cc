#include "proofs_numeric/certificate.h"

#include <ostream>

#include <algorithm>

namespace quadcert::proofs {

namespace {
// the forms a policy token may name
bool is_form(const std::string& t) { return t == "printed" || t == "optimised" || t == "sound"; }

bool matches(const Check& c, const std::string& token) {
  if (token == "all") return true;
  if (token == "none") return false;
  if (is_form(token)) return to_string(c.form) == token;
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

std::string_view to_string(CheckEvidence e) {
  switch (e) {
    case CheckEvidence::kProved: return "proved";
    case CheckEvidence::kRefuted: return "refuted";
    case CheckEvidence::kSampled: return "sampled";
    case CheckEvidence::kSimulated: return "simulated";
    case CheckEvidence::kComputed: return "computed";
    case CheckEvidence::kNotApplicable: return "not_applicable";
  }
  return "computed";
}

std::optional<CheckEvidence> parse_check_evidence(std::string_view s) {
  for (CheckEvidence e : {CheckEvidence::kProved, CheckEvidence::kRefuted, CheckEvidence::kSampled,
                          CheckEvidence::kSimulated, CheckEvidence::kComputed, CheckEvidence::kNotApplicable})
    if (s == to_string(e)) return e;
  return std::nullopt;
}

std::string_view to_string(CheckForm f) {
  switch (f) {
    case CheckForm::kPrinted: return "printed";
    case CheckForm::kOptimised: return "optimised";
    case CheckForm::kSound: return "sound";
    case CheckForm::kMargin: return "margin";
    case CheckForm::kTube: return "tube";
  }
  return "printed";
}

std::ostream& operator<<(std::ostream& os, CheckEvidence e) { return os << to_string(e); }
std::ostream& operator<<(std::ostream& os, CheckForm f) { return os << to_string(f); }

std::optional<CheckForm> parse_check_form(std::string_view s) {
  for (CheckForm f : {CheckForm::kPrinted, CheckForm::kOptimised, CheckForm::kSound, CheckForm::kMargin, CheckForm::kTube})
    if (s == to_string(f)) return f;
  return std::nullopt;
}

EvidenceSummary evidence_summary(const std::vector<Check>& checks) {
  EvidenceSummary s;
  for (const Check& c : checks) {
    if (!c.required) continue;
    ++s.required;
    if (c.evidence == CheckEvidence::kProved) ++s.proved;
    else if (c.evidence == CheckEvidence::kRefuted) ++s.refuted;
    else if (c.evidence == CheckEvidence::kSampled) ++s.sampled;
    else if (c.evidence == CheckEvidence::kSimulated) ++s.simulated;
    else if (c.evidence == CheckEvidence::kNotApplicable) ++s.not_applicable;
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
