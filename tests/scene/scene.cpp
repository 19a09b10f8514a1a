// Scene files: round trip, unit conversion, presets, merging and every error class.
#include "../support/approx.hpp"
#include "../support/scratch_dir.hpp"
#include "turgor/scene/scene.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "turgor/materials/materials.hpp"

namespace sc = turgor::scene;
using turgor::SceneError;

namespace {

/// The message of the SceneError that parsing `text` as `name` throws (fails the test if none).
std::string error_of(std::string_view text, std::string_view name = "test.toml") {
  try {
    (void)sc::parse_scene(text, name);
  } catch (const SceneError& e) {
    return e.what();
  }
  FAIL("no SceneError for: " << text);
  return {};
}

bool contains(const std::string& s, std::string_view part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("the scene's values without comments parse back to the same scene and carry every value line") {
  sc::Scene s;
  s.relaxation.fluid_inertia = 3.0;
  s.cell.wall_particles = 48;
  const std::string values = sc::to_toml(s, sc::Comments::no);
  CHECK_FALSE(contains(values, "#"));
  CHECK(sc::parse_scene(values, "values.toml") == s);
  // The same `key = value` lines, in the same order, as the commented text.
  std::string stripped;
  std::istringstream lines(sc::to_toml(s));
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty() && line.front() == '#') continue;
    const auto note = line.find("  # ");
    if (note != std::string::npos) {
      line.erase(note);
      line.erase(line.find_last_not_of(' ') + 1);
    }
    stripped += line + '\n';
  }
  while (!stripped.empty() && stripped.front() == '\n') stripped.erase(0, 1);
  std::string values_trimmed = values;
  while (!values_trimmed.empty() && values_trimmed.front() == '\n') values_trimmed.erase(0, 1);
  CHECK(values_trimmed == stripped);
  sc::Scene other = s;
  other.relaxation.fluid_inertia = 2.0;
  CHECK(sc::to_toml(other, sc::Comments::no) != values);
}

TEST_CASE("the default scene prints, parses back identically and prints identically") {
  const sc::Scene s;
  const std::string text = sc::to_toml(s);
  const sc::Scene again = sc::parse_scene(text, "defaults.toml");
  CHECK(again == s);
  CHECK(sc::to_toml(again) == text);
  // Every key of the printed scene is commented (unit, meaning, range).
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (line.find(" = ") != std::string::npos && line.front() != '#') CHECK(contains(line, "  # "));
}

TEST_CASE("the default scene is the apple preset, bit for bit in SI") {
  const turgor::materials::Material m = sc::to_material(sc::Scene{});
  const turgor::materials::Material a = turgor::materials::apple_material(96);
  CHECK(m.name == "apple");
  CHECK(m.cell.wall_particles == 96);
  CHECK(m.cell.hexagon_perimeter == a.cell.hexagon_perimeter);
  CHECK(m.cell.height == a.cell.height);
  CHECK(m.cell.shear_modulus == a.cell.shear_modulus);
  CHECK(m.cell.contraction_rigidity == a.cell.contraction_rigidity);
  CHECK(m.cell.turgor == a.cell.turgor);
  CHECK(m.cell.osmotic_potential == a.cell.osmotic_potential);
  CHECK(m.cell.permeability == a.cell.permeability);
  CHECK(m.cell.osmosis_per_particle == a.cell.osmosis_per_particle);
  CHECK(m.tissue.pectin_thickness == a.tissue.pectin_thickness);
  CHECK(m.tissue.pectin_stiffness_ratio == a.tissue.pectin_stiffness_ratio);
  CHECK(m.fresh_moisture_dry_basis == a.fresh_moisture_dry_basis);
  // ... and so is a printed default scene read back.
  const turgor::materials::Material r =
      sc::to_material(sc::parse_scene(sc::to_toml(sc::Scene{}), "printed.toml"));
  CHECK(r.cell.hexagon_perimeter == a.cell.hexagon_perimeter);
  CHECK(r.cell.shear_modulus == a.cell.shear_modulus);
  CHECK(r.cell.height == a.cell.height);
}

