#pragma once
/// \file
/// Scene files: every primary parameter of a run in one TOML file (docs/scene.md).
///
/// Optional component (CMake target `turgor::scene`). The scene headers are the only turgor
/// headers that need toml++ (Debian `libtomlplusplus-dev`, used header-only); they are not part
/// of the umbrella header `turgor/turgor.hpp`, and the rest of the library needs only Eigen.
///
///  - schema.hpp: `Scene`, its sections and keys, `SceneError` (no TOML);
///  - check.hpp: `validate`, `to_material` (no TOML);
///  - parse.hpp: `parse_scene`, `load_scene` (document.hpp holds the toml++ layer);
///  - print.hpp: `to_toml`.
///
/// [cell] and [tissue] are the field tables of cell/parameters.hpp and tissue/parameters.hpp:
/// adding a field there adds its key to the reader, the printer, the checks and docs/scene.md.
#include "turgor/scene/check.hpp"
#include "turgor/scene/parse.hpp"
#include "turgor/scene/print.hpp"
#include "turgor/scene/schema.hpp"
