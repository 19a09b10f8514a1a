#pragma once
// The example programs' figures: scripts/<script> (matplotlib) run on the output directory
// with Debian's Python when both are there; a missing Python or a failing script is reported
// and the program carries on (its tables are written already).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace turgor_examples {

inline void draw_figures(const char* program, const char* script, const std::filesystem::path& out) {
  const std::filesystem::path path = std::filesystem::path(TURGOR_SCRIPTS_DIR) / script;
  if (!std::filesystem::exists("/usr/bin/python3") || !std::filesystem::exists(path)) {
    std::fprintf(stderr, "%s: no /usr/bin/python3 or %s: no figures\n", program, path.c_str());
    return;
  }
  const std::string cmd = "/usr/bin/python3 '" + path.string() + "' '" + out.string() + "'";
  if (std::system(cmd.c_str()) != 0)
    std::fprintf(stderr, "%s: the figure script failed (is python3-matplotlib installed?)\n", program);
}

}  // namespace turgor_examples
