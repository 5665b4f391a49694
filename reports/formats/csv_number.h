// Numbers in the CSV files every command writes (trajectory.csv, worst_disturbance.csv, fig3.csv):
// the shortest decimal text that parses back to the same double (fmt's default "{}" format,
// Ryu/Dragonbox shortest round-trip), so a file read back — by the report, by a user's script,
// by a re-run of the worst case — holds bit-identical values. At 10 significant digits a
// worst-case knot on the rate bound read back breaks that bound by 1.6e-8.
#pragma once

#include <fmt/format.h>

#include <string>

namespace quadcert::reports {

/// Appends the shortest round-trip text of `v` (−0 is written as 0; NaN as "nan").
inline void append_csv_number(fmt::memory_buffer& b, double v) {
  fmt::format_to(std::back_inserter(b), "{}", v + 0.0);
}

/// The shortest round-trip text of `v`.
inline std::string csv_number(double v) { return fmt::format("{}", v + 0.0); }

}  // namespace quadcert::reports
