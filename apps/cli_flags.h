// Validation of the numeric command-line flags of every subcommand (docs/ROBUSTNESS.md, "Flags").
//
// CLI11 alone accepts `nan`, `inf`, hexadecimal and octal integers ("0x10", "010"), and the
// subcommands use "not given" sentinels (e.g. -1) that a user could type: `--dt-out -1` would
// silently mean "the default". These validators run on the flag's text before it is converted,
// so a bad value is refused while the command line is parsed — before any file is read or
// written — with one line naming the flag, the value and the rule, and exit code 2:
//   error: --dt-out: value -1: must be a finite number > 0 (see --help)
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace quadcert::apps::flags {

/// A finite decimal number (locale-free: [+-]digits[.digits][e[+-]digits]) with lo < x (or
/// lo <= x when `lo_inclusive`) and x <= hi. NaN, infinities and overflow are refused.
CLI::Validator number(double lo, bool lo_inclusive, double hi);
/// A finite number > 0 (and <= hi).
CLI::Validator positive(double hi = 1e300);
/// A whole decimal number in [lo, hi] (no sign but '-', no hex/octal, no exponent).
CLI::Validator integer(std::int64_t lo, std::int64_t hi);

/// An output directory (--out): an existing writable directory, or a path whose nearest existing
/// ancestor is a writable directory (it is created when the run writes). Checked before the run,
/// so a bad --out is not found only after the computation.
CLI::Validator output_dir();

/// The check behind the validators: "" when `text` is acceptable, else the rule it breaks.
std::string check_output_dir(const std::string& text);
std::string check_number(const std::string& text, double lo, bool lo_inclusive, double hi);
std::string check_integer(const std::string& text, std::int64_t lo, std::int64_t hi);

}  // namespace quadcert::apps::flags
