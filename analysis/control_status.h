// Whether a simulated run kept control of the attitude: a tumbling vehicle is a result to state,
// not a run that "completed" (e.g. 2.55 N·m of wind against u_max = 1.75 N·m ends 29 rad off in
// roll and −257 rad in yaw, saturated 7.8 of 8 s: such a run must not exit 0 without a word).
#pragma once

#include <string>
#include <vector>

#include "analysis/metrics.h"
#include "controllers/simulation.h"
#include "model/math.h"

namespace quadcert::analysis {

/// |x1_j − x1d_j| above which the attitude is out of control, rad: a quarter turn off the command
/// (π/2). No attitude loop that still tracks leaves its command by that much; the paper's runs stay
/// below 0.31 rad (S2's start error) throughout.
inline constexpr double kLostControlError = 1.5707963267948966;

struct ControlStatus {
  enum class Kind {
    kTracking,     ///< every channel ends inside the settle band
    kNotSettled,   ///< some channel ends outside the band, none beyond kLostControlError
    kLostControl,  ///< some channel ends more than kLostControlError off its command
  };
  Kind kind = Kind::kTracking;
  Vec3d final_error = Vec3d::Zero();  ///< x1 − x1d at the last record, rad
  double t_end = 0;                   ///< time of the last record, s
  double first_lost = -1;             ///< first time some |x1_j − x1d_j| > kLostControlError, s (−1: never)
  std::string message;                ///< one sentence: which channel, how far off, how long saturated
};

std::string to_string(ControlStatus::Kind k);  ///< "tracking", "not_settled", "lost_control"

/// The control status of a run from its records (the last one decides; first_lost from all) and
/// its full-rate metrics (the time saturated, for the message). `band` is metrics.settle_band.
/// An empty record list is kTracking with an empty message (nothing was run).
ControlStatus control_status(const std::vector<controllers::Record>& records, const RunMetrics& metrics, double band);

}  // namespace quadcert::analysis
