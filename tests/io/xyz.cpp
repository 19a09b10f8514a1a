// Extended XYZ writer: three position components (z = 0), the Properties line matching the
// columns, one line per atom with as many fields as declared, invalid frames refused.
#include "../support/scratch_dir.hpp"
#include "turgor/io/xyz.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"

using turgor::Vec2;
using turgor::io::XyzFrame;

namespace {

XyzFrame two_atoms() {
  XyzFrame f;
  f.species = {"F", "W"};
  f.positions = {Vec2(1.5, -2.0), Vec2(0.25, 3.0)};
  f.columns = {{"cell_id", std::vector<std::int64_t>{0, 7}}, {"p_kPa", std::vector<double>{200.5, 0.0}}};
  f.info = {{"x_over_x0", "0.6"}, {"units", "um"}};
  return f;
}

}  // namespace

TEST_CASE("a frame declares pos:R:3 and writes z = 0") {
  std::ostringstream out;
  turgor::io::write_xyz_frame(out, two_atoms());
  CHECK(out.str() ==
        "2\n"
        "Properties=species:S:1:pos:R:3:cell_id:I:1:p_kPa:R:1 x_over_x0=0.6 units=um\n"
        "F 1.5 -2 0 0 200.5\n"
        "W 0.25 3 0 7 0\n");
}

TEST_CASE("a series appends frames and writes them to a file at once") {
  const turgor::test::ScratchDir dir("xyz");
  turgor::io::XyzSeries series;
  series.add(two_atoms());
  XyzFrame second = two_atoms();
  second.positions[0] = Vec2(9.0, 9.0);
  series.add(second);
  CHECK(series.frames() == 2);
  const auto path = dir.path / "s.xyz";
  series.write(path);
  std::ifstream in(path, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  CHECK(text == series.to_string());
  CHECK(text.find("F 9 9 0 0 200.5\n") != std::string::npos);
}

TEST_CASE("an invalid frame is refused before anything is written") {
  std::ostringstream out;
  XyzFrame f = two_atoms();
  f.positions.pop_back();
  CHECK_THROWS_AS(turgor::io::write_xyz_frame(out, f), turgor::ParameterError);
  f = two_atoms();
  f.columns[1].values = std::vector<double>{1.0};
  CHECK_THROWS_WITH_AS(turgor::io::write_xyz_frame(out, f), doctest::Contains("p_kPa"), turgor::ParameterError);
  f = two_atoms();
  f.species[0] = "two words";
  CHECK_THROWS_AS(turgor::io::write_xyz_frame(out, f), turgor::Error);
  f = two_atoms();
  f.info.emplace_back("note", "a b");
  CHECK_THROWS_AS(turgor::io::write_xyz_frame(out, f), turgor::Error);
  CHECK(out.str().empty());
}
