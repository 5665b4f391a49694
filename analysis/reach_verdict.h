// The verdict of the reachable-tube study (analysis/reach_study.h) and of each of its rows: what
// the tube proves, written to reach.json and printed by `quadcert reach` by the names below, and
// read back by the report (reports/html/tube_html.cc), which refuses any other name.
#pragma once

#include <fmt/format.h>

#include <optional>
#include <ostream>
#include <string_view>

namespace quadcert::analysis {

/// What a reach row (or the whole study) rests on.
enum class ReachVerdict {
  kProved,     ///< the tube reached the horizon and the bound meets the rule
  kUndecided,  ///< the tube stopped before the time the row needs, or the bound misses the rule
  kRefuted,    ///< a confirmed attack, a member of the class, breaks the rule
};

/// "proved", "undecided", "refuted".
inline std::string_view to_string(ReachVerdict v) {
  switch (v) {
    case ReachVerdict::kProved: return "proved";
    case ReachVerdict::kUndecided: return "undecided";
    case ReachVerdict::kRefuted: return "refuted";
  }
  return "undecided";
}

/// The verdict named `s`; nullopt when `s` names none.
inline std::optional<ReachVerdict> parse_reach_verdict(std::string_view s) {
  for (ReachVerdict v : {ReachVerdict::kProved, ReachVerdict::kUndecided, ReachVerdict::kRefuted})
    if (s == to_string(v)) return v;
  return std::nullopt;
}

/// Writes the name (test failure messages, logs).
inline std::ostream& operator<<(std::ostream& os, ReachVerdict v) { return os << to_string(v); }

}  // namespace quadcert::analysis

// `fmt::format("{}", verdict)` prints the name above.
template <>
struct fmt::formatter<quadcert::analysis::ReachVerdict> : fmt::formatter<std::string_view> {
  auto format(quadcert::analysis::ReachVerdict v, fmt::format_context& ctx) const {
    return fmt::formatter<std::string_view>::format(quadcert::analysis::to_string(v), ctx);
  }
};
