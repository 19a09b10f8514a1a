// A downstream program of the scene component: reads a scene, prints it, builds its material.
#include <turgor/scene/scene.hpp>

#include <cstdio>

int main() {
  const turgor::scene::Scene s =
      turgor::scene::parse_scene("material = \"potato\"\n[cell]\nturgor_kpa = 150\n", "consumer.toml");
  const turgor::materials::Material m = turgor::scene::to_material(s);
  const std::string text = turgor::scene::to_toml(s);
  std::printf("turgor scene consumer: %s, turgor %.0f Pa, %zu characters of TOML\n", m.name.c_str(),
              m.cell.turgor, text.size());
  return (m.name == "potato" && m.cell.turgor == 150e3 &&
          turgor::scene::parse_scene(text, "printed.toml") == s)
             ? 0
             : 1;
}
