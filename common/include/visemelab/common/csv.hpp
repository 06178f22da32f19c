// Tidy CSV in and out (RFC 4180 quoting), with the line number of every row kept so that
// errors can name it.
//
//   vl::CsvTable t = vl::read_csv("segments.csv");
//   t.require_columns({"phoneme", "start_s", "end_s"});
//   for (const auto& row : t.rows) double s = t.number(row, "start_s");  // throws "file:4: ..."
//
//   vl::CsvWriter w(out_stream); w.row({"a", "b,c"});   // quotes where needed
#pragma once
#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace vl {

struct CsvRow {
  int line = 0;                     ///< 1-based line in the file where the row starts
  std::vector<std::string> fields;
};

struct CsvTable {
  std::string source;                ///< file name for messages
  std::vector<std::string> header;
  std::vector<CsvRow> rows;

  /// Index of a column, or nullopt.
  std::optional<std::size_t> column(const std::string& name) const;
  /// Throws InputError naming the file and the missing columns.
  void require_columns(const std::vector<std::string>& names) const;
  /// Throws InputError unless the header is exactly `names` in order.
  void require_exact_header(const std::vector<std::string>& names) const;
  const std::string& text(const CsvRow& row, const std::string& column) const;
  /// A finite number; throws InputError "file:line: column 'x': 'abc' is not a number".
  double number(const CsvRow& row, const std::string& column) const;
  long long integer(const CsvRow& row, const std::string& column) const;
};

/// Parses CSV text. The first row is the header; every row must have as many fields.
CsvTable parse_csv(const std::string& text, const std::string& source);
CsvTable read_csv(const std::filesystem::path& path);

/// Writes rows with quoting where a field holds a comma, quote or newline.
class CsvWriter {
 public:
  explicit CsvWriter(std::ostream& out) : out_(out) {}
  void row(const std::vector<std::string>& fields);

 private:
  std::ostream& out_;
};

/// Writes a whole CSV file (header, then rows) through a temporary renamed onto `path`.
void write_csv(const std::filesystem::path& path, const std::vector<std::string>& header,
               const std::vector<std::vector<std::string>>& rows);

/// Shortest text that reads back as the same double, in %g style with at least 9 significant
/// digits (0.1 -> "0.1", 100000 -> "100000", 1.0/3 -> "0.3333333333333333"). Locale-independent.
std::string format_number(double value);

/// `value` with exactly `digits` decimals ("%.*f" style, through an ostream in the classic
/// locale), for messages and reports that show measurements at a fixed precision.
std::string format_fixed(double value, int digits);

}  // namespace vl
