// Checkpoints: a cell or tissue saved and loaded continues bit for bit like the original, and a
// wrong, truncated or foreign file is refused with an IoError naming it.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <tuple>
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
    std::string v3 = bytes;
    v3[8] = 3;  // the format version follows the 8-byte magic
    const auto f = dir.path / "v3.ckpt";
    write_all(f, v3);
    CHECK_THROWS_WITH_AS((void)turgor::io::load_checkpoint<turgor::Cell>(f), doctest::Contains("format version 3"),
                         turgor::IoError);
  }
  // A cell file is not a tissue, and a file of other policies is not this type.
  CHECK_THROWS_WITH_AS((void)turgor::io::load_checkpoint<turgor::Tissue>(good), doctest::Contains("expected a tissue"),
                       turgor::IoError);
  using NoBendingCell = turgor::BasicCell<NoBendingPolicies>;
  CHECK_THROWS_WITH_AS((void)turgor::io::load_checkpoint<NoBendingCell>(good), doctest::Contains("policies"),
                       turgor::IoError);
}

namespace {

/// The message of the IoError that loading `file` as a Cell throws ("" if it loads).
std::string refusal(const std::filesystem::path& file) {
  try {
    (void)turgor::io::load_checkpoint<turgor::Cell>(file);
  } catch (const turgor::IoError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST_CASE("a checkpoint with flipped bytes is refused by name: the checksum covers the payload") {
  const turgor::test::ScratchDir dir("checkpoint_corrupt");
  turgor::Cell cell(turgor::materials::apple(24));
  step(cell, 50);
  const auto good = dir.path / "apple_fresh.ckpt";
  turgor::io::save_checkpoint(good, cell);
  const std::string bytes = read_all(good);
  // 16 bytes in the middle (particle data, as in the report), one byte near the end,
  // and one bit of the metadata: each is refused, none is read as a state.
  for (const auto& [at, n, mask] : {std::tuple{bytes.size() / 2, std::size_t{16}, 0xFF},
                                    std::tuple{bytes.size() - 3, std::size_t{1}, 0x01},
                                    std::tuple{std::size_t{60}, std::size_t{1}, 0x10}}) {
    CAPTURE(at);
    std::string bad = bytes;
    for (std::size_t i = 0; i < n; ++i) bad[at + i] = static_cast<char>(bad[at + i] ^ mask);
    const auto f = dir.path / "apple_case_hardened_0.30.ckpt";
    write_all(f, bad);
    const std::string msg = refusal(f);
    CHECK(msg.find("apple_case_hardened_0.30.ckpt") != std::string::npos);
    CHECK(msg.find("corrupt") != std::string::npos);
    CHECK(msg.find("checksum") != std::string::npos);
  }
}

TEST_CASE("a truncated checkpoint is refused by name, at every length") {
  const turgor::test::ScratchDir dir("checkpoint_truncated");
  turgor::Cell cell(turgor::materials::apple(24));
  const auto good = dir.path / "cell.ckpt";
  turgor::io::save_checkpoint(good, cell);
  const std::string bytes = read_all(good);
  for (std::size_t cut : {std::size_t{0}, std::size_t{7}, std::size_t{12}, std::size_t{30}, std::size_t{50},
                          bytes.size() / 3, bytes.size() / 2, bytes.size() - 1}) {
    CAPTURE(cut);
    const auto f = dir.path / "apple_uniform_0.60.ckpt";
    write_all(f, bytes.substr(0, cut));
    const std::string msg = refusal(f);
    CHECK(msg.find("apple_uniform_0.60.ckpt") != std::string::npos);
    CHECK(msg.find("truncated") != std::string::npos);
  }
}

TEST_CASE("a checkpoint of another turgor version, or of format 1, is refused naming both versions") {
  const turgor::test::ScratchDir dir("checkpoint_version");
  turgor::Cell cell(turgor::materials::apple(24));
  const auto good = dir.path / "cell.ckpt";
  turgor::io::save_checkpoint(good, cell);
  const std::string bytes = read_all(good);
  const std::string ours(turgor::io::checkpoint_turgor_version);
  {
    std::string other = bytes;
    const std::size_t at = other.find(ours);
    REQUIRE(at == 8 + 4 + 4 + 8);  // magic, format, byte order, length
    other.replace(at, ours.size(), std::string(ours.size(), '9'));  // same length: "99999"
    const auto f = dir.path / "other.ckpt";
    write_all(f, other);
    const std::string msg = refusal(f);
    CHECK(msg.find("other.ckpt") != std::string::npos);
    CHECK(msg.find("turgor " + std::string(ours.size(), '9')) != std::string::npos);
    CHECK(msg.find("turgor " + ours) != std::string::npos);
  }
  {
    std::string v1 = bytes;
    v1[8] = 1;  // a file of turgor 0.1: format 1, no version, no checksum
    const auto f = dir.path / "old.ckpt";
    write_all(f, v1);
    const std::string msg = refusal(f);
    CHECK(msg.find("old.ckpt") != std::string::npos);
    CHECK(msg.find("turgor 0.1") != std::string::npos);
    CHECK(msg.find("turgor " + ours) != std::string::npos);
  }
}

TEST_CASE("the checksum is FNV-1a 64") {
  // The published test vectors of FNV-1a 64.
  CHECK(turgor::io::detail::fnv1a64("") == 0xcbf29ce484222325ull);
  CHECK(turgor::io::detail::fnv1a64("a") == 0xaf63dc4c8601ec8cull);
  CHECK(turgor::io::detail::fnv1a64("foobar") == 0x85944171f73967e8ull);
}

namespace {

/// `bytes` (a tissue checkpoint) with the first bond's stored rest length multiplied by
/// `factor` and the checksum rewritten, so only the bond comparison can refuse it.
std::string with_first_rest_length_scaled(std::string bytes, double rest, double factor) {
  const std::size_t field = bytes.find("bonds.rest_length");
  REQUIRE(field != std::string::npos);
  char pattern[sizeof(double)];
  std::memcpy(pattern, &rest, sizeof rest);
  const std::size_t at = bytes.find(std::string(pattern, sizeof pattern), field);
  REQUIRE(at != std::string::npos);
  const double scaled = rest * factor;
  std::memcpy(bytes.data() + at, &scaled, sizeof scaled);
  // Header: magic, format, byte order, version length and text, payload size, checksum.
  const std::size_t version = 8 + 4 + 4 + 8;
  const std::size_t checksum_at = version + turgor::io::checkpoint_turgor_version.size() + 8;
  const std::size_t payload_at = checksum_at + 8;
  const std::uint64_t sum = turgor::io::detail::fnv1a64(std::string_view(bytes).substr(payload_at));
  std::memcpy(bytes.data() + checksum_at, &sum, sizeof sum);
  return bytes;
}

}  // namespace

TEST_CASE("a tissue checkpoint's bond rest lengths may differ from its layout's by rounding, not more") {
  // Another build (-march=native, another compiler) computes the layout's rest lengths a few
  // ulp apart; its files must load and keep their own lengths. A length off by 1e-6 is another
  // layout and is refused, naming the bond.
  const turgor::CellParameters p = turgor::materials::apple(24);
  const turgor::TissueParameters tp{};
  const turgor::Tissue t(p, turgor::block_layout(2, 2, turgor::lattice_pitch(p.hexagon_perimeter, tp.pectin_thickness)),
                         tp);
  const turgor::test::ScratchDir dir("checkpoint_bonds");
  const auto file = dir.path / "tissue.ckpt";
  turgor::io::save_checkpoint(file, t);
  const std::string bytes = read_all(file);
  const double rest = t.bonds().front().rest_length;

  write_all(file, with_first_rest_length_scaled(bytes, rest, 1.0 + 4e-16));
  const turgor::Tissue close = turgor::io::load_checkpoint<turgor::Tissue>(file);
  CHECK(close.bonds().front().rest_length == rest * (1.0 + 4e-16));
  CHECK(close.bonds().front().rest_length != rest);

  write_all(file, with_first_rest_length_scaled(bytes, rest, 1.0 + 1e-6));
  try {
    (void)turgor::io::load_checkpoint<turgor::Tissue>(file);
    FAIL("a rest length 1e-6 off was accepted");
  } catch (const turgor::IoError& e) {
    const std::string msg = e.what();
    CHECK(msg.find("tissue.ckpt") != std::string::npos);
    CHECK(msg.find("pectin bond 0's rest length") != std::string::npos);
  }
}
