// trajectory.csv: the columns `simulate` promises, then extra columns.
#pragma once

#include <string>
#include <vector>

#include "controllers/simulation.h"

namespace quadcert::reports {

/// The required header, in order.
extern const char* const kTrajectoryColumns;

/// CSV text of `records`, subsampled to every `stride`-th row (stride >= 1). Numbers use
/// 10 significant digits; the same input gives byte-identical text.
std::string trajectory_csv(const std::vector<controllers::Record>& records, std::size_t stride = 1);

}  // namespace quadcert::reports
