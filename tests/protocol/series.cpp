// The drying protocol: settle relaxes and checkpoints a state, a resumed protocol loads it
// bitwise instead of relaxing it, a step cap is an outcome, and dry_through continues from
// state to state and stops on request.
#include "turgor/protocol/series.hpp"

#include <doctest/doctest.h>

#include <cstring>
#include <stop_token>
#include <string>
#include <vector>

#include "../support/scratch_dir.hpp"
#include "turgor/cell/cell.hpp"
#include "turgor/cell/drying.hpp"
#include "turgor/materials/apple.hpp"

namespace tp = turgor::protocol;

namespace {

turgor::RelaxationSettings capped(std::size_t steps) {
  turgor::RelaxationSettings s;
  s.max_steps = steps;
  s.check_interval = 100;
  s.window_steps = 200;
  return s;
}

bool same_positions(const turgor::Cell& a, const turgor::Cell& b) {
  const auto& x = a.fluid().position;
  const auto& y = b.fluid().position;
  return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(turgor::Vec2)) == 0;
}

}  // namespace

TEST_CASE("dried_states and state_tag") {
  CHECK(tp::dried_states({1.0, 0.3, 0.6, 0.3, 0.8}) == std::vector<double>{0.8, 0.6, 0.3});
  CHECK(tp::state_tag(0.3) == "0.30");
}

TEST_CASE("settle checkpoints a state; a resumed protocol loads it instead of relaxing it") {
  const turgor::test::ScratchDir dir("protocol_series");
  const tp::CheckpointStore store(dir.path, {{"run", "a"}}, false);
  const tp::DryingProtocol first({}, &store);
  turgor::Cell cell(turgor::materials::apple(24));
  const tp::StateOutcome o = first.relax_fresh(cell, "fresh", "apple fresh", capped(300));
  CHECK(o.status == turgor::RelaxationStatus::step_cap);
  CHECK(o.steps == 300);
  CHECK_FALSE(o.loaded);
  CHECK(o.message.find("max_steps = 300") != std::string::npos);
  CHECK(cell.has_fresh_reference());
  CHECK(std::filesystem::exists(dir.path / "fresh.ckpt"));

  const tp::CheckpointStore resumed_store(dir.path, {{"run", "a"}}, true);
  tp::DryingProtocol resumed({}, &resumed_store);
  int relaxed = 0, finished = 0;
  resumed.on_relax = [&](const std::string&) { ++relaxed; };
  resumed.on_state = [&](const std::string& what, const tp::StateOutcome& s) {
    ++finished;
    CHECK(what == "apple fresh");
    CHECK(s.loaded);
  };
  turgor::Cell again(turgor::materials::apple(24));
  const tp::StateOutcome l = resumed.relax_fresh(again, "fresh", "apple fresh", capped(300));
  CHECK(l.loaded);
  CHECK(l.steps == 300);
  CHECK(relaxed == 0);
  CHECK(finished == 1);
  CHECK(same_positions(cell, again));

  // Another fingerprint is refused naming the key; a damaged file naming the state.
  const tp::CheckpointStore other(dir.path, {{"run", "b"}}, true);
  turgor::Cell third(turgor::materials::apple(24));
  CHECK_THROWS_WITH_AS((void)tp::DryingProtocol({}, &other).settle(third, "fresh", "apple fresh", capped(300)),
                       doctest::Contains("written with run = 'a', this run has 'b'"), turgor::IoError);
  std::filesystem::resize_file(dir.path / "fresh.ckpt", 100);
  CHECK_THROWS_WITH_AS((void)resumed.settle(third, "fresh", "apple fresh", capped(300)),
                       doctest::Contains("apple fresh"), turgor::IoError);
}

TEST_CASE("dry_through continues from state to state and stops on request") {
  turgor::Cell cell(turgor::materials::apple(24));
  const tp::DryingProtocol plain;
  (void)plain.relax_fresh(cell, "fresh", "fresh", capped(200));
  std::vector<double> seen;
  const auto name = [](double x) { return tp::state_tag(x); };
  const auto prepare = [](turgor::Cell& c, double x) { turgor::prepare_dried_state(c, x, turgor::OsmoticDrying{}); };
  CHECK(plain.dry_through(cell, {0.8, 0.6}, prepare, name, name, capped(200),
                          [&](double x, const tp::StateOutcome& o) {
                            seen.push_back(x);
                            CHECK(o.steps == 200);
                          }));
  CHECK(seen == std::vector<double>{0.8, 0.6});
  CHECK(cell.state().x_over_x0 == 0.6);

  std::stop_source stop;
  stop.request_stop();
  const tp::DryingProtocol stopped(stop.get_token());
  seen.clear();
  CHECK_FALSE(stopped.dry_through(cell, {0.4, 0.3}, prepare, name, name, capped(200),
                                  [&](double x, const tp::StateOutcome&) { seen.push_back(x); }));
  CHECK(seen.empty());
}