TEST_CASE("keys in practical units convert to SI") {
  const sc::Scene s = sc::parse_scene(R"(
[cell]
hexagon_perimeter_um = 500
height_um = 100.0
wall_thickness_um = 1.5
shear_modulus_mpa = 30
compression_modulus_mpa = 2.5
turgor_kpa = 150
osmotic_potential_kpa = -120.5
viscosity_pa_s = 0.1
permeability_m_per_pa_s = 2e-6
contraction_rigidity_n = 0.2
wall_density_kg_per_m3 = 1200
fluid_density_kg_per_m3 = 1050
fresh_moisture_kg_per_kg = 6
[tissue]
pectin_thickness_um = 1.25
pectin_stiffness_ratio = 0.2
)",
                                      "units.toml");
  const turgor::materials::Material m = sc::to_material(s);
  // Hand-computed: um -> 1e-6 m, MPa -> 1e6 Pa, kPa -> 1e3 Pa.
  CHECK(m.cell.hexagon_perimeter == turgor::test::approx(500e-6).epsilon(1e-15));
  CHECK(m.cell.height == turgor::test::approx(100e-6).epsilon(1e-15));
  CHECK(m.cell.wall_thickness == turgor::test::approx(1.5e-6).epsilon(1e-15));
  CHECK(m.cell.shear_modulus == 30e6);
  CHECK(m.cell.compression_modulus == 2.5e6);
  CHECK(m.cell.turgor == 150e3);
  CHECK(m.cell.osmotic_potential == -120.5e3);
  CHECK(m.cell.viscosity == 0.1);
  CHECK(m.cell.permeability == 2e-6);
  CHECK(m.cell.contraction_rigidity == 0.2);
  CHECK(m.cell.wall_density == 1200.0);
  CHECK(m.cell.fluid_density == 1050.0);
  CHECK(m.fresh_moisture_dry_basis == 6.0);
  CHECK(m.tissue.pectin_thickness == turgor::test::approx(1.25e-6).epsilon(1e-15));
  CHECK(m.tissue.pectin_stiffness_ratio == 0.2);
  // Values not given stay the apple preset's.
  CHECK(m.cell.beta == turgor::materials::apple(96).beta);
  CHECK(m.cell.contraction_ratio == turgor::materials::apple(96).contraction_ratio);
}

