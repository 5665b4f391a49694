// Starter parameter files for `quadcert init`: complete and commented, every section the loader
// requires present, values of a named airframe.
#pragma once

#include <string>
#include <vector>

namespace quadcert::config {

/// The airframes starter_config knows: "paper" (Zhang, Li, Zhang 2024, Section 4) and
/// "crazyflie21" (Bitcraze Crazyflie 2.1, configs/airframes/crazyflie21.yaml).
std::vector<std::string> starter_airframes();

/// A complete, commented parameter file for `airframe` that parse_config accepts without
/// warnings. Throws InputError naming the known airframes when `airframe` is not one of them.
std::string starter_config(const std::string& airframe);

}  // namespace quadcert::config
