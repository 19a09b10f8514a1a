// A downstream program: builds one apple cell from the installed package and checks it.
#include <turgor/turgor.hpp>

#include <cstdio>

int main() {
  const turgor::Cell cell(turgor::materials::apple(48));
  const auto limits = cell.time_step_limits();
  std::printf("turgor consumer: %zu fluid, %zu wall particles, stable dt %.3g s (%s)\n",
              cell.fluid().size(), cell.wall().size(), limits.stable(),
              std::string(limits.limiting()).c_str());
  return (cell.fluid().size() == 160 && limits.stable() > 0.0) ? 0 : 1;
}
