// VTK XML writers: the files are well-formed XML with the structure ParaView expects, and
// the arrays read back to the values written.
#include "../support/scratch_dir.hpp"
#include "turgor/io/vtk.hpp"

#include <doctest/doctest.h>

#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ios>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"

namespace fs = std::filesystem;
using turgor::Vec2;
using turgor::io::PolyData;

using turgor::test::ScratchDir;

namespace {


std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A minimal XML element tree: enough to check that the writer's output is well formed (one
/// root, every tag closed in order, quoted attributes, known entities) and to read it back.
struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;
  std::vector<std::unique_ptr<Element>> children;

  [[nodiscard]] std::vector<const Element*> all(const std::string& child_name) const {
    std::vector<const Element*> out;
    for (const auto& c : children) {
      if (c->name == child_name) out.push_back(c.get());
    }
    return out;
  }
  [[nodiscard]] const Element& one(const std::string& child_name) const {
    const auto v = all(child_name);
    REQUIRE_MESSAGE(v.size() == 1, "expected one <" << child_name << "> in <" << name << ">");
    return *v[0];
  }
  [[nodiscard]] const std::string& attr(const std::string& key) const {
    const auto it = attributes.find(key);
    REQUIRE_MESSAGE(it != attributes.end(), "<" << name << "> lacks attribute " << key);
    return it->second;
  }
};

class XmlParser {
 public:
  explicit XmlParser(std::string s) : s_(std::move(s)) {}

  std::unique_ptr<Element> parse() {
    skip_space();
    if (s_.compare(i_, 5, "<?xml") == 0) {
      const std::size_t end = s_.find("?>", i_);
      REQUIRE(end != std::string::npos);
      i_ = end + 2;
    }
    skip_space();
    auto root = element();
    skip_space();
    REQUIRE_MESSAGE(i_ == s_.size(), "content after the root element");
    return root;
  }

 private:
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  std::string name() {
    const std::size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) ||
                              s_[i_] == '_' || s_[i_] == ':' || s_[i_] == '-' || s_[i_] == '.')) {
      ++i_;
    }
    REQUIRE_MESSAGE(i_ > start, "expected a name at offset " << start);
    return s_.substr(start, i_ - start);
  }
  std::string decode(const std::string& raw) {
    std::string out;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] != '&') {
        REQUIRE(raw[k] != '<');
        out += raw[k];
        continue;
      }
      const std::size_t semi = raw.find(';', k);
      REQUIRE(semi != std::string::npos);
      const std::string ent = raw.substr(k + 1, semi - k - 1);
      if (ent == "amp") out += '&';
      else if (ent == "lt") out += '<';
      else if (ent == "gt") out += '>';
      else if (ent == "quot") out += '"';
      else if (ent == "apos") out += '\'';
      else FAIL("unknown entity &" << ent << ";");
      k = semi;
    }
    return out;
  }
  std::unique_ptr<Element> element() {
    REQUIRE(s_[i_] == '<');
    ++i_;
    auto e = std::make_unique<Element>();
    e->name = name();
    while (true) {
      skip_space();
      REQUIRE(i_ < s_.size());
      if (s_.compare(i_, 2, "/>") == 0) {
        i_ += 2;
        return e;
      }
      if (s_[i_] == '>') {
        ++i_;
        break;
      }
      const std::string key = name();
      REQUIRE(s_[i_] == '=');
      ++i_;
      const char quote = s_[i_];
      REQUIRE((quote == '"' || quote == '\''));
      const std::size_t end = s_.find(quote, i_ + 1);
      REQUIRE(end != std::string::npos);
      REQUIRE_MESSAGE(e->attributes.count(key) == 0, "duplicate attribute " << key);
      e->attributes[key] = decode(s_.substr(i_ + 1, end - i_ - 1));
      i_ = end + 1;
    }
    while (true) {
      const std::size_t lt = s_.find('<', i_);
      REQUIRE(lt != std::string::npos);
      e->text += decode(s_.substr(i_, lt - i_));
      i_ = lt;
      if (s_.compare(i_, 2, "</") == 0) {
        i_ += 2;
        const std::string closing = name();
        REQUIRE_MESSAGE(closing == e->name, "<" << e->name << "> closed by </" << closing << ">");
        skip_space();
        REQUIRE(s_[i_] == '>');
        ++i_;
        return e;
      }
      e->children.push_back(element());
    }
  }

  std::string s_;
  std::size_t i_ = 0;
};

std::unique_ptr<Element> parse_file(const fs::path& p) { return XmlParser(slurp(p)).parse(); }

