// A floating sphere in heave: equilibrium draft, hydrostatic stiffness, frequency-dependent
// added mass and radiation damping, natural and damped period.
// Sources: spherical-cap volume V(s) = pi s^2 (3R - s)/3 (Archimedes; any handbook);
// heave added mass mu and damping lambda of the floating hemisphere from Hulme (1982), "The
// wave forces acting on a floating hemisphere undergoing forced periodic oscillations",
// J. Fluid Mech. 121, 443-463, table 1 (mu / (rho 2/3 pi R^3) and lambda / (rho 2/3 pi R^3 w)
// against K R = w^2 R / g, deep water), with its limits 0.8310 (K R -> 0, Hulme 1982; Storti &
// D'Elia 2004, J. Fluids Eng. 126) and 0.5 (K R -> inf: the free surface becomes a node of
// the potential and the hemisphere with its image is a sphere in unbounded fluid, added mass
// half the displaced volume).
// A sphere at another draft: we use the hemisphere's non-dimensional coefficients at the
// same K R, scaled by the submerged volume rho V(s) instead of rho 2/3 pi R^3 (an
// approximation, exact at s = R, that keeps the frequency dependence; a warning is returned
// when |s/R - 1| > 0.2). Deep water is assumed (the buoy's K d >> 1 in the nanoCIEM tank).
// nanoCIEM buoy (R = 0.030795 m, M = 0.06078 kg): T_n = 0.3414 s, T_d = 0.3426 s, against the
// seed's theoretical T_n = 0.3399 s (its unstated added mass is 3 % below Hulme's a(w_n)) and
// the experiment's 0.334 s (viscous damping, the decay tank's finite depth and walls are not
// modelled); see docs/wavetheory.md.
#pragma once

#include "wavetank/wavetheory/constants.hpp"

#include <string>
#include <vector>

namespace wavetank::wavetheory {

/// Volume [m^3] of a spherical cap of height s [m] (0 <= s <= 2R) of a sphere of radius R [m].
double spherical_cap_volume(double radius, double s);

/// Equilibrium draft s [m] of a sphere of radius R [m], mass M [kg] in water of density rho
/// [kg/m^3]: rho V(s) = M, by bisection to 1e-14 R. Throws std::domain_error when M exceeds
/// the fully submerged buoyancy rho 4/3 pi R^3 (it sinks) or an input is not positive.
double sphere_draft(double radius, double mass, double rho = kRhoWater);

/// Non-dimensional heave coefficients of the floating hemisphere (Hulme 1982, table 1).
struct HemisphereHeave {
  double added_mass;  ///< mu / (rho 2/3 pi R^3) [-]
  double damping;     ///< lambda / (rho 2/3 pi R^3 w) [-]
};
/// At K R = w^2 R / g [-] >= 0, monotone cubic (Fritsch-Carlson) interpolation of the table;
/// beyond K R = 10 the added mass tends to 0.5 linearly in 1/(K R) and the damping decays
/// with the power law of the table's last two points.
HemisphereHeave hulme_hemisphere_heave(double kr);

/// Low- and high-frequency limits of Hulme's non-dimensional heave added mass.
inline constexpr double kHemisphereAddedMassLow = 0.8310;
inline constexpr double kHemisphereAddedMassHigh = 0.5;

struct FloatingSphere {
  double radius;                ///< R [m]
  double mass;                  ///< M [kg]
  double rho;                   ///< water density [kg/m^3]
  double gravity;               ///< g [m/s^2]
  double draft;                 ///< equilibrium draft s [m]
  double submerged_volume;      ///< V(s) [m^3]
  double waterplane_area;       ///< pi (2 R s - s^2) [m^2]
  double stiffness;             ///< C = rho g pi (2 R s - s^2) [N/m]
  double added_mass_low_freq;   ///< 0.8310 rho V(s) [kg]
  double added_mass_high_freq;  ///< 0.5 rho V(s) [kg]
  double natural_frequency;     ///< w_n = sqrt(C / (M + a(w_n))) [rad/s]
  double natural_period;        ///< T_n = 2 pi / w_n [s]
  double kr;                    ///< K R = w_n^2 R / g at the natural frequency [-]
  double added_mass;            ///< a(w_n) [kg]
  double radiation_damping;     ///< b(w_n) [kg/s]
  double damping_ratio;         ///< zeta = b / (2 (M + a) w_n) [-]
  double damped_frequency;      ///< w_d = w_n sqrt(1 - zeta^2) [rad/s]
  double damped_period;         ///< T_d = T_n / sqrt(1 - zeta^2) [s]
  std::vector<std::string> warnings;
};

/// Heave of a freely floating sphere of radius R [m] and mass M [kg]. Throws
/// std::domain_error for non-positive input or a sphere that sinks.
FloatingSphere floating_sphere_heave(double radius, double mass, double rho = kRhoWater,
                                     double gravity = kGravity);

/// Heave of the sphere released from rest a height `release` [m] above its equilibrium, with
/// the hydrostatic force of the actual spherical cap, rho g V(s - z) - M g (z the centre's
/// height above equilibrium [m]; V clamped to 0 out of the water and 4/3 pi R^3 under it), and
/// the radiation added mass a(w_n) and damping b(w_n) of the linear theory held at the natural
/// frequency (Cummins's equation with constant coefficients: no memory of the radiated wave):
///   (M + a) z'' + b z' = rho g V(s - z) - M g.
/// At a release comparable to R the waterplane shrinks as the buoy leaves the equator (a
/// sphere floating near half-submerged): the restoring force softens and the period grows
/// with the amplitude (about +3 % at 1.5 cm for the nanoCIEM buoy), which the linear T_d
/// above cannot show. Classical fourth-order Runge-Kutta with step dt [s] to t_end [s];
/// `with_damping` false drops b (an undamped oscillator: its period is the energy integral's).
struct HeaveSeries {
  std::vector<double> t;  ///< time since the release [s]
  std::vector<double> z;  ///< centre height above equilibrium [m]
};
HeaveSeries sphere_release_heave(const FloatingSphere& f, double release, double t_end, double dt,
                                 bool with_damping = true);

}  // namespace wavetank::wavetheory
