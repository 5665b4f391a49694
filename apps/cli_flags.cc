#include "apps/cli_flags.h"

#include <fmt/format.h>

#include <unistd.h>

#include <charconv>
#include <filesystem>
#include <cmath>
#include <limits>

namespace quadcert::apps::flags {
namespace {

// [+-]? digits [. digits]? ([eE] [+-]? digits)?  or  [+-]? . digits ...  (nothing else)
bool decimal_syntax(const std::string& s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t e = 0;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i, ++e;
    if (e == 0) return false;
  }
  return i == s.size();
}

std::string shown(const std::string& s) {
  std::string out;
  for (unsigned char ch : s.substr(0, 40)) out += (ch >= 0x20 && ch < 0x7f) ? std::string(1, static_cast<char>(ch)) : fmt::format("\\x{:02x}", ch);
  return s.size() > 40 ? out + "..." : out;
}

std::string fmt_num(double v) { return fmt::format("{:g}", v); }

std::string range_rule(double lo, bool lo_inclusive, double hi) {
  std::string r = fmt::format("must be a finite number {} {}", lo_inclusive ? ">=" : ">", fmt_num(lo));
  if (hi < 1e299) r += " and <= " + fmt_num(hi);
  return r;
}

}  // namespace

std::string check_number(const std::string& text, double lo, bool lo_inclusive, double hi) {
  const std::string rule = range_rule(lo, lo_inclusive, hi);
  if (!decimal_syntax(text)) return fmt::format("value {}: {} (a plain decimal number)", shown(text), rule);
  double v = 0;
  const char* b = text.data() + (text[0] == '+' ? 1 : 0);
  const auto [end, ec] = std::from_chars(b, text.data() + text.size(), v);
  if (ec == std::errc::result_out_of_range || !std::isfinite(v)) {
    // from_chars reports underflow as out of range too: a denormal-small value is still "> 0"
    // only in name; refuse it with the same rule
    return fmt::format("value {}: {} (outside the range of a double)", shown(text), rule);
  }
  if (ec != std::errc() || end != text.data() + text.size()) return fmt::format("value {}: {}", shown(text), rule);
  if (!(lo_inclusive ? v >= lo : v > lo) || !(v <= hi)) return fmt::format("value {}: {}", shown(text), rule);
  return {};
}

std::string check_integer(const std::string& text, std::int64_t lo, std::int64_t hi) {
  const std::string rule = fmt::format("must be a whole number in [{}, {}]", lo, hi);
  std::size_t i = text.size() > 0 && text[0] == '-' ? 1 : 0;
  bool digits = i < text.size();
  for (std::size_t k = i; k < text.size(); ++k) digits = digits && text[k] >= '0' && text[k] <= '9';
  if (!digits) return fmt::format("value {}: {} (decimal digits only)", shown(text), rule);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi)
    return fmt::format("value {}: {}", shown(text), rule);
  return {};
}

std::string check_output_dir(const std::string& text) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (text.empty()) return "must name a directory";
  fs::path dir(text);
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) return fmt::format("value {}: exists and is not a directory", shown(text));
  while (!fs::exists(dir, ec)) {
    const fs::path up = dir.parent_path();
    if (up.empty()) { dir = "."; break; }
    if (up == dir) break;
    dir = up;
  }
  if (!fs::is_directory(dir, ec))
    return fmt::format("value {}: cannot be created ({} is not a directory)", shown(text), shown(dir.string()));
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    return fmt::format("value {}: {} is not writable", shown(text), shown(dir.string()));
  return {};
}

CLI::Validator output_dir() {
  return CLI::Validator([](std::string& s) { return check_output_dir(s); }, "DIR", "quadcert_output_dir");
}

CLI::Validator number(double lo, bool lo_inclusive, double hi) {
  return CLI::Validator(
      [=](std::string& s) { return check_number(s, lo, lo_inclusive, hi); },
      range_rule(lo, lo_inclusive, hi).substr(8) /* "a finite number > 0" */, "quadcert_number");
}

CLI::Validator positive(double hi) { return number(0.0, false, hi); }

CLI::Validator integer(std::int64_t lo, std::int64_t hi) {
  return CLI::Validator([=](std::string& s) { return check_integer(s, lo, hi); },
                        fmt::format("INT in [{}, {}]", lo, hi), "quadcert_integer");
}

}  // namespace quadcert::apps::flags