template <class T>
std::vector<T> numbers(const Element& data_array) {
  std::istringstream in(data_array.text);
  std::vector<T> v;
  T x{};
  while (in >> x) v.push_back(x);
  REQUIRE(in.eof());  // everything was a number
  return v;
}

const Element& named_array(const Element& parent, const std::string& array_name) {
  for (const Element* a : parent.all("DataArray")) {
    if (a->attr("Name") == array_name) return *a;
  }
  FAIL("no DataArray named " << array_name);
  throw;  // unreachable
}

/// Optional second opinion from a real XML parser, when one is installed.
void check_with_python_if_available(const fs::path& p) {
  if (std::system("/usr/bin/python3 -c \"import xml.dom.minidom\" > /dev/null 2>&1") != 0) return;
  const std::string cmd = "/usr/bin/python3 -c \"import sys, xml.dom.minidom as m; "
                          "m.parse(sys.argv[1])\" '" + p.string() + "'";
  CHECK_MESSAGE(std::system(cmd.c_str()) == 0, "python's XML parser rejected " << p);
}

/// Two cells: a closed triangle outline and an open 2-segment line, over 6 points.
PolyData sample() {
  PolyData d;
  d.points = {Vec2(0.0, 0.0),   Vec2(1e-5, 0.0),  Vec2(0.5e-5, 0.8e-5),
              Vec2(2e-5, 1e-5), Vec2(3e-5, 1e-5), Vec2(3e-5, 2e-5)};
  d.point_scalars = {{"pressure [Pa]", {1e5, 1.1e5, 0.1, -3.25, 1.0 / 3.0, 6.02e23}},
                     {"density", {1000, 1001, 999.5, 1000, 1000, 1000.125}}};
  d.point_ints = {{"kind", {0, 0, 0, 1, 1, 1}}, {"cell", {7, 7, 7, -1, -1, 2147483647}}};
  d.polylines = {{0, 1, 2, 0}, {3, 4, 5}};
  d.field_data = {{"time", {12.5}}, {"X/X0 & <more>", {0.8, 0.9}}};
  return d;
}

}  // namespace

TEST_CASE("vtp: structure, counts, cells and arrays read back") {
  ScratchDir dir("vtk");
  const fs::path p = dir.path / "cell_0001.vtp";
  const PolyData d = sample();
  turgor::io::write_vtp(p, d);
  CHECK(dir.entries() == 1);

  const auto root = parse_file(p);
  CHECK(root->name == "VTKFile");
  CHECK(root->attr("type") == "PolyData");
  CHECK(root->attr("version") == "0.1");
  CHECK(root->attr("byte_order") == "LittleEndian");
  const Element& poly = root->one("PolyData");

  const Element& field = poly.one("FieldData");
  const Element& time = named_array(field, "time");
  CHECK(time.attr("type") == "Float64");
  CHECK(time.attr("NumberOfTuples") == "1");
  CHECK(numbers<double>(time) == std::vector<double>{12.5});
  const Element& ratio = named_array(field, "X/X0 & <more>");  // escaped and decoded
  CHECK(ratio.attr("NumberOfTuples") == "2");
  CHECK(numbers<double>(ratio) == std::vector<double>{0.8, 0.9});

  const Element& piece = poly.one("Piece");
  CHECK(piece.attr("NumberOfPoints") == "6");
  CHECK(piece.attr("NumberOfVerts") == "6");
  CHECK(piece.attr("NumberOfLines") == "2");
  CHECK(piece.attr("NumberOfStrips") == "0");
  CHECK(piece.attr("NumberOfPolys") == "0");

  const Element& points = piece.one("Points").one("DataArray");
  CHECK(points.attr("type") == "Float64");
  CHECK(points.attr("NumberOfComponents") == "3");
  const auto xyz = numbers<double>(points);
  REQUIRE(xyz.size() == 18);
  for (std::size_t i = 0; i < 6; ++i) {
    CHECK(xyz[3 * i] == d.points[i].x());
    CHECK(xyz[3 * i + 1] == d.points[i].y());
    CHECK(xyz[3 * i + 2] == 0.0);
  }

  const Element& pd = piece.one("PointData");
  CHECK(pd.attr("Scalars") == "pressure [Pa]");
  for (const auto& [name, values] : d.point_scalars) {
    const Element& a = named_array(pd, name);
    CHECK(a.attr("type") == "Float64");
    CHECK(a.attr("format") == "ascii");
    CHECK(numbers<double>(a) == values);  // exact: shortest round-trip formatting
  }
  for (const auto& [name, values] : d.point_ints) {
    const Element& a = named_array(pd, name);
    CHECK(a.attr("type") == "Int32");
    CHECK(numbers<std::int32_t>(a) == values);
  }

  const Element& verts = piece.one("Verts");
  CHECK(named_array(verts, "connectivity").attr("type") == "Int32");
  CHECK(named_array(verts, "offsets").attr("type") == "Int32");
  CHECK(numbers<std::int32_t>(named_array(verts, "connectivity")) ==
        std::vector<std::int32_t>{0, 1, 2, 3, 4, 5});
  CHECK(numbers<std::int32_t>(named_array(verts, "offsets")) ==
        std::vector<std::int32_t>{1, 2, 3, 4, 5, 6});

  const Element& lines = piece.one("Lines");
  CHECK(numbers<std::int32_t>(named_array(lines, "connectivity")) ==
        std::vector<std::int32_t>{0, 1, 2, 0, 3, 4, 5});
  CHECK(numbers<std::int32_t>(named_array(lines, "offsets")) ==
        std::vector<std::int32_t>{4, 7});
  CHECK(piece.all("Polys").empty());

  check_with_python_if_available(p);
}

