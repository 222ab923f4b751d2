// SPH smoothing kernels: Wendland C2 and the cubic B-spline, in 2D and 3D, with compact
// support 2h. Each evaluator gives W(r) [1/m^D] and F(r) = (dW/dr)/r [1/m^(D+2)], so that
// grad_i W_ij = F(r_ij) (x_i - x_j); this is DualSPHysics's `fac` convention.
// Sources:
//  - Wendland, H. (1995), "Piecewise polynomial, positive definite and compactly supported
//    radial functions of minimal degree", Adv. Comput. Math. 4: W = a_D (1 - q/2)^4 (2q + 1),
//    q = r/h <= 2, a_2D = 7 / (4 pi h^2), a_3D = 21 / (16 pi h^3) (DualSPHysics User Guide
//    v5, sec. 3.2);
//  - Monaghan, J.J. & Lattanzio, J.C. (1985), A&A 149: the cubic spline,
//    W = s_D (1 - 1.5 q^2 + 0.75 q^3) for q < 1, s_D (2 - q)^3 / 4 for 1 <= q < 2,
//    s_2D = 10 / (7 pi h^2), s_3D = 1 / (pi h^3).
// Plain structs with WAVETANK_HD inline functions: no allocation, no exceptions.
#pragma once

#include "wavetank/solver/physics/hostdevice.hpp"

namespace wavetank::solver::physics {

inline constexpr double kPi = 3.14159265358979323846;

/// Wendland C2 kernel in D = 2 or 3 dimensions, smoothing length h [m].
template <int D, typename Real = float>
struct WendlandC2 {
  Real h;      ///< smoothing length [m]
  Real inv_h;  ///< 1/h [1/m]
  Real alpha;  ///< a_D [1/m^D]

  WAVETANK_HD explicit WendlandC2(Real h_) : h(h_), inv_h(Real(1) / h_), alpha(norm(h_)) {}

  WAVETANK_HD static Real norm(Real h_) {
    return D == 2 ? Real(7.0 / (4.0 * kPi)) / (h_ * h_)
                  : Real(21.0 / (16.0 * kPi)) / (h_ * h_ * h_);
  }
  /// Support radius 2h [m].
  WAVETANK_HD Real support() const { return Real(2) * h; }
  /// W(r) [1/m^D]; 0 for r >= 2h.
  WAVETANK_HD Real w(Real r) const { return r * inv_h < Real(2) ? w_inside(r) : Real(0); }
  /// W(r) for 0 <= r < 2h, without the support test (loops over a neighbour list).
  WAVETANK_HD Real w_inside(Real r) const {
    const Real q = r * inv_h;
    const Real a = Real(1) - Real(0.5) * q;
    const Real a2 = a * a;
    return alpha * a2 * a2 * (Real(2) * q + Real(1));
  }
  /// F(r) = W'(r) / r [1/m^(D+2)]: W' = -5 a_D q (1 - q/2)^3 / h, so F = -5 a_D (1 - q/2)^3 / h^2.
  WAVETANK_HD Real f(Real r) const {
    const Real q = r * inv_h;
    return q < Real(2) ? f_inside(r) : Real(0);
  }
  /// F(r) for 0 < r < 2h, without the support test (pair loops over a neighbour list).
  WAVETANK_HD Real f_inside(Real r) const {
    const Real a = Real(1) - Real(0.5) * r * inv_h;
    return Real(-5) * alpha * a * a * a * inv_h * inv_h;
  }
};

/// Cubic B-spline kernel (Monaghan & Lattanzio 1985) in D = 2 or 3 dimensions.
template <int D, typename Real = float>
struct CubicSpline {
  Real h;
  Real inv_h;
  Real sigma;  ///< s_D [1/m^D]

  WAVETANK_HD explicit CubicSpline(Real h_) : h(h_), inv_h(Real(1) / h_), sigma(norm(h_)) {}

  WAVETANK_HD static Real norm(Real h_) {
    return D == 2 ? Real(10.0 / (7.0 * kPi)) / (h_ * h_) : Real(1.0 / kPi) / (h_ * h_ * h_);
  }
  WAVETANK_HD Real support() const { return Real(2) * h; }
  WAVETANK_HD Real w(Real r) const { return r * inv_h < Real(2) ? w_inside(r) : Real(0); }
  /// W(r) for 0 <= r < 2h, without the support test; both branches computed, one selected.
  WAVETANK_HD Real w_inside(Real r) const {
    const Real q = r * inv_h;
    const Real inner = sigma * (Real(1) - Real(1.5) * q * q + Real(0.75) * q * q * q);
    const Real b = Real(2) - q;
    const Real outer = sigma * Real(0.25) * b * b * b;
    return q < Real(1) ? inner : outer;
  }
  /// F(r) = W'(r) / r: W' = s_D (-3 q + 2.25 q^2) / h for q < 1, -0.75 s_D (2 - q)^2 / h after.
  WAVETANK_HD Real f(Real r) const {
    const Real q = r * inv_h;
    return q < Real(2) ? f_inside(r) : Real(0);
  }
  /// F(r) for 0 < r < 2h, without the support test (pair loops over a neighbour list); both
  /// branches computed and one selected, so that such loops vectorise.
  WAVETANK_HD Real f_inside(Real r) const {
    const Real q = r * inv_h;
    const Real inner = sigma * (Real(-3) + Real(2.25) * q) * inv_h * inv_h;
    const Real b = Real(2) - q;
    const Real outer = Real(-0.75) * sigma * b * b * inv_h / r;  // r > 0 in the support
    return q < Real(1) ? inner : outer;
  }
};

}  // namespace wavetank::solver::physics
