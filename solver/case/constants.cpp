// resolve_constants (constants.hpp).
#include "constants.hpp"

#include <cmath>

namespace wavetank::solver::detail {

void resolve_constants(Case& c, const GivenConstants& given) {
  Constants& k = c.constants;
  const double dim = c.two_d ? 2.0 : 3.0;
  const double g = std::sqrt(k.gravity[0] * k.gravity[0] + k.gravity[1] * k.gravity[1] +
                             k.gravity[2] * k.gravity[2]);
  if (given.hdp) k.coefh = *given.hdp / std::sqrt(dim);
  k.h = given.h ? *given.h : k.coefh * std::sqrt(dim * c.dp * c.dp);
  const double speedsystem = given.speedsystem ? *given.speedsystem : std::sqrt(g * k.hswl);
  k.c0 = given.speedsound ? *given.speedsound : k.coefsound * speedsystem;
  k.b = given.b ? *given.b : k.c0 * k.c0 * k.rho0 / k.gamma;
  // dp^D as products, as the XML reader has always computed it (its masses are checked against
  // GenCase's outputs); pow(dp, 3) can differ from it in the last bit.
  const double vol = c.two_d ? c.dp * c.dp : c.dp * c.dp * c.dp;
  k.massbound = given.massbound ? *given.massbound : k.rho0 * vol;
  k.massfluid = given.massfluid ? *given.massfluid : k.rho0 * vol;
}

}  // namespace wavetank::solver::detail
