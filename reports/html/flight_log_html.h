// The report's flight-log section (`quadcert log`, docs/log.md), from log.json and
// flight_signals.csv: the file (version, duration, topics, messages, dropouts, warnings), the
// flight's segments (armed, in air), and with an identification the attitude against its setpoint,
// the rates, the torque command, d̂(t) per axis with the identified class ±D (and the certified
// class when an envelope check was made), histograms of |d̂| per axis, the class table and the
// envelope check, with how each number was obtained.
#pragma once

#include "reports/html/section.h"
#include "reports/html/run_inputs.h"

namespace quadcert::reports {

Section flight_log_section(const FlightLogInputs& in);

}  // namespace quadcert::reports
