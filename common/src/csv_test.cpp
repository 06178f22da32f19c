#include "visemelab/common/csv.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"

namespace vl {

TEST(Csv, ParsesQuotedFieldsAndKeepsLines) {
  CsvTable t = parse_csv("a,b\n1,\"x,y\"\n\"multi\nline\",3\n4,5\n", "t.csv");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0].fields[1], "x,y");
  EXPECT_EQ(t.rows[1].fields[0], "multi\nline");
  EXPECT_EQ(t.rows[2].line, 5);
  EXPECT_EQ(t.number(t.rows[2], "b"), 5.0);
}

TEST(Csv, NamesFileAndLineOnBadNumber) {
  CsvTable t = parse_csv("a,b\n1,2\n1,zz\n", "t.csv");
  try {
    t.number(t.rows[1], "b");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "t.csv:3: column 'b': 'zz' is not a finite number");
  }
  EXPECT_THROW(parse_csv("a,b\n1\n", "t.csv"), InputError);
  EXPECT_THROW(t.require_columns({"c"}), InputError);
}

TEST(Csv, WriterQuotesAndRoundTrips) {
  std::ostringstream out;
  CsvWriter w(out);
  w.row({"h1", "h2"});
  w.row({"a\"b", "c,d"});
  EXPECT_EQ(out.str(), "h1,h2\n\"a\"\"b\",\"c,d\"\n");
  CsvTable t = parse_csv(out.str(), "x");
  EXPECT_EQ(t.rows[0].fields[0], "a\"b");
}

TEST(Csv, WriteCsvWritesTheWholeFileAtomically) {
  const auto dir = std::filesystem::temp_directory_path() / ("vl_csv_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_csv(dir / "t.csv", {"a", "b"}, {{"1", "x,y"}, {"2", ""}});
  EXPECT_EQ(read_file(dir / "t.csv"), "a,b\n1,\"x,y\"\n2,\n");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);  // no temporary left beside it
  std::filesystem::remove_all(dir);
}

TEST(Csv, FormatNumberRoundTrips) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(std::stod(format_number(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_GE(format_number(1.0 / 3.0).size(), 11u);
}

TEST(Csv, FormatNumberKeepsItsStyleAndIsExact) {
  // %g style with at least 9 significant digits: no exponent below 1e9, none for 0.0001.
  EXPECT_EQ(format_number(100000.0), "100000");
  EXPECT_EQ(format_number(123456789.0), "123456789");
  EXPECT_EQ(format_number(1e10), "1e+10");
  EXPECT_EQ(format_number(0.0001), "0.0001");
  EXPECT_EQ(format_number(-2.5), "-2.5");
  EXPECT_EQ(format_number(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(format_number(0.0), "0");
  // Every double reads back exactly, powers of two (asymmetric rounding intervals) included.
  for (double v : {5e-324, 2.2250738585072014e-308, 1.7976931348623157e308, 0x1p-20, 0x1p60, 9007199254740993.0,
                   0.6931471805599453, 1.0 / 7.0})
    EXPECT_EQ(std::strtod(format_number(v).c_str(), nullptr), v) << format_number(v);  // stod refuses subnormals
  for (double v = 1.0; v < 1e300; v *= 2.0) ASSERT_EQ(std::stod(format_number(v)), v) << format_number(v);
}

}  // namespace vl
