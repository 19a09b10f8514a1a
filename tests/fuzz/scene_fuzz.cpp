// libFuzzer target for the scene parser (include/turgor/scene/parse.hpp).
//
// Contract: any bytes are either a scene or a SceneError; nothing else may come out (another
// exception escapes and aborts: libFuzzer reports it as a crash). A scene that parses must
// also print, and its print must parse back to the same Scene and print identically.
// Built as a libFuzzer binary with clang++ (TURGOR_BUILD_FUZZERS, scripts/fuzz.sh) and, with
// any compiler, replayed over tests/fuzz/corpus by replay_main.cpp (test fuzz_scene_corpus).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "turgor/scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  turgor::scene::Scene scene;
  try {
    scene = turgor::scene::parse_scene(text, "fuzz.toml");
  } catch (const turgor::SceneError&) {
    return 0;  // refused, with a message: the expected outcome for most inputs
  }
  const std::string printed = turgor::scene::to_toml(scene);
  try {
    const turgor::scene::Scene again = turgor::scene::parse_scene(printed, "printed.toml");
    if (!(again == scene) || turgor::scene::to_toml(again) != printed) {
      std::fprintf(stderr, "scene_fuzz: the printed scene does not round-trip:\n%s\n",
                   printed.c_str());
      std::abort();
    }
  } catch (const turgor::SceneError& e) {
    std::fprintf(stderr, "scene_fuzz: the printed scene is refused: %s\n%s\n", e.what(),
                 printed.c_str());
    std::abort();
  }
  return 0;
}
