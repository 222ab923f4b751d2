// Cases built in code (no XML): a box of still water in a rectangular tank of boundary
// layers, and the seed's 2D nanoCIEM flume (piston, flat bottom, beach). Used by the tests,
// the benchmark and wherever a case is wanted without a file. Constants are resolved the way
// GenCase resolves them (DualSPHysics User Guide v5, sec. 6 <constantsdef>):
//   h = coefh sqrt(D dp^2), c0 = coefsound sqrt(g hswl), B = c0^2 rho0 / gamma,
//   massfluid = massbound = rho0 dp^D.
#pragma once

#include "wavetank/solver/case/case.hpp"

namespace wavetank::solver {

struct TankSpec {
  bool two_d = true;
  double dp = 0.01;           ///< [m]
  Vec3 tank{1.0, 0.0, 0.5};   ///< inner size of the tank: x, y (3D), z [m]
  Vec3 fluid{1.0, 0.0, 0.3};  ///< the water box from the tank's lower corner [m]
  int layers = 3;             ///< boundary layers under the floor and beside the walls
  double coefh = 1.2;
  double coefsound = 20.0;
  BoundaryMethod boundary = BoundaryMethod::dbc;
  DensityDiffusion ddt = DensityDiffusion::fourtakas_full;
  KernelType kernel = KernelType::wendland;
  /// Initial density of the water and of the wall particles from the hydrostatic pressure
  /// of their depth below the water surface (Tait); false: rho0 everywhere.
  bool hydrostatic_init = true;
};

/// A tank with inner region [0, tank.x] x [0, tank.y] x [0, tank.z] (y ignored in 2D), fluid
/// at the lattice points (i + 1/2) dp inside `fluid`, boundary particles at (k + 1/2) dp
/// outside the walls and floor (open top). mDBC normals point to the mirror of each boundary
/// particle through the nearest wall surface.
Case make_tank_case(const TankSpec& spec);

struct FlumeSpec {
  double dp = 0.01;             ///< [m]
  double depth = 0.132;         ///< water depth over the flat bottom [m]
  double wave_height = 0.0267;  ///< [m] (wave C)
  double wave_period = 0.9;     ///< [s]
  int wave_order = 2;
  double ramp_periods = 1.0;
  double coefh = 1.5;
  BoundaryMethod boundary = BoundaryMethod::dbc;
  DensityDiffusion ddt = DensityDiffusion::fourtakas_full;
  double time_max = 12.0;  ///< [s]
  double time_out = 0.02;  ///< [s]
};

/// The seed's 2D numerical flume (REFERENCE.md; appendix case): piston of 5 layers at
/// x in [-5 dp, 0], flat bottom z = -depth from x = -0.2 to 1.2 m, a beach rising to
/// z = 0.03 at x = 2.8 m, still water z <= 0, a swl gauge at x = 1.035 m and a velocity probe
/// 5 cm below still water; the piston follows Madsen's second-order motion for the wave.
Case make_flume_case(const FlumeSpec& spec);

/// Fills Case::constants' derived values (h, c0, B, masses) from dp, coefh, coefsound,
/// rho0, gamma and hswl, as GenCase does.
void resolve_constants(Case& c);

}  // namespace wavetank::solver
