// The certificate: one row per checked condition (what `quadcert certify` prints and writes to
// certificate.json), and the policy deciding which rows must hold.
#pragma once

#include <fmt/format.h>

#include <iosfwd>
#include <limits>
#include <optional>
#include <string_view>
#include <string>
#include <vector>

#include "common/errors.h"
#include "proofs_numeric/certificate_params.h"

namespace quadcert::proofs {

/// One term of a hint: the derivative of a row's margin with respect to one parameter of the
/// parameter file, by central differences of the row's own computation (certify_hints.h).
struct HintTerm {
  std::string parameter;     ///< the parameter file's key, e.g. "plant.u_max[r]", "observer.k[p]"
  std::string unit;          ///< the parameter's unit
  double value = 0;          ///< its value in the certified scenario
  double step = 0;           ///< the central-difference step h, in the parameter's unit
  double derivative = 0;     ///< (m(p+h) − m(p−h))/(2h): margin unit per parameter unit
  double derivative_2h = 0;  ///< the same with the step 2h (agreement = the difference is resolved)
};

/// Which parameters move a failing row's margin, in which direction and by how much.
struct Hint {
  std::string text;                ///< one sentence for the table and certificate.json ("": no hint)
  std::string margin_unit;         ///< the unit of the margin the derivatives are of
  std::vector<HintTerm> terms;     ///< the one or two parameters of largest |dm/dp|·|p|
};

/// What a row's verdict rests on.
enum class CheckEvidence {
  kProved,         ///< interval arithmetic with outward rounding on the whole stated set
  kRefuted,        ///< a point or a run that violates it
  kSampled,        ///< a falsifier found no counterexample
  kSimulated,      ///< a bound compared with a simulation of the same event
  kComputed,       ///< a closed-form number evaluated in floating point, not outward-rounded
  kNotApplicable,  ///< a premise is refuted or missing, so the row says nothing
};
/// "proved", "refuted", "sampled", "simulated", "computed", "not_applicable".
std::string_view to_string(CheckEvidence e);
/// The evidence named `s`; nullopt when `s` names none.
std::optional<CheckEvidence> parse_check_evidence(std::string_view s);

/// Which statement of a condition a row checks.
enum class CheckForm {
  kPrinted,    ///< the paper's condition as printed
  kOptimised,  ///< the printed form with its free constants optimised
  kSound,      ///< the sound replacement (docs/proofs/)
  kMargin,     ///< a robustness margin of the loop against its threshold (M.*)
  kTube,       ///< a bound of the proved reachable tube (R.*)
};
/// "printed", "optimised", "sound", "margin", "tube".
std::string_view to_string(CheckForm f);
std::optional<CheckForm> parse_check_form(std::string_view s);
/// Writes the name (test failure messages, logs).
std::ostream& operator<<(std::ostream& os, CheckEvidence e);
std::ostream& operator<<(std::ostream& os, CheckForm f);

/// One checked condition.
struct Check {
  std::string id;       ///< e.g. "T2.Pi", "T1s.direct"
  std::string channel;  ///< "p", "q", "r" (or "all" for the joint, channel-coupled sound forms)
  CheckForm form = CheckForm::kPrinted;
  double value = 0.0;   ///< the number checked (NaN: not computable, see note)
  double margin = 0.0;  ///< > 0 (or >= 0 for bounds) when it holds; distance to failing
  bool holds = false;
  bool required = false;  ///< set by apply_policy
  std::string ref;      ///< the theorem/lemma/equation of the paper it comes from
  std::string note;     ///< one line: what was found, why it fails, numbers behind it
  std::string latex;    ///< the condition in LaTeX (for the HTML report)
  /// The condition holds trivially: the run already starts inside the row's target set (a time
  /// bound from V0 <= V_res). That is the best case, not a failure (otherwise the same gains
  /// would certify from a worse start and not from a realistic one), so holds = true and a
  /// required vacuous row passes; its note says VACUOUS and why (it measures no convergence
  /// time). What the gains guarantee is then judged by G.attitude_band.
  bool vacuous = false;
  /// What the verdict rests on.
  CheckEvidence evidence = CheckEvidence::kComputed;
  /// Bound rows: bound / simulated time of the same event (NaN: not a bound, or no simulated time).
  double ratio_to_simulation = std::numeric_limits<double>::quiet_NaN();
  /// Failing required rows: the computed hint (certify_hints.h); empty text otherwise.
  Hint hint{};
};


/// Marks `required` on each check according to the policy (tokens applied left to right).
void apply_policy(std::vector<Check>& checks, const Policy& policy);

/// Overall verdict: every required check holds (a vacuous one holds: its start is inside the target).
bool certified(const std::vector<Check>& checks);

/// How the required rows know what they claim (exit 0 is not "proved"). Counts of the
/// required rows by evidence; `text` is one line for the first line of the certificate, e.g.
/// "required rows: 12 proved, 3 sampled (no counterexample found), 4 simulated (one run) of 19 —
/// NOT all proved".
struct EvidenceSummary {
  int required = 0;
  int proved = 0, refuted = 0, sampled = 0, simulated = 0, computed = 0, not_applicable = 0;
  bool all_proved() const { return required > 0 && proved == required; }
  std::string text;
};
EvidenceSummary evidence_summary(const std::vector<Check>& checks);

/// Splits "a,b, c" into tokens.
std::vector<std::string> split_list(const std::string& s);

}  // namespace quadcert::proofs

// `fmt::format("{}", evidence)` and `… form` print the names above.
template <>
struct fmt::formatter<quadcert::proofs::CheckEvidence> : fmt::formatter<std::string_view> {
  auto format(quadcert::proofs::CheckEvidence e, fmt::format_context& ctx) const {
    return fmt::formatter<std::string_view>::format(quadcert::proofs::to_string(e), ctx);
  }
};
template <>
struct fmt::formatter<quadcert::proofs::CheckForm> : fmt::formatter<std::string_view> {
  auto format(quadcert::proofs::CheckForm f, fmt::format_context& ctx) const {
    return fmt::formatter<std::string_view>::format(quadcert::proofs::to_string(f), ctx);
  }
};