TEST_CASE("vtp: without vertex cells, polylines or arrays") {
  ScratchDir dir("vtk");
  PolyData d;
  d.points = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1)};
  d.polylines = {{0, 1, 2, 0}};
  d.vertices = false;
  const fs::path p = dir.path / "outline.vtp";
  turgor::io::write_vtp(p, d);
  const auto root = parse_file(p);
  const Element& piece = root->one("PolyData").one("Piece");
  CHECK(piece.attr("NumberOfVerts") == "0");
  CHECK(piece.all("Verts").empty());
  CHECK(piece.all("PointData").empty());
  CHECK(root->one("PolyData").all("FieldData").empty());
  CHECK(numbers<std::int32_t>(named_array(piece.one("Lines"), "offsets")) ==
        std::vector<std::int32_t>{4});

  PolyData cloud;
  cloud.points = {Vec2(0.25, -0.5)};
  turgor::io::write_vtp(p, cloud);  // overwrites
  const auto root2 = parse_file(p);
  const Element& piece2 = root2->one("PolyData").one("Piece");
  CHECK(piece2.attr("NumberOfLines") == "0");
  CHECK(piece2.all("Lines").empty());
  CHECK(numbers<double>(piece2.one("Points").one("DataArray")) ==
        std::vector<double>{0.25, -0.5, 0.0});
  check_with_python_if_available(p);
}

TEST_CASE("vtp: invalid data throws ParameterError naming the array, writes nothing") {
  ScratchDir dir("vtk");
  const fs::path p = dir.path / "bad.vtp";
  const auto parameter_of = [&p](const PolyData& d) -> std::string {
    try {
      turgor::io::write_vtp(p, d);
    } catch (const turgor::ParameterError& e) {
      return e.parameter();
    }
    return "no throw";
  };
  {
    PolyData d = sample();
    d.point_scalars[1].second.pop_back();
    CHECK(parameter_of(d).find("'density'") != std::string::npos);
  }
  {
    PolyData d = sample();
    d.point_ints[0].second.push_back(3);
    CHECK(parameter_of(d).find("'kind'") != std::string::npos);
  }
  {
    PolyData d = sample();
    d.polylines[1].push_back(6);
    CHECK(parameter_of(d) == "polyline point index");
  }
  {
    PolyData d = sample();
    d.polylines.push_back({2});
    CHECK(parameter_of(d) == "polyline length");
  }
  {
    PolyData d = sample();
    d.point_scalars[0].second[2] = std::numeric_limits<double>::quiet_NaN();
    CHECK(parameter_of(d).find("'pressure [Pa]'") != std::string::npos);
  }
  {
    PolyData d = sample();
    d.point_ints.emplace_back("density", std::vector<std::int32_t>(6, 0));
    CHECK(parameter_of(d).find("'density'") != std::string::npos);  // duplicate name
  }
  {
    PolyData d = sample();
    d.field_data.emplace_back("empty", std::vector<double>{});
    CHECK(parameter_of(d).find("'empty'") != std::string::npos);
  }
  CHECK(dir.entries() == 0);

  // The previous good file survives a rejected rewrite.
  turgor::io::write_vtp(p, sample());
  const std::string good = slurp(p);
  PolyData bad = sample();
  bad.point_scalars[0].second.clear();
  CHECK_THROWS_AS(turgor::io::write_vtp(p, bad), turgor::ParameterError);
  CHECK(slurp(p) == good);
  CHECK(dir.entries() == 1);

  CHECK_THROWS_AS(turgor::io::write_vtp(dir.path / "missing" / "x.vtp", sample()),
                  turgor::IoError);
  CHECK(dir.entries() == 1);
}