TEST_CASE("a scene with overrides round-trips") {
  const sc::Scene s = sc::parse_scene(R"(
material = "carrot"
method = "fixed_mass"
resolution = "coarse"
states = [1, 0.7, 0.35]
[output]
directory = "out \"dir\"\\x"
figures = false
[relaxation]
max_steps = 1234
kinetic_damping = 50
area_drift_tolerance = 3e-5
fluid_damping = 5
permeability_factor = 0
fresh_fire_steps = 12345
fire_power_at_rest = true
fluid_inertia = 3
integrator = "predictor_leapfrog"
[cell]
osmosis_per_particle = false
contraction_ratio = 0.123456789012345
turgor_kpa = 0.1
[layout]
kind = "positions"
positions = [[0, 0], [0, 1], [1, 0], [-1, 0]]
[case_hardening]
fractions = [1.0, 0.5, 0.0]
)",
                                      "overrides.toml");
  CHECK(s.material == "carrot");
  CHECK(s.method == sc::Method::fixed_mass);
  CHECK(s.cell.wall_particles == 48);
  CHECK(s.states == std::vector<double>{1.0, 0.7, 0.35});
  CHECK(s.output.directory == "out \"dir\"\\x");
  CHECK_FALSE(s.output.figures);
  CHECK(s.relaxation.max_steps == 1234);
  CHECK(s.relaxation.kinetic_damping == 50);
  CHECK(s.relaxation.area_drift_tolerance == 3e-5);
  CHECK(s.relaxation.fluid_damping == 5.0);
  CHECK(sc::relaxation_settings(s).fire.fluid_damping == 5.0);
  CHECK(s.relaxation.permeability_factor == 0.0);
  CHECK(sc::relaxation_settings(s).fire.permeability_factor == 0.0);
  CHECK(s.relaxation.fresh_fire_steps == 12345);
  CHECK(sc::relaxation_settings(s).fire.steps_before_fallback == 0);  // dried states: FIRE alone
  CHECK(turgor::fresh_inflation_settings(sc::relaxation_settings(s)).fire.steps_before_fallback == 12345);
  CHECK(s.relaxation.fire_power_at_rest);
  CHECK(sc::relaxation_settings(s).fire.power_at_rest);
  CHECK_FALSE(turgor::fresh_inflation_settings(sc::relaxation_settings(s)).fire.power_at_rest);
  CHECK_FALSE(sc::relaxation_settings(sc::Scene{}).fire.power_at_rest);  // off by default
  CHECK(s.relaxation.fluid_inertia == 3.0);
  CHECK(sc::relaxation_settings(s).fire.fluid_inertia == 3.0);
  CHECK(turgor::fresh_inflation_settings(sc::relaxation_settings(s)).fire.fluid_inertia == 1.0);
  CHECK(sc::relaxation_settings(sc::Scene{}).fire.fluid_inertia == 1.0);  // off by default
  CHECK(s.relaxation.integrator == turgor::TimeIntegrator::predictor_leapfrog);
  CHECK(sc::relaxation_settings(s).integrator == turgor::TimeIntegrator::predictor_leapfrog);
  // The programs' default (quasi_static_settings()): FIRE on the predictor leapfrog with the
  // viscosity x 0.1 in dried states, the leapfrog and the model's viscosity in the fresh inflation.
  CHECK(sc::relaxation_settings(sc::Scene{}).integrator == turgor::TimeIntegrator::predictor_leapfrog);
  CHECK(sc::relaxation_settings(sc::Scene{}).fire.fluid_damping == 0.1);
  CHECK(turgor::resolved_integrator(turgor::fresh_inflation_settings(sc::relaxation_settings(sc::Scene{}))) ==
        turgor::TimeIntegrator::leapfrog);
  CHECK(turgor::fresh_inflation_settings(sc::relaxation_settings(sc::Scene{})).fire.fluid_damping == 1.0);
  CHECK_FALSE(s.cell.osmosis_per_particle);
  CHECK(s.cell.contraction_ratio == 0.123456789012345);
  CHECK(s.layout.kind == sc::LayoutKind::positions);
  REQUIRE(s.layout.positions.size() == 4);
  CHECK(s.layout.positions[3] == turgor::LatticePosition{-1, 0});
  CHECK(s.case_hardening == std::vector<double>{1.0, 0.5, 0.0});
  // Carrot's preset where the file says nothing.
  const turgor::materials::Material m = sc::to_material(s);
  const turgor::materials::Material c = turgor::materials::carrot_material(48);
  CHECK(m.cell.shear_modulus == c.cell.shear_modulus);
  CHECK(m.cell.wall_thickness == c.cell.wall_thickness);
  CHECK(m.tissue.pectin_thickness == c.tissue.pectin_thickness);
  CHECK(m.cell.turgor == 100.0);
  CHECK(sc::tissue_layout(s, m).cell_count() == 4);

  const std::string text = sc::to_toml(s);
  const sc::Scene again = sc::parse_scene(text, "printed.toml");
  CHECK(again == s);
  CHECK(sc::to_toml(again) == text);
}

TEST_CASE("the file applies on top of the program's defaults") {
  sc::Scene defaults;
  defaults.method = sc::Method::fixed_mass;
  defaults.output.directory = "program_out";
  defaults.cell.contraction_ratio = 0.4;
  CHECK(sc::parse_scene("", "empty.toml", defaults) == defaults);
  const sc::Scene s = sc::parse_scene("[cell]\nturgor_kpa = 100\n", "one.toml", defaults);
  CHECK(s.method == sc::Method::fixed_mass);
  CHECK(s.output.directory == "program_out");
  CHECK(s.cell.contraction_ratio == 0.4);
  CHECK(s.cell.turgor == 100e3);  // the Scene holds SI
  // Naming a material restarts [cell] and [tissue] from its preset.
  const sc::Scene g = sc::parse_scene("material = \"grape\"\n", "grape.toml", defaults);
  CHECK(sc::to_material(g).cell.turgor == turgor::materials::grape_material().cell.turgor);
  CHECK(g.cell.contraction_ratio == turgor::materials::grape_material().cell.contraction_ratio);
}

