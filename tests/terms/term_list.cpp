// Terms as value types: lists, the sum the loops use, the policy concepts, and dropping a term.
#include <doctest/doctest.h>

#include <cmath>
#include <tuple>

#include "turgor/cell/cell.hpp"
#include "turgor/materials/apple.hpp"
#include "turgor/tissue/tissue.hpp"

namespace {

struct Half {
  using acts_on = turgor::acts_on::WallBond;
  [[nodiscard]] double tension(double len, std::size_t) const noexcept { return 0.5 * len; }
};
struct Third {
  using acts_on = turgor::acts_on::WallBond;
  [[nodiscard]] double tension(double len, std::size_t) const noexcept { return len / 3.0; }
};
template <class T>
struct IsHalf : std::bool_constant<std::is_same_v<T, Half>> {};

// A bundle that puts a bond term into the vertex list: the concept must refuse it.
struct MisplacedTerm : turgor::DefaultCellPolicies {
  using vertex_terms = turgor::TermList<turgor::WallSpring>;
};
struct NoBending : turgor::DefaultCellPolicies {
  using vertex_terms = turgor::TermList<turgor::AmbientLoad>;  // the default's list less WallBending
};

}  // namespace

static_assert(turgor::CellPolicies<turgor::DefaultCellPolicies>);
static_assert(!turgor::CellPolicies<MisplacedTerm>);
static_assert(turgor::CellPolicies<NoBending>);
static_assert(turgor::TissuePolicies<turgor::DefaultTissuePolicies>);
static_assert(turgor::has_term<turgor::DefaultCellPolicies::vertex_terms, turgor::WallBending>);
static_assert(!turgor::has_term<NoBending::vertex_terms, turgor::WallBending>);
static_assert(turgor::AxialBondTerm<turgor::WallSpring> && turgor::AxialBondTerm<turgor::WallContraction>);
static_assert(turgor::VelocityBondTerm<turgor::WallDashpot> && !turgor::AxialBondTerm<turgor::WallDashpot>);
static_assert(turgor::MomentumPairTerm<turgor::PressureGradient> && turgor::MomentumPairTerm<turgor::Viscosity>);
static_assert(turgor::ContinuityPairTerm<turgor::Continuity> && !turgor::MomentumPairTerm<turgor::Continuity>);

TEST_CASE("sum_terms adds the selected terms left to right, starting from the first one") {
  const std::tuple<Half, Third, Half> terms{};
  const double len = 0.7;
  const auto eval = [&](const auto& t) { return t.tension(len, 0); };
  // The same operations in the same order as writing the sum out by hand.
  CHECK(turgor::sum_terms<turgor::AnyTerm>(terms, 0.0, eval) == (0.5 * len + len / 3.0) + 0.5 * len);
  CHECK(turgor::sum_terms<IsHalf>(terms, 0.0, eval) == 0.5 * len + 0.5 * len);
  CHECK(turgor::sum_terms<turgor::AnyTerm>(std::tuple<>{}, -1.0, eval) == -1.0);  // none: the zero given
  CHECK(turgor::any_term<IsHalf, std::tuple<Third, Half>>);
  CHECK(!turgor::any_term<IsHalf, std::tuple<Third>>);
}

TEST_CASE("dropping the bending term removes exactly the A.7 forces from the wall") {
  const turgor::CellParameters p = turgor::materials::apple(24);
  turgor::Cell full(p);
  turgor::BasicCell<NoBending> bare(p);
  // A wrinkled wall, so that every vertex bends: move every other wall particle inward.
  for (std::size_t k = 0; k < full.wall().size(); k += 2) {
    const turgor::Vec2 x = full.wall().position[k];
    full.wall().position[k] = 0.97 * x;
    bare.wall().position[k] = 0.97 * x;
  }
  full.compute_rates();
  bare.compute_rates();
  // Oracle: A.7 evaluated vertex by vertex here with the law itself.
  const std::size_t n = full.wall().size();
  const turgor::TangentBending law(full.numerics().bending_stiffness, 2.0 * turgor::pi / p.wall_particles);
  std::vector<turgor::Vec2> bending(n, turgor::Vec2::Zero());
  const auto& x = full.wall().position;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = (k + n - 1) % n, b = (k + 1) % n;
    const turgor::VertexForces f = law.forces(x[a], x[k], x[b]);
    bending[a] += f.previous;
    bending[k] += f.middle;
    bending[b] += f.next;
  }
  double scale = 0.0;
  for (const auto& f : bending) scale = std::max(scale, f.norm());
  REQUIRE(scale > 0.0);
  const double m = full.wall().mass;
  for (std::size_t k = 0; k < n; ++k) {
    const turgor::Vec2 diff = m * (full.wall().acceleration[k] - bare.wall().acceleration[k]);
    // the remaining forces are ~1e4 times the bending ones: allow their round-off
    CHECK((diff - bending[k]).norm() < 1e-6 * scale);
  }
  // The fluid sees no bending.
  for (std::size_t i = 0; i < full.fluid().size(); ++i)
    CHECK(full.fluid().acceleration[i] == bare.fluid().acceleration[i]);
}

TEST_CASE("the neighbour search's settings are set at run time, and the skin does not change the trajectory") {
  const turgor::CellParameters p = turgor::materials::apple(24);
  turgor::Cell a(p);
  turgor::Cell b(p, turgor::Vec2::Zero(), turgor::VerletList(0.6));
  const double dt = a.time_step_limits().stable();
  for (int i = 0; i < 300; ++i) {
    a.step(dt);
    b.step(dt);
  }
  CHECK(a.neighbors().rebuilds() > b.neighbors().rebuilds());  // the wider skin rebuilds less
  CHECK(a.fluid().position == b.fluid().position);              // pairs in brute-force order
  CHECK_THROWS_AS(turgor::VerletList(-0.1), turgor::ParameterError);
}

namespace {
struct WrongSignature {  // a bond term whose tension misses the bond index: no role
  using acts_on = turgor::acts_on::WallBond;
  static WrongSignature make(const turgor::CellTermContext&) { return {}; }
  double tension(double len) const noexcept { return len; }
};
struct BadRole : turgor::DefaultCellPolicies {
  using bond_terms = turgor::TermList<turgor::WallSpring, WrongSignature>;
};
struct StiffSpring {
  using acts_on = turgor::acts_on::WallBond;
  double k;
  static StiffSpring make(const turgor::CellTermContext& c) { return {100.0 * c.numerics.wall_stiffness}; }
  double tension(double, std::size_t) const noexcept { return 0.0; }
  double axial_stiffness() const noexcept { return k; }
};
struct WithStiffSpring : turgor::DefaultCellPolicies {
  using bond_terms = turgor::TermList<turgor::WallSpring, turgor::WallContraction, turgor::WallDashpot, StiffSpring>;
};
}  // namespace
static_assert(!turgor::CellPolicies<BadRole>);
static_assert(turgor::CellPolicies<WithStiffSpring>);

TEST_CASE("a bond term that states its stiffness shortens the wall-spring step limit") {
  const turgor::CellParameters p = turgor::materials::apple(24);
  const double plain = turgor::Cell(p).time_step_limits().wall_spring;
  const double stiff = turgor::BasicCell<WithStiffSpring>(p).time_step_limits().wall_spring;
  // k_max grows by 100 k_w (plus the spring's own ~k_w): the limit falls by about sqrt(101)
  CHECK(stiff < plain / 9.0);
  CHECK(stiff > plain / 11.0);
}
