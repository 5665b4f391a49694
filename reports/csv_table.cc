#include "reports/csv_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>

#include "model/errors.h"

namespace quadcert::reports {
namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.remove_suffix(1);
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  return s;
}

}  // namespace

CsvTable CsvTable::parse(const std::string& text, const std::string& source, const CsvParseOptions& options) {
  CsvTable t;
  t.source_ = source;
  std::string_view rest(text);
  int line_no = 0;
  bool header = true;
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    std::string_view line = rest.substr(0, nl);
    rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
    ++line_no;
    line = trim(line);
    if (line.empty()) continue;
    const auto cells = split(line);
    if (header) {
      for (auto c : cells) {
        c = trim(c);
        if (c.empty()) throw InputError(source, "line 1", "an empty column name in the CSV header");
        t.names_.emplace_back(c);
      }
      t.cols_.resize(t.names_.size());
      t.text_.resize(t.names_.size());
      for (const auto& n : t.names_)
        t.is_text_.push_back(std::find(options.text_columns.begin(), options.text_columns.end(), n) != options.text_columns.end());
      header = false;
      continue;
    }
    if (cells.size() != t.names_.size())
      throw InputError(source, "line " + std::to_string(line_no),
                       "has " + std::to_string(cells.size()) + " fields, the header has " +
                           std::to_string(t.names_.size()) + " (truncated or corrupt file?)");
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string_view c = trim(cells[i]);
      if (t.is_text_[i]) {
        t.text_[i].emplace_back(c);
        continue;
      }
      double v = 0;
      const auto [ptr, ec] = std::from_chars(c.data(), c.data() + c.size(), v);
      const bool nan_text = c == "nan" || c == "-nan" || c == "NaN";
      if (nan_text) {
        v = std::nan("");
      } else if (options.allow_infinite && (c == "inf" || c == "-inf")) {
        v = c == "inf" ? HUGE_VAL : -HUGE_VAL;
      } else if (ec != std::errc() || ptr != c.data() + c.size() || c.empty() || !std::isfinite(v)) {
        // (from_chars also reads "inf"/"infinity": no writer produces them; a gap is written as nan)
        throw InputError(source, "line " + std::to_string(line_no) + ", column " + t.names_[i],
                         "'" + std::string(c) + "' is not a number");
      }
      t.cols_[i].push_back(v);
    }
    ++t.rows_;
  }
  if (header) throw InputError(source, "", "is empty (no CSV header)");
  // every writer (trajectory_csv, fig3_csv, worst_disturbance.csv) ends each row with '\n': a
  // file that does not is truncated, even when its last row still has every field
  if (text.back() != '\n')
    throw InputError(source, "line " + std::to_string(line_no), "does not end with a newline (truncated file?)");
  if (t.rows_ == 0) throw InputError(source, "", "has a header but no data rows");
  return t;
}

bool CsvTable::has(const std::string& name) const {
  for (const auto& n : names_)
    if (n == name) return true;
  return false;
}

const std::vector<double>& CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name && !is_text_[i]) return cols_[i];
  throw InputError(source_, name, "column missing from the CSV header");
}

const std::vector<std::string>& CsvTable::text_column(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name && is_text_[i]) return text_[i];
  throw InputError(source_, name, "text column missing from the CSV header");
}

}  // namespace quadcert::reports
