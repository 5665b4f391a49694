#include "common/validate.h"

#include <cmath>

namespace quadcert {

std::string join_field(std::string_view prefix, std::string_view name) {
  if (prefix.empty()) return std::string(name);
  return std::string(prefix) + "." + std::string(name);
}

std::string index_field(std::string_view field, int j) {
  return std::string(field) + "[" + std::to_string(j) + "]";
}

void check_positive(Problems& out, std::string_view field, double v) {
  if (!std::isfinite(v) || !(v > 0.0))
    out.push_back({std::string(field), format_value(v), "must be a finite number > 0"});
}

void check_nonnegative(Problems& out, std::string_view field, double v) {
  if (!std::isfinite(v) || v < 0.0)
    out.push_back({std::string(field), format_value(v), "must be a finite number >= 0"});
}

void check_finite(Problems& out, std::string_view field, double v) {
  if (!std::isfinite(v)) out.push_back({std::string(field), format_value(v), "must be finite"});
}

void check_range(Problems& out, std::string_view field, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi)
    out.push_back({std::string(field), format_value(v),
                   "must lie in [" + format_value(lo) + ", " + format_value(hi) + "]"});
}

void check_positive(Problems& out, std::string_view field, const Eigen::Vector3d& v) {
  for (int j = 0; j < 3; ++j) check_positive(out, index_field(field, j), v[j]);
}
void check_nonnegative(Problems& out, std::string_view field, const Eigen::Vector3d& v) {
  for (int j = 0; j < 3; ++j) check_nonnegative(out, index_field(field, j), v[j]);
}
void check_finite(Problems& out, std::string_view field, const Eigen::Vector3d& v) {
  for (int j = 0; j < 3; ++j) check_finite(out, index_field(field, j), v[j]);
}

}  // namespace quadcert
