#include "common/errors.h"

#include <charconv>
#include <cmath>

namespace quadcert {
namespace {
std::string join(const Problems& problems) {
  std::string out;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    if (i) out += "; ";
    out += problems[i].str();
  }
  return out;
}
}  // namespace

std::string Problem::str() const {
  std::string out = value.empty() ? field + ": " + rule : field + " = " + value + ": " + rule;
  if (line > 0) out += " (line " + std::to_string(line) + ", column " + std::to_string(column) + ")";
  return out;
}

InputError::InputError(Problems problems)
    : std::runtime_error(join(problems)), problems_(std::move(problems)) {}

InputError::InputError(std::string field, std::string value, std::string rule)
    : InputError(Problems{Problem{std::move(field), std::move(value), std::move(rule)}}) {}

void throw_if_any(const Problems& problems) {
  if (!problems.empty()) throw InputError(problems);
}

std::string format_value(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

}  // namespace quadcert
