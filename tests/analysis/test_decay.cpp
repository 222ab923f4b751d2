// Free decay on a noisy, unevenly sampled damped sine with known T_d and zeta: the best
// estimate within 0.2 % (T_d) and 5 % relative (zeta); the three period methods agree; the
// critical damping uses m + m_a.
#include <gtest/gtest.h>

#include "synthetic.hpp"
#include "wavetank/analysis/decay.hpp"

namespace an = wavetank::analysis;
using namespace wavetank::test;

namespace {
struct Truth {
  double td = 0.334;   // damped period [s] (the seed's experimental decay, sec. 6.3)
  double zeta = 0.06;  // damping ratio [-]
  double a = 0.02;     // release 2 cm above equilibrium [m]
  double eq = 0.1;     // equilibrium level [m]
  double wn() const { return 2 * kPi / (td * std::sqrt(1 - zeta * zeta)); }
};

an::Signal damped(const Truth& tr, double noise_fraction, double jitter, unsigned seed) {
  an::Signal s;
  s.t = time_base(0.0, 1.0 / 240.0, 720, jitter, seed);  // 3 s at ~240 Hz
  const double sg = tr.zeta * tr.wn(), wd = 2 * kPi / tr.td;
  for (double t : s.t) s.x.push_back(tr.eq + tr.a * std::exp(-sg * t) * std::cos(wd * t));
  add_noise(s.x, noise_fraction * tr.a, seed + 100);
  return s;
}
}  // namespace

TEST(Decay, NoisyUnevenDampedSine) {
  const Truth tr;
  for (unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    const auto r = an::analyse_decay(damped(tr, 0.02, 0.3, seed));
    EXPECT_TRUE(r.fit.converged);
    EXPECT_NEAR(r.damped_period, tr.td, 0.002 * tr.td);
    EXPECT_NEAR(r.damping_ratio, tr.zeta, 0.05 * tr.zeta);
    EXPECT_NEAR(r.natural_period, 2 * kPi / tr.wn(), 0.002 * tr.td);
    // The independent estimates: peak to peak, zero crossings, logarithmic decrement.
    EXPECT_NEAR(r.period_peaks, tr.td, 0.01 * tr.td);
    EXPECT_NEAR(r.period_crossings, tr.td, 0.01 * tr.td);
    EXPECT_NEAR(r.damping_ratio_logdec, tr.zeta, 0.1 * tr.zeta);
    EXPECT_NEAR(r.equilibrium, tr.eq, 0.02 * tr.a);
    // The truth lies inside (a generous multiple of) the 95 % interval.
    EXPECT_LT(std::abs(r.fit.damped_period.value - tr.td), 3 * r.fit.damped_period.ci95);
    EXPECT_GT(r.fit.damped_period.ci95, 0.0);
    EXPECT_LT(r.fit.damped_period.ci95, 0.002 * tr.td);
  }
}

TEST(Decay, CleanSineIsExact) {
  const Truth tr;
  const auto r = an::analyse_decay(damped(tr, 0.0, 0.0, 1));
  EXPECT_NEAR(r.damped_period, tr.td, 1e-6);
  EXPECT_NEAR(r.damping_ratio, tr.zeta, 1e-6);
  // The fit's amplitude refers to t0, the first extremum: A(t0) = a exp(-sigma t0).
  EXPECT_NEAR(r.fit.amplitude.value, tr.a * std::exp(-tr.zeta * tr.wn() * r.fit.t0), 1e-6);
  // Log decrement of a damped sine: delta = 2 pi zeta / sqrt(1 - zeta^2).
  EXPECT_NEAR(r.log_decrement, 2 * kPi * tr.zeta / std::sqrt(1 - tr.zeta * tr.zeta), 2e-3);
}

TEST(Decay, CriticalDampingWithAddedMass) {
  const Truth tr;
  an::DecayOptions o;
  o.mass = 0.06078;     // the seed's buoy [kg]
  o.added_mass = 0.03;  // [kg]
  const auto r = an::analyse_decay(damped(tr, 0.0, 0.0, 1), o);
  ASSERT_TRUE(r.critical_damping && r.damping_coefficient && r.stiffness);
  EXPECT_NEAR(*r.critical_damping, 2 * (0.06078 + 0.03) * tr.wn(), 1e-4);
  EXPECT_NEAR(*r.damping_coefficient, tr.zeta * 2 * (0.06078 + 0.03) * tr.wn(), 1e-4);
  EXPECT_NEAR(*r.stiffness, (0.06078 + 0.03) * tr.wn() * tr.wn(), 1e-2);
  o.added_mass.reset();
  const auto r2 = an::analyse_decay(damped(tr, 0.0, 0.0, 1), o);
  EXPECT_FALSE(r2.warnings.empty());
}

TEST(Decay, RejectsNonOscillation) {
  an::Signal s;
  s.t = time_base(0.0, 0.01, 100);
  for (double t : s.t) s.x.push_back(t);
  EXPECT_THROW(an::analyse_decay(s), std::invalid_argument);
}

// A release record as an SPH decay run gives it (bodies.csv at TimeOut 0.005 s): it starts at
// the release crest, decays fast (zeta 0.18) and its rest level drifts by 2 mm while it settles,
// so the last trough lies within a millimetre of the record's mean. Crossings of the mean with
// a hysteresis band lost that trough and found fewer than 3 extrema; turning points by reversal
// find the crests and troughs and the period.
TEST(Decay, ReleaseWithDriftingRestLevel) {
  Truth tr;
  tr.td = 0.356;
  tr.zeta = 0.18;
  an::Signal s;
  s.t = time_base(0.0, 0.005, 181);  // 0 to 0.9 s
  const double sg = tr.zeta * tr.wn(), wd = 2 * kPi / tr.td;
  for (double t : s.t)
    s.x.push_back(0.002 * (1.0 - std::exp(-t / 0.3)) + tr.a * std::exp(-sg * t) * std::cos(wd * t));
  const auto r = an::analyse_decay(s);
  ASSERT_GE(r.extrema.size(), 3u);  // trough, crest, trough (the next crest reverses < 10 %)
  EXPECT_FALSE(r.extrema.front().maximum);  // the release crest at t = 0 is the record's edge
  // The model's constant offset cannot follow the drift: a bias of the order of the drift's
  // share of the amplitude over a period (2 mm of 20 mm over ~1 time constant) in the period.
  EXPECT_NEAR(r.damped_period, tr.td, 0.015 * tr.td);
  EXPECT_NEAR(r.period_peaks, tr.td, 0.03 * tr.td);
}

// The sphere model released by 1e-4 R, sampled at a run's TimeOut (0.005 s) and analysed as a
// record, gives the linear theory's damped period and damping ratio (the cap is linear there).
TEST(Decay, SmallSphereReleaseAnalysesToTheLinearTheory) {
  const auto f = wavetank::wavetheory::floating_sphere_heave(0.0308, 0.06078);
  std::vector<double> t;
  for (int k = 0; k <= 200; ++k) t.push_back(0.005 * k);
  const auto r = an::analyse_sphere_release(f, 1e-4 * f.radius, t);
  EXPECT_NEAR(r.decay.damped_period, f.damped_period, 2e-3 * f.damped_period);
  EXPECT_NEAR(r.decay.damping_ratio, f.damping_ratio, 0.02 * f.damping_ratio);
  EXPECT_NEAR(r.series.x.front(), 1e-4 * f.radius, 1e-12);
  t.front() = -0.1;
  EXPECT_THROW(an::analyse_sphere_release(f, 0.02, t), std::invalid_argument);
}
