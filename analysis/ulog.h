// A defensive reader for PX4 ULog files (PX4 docs, "ULog File Format"), with pyulog
// (github.com/PX4/pyulog) as the reference for the semantics of what is returned.
//
// Every length in the file is checked against the bytes that remain before it is used; nested
// formats are limited in depth and size; a file that cannot be read at all throws InputError,
// anything recoverable becomes a UlogWarning with its file offset.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace quadcert::analysis {

/// One subscription: (name, multi_id).
struct UlogTopic {
  std::string name;
  int multi_id = 0;
  /// Flattened columns, padding fields excluded, pyulog's names ("q[0]", "esc[2].rpm"); includes
  /// "timestamp".
  std::vector<std::string> field_names;
  /// Primitive type of each column ("float", "uint64_t", …).
  std::vector<std::string> field_types;
  /// Bytes per message as pyulog counts them ("message size" of `ulog_info`): every field of the
  /// format except the `_padding*` fields at its very end (padding inside the struct counts).
  std::size_t message_size = 0;
  /// Bytes of the whole struct, trailing padding included (a data message may be this long).
  std::size_t struct_size = 0;
  /// The "timestamp" column exactly, µs (0 for every message when the format has none).
  std::vector<std::uint64_t> timestamp;
  /// columns[i][k] = field i of message k, as double.
  std::vector<std::vector<double>> columns;
  bool timestamps_monotone = true;
  /// The column named `field`, or nullptr.
  const std::vector<double>* column(std::string_view field) const;
  std::size_t size() const { return timestamp.size(); }
};

struct UlogMessage {
  std::uint64_t timestamp = 0;
  int level = 6;           ///< 0 EMERGENCY … 7 DEBUG (for 'L'/'C': the ASCII digit's value)
  std::string level_name;  ///< "INFO", …; "UNKNOWN" for a level outside 0..7
  std::string text;
  int tag = -1;  ///< -1: untagged ('L'); the tag of a 'C' message otherwise
};
struct UlogDropout {
  std::uint64_t timestamp = 0;
  std::uint16_t duration_ms = 0;
};
struct UlogParameter {
  std::string name;
  bool is_integer = false;
  double value = 0;
};
struct UlogParameterChange {
  std::uint64_t timestamp = 0;
  UlogParameter parameter;
};
struct UlogDefaultParameter {
  std::string name;
  int default_types = 0;  ///< bit 0: system default, bit 1: current-configuration default
  bool is_integer = false;
  double value = 0;
};
struct UlogWarning {
  std::uint64_t offset = 0;
  std::string text;
};

struct UlogFile {
  int version = 0;
  std::uint64_t start_timestamp = 0;  ///< header
  std::uint64_t last_timestamp = 0;   ///< largest data timestamp seen (pyulog's last_timestamp)
  std::array<std::uint8_t, 8> compat_flags{}, incompat_flags{};
  std::array<std::uint64_t, 3> appended_offsets{};
  /// Info values as text: strings as they are, numbers as pyulog prints them (floats as Python's
  /// repr), other arrays as Python's bytes repr (b'..').
  std::map<std::string, std::string> info;
  std::map<std::string, std::string> info_types;  ///< the type of each info value ("char[3]", …)
  /// Raw bytes as std::string per item; a list of lists per key as in pyulog.
  std::map<std::string, std::vector<std::vector<std::string>>> info_multiple;
  std::map<std::string, std::string> info_multiple_types;
  std::vector<UlogParameter> parameters;  ///< initial values (definitions section), file order
  std::vector<UlogParameterChange> changed_parameters;
  std::vector<UlogDefaultParameter> default_parameters;  ///< file order, one per 'Q' message
  std::vector<UlogTopic> topics;                         ///< sorted by (name, multi_id)
  std::vector<UlogMessage> messages;                     ///< 'L' and 'C' messages, file order
  std::vector<UlogMessage> events;  ///< decoded PX4 events (group "default"), file order
  std::vector<UlogDropout> dropouts;
  std::vector<UlogWarning> warnings;  ///< recoverable problems, each with its file offset
  bool corrupt = false;  ///< pyulog's file_corruption: data was skipped because it was damaged
  std::size_t sync_count = 0;  ///< 'S' messages seen

  const UlogTopic* topic(std::string_view name, int multi_id = 0) const;  ///< nullptr when absent
  std::optional<double> parameter(std::string_view name) const;          ///< initial value
};

struct UlogReadOptions {
  std::size_t max_bytes = std::size_t{1} << 31;  ///< refuse larger inputs
  bool decode_events = true;
  /// Event definitions (libevents JSON, plain or xz-compressed) used when the log carries none of
  /// its own (pyulog would download PX4's all_events.json.xz; this reader never downloads).
  /// Empty: events of such a log become "[Unknown event with ID N]".
  std::string default_event_definitions;
  std::size_t max_warnings = 1000;  ///< further warnings are counted in one last warning
};

/// Parses a ULog image. Throws quadcert::InputError (field "ulog", value "offset N", rule = what is
/// wrong) for a file that cannot be read at all (bad magic, truncated header, unknown incompat
/// flag, a subscription whose format is undefined or references an undefined type, recursion or
/// excessive size in nested formats, input larger than max_bytes). A truncated message at the end
/// or a corrupt message header ends parsing with a warning (what was read before stays), unless a
/// sync message follows the corrupt header, where parsing resumes.
UlogFile parse_ulog(std::string_view bytes, const UlogReadOptions& options = {});
/// Reads the file and parses it; InputError (field = the path) when it cannot be opened.
UlogFile read_ulog(const std::string& path, const UlogReadOptions& options = {});
/// The text pyulog's `ulog_messages` prints for this file: for a PX4 log (info sys_name = "PX4")
/// the untagged logged messages not ending in '\t' merged with the decoded events, sorted by
/// timestamp (stable); otherwise the untagged logged messages in file order. One
/// "H:MM:SS LEVEL: text\n" line each.
std::string messages_text(const UlogFile& f);
/// The text pyulog's `ulog_info` prints (`-v` when verbose), including the final newline.
std::string info_text(const UlogFile& f, bool verbose = true);

/// Python's repr() of a float (shortest round trip, "1e-05", "2.5", "inf").
std::string python_float_repr(double v);
/// Python's repr() of a str (quote choice and escapes as CPython; bytes >= 0x80 kept as they are).
std::string python_str_repr(std::string_view s);
/// Python's repr() of a bytes object (b'..').
std::string python_bytes_repr(std::string_view s);

}  // namespace quadcert::analysis
