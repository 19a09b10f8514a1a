#include "turgor/kernels/concepts.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <string_view>

#include "turgor/kernels/cubic_spline.hpp"
#include "turgor/kernels/quartic.hpp"
#include "turgor/kernels/wendland_c2.hpp"

// A named namespace (not an anonymous one): the fixtures' unused members would otherwise warn.
namespace kernel_concept_fixtures {

using turgor::Vec2;

static_assert(turgor::SmoothingKernel<turgor::QuarticKernel>);
static_assert(turgor::SmoothingKernel<turgor::CubicSplineKernel>);
static_assert(turgor::SmoothingKernel<turgor::WendlandC2Kernel>);

// A well-formed reference type, so that each broken variant below differs in one respect.
struct Good {
  static constexpr double support_radius = 2.0;
  static constexpr const char* name = "good";
  double value(double, double) const noexcept { return 0.0; }
  double derivative(double, double) const noexcept { return 0.0; }
  Vec2 gradient(const Vec2&, double, double) const noexcept { return Vec2::Zero(); }
};
static_assert(turgor::SmoothingKernel<Good>);

struct MissingDerivative {
  static constexpr double support_radius = 2.0;
  static constexpr const char* name = "missing_derivative";
  double value(double, double) const noexcept { return 0.0; }
  Vec2 gradient(const Vec2&, double, double) const noexcept { return Vec2::Zero(); }
};
static_assert(!turgor::SmoothingKernel<MissingDerivative>);

struct VectorDerivative {
  static constexpr double support_radius = 2.0;
  static constexpr const char* name = "vector_derivative";
  double value(double, double) const noexcept { return 0.0; }
  Vec2 derivative(double, double) const noexcept { return Vec2::Zero(); }
  Vec2 gradient(const Vec2&, double, double) const noexcept { return Vec2::Zero(); }
};
static_assert(!turgor::SmoothingKernel<VectorDerivative>);

struct FloatValue {
  static constexpr double support_radius = 2.0;
  static constexpr const char* name = "float_value";
  float value(double, double) const noexcept { return 0.0f; }
  double derivative(double, double) const noexcept { return 0.0; }
  Vec2 gradient(const Vec2&, double, double) const noexcept { return Vec2::Zero(); }
};
static_assert(!turgor::SmoothingKernel<FloatValue>);

struct ScalarGradient {
  static constexpr double support_radius = 2.0;
  static constexpr const char* name = "scalar_gradient";
  double value(double, double) const noexcept { return 0.0; }
  double derivative(double, double) const noexcept { return 0.0; }
  double gradient(const Vec2&, double, double) const noexcept { return 0.0; }
};
static_assert(!turgor::SmoothingKernel<ScalarGradient>);

struct ThrowingValue {  // not noexcept: kernels belong to the hot path
  static constexpr double support_radius = 2.0;
  static constexpr const char* name = "throwing_value";
  double value(double, double) const { return 0.0; }
  double derivative(double, double) const noexcept { return 0.0; }
  Vec2 gradient(const Vec2&, double, double) const noexcept { return Vec2::Zero(); }
};
static_assert(!turgor::SmoothingKernel<ThrowingValue>);

struct MutatingValue {  // value() must be callable on a const kernel
  static constexpr double support_radius = 2.0;
  static constexpr const char* name = "mutating_value";
  double value(double, double) noexcept { return 0.0; }
  double derivative(double, double) const noexcept { return 0.0; }
  Vec2 gradient(const Vec2&, double, double) const noexcept { return Vec2::Zero(); }
};
static_assert(!turgor::SmoothingKernel<MutatingValue>);

struct NoSupportRadius {
  static constexpr const char* name = "no_support_radius";
  double value(double, double) const noexcept { return 0.0; }
  double derivative(double, double) const noexcept { return 0.0; }
  Vec2 gradient(const Vec2&, double, double) const noexcept { return Vec2::Zero(); }
};
static_assert(!turgor::SmoothingKernel<NoSupportRadius>);

struct RuntimeSupportRadius {  // support_radius must be a compile-time constant
  static inline double support_radius = 2.0;
  static constexpr const char* name = "runtime_support_radius";
  double value(double, double) const noexcept { return 0.0; }
  double derivative(double, double) const noexcept { return 0.0; }
  Vec2 gradient(const Vec2&, double, double) const noexcept { return Vec2::Zero(); }
};
static_assert(!turgor::SmoothingKernel<RuntimeSupportRadius>);

struct NonPositiveSupportRadius {
  static constexpr double support_radius = 0.0;
  static constexpr const char* name = "zero_support";
  double value(double, double) const noexcept { return 0.0; }
  double derivative(double, double) const noexcept { return 0.0; }
  Vec2 gradient(const Vec2&, double, double) const noexcept { return Vec2::Zero(); }
};
static_assert(!turgor::SmoothingKernel<NonPositiveSupportRadius>);

struct NoName {
  static constexpr double support_radius = 2.0;
  double value(double, double) const noexcept { return 0.0; }
  double derivative(double, double) const noexcept { return 0.0; }
  Vec2 gradient(const Vec2&, double, double) const noexcept { return Vec2::Zero(); }
};
static_assert(!turgor::SmoothingKernel<NoName>);

static_assert(!turgor::SmoothingKernel<double>);
static_assert(!turgor::SmoothingKernel<Vec2>);

// Generic code constrained on the concept: W at the origin times h^2 (dimensionless).
template <turgor::SmoothingKernel K>
double peak_times_h2(const K& kernel, double h) {
  return kernel.value(0.0, h) * h * h;
}

}  // namespace kernel_concept_fixtures

