// The lumped-mass lines against MoorDyn-C v2.7.1 under the same prescribed fairlead motion
// (label validation). The references in data/ were computed by MoorDyn-C itself, driven
// through its C API (MoorDyn_Init, then MoorDyn_Step with the fairlead's position and
// velocity, one dtM per call so that every interval maximum is at full resolution); data/
// README.md gives the version, commit and command. The motion is a surge
// d(t) = A (1 - cos(2 pi t / T)), zero velocity at t = 0, piecewise linear over 1 ms outer
// steps in both codes; MoorDyn started from its own initial state held at rest for a while,
// ours from the static solve.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "helpers.hpp"
#include "wavetank/analysis/readers.hpp"
#include "wavetank/solver/mooring/mooring_system.hpp"
#include "wavetank/solver/mooring/moorings_xml.hpp"
#include "wavetank/solver/mooring/prescribed_motion.hpp"

namespace {

using namespace mooring_test;
namespace an = wavetank::analysis;

const std::string kData = MOORING_TEST_DATA;

const an::Channel& channel(const an::TimeSeries& ts, const std::string& name) {
  for (const an::Channel& c : ts.channels)
    if (c.name == name) return c;
  throw std::runtime_error(ts.source + ": no column " + name);
}

// The surge of the references, sampled every 1 ms (the outer step of both codes).
mr::PrescribedMotion surge(double amplitude, double period, double t_max) {
  mr::PrescribedMotion m;
  m.source = "surge";
  const long n = std::lround(t_max / 1e-3) + 1;
  for (long k = 0; k <= n; ++k) {
    const double t = 1e-3 * double(k);
    m.t.push_back(t);
    m.displacement.push_back(
        {amplitude * (1.0 - std::cos(2.0 * std::numbers::pi * t / period)), 0.0, 0.0});
  }
  return m;
}

// Our run: static initial state, then the motions (one per body); one sample per output
// interval.
std::vector<mr::MooringSample> run(mr::MooringSystem& sys,
                                   const std::vector<mr::PrescribedMotion>& motions, double t_max,
                                   double dt_out) {
  mr::StandaloneOptions o;
  o.t_max = t_max;
  o.dt_out = dt_out;
  o.dt_outer = 1e-3;
  std::vector<mr::MooringSample> out;
  const mr::StandaloneResult r =
      mr::run_standalone(sys, motions, o, [&](const mr::MooringSample& s) { out.push_back(s); });
  EXPECT_TRUE(r.relaxation.static_converged);
  return out;
}

std::vector<mr::MooringSample> run(mr::MooringSystem& sys, const mr::PrescribedMotion& motion,
                                   double t_max, double dt_out) {
  return run(sys, std::vector<mr::PrescribedMotion>{motion}, t_max, dt_out);
}

mr::MooringConfig read_xml(const std::string& path, const std::vector<mr::MooringBody>& bodies) {
  pugi::xml_document doc;
  if (!doc.load_file(path.c_str())) throw std::runtime_error("cannot parse " + path);
  mr::MooringReadContext ctx;
  ctx.source = path;
  ctx.gravity = 9.81;
  ctx.rho_w = 1025.0;
  ctx.bodies = bodies;
  return mr::read_moorings(doc.child("moorings"), ctx);
}

struct Comparison {
  double worst_relative = 0.0;  ///< largest |ours - ref| / ref over the compared intervals
  double worst_time = 0.0;
  double worst_relative_above_half = 0.0;  ///< the same where ref > peak / 2
  double worst_absolute = 0.0;             ///< largest |ours - ref| [N]
  double worst_absolute_time = 0.0;
  double rms = 0.0;   ///< RMS of ours - ref [N]
  double peak = 0.0;  ///< the reference's largest interval maximum [N]
};

// The fairlead interval maxima from t_from on (ours against the reference's).
Comparison compare_peaks(const std::vector<mr::MooringSample>& ours, const an::TimeSeries& ref,
                         std::size_t line, double t_from, bool fairlead) {
  const an::Channel& c =
      channel(ref, "line" + std::to_string(line) + (fairlead ? "_fairlead_peak" : "_anchor_peak"));
  EXPECT_EQ(ours.size(), ref.time.size());
  Comparison cmp;
  double sum2 = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < std::min(ours.size(), ref.time.size()); ++k) {
    EXPECT_NEAR(ours[k].t, ref.time[k], 1e-9);
    if (ref.time[k] < t_from - 1e-9) continue;
    const mr::EndTensions& e = ours[k].tensions.at(line);
    const double mine = fairlead ? e.fairlead_peak : e.anchor_peak;
    const double theirs = c.values[k];
    const double rel = std::abs(mine - theirs) / theirs;
    if (rel > cmp.worst_relative) cmp.worst_relative = rel, cmp.worst_time = ref.time[k];
    if (std::abs(mine - theirs) > cmp.worst_absolute)
      cmp.worst_absolute = std::abs(mine - theirs), cmp.worst_absolute_time = ref.time[k];
    sum2 += (mine - theirs) * (mine - theirs);
    cmp.peak = std::max(cmp.peak, theirs);
    ++n;
  }
  cmp.rms = std::sqrt(sum2 / std::max(n, 1));
  for (std::size_t k = 0; k < std::min(ours.size(), ref.time.size()); ++k) {
    if (ref.time[k] < t_from - 1e-9 || c.values[k] <= 0.5 * cmp.peak) continue;
    const mr::EndTensions& e = ours[k].tensions.at(line);
    const double mine = fairlead ? e.fairlead_peak : e.anchor_peak;
    cmp.worst_relative_above_half =
        std::max(cmp.worst_relative_above_half, std::abs(mine - c.values[k]) / c.values[k]);
  }
  return cmp;
}

