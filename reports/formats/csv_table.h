// A numeric CSV table read back from a run directory (header row of names, then numbers), for
// the report: every column by name. Strict: a ragged row, a non-number or an empty file is an
// InputError naming the file, the line and the column.
#pragma once

#include <string>
#include <vector>

namespace quadcert::reports {

/// What a CSV file may hold beyond finite numbers.
struct CsvParseOptions {
  bool allow_infinite = false;             ///< "inf"/"-inf" read as ±∞ (a margin scan's metric of a diverged run)
  std::vector<std::string> text_columns;   ///< columns kept as text (e.g. a scan's "phase"), see text_column()
  bool empty_is_nan = false;               ///< an empty numeric field is a gap (NaN), as sweep.csv writes one
  bool booleans = false;                   ///< "true"/"false" read as 1/0 (a sweep's spec_pass, certified)
  bool quoted = false;                     ///< RFC 4180 quoting: a field in double quotes may hold commas,
                                           ///< newlines and doubled quotes (sweep.csv's message)
};

class CsvTable {
 public:
  /// Parses `text`; `source` names it in error messages (e.g. the file's path). Without options
  /// every field must be a finite number (or "nan", a gap).
  static CsvTable parse(const std::string& text, const std::string& source, const CsvParseOptions& options = {});

  const std::vector<std::string>& names() const { return names_; }
  std::size_t rows() const { return rows_; }
  bool has(const std::string& name) const;
  /// The column `name`. Throws InputError naming the source and the missing column.
  const std::vector<double>& column(const std::string& name) const;
  /// A column named in CsvParseOptions::text_columns, as text. Throws InputError when there is none.
  const std::vector<std::string>& text_column(const std::string& name) const;
  const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> cols_;
  std::vector<bool> is_text_;
  std::vector<std::vector<std::string>> text_;
  std::size_t rows_ = 0;
};

}  // namespace quadcert::reports
