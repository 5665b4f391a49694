// What `quadcert log FILE.ulg` computes and writes, as a library call (the app only maps flags;
// docs/log.md): the file's contents (log.json), and with a parameter file the flight identified
// (flight_signals.csv, the class as a ready block in class.yaml), the envelope check against the
// file's certificate assumptions, and optionally a parameter file that replays the flight.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "analysis/flight_log.h"
#include "analysis/ulog.h"

namespace quadcert::studies {

struct LogOptions {
  std::string ulog;                ///< the ULog file
  std::string config;              ///< a parameter file (gains) or an airframe file (plant, log, motors); "" = none
  analysis::FlightWindow window;   ///< --from / --to, s since the log's start (NaN: the flight in the air)
  std::string emit;                ///< where to write the replaying parameter file ("" = not written)
};

struct LogResult {
  analysis::UlogFile log;
  std::optional<analysis::FlightIdentification> id;   ///< with a config
  std::optional<analysis::EnvelopeCheck> envelope;    ///< with a parameter file that has gains
  nlohmann::json log_json;                             ///< log.json
  std::string signals_csv;                             ///< flight_signals.csv ("" without identification)
  std::string class_yaml;                              ///< class.yaml ("" without identification)
  std::string emitted;                                 ///< the parameter file for --emit ("" when not asked)
  std::vector<std::string> notes;                      ///< what was not done, and why
};

/// Reads, identifies, checks. Throws InputError for an unreadable log or config, a window outside
/// the log, missing topics or settings (each naming the field), and `--emit` without gains. The
/// emitted file is loaded back (parse_config) before it is returned: it is a valid parameter file.
LogResult run_log(const LogOptions& options);

/// log.json's "topics": key = name (multi_id 0) or "name/<multi_id>"; {multi_id, count,
/// message_size, fields, types, timestamps_monotone}.
nlohmann::json topics_json(const analysis::UlogFile& log);

}  // namespace quadcert::studies
