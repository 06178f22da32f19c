#include "visemelab/common/csv.hpp"

#include <locale>
#include <sstream>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"

namespace vl {

std::optional<std::size_t> CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  return std::nullopt;
}

void CsvTable::require_columns(const std::vector<std::string>& names) const {
  std::string missing;
  for (const auto& n : names)
    if (!column(n)) missing += (missing.empty() ? "" : ", ") + n;
  if (!missing.empty()) throw InputError(SourceLocation{source, 1}, "missing column(s): " + missing);
}

void CsvTable::require_exact_header(const std::vector<std::string>& names) const {
  if (header == names) return;
  std::string want, got;
  for (const auto& n : names) want += (want.empty() ? "" : ",") + n;
  for (const auto& n : header) got += (got.empty() ? "" : ",") + n;
  throw InputError(SourceLocation{source, 1}, "header must be '" + want + "', found '" + got + "'");
}

const std::string& CsvTable::text(const CsvRow& row, const std::string& name) const {
  auto c = column(name);
  if (!c) throw InputError(SourceLocation{source, 1}, "missing column: " + name);
  return row.fields[*c];
}

double CsvTable::number(const CsvRow& row, const std::string& name) const {
  const std::string& s = text(row, name);
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v))
    throw InputError(SourceLocation{source, row.line},
                     "column '" + name + "': '" + s + "' is not a finite number");
  return v;
}

long long CsvTable::integer(const CsvRow& row, const std::string& name) const {
  const std::string& s = text(row, name);
  long long v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || p != s.data() + s.size())
    throw InputError(SourceLocation{source, row.line},
                     "column '" + name + "': '" + s + "' is not a whole number");
  return v;
}

CsvTable parse_csv(const std::string& text, const std::string& source) {
  CsvTable table;
  table.source = source;
  std::vector<std::vector<std::string>> records;
  std::vector<int> record_lines;
  std::vector<std::string> fields;
  std::string field;
  bool in_quotes = false, field_started = false, any = false;
  int line = 1, record_line = 1;
  auto end_record = [&] {
    if (any || !field.empty() || !fields.empty()) {
      fields.push_back(field);
      records.push_back(fields);
      record_lines.push_back(record_line);
    }
    fields.clear();
    field.clear();
    any = field_started = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    char ch = text[i];
    if (in_quotes) {
      if (ch == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          in_quotes = false;
        }
      } else {
        if (ch == '\n') ++line;
        field += ch;
      }
      continue;
    }
    if (!any && !field_started && fields.empty()) record_line = line;
    if (ch == '"' && field.empty()) {
      in_quotes = field_started = any = true;
    } else if (ch == ',') {
      fields.push_back(field);
      field.clear();
      any = true;
      field_started = false;
    } else if (ch == '\r') {
      // tolerate CRLF files
    } else if (ch == '\n') {
      end_record();
      ++line;
    } else {
      field += ch;
      any = true;
    }
  }
  if (in_quotes) throw InputError(SourceLocation{source, record_line}, "unterminated quoted field");
  end_record();
  if (records.empty()) throw InputError(source, "empty file (expected a header row)");
  table.header = records[0];
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != table.header.size())
      throw InputError(SourceLocation{source, record_lines[r]},
                       "expected " + std::to_string(table.header.size()) + " fields, found " +
                           std::to_string(records[r].size()));
    table.rows.push_back(CsvRow{record_lines[r], std::move(records[r])});
  }
  return table;
}

CsvTable read_csv(const std::filesystem::path& path) {
  return parse_csv(read_file(path), path.string());
}

void CsvWriter::row(const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out_ << ',';
    const std::string& f = fields[i];
    if (f.find_first_of(",\"\n\r") != std::string::npos) {
      out_ << '"';
      for (char ch : f) {
        if (ch == '"') out_ << '"';
        out_ << ch;
      }
      out_ << '"';
    } else {
      out_ << f;
    }
  }
  out_ << '\n';
}

void write_csv(const std::filesystem::path& path, const std::vector<std::string>& header,
               const std::vector<std::vector<std::string>>& rows) {
  AtomicFile out(path);
  CsvWriter w(out.stream());
  w.row(header);
  for (const auto& r : rows) w.row(r);
  out.commit();
}

std::string format_number(double value) {
  // std::to_chars without a precision gives the shortest digits that read back as `value`
  // (and, unlike printf, ignores the locale). That digit count, at least 9, is then used as a
  // %g precision so the text keeps the style the formats have always shown ("100000", not
  // "1e+05"). Near a power of two the nearest k-digit number can miss the narrower side of
  // the rounding interval that the shortest form hit, hence the read-back check.
  char buf[64];
  const auto shortest = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::scientific);
  int digits = 0;
  for (const char* c = buf; c != shortest.ptr && *c != 'e'; ++c) digits += (*c >= '0' && *c <= '9');
  for (int precision = std::max(digits, 9);; ++precision) {
    const auto end = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, precision).ptr;
    double back = 0;
    std::from_chars(buf, end, back);
    if (back == value || precision >= 17 || !std::isfinite(value)) return std::string(buf, end);
  }
}

std::string format_fixed(double value, int digits) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << value;
  return s.str();
}

}  // namespace vl