TEST_CASE("pvd collection is well formed") {
  ScratchDir dir("vtk");
  const fs::path p = dir.path / "series.pvd";
  const std::vector<std::pair<double, std::string>> steps = {
      {0.0, "cell_0000.vtp"}, {0.5, "cell_0001.vtp"}, {1e3, "sub/cell \"2\" & more.vtp"}};
  turgor::io::write_pvd(p, steps);
  const auto root = parse_file(p);
  CHECK(root->name == "VTKFile");
  CHECK(root->attr("type") == "Collection");
  CHECK(root->attr("version") == "0.1");
  CHECK(root->attr("byte_order") == "LittleEndian");
  const auto sets = root->one("Collection").all("DataSet");
  REQUIRE(sets.size() == steps.size());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    CHECK(std::stod(sets[i]->attr("timestep")) == steps[i].first);
    CHECK(sets[i]->attr("file") == steps[i].second);
    CHECK(sets[i]->attr("part") == "0");
    CHECK(sets[i]->children.empty());
  }
  check_with_python_if_available(p);

  turgor::io::write_pvd(p, {});
  CHECK(parse_file(p)->one("Collection").children.empty());

  CHECK_THROWS_AS(turgor::io::write_pvd(p, {{std::numeric_limits<double>::infinity(), "a.vtp"}}),
                  turgor::ParameterError);
  CHECK_THROWS_AS(turgor::io::write_pvd(p, {{1.0, ""}}), turgor::ParameterError);
  CHECK(dir.entries() == 1);
}

#include "turgor/cell/cell.hpp"
#include "turgor/materials/apple.hpp"
#include "turgor/tissue/tissue.hpp"

TEST_CASE("cell_poly_data and tissue_poly_data: one mapping of particles to points and arrays") {
  const turgor::Cell cell(turgor::materials::apple(24));
  const std::size_t nf = cell.fluid().size(), nw = cell.wall().size();
  const PolyData d = turgor::io::cell_poly_data(cell, 0.6, true);
  REQUIRE(d.points.size() == nf + 2 * nw);
  REQUIRE(d.polylines.size() == 1);
  CHECK(d.polylines[0].size() == nw + 1);
  CHECK(d.polylines[0].front() == static_cast<std::int32_t>(nf));
  CHECK(d.polylines[0].back() == d.polylines[0].front());
  REQUIRE(d.point_ints.size() == 1);
  const auto& kind = d.point_ints[0].second;
  CHECK(kind[0] == 0);
  CHECK(kind[nf] == 1);
  CHECK(kind[nf + nw] == 2);
  CHECK(d.points[nf + nw] == cell.wall().virtual_position[0]);
  for (const auto& [name, v] : d.point_scalars) CHECK_MESSAGE(v.size() == d.points.size(), name);
  CHECK(d.point_scalars[0].first == "pressure_Pa");
  CHECK(d.point_scalars[0].second[0] == cell.fluid().pressure[0]);
  CHECK(d.field_data.at(0).second.at(0) == 0.6);

  const turgor::CellParameters p = turgor::materials::apple(24);
  const turgor::TissueParameters tp{};
  const turgor::Tissue t(p, turgor::block_layout(1, 2, turgor::lattice_pitch(p.hexagon_perimeter, tp.pectin_thickness)), tp);
  const PolyData td = turgor::io::tissue_poly_data(t, {1.0, 0.5}, 0.5);
  const std::size_t n0 = t.cell(0).fluid().size() + t.cell(0).wall().size();
  CHECK(td.points.size() == n0 + t.cell(1).fluid().size() + t.cell(1).wall().size());
  CHECK(td.polylines.size() == 2);
  for (const auto& [name, v] : td.point_ints) CHECK_MESSAGE(v.size() == td.points.size(), name);
  for (const auto& [name, v] : td.point_scalars) CHECK_MESSAGE(v.size() == td.points.size(), name);
  CHECK(td.point_ints[1].first == "cell_id");
  CHECK(td.point_ints[1].second[n0 - 1] == 0);
  CHECK(td.point_ints[1].second[n0] == 1);
  CHECK(td.point_scalars.back().second[n0] == 0.5);
  CHECK_THROWS_AS((void)turgor::io::tissue_poly_data(t, {1.0}, 1.0), turgor::ParameterError);
}
