// CsvTable: the written text parses back (RFC 4180) to the header and the typed cells.
#include "../support/scratch_dir.hpp"
#include "turgor/io/csv.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ios>
#include <iterator>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"

namespace fs = std::filesystem;
using turgor::io::CsvCell;
using turgor::io::CsvTable;

using turgor::test::ScratchDir;

namespace {

struct Field {
  std::string text;
  bool quoted = false;
};
using Record = std::vector<Field>;

/// A strict RFC 4180 reader: quoted fields with doubled quotes, '\n' record ends.
std::vector<Record> parse_csv(const std::string& s) {
  std::vector<Record> records;
  Record rec;
  Field field;
  std::size_t i = 0;
  bool at_field_start = true;
  while (i < s.size()) {
    const char c = s[i];
    if (at_field_start && c == '"') {
      field.quoted = true;
      ++i;
      while (true) {
        REQUIRE(i < s.size());  // unterminated quote
        if (s[i] == '"') {
          if (i + 1 < s.size() && s[i + 1] == '"') {
            field.text += '"';
            i += 2;
          } else {
            ++i;
            break;
          }
        } else {
          field.text += s[i++];
        }
      }
      REQUIRE((i == s.size() || s[i] == ',' || s[i] == '\n'));  // nothing after closing quote
      at_field_start = false;
      continue;
    }
    if (c == ',') {
      rec.push_back(field);
      field = Field{};
      at_field_start = true;
    } else if (c == '\n') {
      rec.push_back(field);
      records.push_back(rec);
      rec.clear();
      field = Field{};
      at_field_start = true;
    } else {
      REQUIRE(c != '"');  // a bare quote inside an unquoted field
      field.text += c;
      at_field_start = false;
    }
    ++i;
  }
  REQUIRE(rec.empty());  // the text ends with a record end
  REQUIRE(at_field_start);
  return records;
}

double to_double(const std::string& s) {
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  REQUIRE(end == s.c_str() + s.size());
  return x;
}


}  // namespace

TEST_CASE("header and typed rows round-trip through the text") {
  CsvTable t({"time [s]", "step", "converged", "label", "X/X0", "count"});
  CHECK(t.columns() == 6);
  CHECK(t.rows() == 0);

  const std::vector<double> numbers = {0.1,     1.0 / 3.0, turgor::pi, -2.5e10, 1e-300,
                                       6.02e23, 0.0,       -0.0,       12345.0, 5e-324};
  const std::optional<double> missing;
  const std::optional<double> present = 0.75;
  const std::size_t big = std::numeric_limits<std::size_t>::max();
  for (std::size_t i = 0; i < numbers.size(); ++i) {
    t.add_row({numbers[i], static_cast<int>(i) - 3, i % 2 == 0, "cell " + std::to_string(i),
               i % 3 == 0 ? missing : present, i});
  }
  t.add_row({std::nullopt, std::int64_t{-9000000000}, false, "a, \"quoted\"\nline", CsvCell{},
             big});
  t.add_row({1.5f, 0, true, "", " padded", std::string_view("sv")});
  CHECK(t.rows() == numbers.size() + 2);

  const std::vector<Record> recs = parse_csv(t.to_string());
  REQUIRE(recs.size() == numbers.size() + 3);
  for (const Record& r : recs) REQUIRE(r.size() == 6);
  const std::vector<std::string> header = {"time [s]", "step",  "converged",
                                           "label",    "X/X0", "count"};
  for (std::size_t c = 0; c < 6; ++c) CHECK(recs[0][c].text == header[c]);

  for (std::size_t i = 0; i < numbers.size(); ++i) {
    CAPTURE(i);
    const Record& r = recs[i + 1];
    const double x = to_double(r[0].text);
    CHECK(x == numbers[i]);  // bit-exact round trip
    CHECK(std::signbit(x) == std::signbit(numbers[i]));
    CHECK(r[1].text == std::to_string(static_cast<int>(i) - 3));
    CHECK(r[2].text == (i % 2 == 0 ? "true" : "false"));
    CHECK(r[3].text == "cell " + std::to_string(i));
    CHECK_FALSE(r[3].quoted);
    if (i % 3 == 0) {
      CHECK(r[4].text.empty());
      CHECK_FALSE(r[4].quoted);
    } else {
      CHECK(to_double(r[4].text) == 0.75);
    }
    CHECK(r[5].text == std::to_string(i));
  }
  const Record& special = recs[numbers.size() + 1];
  CHECK(special[0].text.empty());
  CHECK(special[1].text == "-9000000000");
  CHECK(special[2].text == "false");
  CHECK(special[3].text == "a, \"quoted\"\nline");
  CHECK(special[3].quoted);
  CHECK(special[4].text.empty());
  CHECK(special[5].text == std::to_string(big));

  const Record& last = recs[numbers.size() + 2];
  CHECK(to_double(last[0].text) == 1.5);
  CHECK(last[1].text == "0");
  CHECK(last[3].text.empty());
  CHECK(last[3].quoted);  // an empty string is "" and not an empty cell
  CHECK(last[4].text == " padded");
  CHECK(last[4].quoted);
  CHECK(last[5].text == "sv");

  // Short numbers stay short.
  CsvTable s({"x"});
  s.add_row({0.1});
  s.add_row({100.0});
  CHECK(s.to_string() == "x\n0.1\n100\n");
}

