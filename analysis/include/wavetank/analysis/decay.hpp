// Free-decay test analysis: extrema and zero crossings, the damped period by three methods
// (peak to peak, zero crossings, least-squares damped-sine fit), the logarithmic decrement,
// damping ratio and natural period, and (with the mass) the damping coefficient with added mass.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "wavetank/analysis/series.hpp"
#include "wavetank/wavetheory/sphere.hpp"

namespace wavetank::analysis {

/// A local extremum, its time and value refined by a least-squares parabola over nearby samples.
struct Extremum {
  double t = 0.0;       ///< [s]
  double x = 0.0;       ///< [unit]
  bool maximum = true;  ///< crest (true) or trough
};

/// A fitted parameter and the half-width of its 95 % confidence interval (1.96 standard errors
/// from the covariance s^2 (J^T J)^-1; Press et al. 2007, "Numerical Recipes", sec. 15.4-15.6).
struct FitParameter {
  double value = 0.0;
  double ci95 = 0.0;
};

/// x(t) = offset + A exp(-sigma (t - t0)) cos(omega_d (t - t0) + phi), fitted by
/// Levenberg-Marquardt (Marquardt 1963, SIAM J. Appl. Math. 11(2)) on every sample t >= t0.
struct DampedSineFit {
  double t0 = 0.0;              ///< reference time (first extremum) [s]
  FitParameter amplitude;       ///< A [unit]
  FitParameter decay_rate;      ///< sigma = zeta omega_n [1/s]
  FitParameter omega_d;         ///< damped angular frequency [rad/s]
  FitParameter phase;           ///< phi [rad]
  FitParameter offset;          ///< equilibrium [unit]
  FitParameter damped_period;   ///< T_d = 2 pi / omega_d [s]
  FitParameter damping_ratio;   ///< zeta = sigma / sqrt(sigma^2 + omega_d^2) [-]
  FitParameter natural_period;  ///< T_n = 2 pi / sqrt(sigma^2 + omega_d^2) [s]
  double rms_residual = 0.0;    ///< [unit]
  int iterations = 0;
  bool converged = false;
};

/// Initial guess for the fit (from the extrema).
struct DampedSineGuess {
  double t0 = 0.0, amplitude = 0.0, decay_rate = 0.0, omega_d = 0.0, phase = 0.0, offset = 0.0;
};
DampedSineFit fit_damped_sine(const Signal& s, const DampedSineGuess& guess);

struct DecayOptions {
  std::optional<double> mass;        ///< body mass m [kg]
  std::optional<double> added_mass;  ///< added mass m_a [kg] (e.g. from sphere heave theory)
};

struct DecayResult {
  double equilibrium = 0.0;           ///< rest level [unit] (from successive extrema)
  std::vector<Extremum> extrema;      ///< alternating crests and troughs
  std::vector<double> crossings;      ///< crossings of the equilibrium [s]
  double period_peaks = 0.0;          ///< T_d from successive crests and troughs [s]
  double period_crossings = 0.0;      ///< T_d from crossings of the equilibrium [s]
  double period_fit = 0.0;            ///< T_d of the damped-sine fit [s]
  double damped_period = 0.0;         ///< best estimate (fit, else peaks) [s]
  double log_decrement = 0.0;         ///< delta per full cycle = ln(x_i / x_{i+1}) [-]
  double damping_ratio_logdec = 0.0;  ///< zeta = delta / sqrt(4 pi^2 + delta^2) [-]
  double damping_ratio = 0.0;         ///< best estimate (fit, else log decrement) [-]
  double natural_period = 0.0;        ///< T_n = T_d sqrt(1 - zeta^2) [s]
  DampedSineFit fit;
  // With the mass (m + m_a): critical damping 2 (m + m_a) omega_n, c = zeta c_c, k = (m+m_a) w_n^2.
  std::optional<double> total_mass;           ///< m + m_a [kg]
  std::optional<double> critical_damping;     ///< [N s/m]
  std::optional<double> damping_coefficient;  ///< [N s/m]
  std::optional<double> stiffness;            ///< [N/m]
  std::vector<std::string> warnings;
};

/// Analyses a free decay (already windowed to start at or after the release). Throws
/// std::invalid_argument when fewer than 3 extrema are found.
DecayResult analyse_decay(const Signal& s, const DecayOptions& options = {});

/// The large-amplitude sphere model (wavetheory::sphere_release_heave: the cap's hydrostatic
/// force, Hulme's a and b at w_n) released `release` [m] above equilibrium at t = 0, sampled at
/// `times` [s since the release] (linear interpolation of a 1e-5 s Runge-Kutta series) and
/// analysed as a record: the theory that a measured or simulated release compares with over
/// the same window, where the linear T_d misses the softening of the cap.
struct SphereReleaseDecay {
  Signal series;      ///< the model at the given times [s], [m]
  DecayResult decay;  ///< its analysis
};
SphereReleaseDecay analyse_sphere_release(const wavetheory::FloatingSphere& sphere, double release,
                                          const std::vector<double>& times,
                                          const DecayOptions& options = {});

}  // namespace wavetank::analysis