TEST_CASE("block layouts and resolutions") {
  const sc::Scene s =
      sc::parse_scene("resolution = \"fine\"\n[layout]\nkind = \"block\"\nrows = 2\ncolumns = 3\n", "b.toml");
  CHECK(s.cell.wall_particles == 192);
  CHECK(sc::resolution_of(s) == sc::Resolution::fine);
  CHECK(sc::tissue_layout(s, sc::to_material(s)).cell_count() == 6);
  CHECK(sc::tissue_layout(sc::Scene{}, sc::to_material(sc::Scene{})).cell_count() == 23);
}

TEST_CASE("unknown keys are refused with file, line and key") {
  const std::string top = error_of("material = \"apple\"\nmaterail = \"apple\"\n", "typo.toml");
  CHECK(contains(top, "typo.toml:2:"));
  CHECK(contains(top, "'materail'"));
  CHECK(contains(top, "unknown key"));
  CHECK(contains(top, "valid keys: material"));
  const std::string cell = error_of("[cell]\nturgor_kpa = 200\nturgr_kpa = 200\n", "cell.toml");
  CHECK(contains(cell, "cell.toml:3:"));
  CHECK(contains(cell, "'cell.turgr_kpa'"));
  CHECK(contains(cell, "turgor_kpa"));
  const std::string unit = error_of("[cell]\nturgor = 200000\n");  // SI name without its unit
  CHECK(contains(unit, "'cell.turgor'"));
  CHECK(contains(error_of("[tissue]\npectin_thickness = 2e-6\n"), "'tissue.pectin_thickness'"));
  CHECK(contains(error_of("[layout]\nshape = \"paper\"\n"), "'layout.shape'"));
  CHECK(contains(error_of("[cells]\n"), "'cells'"));
  CHECK(contains(error_of("[output]\ndir = \"x\"\n"), "'output.dir'"));
  const std::string integrator = error_of("[relaxation]\nintegrator = \"euler\"\n");
  CHECK(contains(integrator, "'relaxation.integrator'"));
  CHECK(contains(integrator, "\"euler\""));
  CHECK(contains(integrator, "automatic, leapfrog, predictor_leapfrog"));
}

TEST_CASE("wrong types are refused with the value and the expected type") {
  const std::string s = error_of("\n[cell]\nturgor_kpa = \"high\"\n", "type.toml");
  CHECK(contains(s, "type.toml:3:"));
  CHECK(contains(s, "'cell.turgor_kpa'"));
  CHECK(contains(s, "\"high\""));
  CHECK(contains(s, "a number"));
  // A float where an integer is expected is refused; an integer for a float is accepted.
  const std::string f = error_of("[cell]\nwall_particles = 96.0\n");
  CHECK(contains(f, "'cell.wall_particles'"));
  CHECK(contains(f, "an integer"));
  CHECK(contains(f, "96.0"));
  CHECK(sc::parse_scene("[cell]\nturgor_kpa = 200\n", "int.toml").cell.turgor == 200e3);
  CHECK(contains(error_of("method = 1\n"), "'method'"));
  CHECK(contains(error_of("states = 0.5\n"), "an array"));
  CHECK(contains(error_of("states = [1.0, \"x\"]\n"), "'states[1]'"));
  CHECK(contains(error_of("cell = 3\n"), "a table"));
  CHECK(contains(error_of("[cell]\nosmosis_per_particle = 1\n"), "a boolean"));
  CHECK(contains(error_of("[layout]\npositions = [[0, 0, 1]]\n"), "[row, column]"));
  CHECK(contains(error_of("[cell]\nturgor_kpa = 9007199254740993\n"), "exactly representable"));
}

