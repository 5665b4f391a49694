// The exit codes of the `quadcert` command (documented in README.md and `quadcert --help`).
#pragma once

namespace quadcert::apps {
inline constexpr int kExitOk = 0;             ///< success; every required condition holds
inline constexpr int kExitConditionFailed = 1;///< a required condition does not hold
inline constexpr int kExitBadInput = 2;       ///< bad parameter file, flag or saved result
inline constexpr int kExitNumerical = 3;      ///< the run could not produce a result
inline constexpr int kExitInterrupted = 130;  ///< SIGINT/SIGTERM: nothing half-written is left
}  // namespace quadcert::apps
