// Checkpoints: a cell or tissue saved and loaded continues bit for bit like the original, and a
// wrong, truncated or foreign file is refused with an IoError naming it.
#include <doctest/doctest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../support/scratch_dir.hpp"
#include "turgor/cell/drying.hpp"
#include "turgor/io/checkpoint.hpp"
#include "turgor/materials/apple.hpp"
#include "turgor/tissue/tissue.hpp"

namespace {

struct NoBendingPolicies : turgor::DefaultCellPolicies {
  using vertex_terms = turgor::TermList<>;  // no bending
};

template <class T>
void step(T& object, int n) {
  const double dt = object.time_step_limits().stable();
  for (int i = 0; i < n; ++i) object.step(dt);
}

/// Every particle position and velocity of a cell, bitwise.
bool same_bits(const turgor::Cell& a, const turgor::Cell& b) {
  const auto eq = [](const std::vector<turgor::Vec2>& x, const std::vector<turgor::Vec2>& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(turgor::Vec2)) == 0;
  };
  const auto eqd = [](const std::vector<double>& x, const std::vector<double>& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0;
  };
  return eq(a.fluid().position, b.fluid().position) && eq(a.fluid().velocity, b.fluid().velocity) &&
         eqd(a.fluid().density, b.fluid().density) && eqd(a.fluid().mass, b.fluid().mass) &&
         eq(a.wall().position, b.wall().position) && eq(a.wall().velocity, b.wall().velocity) &&
         a.time() == b.time() && a.steps() == b.steps();
}

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void write_all(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

}  // namespace

TEST_CASE("a dried cell resumed from a checkpoint continues bitwise like the uninterrupted one") {
  turgor::Cell cell(turgor::materials::apple(24));
  step(cell, 200);
  cell.set_fresh_reference();
  turgor::prepare_dried_state(cell, 0.6, turgor::OsmoticDrying{});
  step(cell, 100);
  const turgor::test::ScratchDir dir("checkpoint_cell");
  const auto file = dir.path / "cell.ckpt";
  turgor::io::save_checkpoint(file, cell, {{"note", "mid-relaxation"}});
  turgor::io::CheckpointMetadata meta;
  turgor::Cell resumed = turgor::io::load_checkpoint<turgor::Cell>(file, &meta);
  CHECK(meta.at("note") == "mid-relaxation");
  CHECK(same_bits(cell, resumed));
  step(cell, 150);
  step(resumed, 150);
  CHECK(same_bits(cell, resumed));
  CHECK(resumed.state().x_over_x0 == 0.6);
}

TEST_CASE("a tissue resumed from a checkpoint continues bitwise like the uninterrupted one") {
  const turgor::CellParameters p = turgor::materials::apple(24);
  const turgor::TissueParameters tp{};
  turgor::Tissue t(p, turgor::block_layout(2, 2, turgor::lattice_pitch(p.hexagon_perimeter, tp.pectin_thickness)), tp);
  step(t, 200);
  t.set_fresh_reference();
  t.prepare_dried_state(0.6, turgor::CaseHardeningProfile{}, turgor::OsmoticDrying{});
  step(t, 100);
  const turgor::test::ScratchDir dir("checkpoint_tissue");
  const auto file = dir.path / "tissue.ckpt";
  turgor::io::save_checkpoint(file, t);
  turgor::Tissue resumed = turgor::io::load_checkpoint<turgor::Tissue>(file);
  REQUIRE(resumed.size() == t.size());
  CHECK(resumed.bonds().size() == t.bonds().size());
  CHECK(resumed.boundary_moisture() == t.boundary_moisture());
  step(t, 150);
  step(resumed, 150);
  for (std::size_t c = 0; c < t.size(); ++c) CHECK(same_bits(t.cell(c), resumed.cell(c)));
  CHECK(resumed.steps() == t.steps());
}

TEST_CASE("a missing, truncated, foreign or mismatched checkpoint is refused with an IoError") {
  const turgor::test::ScratchDir dir("checkpoint_errors");
  turgor::Cell cell(turgor::materials::apple(24));
  const auto good = dir.path / "cell.ckpt";
  turgor::io::save_checkpoint(good, cell);
  const std::string bytes = read_all(good);

  CHECK_THROWS_AS((void)turgor::io::load_checkpoint<turgor::Cell>(dir.path / "none.ckpt"), turgor::IoError);
  CHECK_THROWS_WITH_AS((void)turgor::io::load_checkpoint<turgor::Cell>(dir.path / "none.ckpt"),
                       doctest::Contains("none.ckpt"), turgor::IoError);

  for (std::size_t cut : {std::size_t{0}, std::size_t{5}, std::size_t{40}, bytes.size() / 2, bytes.size() - 1}) {
    CAPTURE(cut);
    const auto f = dir.path / "cut.ckpt";
    write_all(f, bytes.substr(0, cut));
    CHECK_THROWS_AS((void)turgor::io::load_checkpoint<turgor::Cell>(f), turgor::IoError);
  }
  {
    const auto f = dir.path / "long.ckpt";
    write_all(f, bytes + "x");
    CHECK_THROWS_WITH_AS((void)turgor::io::load_checkpoint<turgor::Cell>(f), doctest::Contains("unexpected bytes"),
                         turgor::IoError);
  }
  {
    const auto f = dir.path / "text.ckpt";
    write_all(f, "material,condition\napple,uniform\n");
    CHECK_THROWS_WITH_AS((void)turgor::io::load_checkpoint<turgor::Cell>(f), doctest::Contains("bad magic"),
                         turgor::IoError);
  }
  {
    std::string v2 = bytes;
    v2[8] = 2;  // the format version follows the 8-byte magic
    const auto f = dir.path / "v2.ckpt";
    write_all(f, v2);
    CHECK_THROWS_WITH_AS((void)turgor::io::load_checkpoint<turgor::Cell>(f), doctest::Contains("format version 2"),
                         turgor::IoError);
  }
  // A cell file is not a tissue, and a file of other policies is not this type.
  CHECK_THROWS_WITH_AS((void)turgor::io::load_checkpoint<turgor::Tissue>(good), doctest::Contains("expected a tissue"),
                       turgor::IoError);
  using NoBendingCell = turgor::BasicCell<NoBendingPolicies>;
  CHECK_THROWS_WITH_AS((void)turgor::io::load_checkpoint<NoBendingCell>(good), doctest::Contains("policies"),
                       turgor::IoError);
}