TEST(MoorDynReference, StudyLineSnappedTautBySurgeAndHeave) {
  // Case (a): the seed case's line as the case file gives it (2 mm nylon, EA = 4995 N, 5
  // segments, buoyant, dtM = 1e-6 s); the buoy surges 0 to 3 cm and heaves 0 to 0.6 cm over
  // the wave period 0.9 s, which snaps the slack line taut once a period.
  const an::TimeSeries ref = an::read_csv(kData + "/study_line_moordyn.csv");
  const mr::MooringCase mc = mr::read_mooring_case(kData + "/nanociem_moored_waveC.xml");
  mr::MooringSystem sys(mc.config);
  mr::PrescribedMotion m = surge(0.015, 0.9, 3.0);
  for (Vec3& d : m.displacement) d[2] = 0.2 * d[0];
  const auto ours = run(sys, m, 3.0, 0.02);
  ASSERT_FALSE(ours.empty());
  // After the first period (MoorDyn's start is its line still creeping up, ours the static
  // equilibrium), the interval maxima every 0.02 s within 2 %: of the peak for every
  // interval, and of their own value for the intervals with a snap (above half the peak).
  for (const bool fairlead : {true, false}) {
    SCOPED_TRACE(fairlead ? "fairlead" : "anchor");
    const Comparison c = compare_peaks(ours, ref, 0, 0.9, fairlead);
    EXPECT_LT(c.worst_absolute, 0.02 * c.peak) << "at t = " << c.worst_absolute_time << " s";
    EXPECT_LT(c.worst_relative_above_half, 0.02) << "at t = " << c.worst_time << " s";
    EXPECT_GT(c.peak, 10.0);  // the snaps: tens of newtons
  }
}

TEST(MoorDynReference, GroundedChainCatenaryUnderSurge) {
  // Case (b): 60 m of chain, 20 segments, 20 m of water, surge 0 to 3 m over T = 10 s.
  const an::TimeSeries ref = an::read_csv(kData + "/grounded_chain_moordyn.csv");
  mr::MooringSystem sys(reference_chain(20));
  const auto ours = run(sys, surge(1.5, 10.0, 30.0), 30.0, 0.1);
  ASSERT_FALSE(ours.empty());
  // Pretension within 0.5 %: MoorDyn's fairlead tension, and the net force on the body.
  const double t0 = channel(ref, "line0_fairlead_tension").values[0];
  EXPECT_NEAR(ours[0].tensions[0].fairlead, t0, 0.005 * t0);
  EXPECT_NEAR(ours[0].tensions[0].anchor, channel(ref, "line0_anchor_tension").values[0],
              0.005 * t0);
  const Vec3 f0 = ours[0].tensions[0].fairlead_force;
  EXPECT_NEAR(f0[0], channel(ref, "point0_fx").values[0], 0.005 * t0);
  EXPECT_NEAR(f0[2], channel(ref, "point0_fz").values[0], 0.005 * t0);
  // After the first period (the start-up), every 0.1 s interval maximum within 2 % and their
  // RMS difference within 2 % of the peak, at the fairlead and at the anchor.
  for (const bool fairlead : {true, false}) {
    SCOPED_TRACE(fairlead ? "fairlead" : "anchor");
    const Comparison c = compare_peaks(ours, ref, 0, 10.0, fairlead);
    EXPECT_LT(c.worst_relative, 0.02) << "at t = " << c.worst_time << " s";
    EXPECT_LT(c.rms, 0.02 * c.peak);
  }
}

