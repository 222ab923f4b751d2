// Cell-linked list: grid, counting sort by cell.
#include "wavetank/solver/cell_list.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace wavetank::solver {

CellGrid CellGrid::make(const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                        double cell_size, bool two_d, int reach, double period_y) {
  if (!(cell_size > 0.0)) throw std::invalid_argument("cell list: cell size must be > 0");
  if (reach < 1) throw std::invalid_argument("cell list: reach must be >= 1");
  CellGrid g;
  g.size = cell_size;
  g.two_d = two_d;
  g.reach = reach;
  for (int a = 0; a < 3; ++a) {
    g.origin[a] = lo[a];
    const double len = hi[a] - lo[a];
    g.n[a] = std::max(1, int(std::ceil(len / cell_size)));
    if (g.n[a] > (1 << 20)) throw std::invalid_argument("cell list: domain too large for h");
  }
  g.size_y = cell_size;
  if (two_d) g.n[1] = 1;
  if (period_y > 0.0) {
    if (two_d) throw std::invalid_argument("cell list: a 2D case cannot be periodic in y");
    const int ny = int(std::floor(period_y / cell_size));
    if (ny < 2 * reach + 1)
      throw std::invalid_argument("periodic y: the period must hold at least " +
                                  std::to_string(2 * reach + 1) + " cells of the search radius / " +
                                  std::to_string(reach) + " (period too short for h)");
    g.n[1] = ny;
    g.size_y = period_y / ny;
    g.period_y = period_y;
  }
  return g;
}

std::array<int, 3> CellGrid::coords(double x, double y, double z) const {
  const double p[3] = {x, y, z};
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) {
    // Periodic y too: a point slightly outside the period (a half-step position before the
    // step's wrap) is clamped into the end cell, whose wrapped neighbour rows then carry the
    // right image shift; wrapping it instead would pair it with the wrong images.
    const double f = (p[a] - origin[a]) / (a == 1 ? size_y : size);
    int k = f >= 0.0 ? int(f) : -1;
    if (!(f == f)) k = 0;  // NaN: any cell; exclusion removes the particle
    if (k < 0) k = 0;
    if (k >= n[a]) k = n[a] - 1;
    c[a] = k;
  }
  if (two_d) c[1] = 0;
  return c;
}

std::vector<std::uint32_t> CellList::build(const CellGrid& g, const double* x, const double* y,
                                           const double* z, std::size_t n) {
  grid = g;
  const std::size_t nc = g.cell_count();
  std::vector<std::uint32_t> key(n);
  start.assign(nc + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    key[i] = g.index(g.coords(x[i], y[i], z[i]));
    ++start[key[i] + 1];
  }
  for (std::size_t c = 0; c < nc; ++c) start[c + 1] += start[c];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  std::vector<std::uint32_t> perm(n);
  cell.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t dst = fill[key[i]]++;
    perm[dst] = std::uint32_t(i);
    cell[dst] = key[i];
  }
  return perm;
}

}  // namespace wavetank::solver
