// mooring.csv: names, units and order of the columns (see tension_csv.hpp and docs/mooring.md).
#include "wavetank/solver/mooring/tension_csv.hpp"

#include <fmt/format.h>

namespace wavetank::solver::mooring {

std::string tensions_header(const MooringSystem& m) {
  std::string h = "t [s]";
  for (std::size_t i = 0; i < m.line_count(); ++i)
    h += fmt::format(
        ",line{0}_fairlead_tension [N],line{0}_anchor_tension [N],line{0}_fairlead_peak [N],"
        "line{0}_anchor_peak [N],line{0}_fairlead_fx [N],line{0}_fairlead_fy [N],"
        "line{0}_fairlead_fz [N],line{0}_anchor_fx [N],line{0}_anchor_fy [N],"
        "line{0}_anchor_fz [N],line{0}_fairlead_force_peak [N],line{0}_anchor_force_peak [N],"
        "line{0}_broken [-]",
        i);
  for (std::size_t p = 0; p < m.config().points.size(); ++p)
    h += fmt::format(",point{0}_x [m],point{0}_y [m],point{0}_z [m]", p);
  return h;
}

void write_tensions_row(std::ostream& out, double t, const MooringSystem& m) {
  out << t;
  const auto tensions = m.tensions();
  for (std::size_t i = 0; i < tensions.size(); ++i) {
    const EndTensions& e = tensions[i];
    out << ',' << e.fairlead << ',' << e.anchor << ',' << e.fairlead_peak << ',' << e.anchor_peak;
    for (const Vec3& f : {e.fairlead_force, e.anchor_force})
      out << ',' << f[0] << ',' << f[1] << ',' << f[2];
    out << ',' << e.fairlead_force_peak << ',' << e.anchor_force_peak << ','
        << (m.broken(i) ? 1 : 0);
  }
  for (std::size_t p = 0; p < m.config().points.size(); ++p) {
    const Vec3& r = m.point_position(p);
    out << ',' << r[0] << ',' << r[1] << ',' << r[2];
  }
  out << '\n';
}

}  // namespace wavetank::solver::mooring