TEST_CASE("values out of range are refused with file, line, key, value and range") {
  const std::string t = error_of("# turgor\n[cell]\nturgor_kpa = -5\n", "range.toml");
  CHECK(contains(t, "range.toml:3:"));
  CHECK(contains(t, "'cell.turgor_kpa'"));
  CHECK(contains(t, "-5.0"));
  CHECK(contains(t, "(0, inf)"));
  const std::string b = error_of("[cell]\nbeta = 1.5\n");
  CHECK(contains(b, "'cell.beta'"));
  CHECK(contains(b, "1.5"));
  CHECK(contains(b, "[0, 1]"));
  const std::string n = error_of("[cell]\nwall_particles = 4\n");
  CHECK(contains(n, "[12, 100000]"));
  CHECK(contains(n, "value 4"));
  CHECK(contains(error_of("[cell]\nosmotic_potential_kpa = 10\n"), "(-inf, 0]"));
  CHECK(contains(error_of("[cell]\nheight_um = nan\n"), "'cell.height_um'"));
  CHECK(contains(error_of("[cell]\nshear_modulus_mpa = inf\n"), "'cell.shear_modulus_mpa'"));
  CHECK(contains(error_of("[tissue]\npectin_stiffness_ratio = -1\n"), "'tissue.pectin_stiffness_ratio'"));
  const std::string st = error_of("\nstates = [1.0, 1.5]\n", "states.toml");
  CHECK(contains(st, "states.toml:2:"));
  CHECK(contains(st, "'states[1]'"));
  CHECK(contains(st, "1.5"));
  CHECK(contains(st, "(0, 1]"));
  CHECK(contains(error_of("states = []\n"), "at least one"));
  const std::string fr = error_of("[case_hardening]\nfractions = [1.0, 2.0]\n");
  CHECK(contains(fr, "'case_hardening.fractions'"));
  CHECK(contains(fr, "[0, 1]"));
  CHECK(contains(error_of("[relaxation]\nmax_steps = 0\n"), "[1, 100000000]"));
  CHECK(contains(error_of("[relaxation]\narea_drift_tolerance = 0\n"), "(0, inf)"));
  const std::string fd = error_of("[relaxation]\nfluid_damping = 0.005\n");
  CHECK(contains(fd, "'relaxation.fluid_damping'"));
  CHECK(contains(fd, "[0.01, 1000]"));
  for (const char* bad : {"0.5", "20"}) {
    const std::string fi = error_of(std::string("[relaxation]\nfluid_inertia = ") + bad + "\n");
    CHECK(contains(fi, "'relaxation.fluid_inertia'"));
    CHECK(contains(fi, "[1, 10]"));
  }
  for (const char* bad : {"-1", "1.5", "200000000"}) {
    const std::string fs = error_of(std::string("[relaxation]\nfresh_fire_steps = ") + bad + "\n");
    CHECK(contains(fs, "'relaxation.fresh_fire_steps'"));
  }
  for (const char* bad : {"0.5", "2000", "-1"}) {
    const std::string pf = error_of(std::string("[relaxation]\npermeability_factor = ") + bad + "\n");
    CHECK(contains(pf, "'relaxation.permeability_factor'"));
    CHECK(contains(pf, "1000"));
    CHECK(contains(pf, "0 (automatic)"));  // the same rule for 0.5 and for 2000
  }
  CHECK(contains(error_of("material = \"banana\"\n"), "apple, potato, carrot, grape"));
  CHECK(contains(error_of("method = \"dry\"\n"), "osmotic, fixed_mass"));
  CHECK(contains(error_of("resolution = \"ultra\"\n"), "coarse"));
  CHECK(contains(error_of("resolution = \"fine\"\n[cell]\nwall_particles = 48\n"), "contradicts"));
  CHECK(contains(error_of("[layout]\nkind = \"block\"\nrows = 0\n"), "'layout.rows'"));
  const std::string lay =
      error_of("[layout]\nkind = \"positions\"\npositions = [[0, 0], [4, 4]]\n", "lay.toml");
  CHECK(contains(lay, "lay.toml:3:"));
  CHECK(contains(lay, "edge-connected"));
  CHECK(contains(error_of("[layout]\nkind = \"positions\"\n"), "'layout'"));  // no positions
}

