// PX4 events in a ULog: the `event` topic (id, arguments[25], log_levels) decoded with the event
// definitions (libevents JSON) the log carries in info_multiple "metadata_events" (xz-compressed),
// the way pyulog/px4_events.py and libevents' parser do it: profile "dev", group "default" only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/ulog.h"

namespace quadcert::analysis {

/// Decompresses an .xz stream with liblzma; InputError (field "xz") when it is not one, or when
/// the output would exceed max_output bytes.
std::string xz_decompress(std::string_view data, std::size_t max_output = std::size_t{64} << 20);

/// One decoded event.
struct UlogEvent {
  std::string group;    ///< event group ("default", "arming_check", …)
  std::string message;  ///< the message with arguments, units and profile tags processed
};

/// Event definitions loaded from libevents JSON (only what the message formatting needs).
class UlogEventDefinitions {
 public:
  UlogEventDefinitions();
  ~UlogEventDefinitions();
  UlogEventDefinitions(UlogEventDefinitions&&) noexcept;
  UlogEventDefinitions& operator=(UlogEventDefinitions&&) noexcept;
  /// Parses the JSON text (or xz-compressed JSON); InputError (field "events") when it is not
  /// valid libevents JSON of version >= 1.
  static UlogEventDefinitions parse(std::string_view json_or_xz);
  std::size_t size() const;  ///< number of events defined
  /// The event `id` with its argument bytes formatted, or nullopt when the id is not defined
  /// (or its arguments do not fit). `profile` as libevents' set_profile.
  std::optional<UlogEvent> decode(std::uint32_t id, const std::uint8_t* args, std::size_t n_args,
                                  std::string_view profile = "dev") const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The event definitions JSON the log carries (decompressed), or "" when it carries none (pyulog's
/// condition: info_multiple "metadata_events" and info "metadata_events_sha256" alphanumeric).
/// InputError when they are present but cannot be decompressed.
std::string embedded_event_definitions(const UlogFile& f);

/// The events of `f` as pyulog's PX4Events.get_logged_events returns them, in file order: events
/// with log level >= 8 dropped, events of other groups than "default" dropped, events without a
/// definition "[Unknown event with ID N]". `defaults` is used when the log carries no definitions
/// (may be null). Problems are appended to f.warnings.
std::vector<UlogMessage> decode_ulog_events(UlogFile& f, const UlogEventDefinitions* defaults);

}  // namespace quadcert::analysis
