#pragma once
// doctest's Approx compares |a - b| < epsilon (scale + max(|a|, |b|)) with scale = 1 by default,
// which turns every check of an SI quantity far below 1 (areas of 1e-8 m^2, masses of 1e-12 kg)
// into an absolute tolerance that cannot fail. turgor's tests use this purely relative form;
// a check against zero must say its absolute scale with .scale(...).
#include <doctest/doctest.h>

namespace turgor::test {
[[nodiscard]] inline doctest::Approx approx(double value) { return doctest::Approx(value).scale(0.0); }
}  // namespace turgor::test
