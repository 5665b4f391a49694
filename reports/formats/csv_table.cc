#include "reports/formats/csv_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>

#include "common/errors.h"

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

/// Fields of an RFC 4180 record: a field opening with a quote runs to the closing one (two quotes
/// inside are one). False when a quoted field is not closed or is followed by other than a comma.
bool split_quoted(std::string_view line, std::vector<std::string>& out) {
  out.clear();
  std::size_t i = 0;
  for (;;) {
    std::string f;
    if (i < line.size() && line[i] == '"') {
      ++i;
      for (;;) {
        if (i >= line.size()) return false;
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            f += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        f += line[i++];
      }
      if (i < line.size() && line[i] != ',') return false;
    } else {
      const std::size_t comma = line.find(',', i);
      f = std::string(line.substr(i, comma == std::string_view::npos ? std::string_view::npos : comma - i));
      i = comma == std::string_view::npos ? line.size() : comma;
    }
    out.push_back(std::move(f));
    if (i >= line.size()) return true;
    ++i;  // the comma
  }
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
    const int first_line = line_no;
    std::string record;  // a quoted record may span lines: join them while a quote is open
    if (options.quoted && std::count(line.begin(), line.end(), '"') % 2 == 1) {
      record = std::string(line);
      while (std::count(record.begin(), record.end(), '"') % 2 == 1 && !rest.empty()) {
        const std::size_t nl2 = rest.find('\n');
        record += '\n';
        record += rest.substr(0, nl2);
        rest = nl2 == std::string_view::npos ? std::string_view{} : rest.substr(nl2 + 1);
        ++line_no;
      }
      line = record;
    }
    line = trim(line);
    if (line.empty()) continue;
    std::vector<std::string> quoted_cells;
    if (options.quoted && !split_quoted(line, quoted_cells))
      throw InputError(source, "line " + std::to_string(first_line),
                       "has an unterminated or malformed quoted field (truncated or corrupt file?)");
    std::vector<std::string_view> cells;
    if (options.quoted)
      cells.assign(quoted_cells.begin(), quoted_cells.end());
    else
      cells = split(line);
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
      const bool nan_text = c == "nan" || c == "-nan" || c == "NaN" || (options.empty_is_nan && c.empty());
      if (nan_text) {
        v = std::nan("");
      } else if (options.booleans && (c == "true" || c == "false")) {
        v = c == "true" ? 1.0 : 0.0;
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