TEST_CASE("wrong row length throws and leaves the table unchanged") {
  CsvTable t({"a", "b"});
  t.add_row({1, 2});
  const std::string before = t.to_string();
  for (const std::vector<CsvCell>& row :
       {std::vector<CsvCell>{1}, std::vector<CsvCell>{1, 2, 3}, std::vector<CsvCell>{}}) {
    bool thrown = false;
    try {
      t.add_row(row);
    } catch (const turgor::ParameterError& e) {
      thrown = true;
      CHECK(e.parameter() == "row length");
      CHECK(e.value() == static_cast<double>(row.size()));
    }
    CHECK(thrown);
  }
  CHECK(t.to_string() == before);
  CHECK(t.rows() == 1);
  CHECK_THROWS_AS(CsvTable(std::vector<std::string>{}), turgor::ParameterError);
}

TEST_CASE("header fields are quoted when needed") {
  CsvTable t({"plain", "with,comma", "say \"hi\"", ""});
  CHECK(t.to_string() == "plain,\"with,comma\",\"say \"\"hi\"\"\",\"\"\n");
}

TEST_CASE("write goes through a file and back") {
  ScratchDir dir("csv");
  CsvTable t({"t", "area"});
  t.add_row({0.0, 1.25e-9});
  t.add_row({10.0, std::nullopt});
  const fs::path p = dir.path / "shape.csv";
  t.write(p);
  std::ifstream in(p, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  CHECK(text == t.to_string());
  CHECK(text == "t,area\n0,1.25e-09\n10,\n");

  const fs::path missing = dir.path / "nope" / "shape.csv";
  CHECK_THROWS_AS(t.write(missing), turgor::IoError);
  CHECK_FALSE(fs::exists(missing.parent_path()));
}

TEST_CASE("csv_records counts data records, not line ends inside quotes") {
  CHECK(turgor::io::csv_records("") == 0);
  CHECK(turgor::io::csv_records("a,b\n") == 0);
  CHECK(turgor::io::csv_records("a,b\n1,2\n3,4\n") == 2);
  CHECK(turgor::io::csv_records("a,b\n1,2\n3,4") == 2);  // no final line end
  CHECK(turgor::io::csv_records("a,b\n1,\"two\nlines\"\n3,4\n") == 2);
}

TEST_CASE("write_unless_shorter never replaces a table by one with fewer rows") {
  ScratchDir dir("csv_shorter");
  const fs::path p = dir.path / "study.csv";
  CsvTable three({"x"});
  for (int i = 0; i < 3; ++i) three.add_row({i});
  CHECK(three.write_unless_shorter(p));  // no file yet
  CsvTable two({"x"});
  for (int i = 0; i < 2; ++i) two.add_row({i});
  CHECK_FALSE(two.write_unless_shorter(p));
  CHECK(turgor::io::csv_file_rows(p) == 3);
  CsvTable other({"x"});
  for (int i = 0; i < 3; ++i) other.add_row({10 + i});
  CHECK(other.write_unless_shorter(p));  // as many rows: the newer table
  std::ifstream in(p, std::ios::binary);
  CHECK(std::string{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()} == other.to_string());
  two.write(p);  // write() is the complete table: always
  CHECK(turgor::io::csv_file_rows(p) == 2);
}