TEST(MoorDynReference, ThreeLineSpreadMooringOfAMovingBody) {
  // Case (c): three chains as in (b) at 0, 120 and 240 degrees around a body, fairleads 5 m
  // from its centre; the body surges 0 to 3 m and sways 0 to 1.5 m over T = 10 s, so one line
  // goes slack and the others are pulled.
  const an::TimeSeries ref = an::read_csv(kData + "/spread_mooring_moordyn.csv");
  mr::MooringConfig c = reference_chain(20);
  c.bodies[0].centre = {0.0, 0.0, -5.0};
  const mr::LineConfig proto = c.lines[0];
  c.lines.clear();
  for (int k = 0; k < 3; ++k) {
    const double th = 2.0 * std::numbers::pi * k / 3.0;
    mr::LineConfig l = proto;
    l.name = "line " + std::to_string(k);
    l.anchor = {60.0 * std::cos(th), 60.0 * std::sin(th), -20.0};
    l.fairlead = {5.0 * std::cos(th), 5.0 * std::sin(th), -5.0};
    c.lines.push_back(l);
  }
  mr::MooringSystem sys(c);
  mr::PrescribedMotion m = surge(1.5, 10.0, 30.0);
  for (Vec3& d : m.displacement) d[1] = 0.5 * d[0];
  const auto ours = run(sys, m, 30.0, 0.1);
  ASSERT_FALSE(ours.empty());
  // Every line's tension within 3 %: the pretension, then after the first period each 0.1 s
  // interval maximum at both ends within 3 % of that line's peak and within 3 % of its own
  // value where above half the peak (the slackening line's anchor at its lowest, a third of
  // its peak, differs by 3-4 % of its own value).
  for (std::size_t i = 0; i < 3; ++i) {
    SCOPED_TRACE("line " + std::to_string(i));
    const double t0 = channel(ref, "line" + std::to_string(i) + "_fairlead_tension").values[0];
    EXPECT_NEAR(ours[0].tensions[i].fairlead, t0, 0.03 * t0);
    for (const bool fairlead : {true, false}) {
      SCOPED_TRACE(fairlead ? "fairlead" : "anchor");
      const Comparison cmp = compare_peaks(ours, ref, i, 10.0, fairlead);
      EXPECT_LT(cmp.worst_absolute, 0.03 * cmp.peak) << "at t = " << cmp.worst_absolute_time;
      EXPECT_LT(cmp.worst_relative_above_half, 0.03);
      EXPECT_LT(cmp.rms, 0.03 * cmp.peak);
    }
  }
  // The net force on the body: the sum of the three fairlead forces, against MoorDyn's
  // forces on the three coupled points, at the last row.
  const std::size_t last = ours.size() - 1;
  for (int a = 0; a < 3; ++a) {
    double mine = 0.0, theirs = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
      mine += ours[last].tensions[i].fairlead_force[std::size_t(a)];
      theirs += channel(ref, "point" + std::to_string(i) + "_f" + "xyz"[a]).values[last];
      scale = std::max(scale, ours[last].tensions[i].fairlead);
    }
    EXPECT_NEAR(mine, theirs, 0.03 * scale) << "component "
                                            << "xyz"[a];
  }
}

// Case (d): the comparison of a clump weight system with MoorDyn-C's reference.
void check_clump(mr::MooringSystem& sys) {
  const an::TimeSeries ref = an::read_csv(kData + "/clump_weight_moordyn.csv");
  const auto ours = run(sys, surge(1.5, 10.0, 30.0), 30.0, 0.1);
  ASSERT_FALSE(ours.empty());
  // The static state: both lines' end tensions within 0.5 % of the upper line's pretension.
  const double t0 = channel(ref, "line1_fairlead_tension").values[0];
  for (std::size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE("line " + std::to_string(i));
    const std::string l = "line" + std::to_string(i);
    EXPECT_NEAR(ours[0].tensions[i].fairlead, channel(ref, l + "_fairlead_tension").values[0],
                0.005 * t0);
    EXPECT_NEAR(ours[0].tensions[i].anchor, channel(ref, l + "_anchor_tension").values[0],
                0.005 * t0);
    // After the first period, every 0.1 s interval maximum within 2 % of the line's peak.
    for (const bool fairlead : {true, false}) {
      SCOPED_TRACE(fairlead ? "fairlead" : "anchor");
      const Comparison cmp = compare_peaks(ours, ref, i, 10.0, fairlead);
      EXPECT_LT(cmp.worst_absolute, 0.02 * cmp.peak) << "at t = " << cmp.worst_absolute_time;
      EXPECT_LT(cmp.rms, 0.02 * cmp.peak);
    }
  }
}

