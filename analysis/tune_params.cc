// TuneParams::validate and the objective names (analysis/tune_params.h).
#include <fmt/format.h>

#include <cmath>

#include "analysis/tune_params.h"
#include "common/validate.h"

namespace quadcert::analysis {

const std::vector<std::string>& tune_objective_names() {
  static const std::vector<std::string> names = {"margin", "residual", "ise"};
  return names;
}

std::string to_string(TuneObjective o) { return tune_objective_names().at(static_cast<std::size_t>(o)); }

std::optional<TuneObjective> parse_tune_objective(std::string_view s) {
  const auto& names = tune_objective_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (s == names[i]) return static_cast<TuneObjective>(i);
  return std::nullopt;
}

namespace {

/// The path without its trailing "[i]" ("controller.C1[0]" → "controller.C1"), or itself.
std::string shared_of(const std::string& path) {
  if (path.empty() || path.back() != ']') return path;
  const auto b = path.rfind('[');
  return b == std::string::npos ? path : path.substr(0, b);
}

}  // namespace

Problems TuneParams::validate(const std::string& prefix) const {
  Problems ps;
  const std::string fr = join_field(prefix, "free");
  for (std::size_t i = 0; i < free.size(); ++i) {
    const TuneVariable& v = free[i];
    const std::string at = index_field(fr, static_cast<int>(i));
    if (v.path.empty()) ps.push_back({join_field(at, "path"), "", "must name a gain of the file, e.g. controller.C1"});
    // gains are positive: both bounds > 0, lo < hi, the file's value inside
    check_positive(ps, join_field(at, "lo"), v.lo);
    check_positive(ps, join_field(at, "hi"), v.hi);
    if (std::isfinite(v.lo) && std::isfinite(v.hi) && v.lo > 0 && v.hi > 0 && !(v.lo < v.hi))
      ps.push_back({join_field(at, "hi"), format_value(v.hi), fmt::format("must be > lo = {}", format_value(v.lo))});
    if (std::isfinite(v.lo) && std::isfinite(v.hi) && v.lo < v.hi && !(v.file_value >= v.lo && v.file_value <= v.hi))
      ps.push_back({at, v.path + " = " + format_value(v.file_value),
                    fmt::format("the file's value must lie in [lo, hi] = [{}, {}] (the search starts there)", format_value(v.lo),
                                format_value(v.hi))});
    // a path listed twice, or a shared path and one of its entries, would give one gain two values
    for (std::size_t k = 0; k < i; ++k) {
      const std::string& q = free[k].path;
      if (q == v.path) {
        ps.push_back({join_field(at, "path"), v.path, fmt::format("is listed twice (also {})", index_field(fr, static_cast<int>(k)))});
      } else if (shared_of(q) == v.path || shared_of(v.path) == q) {
        ps.push_back({join_field(at, "path"), v.path,
                      fmt::format("overlaps {} = {} (a shared path already moves every entry)", index_field(fr, static_cast<int>(k)), q)});
      }
    }
  }
  if (!(margin >= 0 && margin < 1)) ps.push_back({join_field(prefix, "margin"), format_value(margin), "must lie in [0, 1)"});
  if (!(u_margin >= 0 && u_margin < 1)) ps.push_back({join_field(prefix, "u_margin"), format_value(u_margin), "must lie in [0, 1)"});
  if (!(max_ise_ratio >= 1) || !std::isfinite(max_ise_ratio))
    ps.push_back({join_field(prefix, "max_ise_ratio"), format_value(max_ise_ratio), "must be a finite number >= 1"});
  if (starts < 1 || starts > 256) ps.push_back({join_field(prefix, "starts"), std::to_string(starts), "must lie in [1, 256]"});
  if (max_iter < 1) ps.push_back({join_field(prefix, "max_iter"), std::to_string(max_iter), "must be >= 1"});
  if (backtracks < 0) ps.push_back({join_field(prefix, "backtracks"), std::to_string(backtracks), "must be >= 0"});
  if (refine < 0 || refine > 20) ps.push_back({join_field(prefix, "refine"), std::to_string(refine), "must be in [0, 20]"});
  if (candidates < 1) ps.push_back({join_field(prefix, "candidates"), std::to_string(candidates), "must be >= 1"});
  if (ise_evaluations < 10)
    ps.push_back({join_field(prefix, "ise_evaluations"), std::to_string(ise_evaluations), "must be >= 10 (Nelder–Mead simulations)"});
  if (jobs < 1) ps.push_back({join_field(prefix, "jobs"), std::to_string(jobs), "must be >= 1"});
  return ps;
}

}  // namespace quadcert::analysis
