#include "analysis/control_status.h"

#include <fmt/format.h>

#include <cmath>

namespace quadcert::analysis {

std::string to_string(ControlStatus::Kind k) {
  switch (k) {
    case ControlStatus::Kind::kTracking: return "tracking";
    case ControlStatus::Kind::kNotSettled: return "not_settled";
    case ControlStatus::Kind::kLostControl: return "lost_control";
  }
  return "tracking";
}

ControlStatus control_status(const std::vector<controllers::Record>& records, const RunMetrics& metrics, double band) {
  ControlStatus s;
  if (records.empty()) return s;
  const controllers::Record& last = records.back();
  s.t_end = last.t;
  s.final_error = last.x1 - last.x1d;
  for (const controllers::Record& r : records)
    if (((r.x1 - r.x1d).cwiseAbs().array() > kLostControlError).any()) {
      s.first_lost = r.t;
      break;
    }
  int worst = 0;
  for (int j = 1; j < 3; ++j)
    if (std::abs(s.final_error[j]) > std::abs(s.final_error[worst])) worst = j;
  const double e = std::abs(s.final_error[worst]);
  const char* name[] = {"roll", "pitch", "yaw"};
  const auto& m = metrics.channel[static_cast<std::size_t>(worst)];
  const double span = last.t - records.front().t;
  if (e > kLostControlError) {
    s.kind = ControlStatus::Kind::kLostControl;
    s.message = fmt::format(
        "lost control: the {} error is {:.3g} rad at t = {:.4g} s (more than a quarter turn off the command since "
        "t = {:.4g} s); {} saturated {:.3g} of {:.3g} s, peak |u|/u_max = {:.3g}",
        name[worst], s.final_error[worst], last.t, s.first_lost, name[worst], m.time_saturated, span, m.peak_u_ratio);
  } else if (e > band) {
    s.kind = ControlStatus::Kind::kNotSettled;
    s.message = fmt::format("not settled: the {} error is {:.3g} rad at t = {:.4g} s, outside the settle band {:.3g} rad",
                            name[worst], s.final_error[worst], last.t, band);
  }
  return s;
}

}  // namespace quadcert::analysis
