// Helpers that Params::validate() functions use to collect every problem at once.
#pragma once

#include <string>
#include <string_view>

#include <Eigen/Core>

#include "common/errors.h"

namespace quadcert {

/// "prefix" + "name" with a dot between when prefix is not empty.
std::string join_field(std::string_view prefix, std::string_view name);
/// "field[j]".
std::string index_field(std::string_view field, int j);

/// Appends a problem unless `v` is finite and > 0.
void check_positive(Problems& out, std::string_view field, double v);
/// Appends a problem unless `v` is finite and >= 0.
void check_nonnegative(Problems& out, std::string_view field, double v);
/// Appends a problem unless `v` is finite.
void check_finite(Problems& out, std::string_view field, double v);
/// Appends a problem unless lo <= v <= hi (and finite).
void check_range(Problems& out, std::string_view field, double v, double lo, double hi);
/// Elementwise check_positive with fields "field[0]", "field[1]", "field[2]".
void check_positive(Problems& out, std::string_view field, const Eigen::Vector3d& v);
void check_nonnegative(Problems& out, std::string_view field, const Eigen::Vector3d& v);
void check_finite(Problems& out, std::string_view field, const Eigen::Vector3d& v);

}  // namespace quadcert
