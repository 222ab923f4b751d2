// The output schedule (output_times.hpp).
#include "wavetank/solver/output_times.hpp"

#include <cmath>
#include <limits>

namespace wavetank::solver {

double next_output_time(const Parameters& p, double t) {
  const auto& tab = p.time_out_table;
  if (tab.empty()) return (std::floor(t / p.time_out + 1e-9) + 1.0) * p.time_out;
  if (t < tab.front().time - 1e-9 * tab.front().interval) return tab.front().time;
  std::size_t i = 0;
  while (i + 1 < tab.size() && t >= tab[i + 1].time - 1e-9 * tab[i + 1].interval) ++i;
  const double next_entry =
      i + 1 < tab.size() ? tab[i + 1].time : std::numeric_limits<double>::infinity();
  const double tb = tab[i].time, dt = tab[i].interval;
  const double next = tb + (std::floor((t - tb) / dt + 1e-9) + 1.0) * dt;
  return next > next_entry ? next_entry : next;
}

}  // namespace wavetank::solver
