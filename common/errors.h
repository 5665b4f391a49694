// Error types shared by every quadcert library.
//
// Two tiers of checks (see docs/DESIGN.md): user input throws InputError (exit code 2), a run
// that cannot produce a result throws NumericalError (exit code 3); a broken internal invariant
// throws InternalError through QUADCERT_DEMAND (common/check.h), armed in every build type.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace quadcert {

/// One problem found in user input: which field, what value it had, which rule it breaks.
struct Problem {
  std::string field;  ///< dotted path of the field, e.g. "controller.C1[0]"
  std::string value;  ///< the offending value as text ("" when the field is missing)
  std::string rule;   ///< the rule broken, e.g. "must be > 0"
  int line = 0;       ///< 1-based line in the parameter file (0: unknown)
  int column = 0;     ///< 1-based column (0: unknown)
  /// "field = value: rule (line L, column C)" (parts that are unknown are left out).
  std::string str() const;
};
using Problems = std::vector<Problem>;

/// Bad user input (parameter file, flag, saved result). Carries every problem found.
class InputError : public std::runtime_error {
 public:
  explicit InputError(Problems problems);
  InputError(std::string field, std::string value, std::string rule);
  const Problems& problems() const { return problems_; }

 private:
  Problems problems_;
};

/// A computation that cannot produce a trustworthy result (non-finite state, Euler
/// singularity, step-size underflow, optimiser failure).
class NumericalError : public std::runtime_error {
 public:
  NumericalError(std::string what, double t = 0.0, std::string variable = {})
      : std::runtime_error(std::move(what)), t_(t), variable_(std::move(variable)) {}
  double time() const { return t_; }
  const std::string& variable() const { return variable_; }

 private:
  double t_;
  std::string variable_;
};

/// A broken internal invariant: a bug in quadcert, never the user's input. Thrown only by
/// QUADCERT_DEMAND (common/check.h); `quadcert` reports it as "error: internal: …" (exit code 3).
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Throws InputError when `problems` is not empty.
void throw_if_any(const Problems& problems);

/// Formats a double the way error messages show it (shortest round-trip form).
std::string format_value(double v);

}  // namespace quadcert