using kernel_concept_fixtures::peak_times_h2;

TEST_CASE("SmoothingKernel: generic code runs on every kernel") {
  CHECK(peak_times_h2(turgor::QuarticKernel{}, 0.1) == turgor::test::approx(10.0 / (7.0 * turgor::pi)));
  CHECK(peak_times_h2(turgor::CubicSplineKernel{}, 0.1) ==
        turgor::test::approx(10.0 / (7.0 * turgor::pi)));
  CHECK(peak_times_h2(turgor::WendlandC2Kernel{}, 0.1) == turgor::test::approx(7.0 / (4.0 * turgor::pi)));
  CHECK(std::string_view(turgor::QuarticKernel::name) == "quartic");
  CHECK(std::string_view(turgor::CubicSplineKernel::name) == "cubic_spline");
  CHECK(std::string_view(turgor::WendlandC2Kernel::name) == "wendland_c2");
}

namespace kernel_concept_fixtures {
// A kernel without scaled_gradient_factor: dW/dr = -3 r / h^3 (a paraboloid's slope).
struct ParaboloidSlope {
  static constexpr double support_radius = 1.0;
  static constexpr const char* name = "paraboloid_slope";
  double value(double, double) const noexcept { return 0.0; }
  double derivative(double r, double h) const noexcept { return -3.0 * r / (h * h * h); }
  Vec2 gradient(const Vec2& x, double r, double h) const noexcept {
    return r > 0.0 ? Vec2((derivative(r, h) / r) * x) : Vec2::Zero();
  }
};
static_assert(turgor::SmoothingKernel<ParaboloidSlope>);
static_assert(!turgor::HasScaledGradientFactor<ParaboloidSlope>);
static_assert(turgor::HasScaledGradientFactor<turgor::QuarticKernel>);
static_assert(turgor::HasScaledGradientFactor<turgor::CubicSplineKernel>);
static_assert(turgor::HasScaledGradientFactor<turgor::WendlandC2Kernel>);
}  // namespace kernel_concept_fixtures

TEST_CASE("KernelGradientFactor falls back to derivative / r for a kernel without the scaled form") {
  const turgor::KernelGradientFactor<kernel_concept_fixtures::ParaboloidSlope> factor(0.5);
  CHECK(factor(0.25) == turgor::test::approx(-3.0 / 0.125));
  CHECK(factor(0.0) == 0.0);  // the fallback cannot take the limit; r = 0 is never asked for
  CHECK(factor.smoothing_length() == 0.5);
}