TEST(MoorDynReference, ClumpWeightOnAFreeConnectionPoint) {
  // Case (d): a 1000 kg, 0.1 m^3 clump (CdA 0.5 m^2, Ca 1) on a free connection point between
  // two chains as in (b): anchor at (-60, 0, -20) - 30 m, 15 segments - clump - 35 m,
  // 15 segments - fairlead at (0, 0, -5); surge 0 to 3 m over T = 10 s.
  mr::MooringConfig c = reference_chain(15);
  c.points.push_back({"anchor", {-60.0, 0.0, -20.0}, true, 0.0, 0.0, 0.0, 0.0});
  c.points.push_back({"clump", {-32.0, 0.0, -17.0}, false, 1000.0, 0.1, 0.5, 1.0});
  mr::LineConfig lower = c.lines[0], upper = c.lines[0];
  lower.name = "line 0";
  lower.props.length = 30.0;
  lower.anchor_point = 0;
  lower.fairlead_point = 1;
  upper.name = "line 1";
  upper.props.length = 35.0;
  upper.anchor_point = 1;
  c.lines = {lower, upper};
  mr::MooringSystem sys(c);
  check_clump(sys);
}

TEST(MoorDynReference, ClumpWeightOnAConnectOfTheMoorDynPlusXml) {
  // Case (d) written in MoorDynPlus's XML (data/clump_weight_moordynplus.xml): the clump is a
  // <connects><connect conref="1" M V><coeffini cda ca/> that the two lines' <connect
  // conref="1"/> attach to, the anchor a <fixconnection>.
  const mr::MooringConfig c = read_xml(kData + "/clump_weight_moordynplus.xml",
                                       {mr::MooringBody{1, {0.0, 0.0, -5.0}, -1.0}});
  ASSERT_EQ(c.points.size(), 1u);
  ASSERT_EQ(c.lines.size(), 2u);
  EXPECT_TRUE(c.warnings.empty());  // M and V given: nothing to say
  mr::MooringSystem sys(c);
  check_clump(sys);
}

TEST(MoorDynReference, ChainBetweenTwoBodiesOneOfThemMoving) {
  // Case (e): a 50 m chain (as in (b), 20 segments) between body 1 at (-20, 0, -6) and body 2
  // at (20, 0, -4), read from MoorDynPlus's XML (two <vesselconnection>); body 1, at the
  // line's node 0, moves 0 to 3 m outward and 0 to 1 m up over T = 10 s, body 2 is held.
  // MoorDyn-C: the same line between two coupled points, only the first moved.
  const an::TimeSeries ref = an::read_csv(kData + "/two_bodies_moordyn.csv");
  const mr::MooringConfig c = read_xml(
      kData + "/two_bodies_moordynplus.xml",
      {mr::MooringBody{1, {-20.0, 0.0, -6.0}, -1.0}, mr::MooringBody{2, {20.0, 0.0, -4.0}, -1.0}});
  ASSERT_EQ(c.lines.size(), 1u);
  ASSERT_TRUE(c.lines[0].anchor_on_body);
  mr::MooringSystem sys(c);
  ASSERT_EQ(sys.config().bodies[0].ref, 1u);
  mr::PrescribedMotion m1 = surge(-1.5, 10.0, 30.0), m2 = surge(0.0, 10.0, 30.0);
  for (Vec3& d : m1.displacement) d[2] = -d[0] / 3.0;
  const auto ours = run(sys, {m1, m2}, 30.0, 0.1);
  ASSERT_FALSE(ours.empty());
  const double t0 = channel(ref, "line0_fairlead_tension").values[0];
  EXPECT_NEAR(ours[0].tensions[0].fairlead, t0, 0.005 * t0);
  EXPECT_NEAR(ours[0].tensions[0].anchor, channel(ref, "line0_anchor_tension").values[0],
              0.005 * t0);
  for (const bool fairlead : {true, false}) {
    SCOPED_TRACE(fairlead ? "fairlead (body 2)" : "anchor end (body 1)");
    const Comparison cmp = compare_peaks(ours, ref, 0, 10.0, fairlead);
    EXPECT_LT(cmp.worst_absolute, 0.02 * cmp.peak) << "at t = " << cmp.worst_absolute_time;
    EXPECT_LT(cmp.rms, 0.02 * cmp.peak);
  }
  // The force on each body, every row: MoorDyn's force on each coupled point, within 2 % of
  // the pretension. Body 1 feels the net force on node 0, body 2 that on node N.
  double worst = 0.0;
  for (std::size_t k = 0; k < ours.size(); ++k)
    for (int a = 0; a < 3; ++a) {
      const std::string ax(1, "xyz"[a]);
      worst = std::max(worst, std::abs(ours[k].tensions[0].anchor_force[std::size_t(a)] -
                                       channel(ref, "point0_f" + ax).values[k]));
      worst = std::max(worst, std::abs(ours[k].tensions[0].fairlead_force[std::size_t(a)] -
                                       channel(ref, "point1_f" + ax).values[k]));
    }
  EXPECT_LT(worst, 0.02 * t0);
}

}  // namespace
