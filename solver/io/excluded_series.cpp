// OUT/excluded.csv rows (io/excluded_series.hpp).
#include "wavetank/solver/io/excluded_series.hpp"

#include <ios>

namespace wavetank::solver::io {

std::string excluded_header() {
  return "t [s],step,id,reason,x [m],y [m],z [m],vx [m/s],vy [m/s],vz [m/s],rho [kg/m^3]";
}

void write_excluded_rows(std::ostream& out, std::span<const ExcludedParticle> rows) {
  const auto precision = out.precision(9);
  for (const ExcludedParticle& e : rows)
    out << e.t << ',' << e.step << ',' << e.id << ',' << to_string(e.reason) << ',' << e.x[0] << ','
        << e.x[1] << ',' << e.x[2] << ',' << e.v[0] << ',' << e.v[1] << ',' << e.v[2] << ','
        << e.rho << '\n';
  out.precision(precision);
}

}  // namespace wavetank::solver::io
