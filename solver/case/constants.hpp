// The derived constants of a case (h, c0, B, particle masses), resolved once for the XML reader
// and for the cases built in code, as GenCase / DualSPHysics's JSpaceCtes resolves them:
//   h = coefh sqrt(D dp^2) (D = 2 or 3; hdp given: coefh = hdp / sqrt(D), so h = hdp dp),
//   speedsystem = sqrt(|g| hswl), c0 = coefsound speedsystem, B = c0^2 rho0 / gamma,
//   massfluid = massbound = rho0 dp^D,
// each unless the case gives it (DualSPHysics User Guide v5, <constantsdef>). Private to the
// solver library.
#pragma once

#include <optional>

#include "wavetank/solver/case/case.hpp"

namespace wavetank::solver::detail {

/// The <constantsdef> values a case may give instead of having them derived ("auto" or
/// absent: std::nullopt).
struct GivenConstants {
  std::optional<double> hdp;          ///< h / dp [-], replaces coefh
  std::optional<double> h;            ///< smoothing length [m]
  std::optional<double> speedsystem;  ///< the flow's speed scale [m/s]
  std::optional<double> speedsound;   ///< c0 [m/s]
  std::optional<double> b;            ///< Tait's B [Pa]
  std::optional<double> massbound;    ///< [kg] (2D: [kg/m])
  std::optional<double> massfluid;    ///< [kg] (2D: [kg/m])
};

/// Fills c.constants' coefh (from hdp), h, c0, b, massfluid and massbound from c.dp, c.two_d and
/// c.constants' gravity, rho0, gamma, coefsound, coefh and hswl, or from `given`.
void resolve_constants(Case& c, const GivenConstants& given);

}  // namespace wavetank::solver::detail