TEST_CASE("SceneError carries file, line and key") {
  try {
    (void)sc::parse_scene("\n\n[cell]\nturgor_kpa = -1\n", "fields.toml");
    FAIL("no error");
  } catch (const SceneError& e) {
    CHECK(e.source() == "fields.toml");
    CHECK(e.line() == 4);
    CHECK(e.key() == "cell.turgor_kpa");
  }
}

TEST_CASE("syntax errors name file and line") {
  const std::string s = error_of("material = \"apple\"\nstates = [1.0, 0.5\n", "syntax.toml");
  CHECK(contains(s, "syntax.toml:"));
  CHECK(contains(s, "syntax error"));
  CHECK(contains(error_of("a = 1\na = 2\n", "dup.toml"), "dup.toml:2:"));
  CHECK(contains(error_of(std::string_view("x = \"\xff\"\n")), "syntax error"));
}

TEST_CASE("load_scene reads files and names the ones it cannot read") {
  turgor::test::ScratchDir dir("scene");
  const std::filesystem::path file = dir.path / "my.toml";
  {
    std::ofstream out(file);
    out << "method = \"fixed_mass\"\n[cell]\nturgor_kpa = 180\n";
  }
  const sc::Scene s = sc::load_scene(file);
  CHECK(s.method == sc::Method::fixed_mass);
  CHECK(s.cell.turgor == 180e3);
  const std::filesystem::path missing = dir.path / "missing.toml";
  try {
    (void)sc::load_scene(missing);
    FAIL("no error");
  } catch (const SceneError& e) {
    CHECK(contains(e.what(), missing.string()));
    CHECK(contains(e.what(), "no such file"));
  }
  try {
    (void)sc::load_scene(dir.path);
    FAIL("no error");
  } catch (const SceneError& e) {
    CHECK(contains(e.what(), "directory"));
  }
  {
    std::ofstream out(file);
    out << "[cell]\nheight_um = -1\n";
  }
  try {
    (void)sc::load_scene(file);
    FAIL("no error");
  } catch (const SceneError& e) {
    CHECK(contains(e.what(), file.string() + ":2:"));
  }
}

TEST_CASE("validate checks scenes changed in code, e.g. by command-line options") {
  sc::Scene s;
  s.cell.contraction_ratio = 2.0;
  try {
    sc::validate(s, "command line");
    FAIL("no error");
  } catch (const SceneError& e) {
    CHECK(contains(e.what(), "command line"));
    CHECK(contains(e.what(), "'cell.contraction_ratio'"));
    CHECK(contains(e.what(), "[0, 1]"));
  }
  sc::Scene ok;
  ok.cell.wall_particles = 24;
  CHECK_NOTHROW(sc::validate(ok));
  CHECK(sc::to_material(ok).cell.wall_particles == 24);
}

TEST_CASE("non-ASCII characters: only in comments and one-line strings") {
  // toml++ 3.3.0 has undefined behaviour on some of these outside strings (see scene/document.hpp).
  const std::string m = error_of("[cell]\nheight_um = 5\xc2\xb5m\n", "micro.toml");
  CHECK(contains(m, "micro.toml:2:14:"));
  CHECK(contains(m, "non-ASCII"));
  CHECK(contains(error_of("[output]\ndirectory = \"\"\"a\\\n  \xc3\xa9\"\"\"\n"), "non-ASCII"));
  const sc::Scene s = sc::parse_scene(
      "\xEF\xBB\xBF# r\xc3\xa9sum\xc3\xa9 \xc2\xb5m\n[output]\ndirectory = \"r\xc3\xa9sultats\"\n", "utf8.toml");
  CHECK(s.output.directory == "r\xc3\xa9sultats");
  CHECK(sc::parse_scene(sc::to_toml(s), "again.toml") == s);
  // Quotes inside strings do not confuse the check.
  CHECK(sc::parse_scene("[output]\ndirectory = '''a\"#b'''\n", "q.toml").output.directory == "a\"#b");
}

