// Tissue steps give bitwise the same state for 1 and 2 threads (per-cell work is serial).
#include <doctest/doctest.h>

#include "turgor/materials/apple.hpp"
#include "turgor/tissue/tissue.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace {
turgor::Tissue stepped(int threads) {
#if defined(_OPENMP)
  omp_set_num_threads(threads);
#else
  (void)threads;
#endif
  const turgor::CellParameters p = turgor::materials::apple(24);
  const turgor::TissueParameters tp{};
  turgor::Tissue t(p, turgor::block_layout(2, 2, turgor::lattice_pitch(p.hexagon_perimeter, tp.pectin_thickness)), tp);
  const double dt = t.time_step_limits().stable();
  for (int i = 0; i < 300; ++i) t.step(dt);
  return t;
}
}  // namespace

TEST_CASE("a tissue step is bitwise identical for 1 and 2 threads") {
#if !defined(_OPENMP)
  MESSAGE("built without OpenMP: both runs are serial");
#endif
  const turgor::Tissue a = stepped(1), b = stepped(2);
  for (std::size_t c = 0; c < a.size(); ++c) {
    const auto& fa = a.cell(c).fluid();
    const auto& fb = b.cell(c).fluid();
    for (std::size_t i = 0; i < fa.size(); ++i) {
      REQUIRE(fa.position[i] == fb.position[i]);
      REQUIRE(fa.density[i] == fb.density[i]);
    }
    for (std::size_t k = 0; k < a.cell(c).wall().size(); ++k)
      REQUIRE(a.cell(c).wall().position[k] == b.cell(c).wall().position[k]);
  }
}