TEST_CASE("a quote inside a bare value does not open a string for non-ASCII characters") {
  CHECK(contains(error_of("[output]\ndirectory =0\"r\xc3\xa9sultats\"\n"), "non-ASCII"));
  CHECK(contains(error_of("x = 1=\"\xc3\xa9\"\n"), "non-ASCII"));
  CHECK(contains(error_of("x = [1, a=\"\xc3\xa9\"]\n"), "non-ASCII"));
  CHECK(sc::parse_scene("output = {directory=\"\xc3\xa9\", figures=false}\n", "i.toml").output.directory ==
        "\xc3\xa9");
}

TEST_CASE("[cell] and [tissue] are SI in the Scene, and print back as the file wrote them") {
  const sc::Scene s = sc::parse_scene("[cell]\nheight_um = 0.3\nturgor_kpa = 150\n[tissue]\npectin_thickness_um = 1.3\n",
                                      "si.toml");
  CHECK(s.cell.height == 0.3 / 1e6);  // one division by the exact power of ten
  CHECK(s.cell.turgor == 150e3);
  CHECK(s.tissue.pectin_thickness == 1.3 / 1e6);
  const std::string text = sc::to_toml(s);
  CHECK(contains(text, "\nheight_um = 0.3 "));
  CHECK(contains(text, "\npectin_thickness_um = 1.3 "));
  // A value changed in code prints from SI.
  sc::Scene changed = s;
  changed.cell.height = 5e-5;
  CHECK(contains(sc::to_toml(changed), "\nheight_um = " + sc::detail::format_double(5e-5 * 1e6) + " "));
  CHECK(sc::to_material(changed).cell.height == 5e-5);
}

TEST_CASE("every field of the tables is a key of the printed scene, with its range") {
  const sc::Scene defaults;
  const std::string text = sc::to_toml(defaults);
  sc::for_each_field(defaults, [&](std::string_view section, const auto& f, const auto&) {
    CAPTURE(f.scene.key);
    const std::size_t table = text.find("\n[" + std::string(section) + "]\n");
    REQUIRE(table != std::string::npos);
    const std::size_t at = text.find("\n" + std::string(f.scene.key) + " = ", table);
    REQUIRE(at != std::string::npos);
    CHECK(text.find("\n[", table + 1) > at);  // in its own table
    const std::string line = text.substr(at + 1, text.find('\n', at + 1) - at - 1);
    CHECK(contains(line, sc::detail::scene_range(f)));
  });
}

TEST_CASE("[drying]: drying_in_time's conditions parse, print back and are range-checked") {
  const sc::Scene s = sc::parse_scene(R"(
[drying]
air_temperature_c = 40
relative_humidity = 0.45
mass_transfer_coefficient_m_per_s = 0.01
membrane_permeability_m_per_s_pa = 2e-13
hours = 3
until_x = 0.25
output_interval_s = 30
max_water_step = 0.05
output_every_x = 0.1
mechanics_floor = 0.2
faces = "top"
)", "drying.toml");
  CHECK(s.drying.air_temperature_c == 40.0);
  CHECK(s.drying.air_temperature_k() == turgor::test::approx(313.15));
  CHECK(s.drying.relative_humidity == 0.45);
  CHECK(s.drying.mass_transfer_coefficient == 0.01);
  CHECK(s.drying.membrane_permeability == 2e-13);
  CHECK(s.drying.hours == 3.0);
  CHECK(s.drying.until_x == 0.25);
  CHECK(s.drying.output_interval == 30.0);
  CHECK(s.drying.max_water_step == 0.05);
  CHECK(s.drying.output_every_x == 0.1);
  CHECK(s.drying.mechanics_floor == 0.2);
  CHECK(s.drying.faces == turgor::transport::EvaporatingFaces::top);
  CHECK(sc::parse_scene(sc::to_toml(s), "printed.toml") == s);
  CHECK(contains(error_of("[drying]\nfaces = \"bottom\"\n"), "valid: all, top"));
  CHECK(contains(error_of("[drying]\nrelative_humidity = 1.5\n"), "relative_humidity"));
  CHECK(contains(error_of("[drying]\nair_temperature_c = 120\n"), "[0, 80]"));
  CHECK(contains(error_of("[drying]\nwind = 3\n"), "wind"));
}
