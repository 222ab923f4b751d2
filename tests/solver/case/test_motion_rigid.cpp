// DualSPHysics's <motion> chains as rigid motions (bodies/motion.cpp, physics/imposed_motion.hpp):
// chains that mix translations and turns about different axes, with mvcir* in them, against an
// INDEPENDENT oracle: a step-by-step emulation of DualSPHysics's JMotionObj::ProcesTime written
// here from its source (per time step a 4x4 increment matrix, JMatrix4d::MatrixMov /
// MatrixRot about axisp1 -> axisp2 in case axes, applied to the current positions as
// JSphCpu::MoveMatBound does; an mvcir's ref moved p1 = p2 each step; Vel, VelAng, Phase and
// PhaseUni handed over as JMotionMovActive::NextMov). With steps that fall on the movements'
// ends the emulation is exact, so positions agree to rounding. Also: a case worked by hand (a
// 90-degree turn after a translation), velocities against finite differences of the
// positions, mDBC normals turned as MoveMatBound turns them, the CUDA tables' interpolation
// (physics::interpolate_nodes, run here on the host) against the exact motion, and a
// DualSPHysics-style case with a mixed chain run by run_case (what `wavetank run` does) and
// stepped on the CPU.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "case_text.hpp"
#include "wavetank/solver/bodies/motion.hpp"
#include "wavetank/solver/case/read_case.hpp"
#include "wavetank/solver/physics/imposed_motion.hpp"
#include "wavetank/solver/run.hpp"
#include "wavetank/solver/simulation.hpp"

namespace wavetank::solver::test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// ---- The oracle: 4x4 homogeneous matrices (JMatrix4d's conventions) -------------------------

using M4 = std::array<std::array<double, 4>, 4>;
using P3 = std::array<double, 3>;

M4 identity() {
  M4 m{};
  for (int i = 0; i < 4; ++i) m[i][i] = 1.0;
  return m;
}
M4 mul(const M4& a, const M4& b) {
  M4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}
P3 image(const M4& m, const P3& p) {
  P3 r{};
  for (int i = 0; i < 3; ++i) r[i] = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3];
  return r;
}
M4 translation(const P3& d) {
  M4 m = identity();
  for (int i = 0; i < 3; ++i) m[i][3] = d[i];
  return m;
}
/// MatrixRot(ang, p1, p2): a right-handed turn by ang [rad] about the line p1 -> p2, as
/// T(p1) R T(-p1), R the axis-angle matrix (Goldstein 4.62).
M4 rotation(double ang, const P3& p1, const P3& p2) {
  P3 k{p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]};
  const double n = std::sqrt(k[0] * k[0] + k[1] * k[1] + k[2] * k[2]);
  for (double& x : k) x /= n;
  const double c = std::cos(ang), s = std::sin(ang), t = 1.0 - c;
  M4 r = identity();
  r[0] = {t * k[0] * k[0] + c, t * k[0] * k[1] - s * k[2], t * k[0] * k[2] + s * k[1], 0.0};
  r[1] = {t * k[0] * k[1] + s * k[2], t * k[1] * k[1] + c, t * k[1] * k[2] - s * k[0], 0.0};
  r[2] = {t * k[0] * k[2] - s * k[1], t * k[1] * k[2] + s * k[0], t * k[2] * k[2] + c, 0.0};
  return mul(translation(p1), mul(r, translation({-p1[0], -p1[1], -p1[2]})));
}

/// JMatrix4::MatrixRotX/Y/Z (a right-handed turn by ang [rad] about a case axis).
M4 elemental(char axis, double ang) {
  const int i = axis == 'X' ? 0 : axis == 'Y' ? 1 : 2, j = (i + 1) % 3, k = (i + 2) % 3;
  M4 m = identity();
  m[j][j] = std::cos(ang);
  m[j][k] = -std::sin(ang);
  m[k][j] = std::sin(ang);
  m[k][k] = std::cos(ang);
  return m;
}
/// JMatrix4::MatrixRotateCen(center, a1, a2, a3, axes, intrinsic), as written there.
M4 rotate_cen(const P3& c, const P3& a, const std::string& axes, bool intrinsic) {
  M4 r = identity();
  for (int n = 0; n < 3; ++n) {
    if (intrinsic)
      r = mul(r, elemental(axes[std::size_t(n)], a[std::size_t(n)]));
    else
      r = mul(r, elemental(axes[std::size_t(2 - n)], a[std::size_t(2 - n)]));
  }
  return mul(translation(c), mul(r, translation({-c[0], -c[1], -c[2]})));
}
/// JMotionMovActive::DfGetNewPos / DfGetNewAngXYZ: linear between rows, held after the last.
P3 row_value(const std::vector<double>& tt, const std::vector<P3>& v, double t) {
  if (t >= tt.back()) return v.back();
  std::size_t k = 1;
  while (tt[k] < t) ++k;
  const double f = (t - tt[k - 1]) / (tt[k] - tt[k - 1]);
  P3 r{};
  for (int c = 0; c < 3; ++c) r[c] = v[k - 1][c] + f * (v[k][c] - v[k - 1][c]);
  return r;
}

/// One movement as the emulation holds it (angles in radians).
struct Mv {
  enum Kind {
    wait,
    rect,
    rectace,
    rot,
    rotace,
    cir,
    cirace,
    rectsinu,
    rotsinu,
    cirsinu,
    rotadvfile,
    pathfile
  } kind = wait;
  int steps = 0;  ///< duration in emulation steps
  int next = -1;  ///< index of the next movement, -1: none
  P3 vel{}, ace{}, freq{}, ampl{}, phase{};
  double velang = 0.0, aceang = 0.0, freq1 = 0.0, ampl1 = 0.0, phase1 = 0.0;
  bool velini = true, phase_given = true;
  P3 p1{}, p2{}, ref{};
  // rotadvfile / pathfile: the file's rows, the centre, axes and intrinsic flag.
  std::vector<double> times;
  std::vector<P3> angles, pos;
  P3 center{};
  std::string axes = "XYZ";
  bool intrinsic = false;
};

Mv mv(Mv::Kind kind, int steps, int next) {
  Mv m;
  m.kind = kind;
  m.steps = steps;
  m.next = next;
  return m;
}

/// DualSPHysics's objreal under `movs` from `start_steps`, stepped by dt to `steps`: the
/// accumulated transform of the boundary's rest positions (the product of the increments).
M4 emulate(std::vector<Mv> movs, int start_steps, int steps, double dt) {
  M4 total = identity();
  int k = 0, left = movs[0].steps;
  // JMotionMovActive's state.
  P3 vel = movs[0].vel, phase = movs[0].phase;
  double velang = movs[0].velang, phaseuni = movs[0].phase1;
  if (!movs[0].velini) vel = {}, velang = 0.0;
  P3 last_ang = movs[0].angles.empty() ? P3{} : movs[0].angles[0];
  P3 last_pos = movs[0].pos.empty() ? P3{} : movs[0].pos[0];
  for (int n = start_steps; n < steps && k >= 0; ++n) {
    Mv& mv = movs[std::size_t(k)];
    M4 inc = identity();
    switch (mv.kind) {
      case Mv::rotadvfile:
      case Mv::pathfile: {
        // t = timestep - Start + DfTimes[0] + dtmov; RotateXYZ(last, new, center, axes,
        // intrinsic); for a path, the centre moved first and Move(dpos) after.
        const double t = mv.times[0] + (mv.steps - left + 1) * dt;
        const P3 na = row_value(mv.times, mv.angles, t);
        P3 dpos{};
        if (mv.kind == Mv::pathfile) {
          const P3 np = row_value(mv.times, mv.pos, t);
          for (int c = 0; c < 3; ++c) dpos[c] = np[c] - last_pos[c];
          last_pos = np;
          for (int c = 0; c < 3; ++c) mv.center[c] += dpos[c];
        }
        const P3 minus{-last_ang[0], -last_ang[1], -last_ang[2]};
        inc = mul(rotate_cen(mv.center, na, mv.axes, !mv.intrinsic),
                  rotate_cen(mv.center, minus, mv.axes, mv.intrinsic));
        if (mv.kind == Mv::pathfile) inc = mul(inc, translation(dpos));
        last_ang = na;
        break;
      }
      case Mv::wait:
        break;
      case Mv::rect:
        inc = translation({mv.vel[0] * dt, mv.vel[1] * dt, mv.vel[2] * dt});
        break;
      case Mv::rectace: {
        P3 d{};
        for (int c = 0; c < 3; ++c) {
          d[c] = vel[c] * dt + 0.5 * mv.ace[c] * dt * dt;
          vel[c] += mv.ace[c] * dt;
        }
        inc = translation(d);
        break;
      }
      case Mv::rot:
        inc = rotation(mv.velang * dt, mv.p1, mv.p2);
        break;
      case Mv::rotace:
        inc = rotation(velang * dt + 0.5 * mv.aceang * dt * dt, mv.p1, mv.p2);
        velang += mv.aceang * dt;
        break;
      case Mv::cir:
      case Mv::cirace:
      case Mv::cirsinu: {
        double ang = 0.0;
        if (mv.kind == Mv::cir) ang = mv.velang * dt;
        if (mv.kind == Mv::cirace) {
          ang = velang * dt + 0.5 * mv.aceang * dt * dt;
          velang += mv.aceang * dt;
        }
        if (mv.kind == Mv::cirsinu) {
          const double a0 = mv.ampl1 * std::sin(phaseuni);
          phaseuni += mv.freq1 * 2.0 * kPi * dt;
          ang = mv.ampl1 * std::sin(phaseuni) - a0;
        }
        const P3 q = image(rotation(ang, mv.p1, mv.p2), mv.ref);
        inc = translation({q[0] - mv.ref[0], q[1] - mv.ref[1], q[2] - mv.ref[2]});
        mv.ref = q;  // p1 = p2: the ref stays where this movement left it
        break;
      }
      case Mv::rectsinu: {
        P3 d{};
        for (int c = 0; c < 3; ++c)
          if (mv.ampl[c] != 0.0) {
            const double a0 = mv.ampl[c] * std::sin(phase[c]);
            phase[c] += mv.freq[c] * 2.0 * kPi * dt;
            d[c] = mv.ampl[c] * std::sin(phase[c]) - a0;
          }
        inc = translation(d);
        break;
      }
      case Mv::rotsinu: {
        const double a0 = mv.ampl1 * std::sin(phaseuni);
        phaseuni += mv.freq1 * 2.0 * kPi * dt;
        inc = rotation(mv.ampl1 * std::sin(phaseuni) - a0, mv.p1, mv.p2);
        break;
      }
    }
    total = mul(inc, total);  // MoveMatBound: the step's matrix on the current positions
    if (--left == 0) {
      // NextMov: ConfigData sets the new movement's own values (zero where it has none),
      // then one without <velini> / <phase> takes the previous state.
      const P3 vp = vel, php = phase;
      const double vap = velang, phup = phaseuni;
      k = mv.next;
      if (k < 0) break;
      const Mv& nx = movs[std::size_t(k)];
      left = nx.steps;
      const bool has_vel = nx.kind == Mv::rect || nx.kind == Mv::rectace;
      const bool has_velang = nx.kind == Mv::rot || nx.kind == Mv::rotace || nx.kind == Mv::cir ||
                              nx.kind == Mv::cirace;
      vel = has_vel ? nx.vel : P3{};
      velang = has_velang ? nx.velang : 0.0;
      phase = nx.kind == Mv::rectsinu ? nx.phase : P3{};
      phaseuni = nx.kind == Mv::rotsinu || nx.kind == Mv::cirsinu ? nx.phase1 : 0.0;
      if (nx.kind == Mv::rectace && !nx.velini) vel = vp;
      if ((nx.kind == Mv::rotace || nx.kind == Mv::cirace) && !nx.velini) velang = vap;
      if (nx.kind == Mv::rectsinu && !nx.phase_given) phase = php;
      if ((nx.kind == Mv::rotsinu || nx.kind == Mv::cirsinu) && !nx.phase_given) phaseuni = phup;
      // DfConfig: a file movement starts from its first row.
      if (!nx.angles.empty()) last_ang = nx.angles[0];
      if (!nx.pos.empty()) last_pos = nx.pos[0];
    }
  }
  return total;
}

// ---- The code under test --------------------------------------------------------------------

Case with_motion(const std::string& objreal) {
  CaseText t = paddle_tank();
  t.casedef_extra = "<motion><objreal ref=\"10\">" + objreal + "</objreal></motion>";
  return t.read();
}

P3 placed(const Motion& m, double t, const P3& p, P3* u = nullptr) {
  const physics::RigidMotion rm = rigid_motion(sample_motion(m, t), m.axis_point);
  double x[3], v[3];
  physics::place_rigid(rm, p.data(), x, v);
  if (u) *u = {v[0], v[1], v[2]};
  return {x[0], x[1], x[2]};
}

const P3 kPoints[] = {{0.0, 0.0, 0.0}, {0.3, -0.2, 0.5}, {1.0, 1.0, -0.5}, {-0.7, 0.4, 0.9}};

/// Positions of kPoints against the emulation at every `every` steps up to t_end, and the
/// velocities against central differences of the positions (away from the movements' ends,
/// where the velocity jumps).
void expect_as_dualsphysics(const Motion& m, const std::vector<Mv>& movs, double start, double dt,
                            double t_end, const std::vector<double>& ends) {
  const int n0 = int(std::lround(start / dt)), n_end = int(std::lround(t_end / dt));
  double worst = 0.0;
  for (int n = 0; n <= n_end; n += 7) {
    const double t = n * dt;
    const M4 T = emulate(movs, n0, n, dt);
    for (const P3& p : kPoints) {
      const P3 x = placed(m, t, p), y = image(T, p);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(x[c], y[c], 1e-10) << "t = " << t << " axis " << c;
        worst = std::max(worst, std::abs(x[c] - y[c]));
      }
    }
  }
  // The velocity is the time derivative of the position (central differences, h = 1e-6 s:
  // error h^2 |x'''| / 6 < 1e-11 m/s).
  const double h = 1e-6;
  for (double t = start + 0.0123; t < t_end; t += 0.0517) {
    bool near_end = false;
    for (double e : ends) near_end = near_end || std::abs(t - e) < 2 * h;
    if (near_end) continue;
    for (const P3& p : kPoints) {
      P3 u;
      (void)placed(m, t, p, &u);
      const P3 a = placed(m, t - h, p), b = placed(m, t + h, p);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(u[c], (b[c] - a[c]) / (2 * h), 2e-8) << "t = " << t << " axis " << c;
    }
  }
  ::testing::Test::RecordProperty("worst_position_difference_m", std::to_string(worst));
}

// A 90-degree turn after a translation, by hand: 1 m/s along x for 1 s, then 90 deg/s about
// the y axis through the origin (axisp1 (0,0,0) -> axisp2 (0,1,0)) for 1 s. DualSPHysics's
// axis stays where it was written (case axes): the point at the origin, carried to (1, 0, 0),
// swings round the origin, R_y(a) (1, 0, 0) = (cos a, 0, -sin a), not about itself. At 1.5 s
// (a = 45 deg) it is at (0.7071, 0, -0.7071) m with velocity omega x r = (pi/2) (-sin a, 0,
// -cos a); at 2 s at (0, 0, -1) m and at rest (the chain ended); its normal (1, 0, 0) points
// along (0, 0, -1).
TEST(MotionRigid, QuarterTurnAfterATranslationByHand) {
  const Case c = with_motion(R"(<begin mov="1" start="0" />
      <mvrect id="1" duration="1" next="2"><vel x="1" y="0" z="0" /></mvrect>
      <mvrot id="2" duration="1" anglesunits="degrees"><vel ang="90" />
        <axisp1 x="0" y="0" z="0" /><axisp2 x="0" y="1" z="0" /></mvrot>)");
  const Motion& m = c.motions.at(0);
  ASSERT_EQ(m.type, Motion::Type::chain);
  EXPECT_TRUE(m.turns);
  P3 u;
  const P3 x = placed(m, 1.5, {0.0, 0.0, 0.0}, &u);
  const double r = std::sqrt(0.5), w = kPi / 2;
  EXPECT_NEAR(x[0], r, 1e-12);
  EXPECT_NEAR(x[1], 0.0, 1e-12);
  EXPECT_NEAR(x[2], -r, 1e-12);
  EXPECT_NEAR(u[0], -w * r, 1e-12);
  EXPECT_NEAR(u[1], 0.0, 1e-12);
  EXPECT_NEAR(u[2], -w * r, 1e-12);
  const P3 y = placed(m, 0.5, {0.0, 0.0, 0.0}, &u);
  EXPECT_NEAR(y[0], 0.5, 1e-12);
  EXPECT_NEAR(u[0], 1.0, 1e-12);
  const P3 z = placed(m, 2.5, {0.0, 0.0, 0.0}, &u);
  EXPECT_NEAR(z[0], 0.0, 1e-12);
  EXPECT_NEAR(z[2], -1.0, 1e-12);
  for (double v : u) EXPECT_NEAR(v, 0.0, 1e-15);
  const physics::RigidMotion rm = rigid_motion(sample_motion(m, 2.5), m.axis_point);
  const double n0[3] = {1.0, 0.0, 0.0};
  double n[3];
  physics::turn_normal(rm, n0, n);
  EXPECT_NEAR(n[0], 0.0, 1e-12);
  EXPECT_NEAR(n[2], -1.0, 1e-12);
}

// The mixed loop of the tests below: a translation, a turn about z, an mvcir about a tilted
// axis, an mvrotace about the diagonal whose next is `next`.
std::string mixed_loop(const std::string& next) {
  return R"(<begin mov="1" start="0.2" />
      <mvrect id="1" duration="0.3" next="2"><vel x="0.4" y="-0.1" z="0.2" /></mvrect>
      <mvrot id="2" duration="0.5" anglesunits="degrees" next="3"><vel ang="60" />
        <axisp1 x="0.2" y="0.1" z="0" /><axisp2 x="0.2" y="0.1" z="1" /></mvrot>
      <mvcir id="3" duration="0.4" anglesunits="degrees" next="4"><vel ang="-90" />
        <ref x="1" y="0.5" z="0.3" />
        <axisp1 x="0.5" y="0.5" z="0.3" /><axisp2 x="0.6" y="1.5" z="0.5" /></mvcir>
      <mvrotace id="4" duration="0.5" anglesunits="radians" next=")" +
         next + R"("><ace ang="0.5" />
        <axisp1 x="0" y="0" z="0" /><axisp2 x="1" y="1" z="1" /></mvrotace>)";
}

// Translations and turns about three different axes (z, a tilted one, the diagonal), with an
// mvcir in the loop (its ref keeps going round on each run) and an mvrotace that continues the
// mvcir's rate: twice round the loop, against the emulation.
TEST(MotionRigid, MixedChainWithACircleInALoopIsDualSPHysicsOwn) {
  const Case c = with_motion(mixed_loop("5") + R"(<wait id="5" duration="0.2" next="1" />)");
  const Motion& m = c.motions.at(0);
  ASSERT_EQ(m.type, Motion::Type::chain);
  const double dt = 1e-3;
  std::vector<Mv> movs(5);
  movs[0] = mv(Mv::rect, 300, 1);
  movs[0].vel = {0.4, -0.1, 0.2};
  movs[1] = mv(Mv::rot, 500, 2);
  movs[1].velang = 60 * kDeg;
  movs[1].p1 = {0.2, 0.1, 0.0};
  movs[1].p2 = {0.2, 0.1, 1.0};
  movs[2] = mv(Mv::cir, 400, 3);
  movs[2].velang = -90 * kDeg;
  movs[2].ref = {1.0, 0.5, 0.3};
  movs[2].p1 = {0.5, 0.5, 0.3};
  movs[2].p2 = {0.6, 1.5, 0.5};
  movs[3] = mv(Mv::rotace, 500, 4);
  movs[3].aceang = 0.5;
  movs[3].velini = false;
  movs[3].p1 = {0.0, 0.0, 0.0};
  movs[3].p2 = {1.0, 1.0, 1.0};
  movs[4] = mv(Mv::wait, 200, 0);
  std::vector<double> ends;
  for (double e = 0.2; e < 5.0;)
    for (double d : {0.3, 0.5, 0.4, 0.5, 0.2}) ends.push_back(e += d);
  expect_as_dualsphysics(m, movs, 0.2, dt, 4.3, ends);
  // It turns and translates: the origin is neither where it started nor only translated.
  EXPECT_GT(std::abs(turn_angle(sample_motion(m, 0.9), {0.0, 0.0, 1.0})), 0.2);
}

// Sinusoids one after the other: an mvrotsinu, then one about another axis without <phase>
// (it continues the first's phase), an mvrectsinu and one without <phase> (its phases carry,
// the y one from a zero amplitude stays), an mvrectace without <velini> after them (it starts
// at rest: a sinusoid hands over no Vel), and an mvcirsinu and mvcirace about tilted axes.
TEST(MotionRigid, SinusoidsHandOverTheirPhaseAsDualSPHysics) {
  const Case c = with_motion(R"(<begin mov="1" start="0" />
      <mvrotsinu id="1" duration="0.5" anglesunits="degrees" next="2"><freq v="1" /><ampl v="20" />
        <phase v="30" /><axisp1 x="0" y="0.2" z="0.1" /><axisp2 x="1" y="0.2" z="0.1" /></mvrotsinu>
      <mvrotsinu id="2" duration="0.25" anglesunits="degrees" next="3"><freq v="1" /><ampl v="20" />
        <axisp1 x="0.3" y="0" z="0" /><axisp2 x="0.3" y="1" z="0" /></mvrotsinu>
      <mvrectsinu id="3" duration="0.5" anglesunits="degrees" next="4"><freq x="0.5" y="0" z="1" />
        <ampl x="0.1" y="0" z="0.05" /><phase x="0" y="0" z="90" /></mvrectsinu>
      <mvrectsinu id="4" duration="0.5" next="5"><freq x="0.5" y="2" z="1" />
        <ampl x="0.1" y="0.05" z="0.05" /></mvrectsinu>
      <mvrectace id="5" duration="0.5" next="6"><ace x="0.2" y="0" z="-0.1" /></mvrectace>
      <mvcirsinu id="6" duration="0.5" anglesunits="degrees" next="7"><freq v="2" /><ampl v="30" />
        <ref x="0.2" y="0.3" z="0.4" /><axisp1 x="0" y="0" z="0" /><axisp2 x="0.2" y="0.1" z="1" />
      </mvcirsinu>
      <mvcirace id="7" duration="0.4" anglesunits="degrees"><ace ang="45" /><velini ang="10" />
        <ref x="0.2" y="0.3" z="0.4" /><axisp1 x="0" y="0" z="0" /><axisp2 x="1" y="0" z="1" />
      </mvcirace>)");
  const Motion& m = c.motions.at(0);
  const double dt = 1e-3;
  std::vector<Mv> movs(7);
  movs[0] = mv(Mv::rotsinu, 500, 1);
  movs[0].freq1 = 1.0;
  movs[0].ampl1 = 20 * kDeg;
  movs[0].phase1 = 30 * kDeg;
  movs[0].p1 = {0.0, 0.2, 0.1};
  movs[0].p2 = {1.0, 0.2, 0.1};
  movs[1] = movs[0];
  movs[1].steps = 250;
  movs[1].next = 2;
  movs[1].phase_given = false;
  movs[1].phase1 = 0.0;
  movs[1].p1 = {0.3, 0.0, 0.0};
  movs[1].p2 = {0.3, 1.0, 0.0};
  movs[2] = mv(Mv::rectsinu, 500, 3);
  movs[2].freq = {0.5, 0.0, 1.0};
  movs[2].ampl = {0.1, 0.0, 0.05};
  movs[2].phase = {0.0, 0.0, 90 * kDeg};
  movs[3] = mv(Mv::rectsinu, 500, 4);
  movs[3].freq = {0.5, 2.0, 1.0};
  movs[3].ampl = {0.1, 0.05, 0.05};
  movs[3].phase_given = false;
  movs[4] = mv(Mv::rectace, 500, 5);
  movs[4].ace = {0.2, 0.0, -0.1};
  movs[4].velini = false;
  movs[5] = mv(Mv::cirsinu, 500, 6);
  movs[5].freq1 = 2.0;
  movs[5].ampl1 = 30 * kDeg;
  movs[5].phase_given = false;
  movs[5].ref = {0.2, 0.3, 0.4};
  movs[5].p1 = {0.0, 0.0, 0.0};
  movs[5].p2 = {0.2, 0.1, 1.0};
  movs[6] = mv(Mv::cirace, 400, -1);
  movs[6].aceang = 45 * kDeg;
  movs[6].velang = 10 * kDeg;
  movs[6].ref = {0.2, 0.3, 0.4};
  movs[6].p1 = {0.0, 0.0, 0.0};
  movs[6].p2 = {1.0, 0.0, 1.0};
  expect_as_dualsphysics(m, movs, 0.0, dt, 3.6, {0.5, 0.75, 1.25, 1.75, 2.25, 2.75, 3.15});
}

// The mDBC normal turns with the boundary as JSphCpu::MoveMatBound turns it (the image of
// p + n minus the image of p under the step matrices).
TEST(MotionRigid, NormalsTurnAsTheBoundary) {
  const Case c = with_motion(R"(<begin mov="1" start="0" />
      <mvrot id="1" duration="0.5" anglesunits="degrees" next="2"><vel ang="50" />
        <axisp1 x="0.2" y="0" z="0" /><axisp2 x="0.2" y="0" z="1" /></mvrot>
      <mvrect id="2" duration="0.3" next="3"><vel x="0.1" y="0.2" z="0" /></mvrect>
      <mvrot id="3" duration="1" anglesunits="degrees"><vel ang="-70" />
        <axisp1 x="0" y="0" z="0.5" /><axisp2 x="1" y="0" z="0.5" /></mvrot>)");
  const Motion& m = c.motions.at(0);
  std::vector<Mv> movs(3);
  movs[0] = mv(Mv::rot, 500, 1);
  movs[0].velang = 50 * kDeg;
  movs[0].p1 = {0.2, 0.0, 0.0};
  movs[0].p2 = {0.2, 0.0, 1.0};
  movs[1] = mv(Mv::rect, 300, 2);
  movs[1].vel = {0.1, 0.2, 0.0};
  movs[2] = mv(Mv::rot, 1000, -1);
  movs[2].velang = -70 * kDeg;
  movs[2].p1 = {0.0, 0.0, 0.5};
  movs[2].p2 = {1.0, 0.0, 0.5};
  for (double t : {0.3, 0.65, 1.2, 2.0}) {
    const M4 T = emulate(movs, 0, int(std::lround(t / 1e-3)), 1e-3);
    const physics::RigidMotion rm = rigid_motion(sample_motion(m, t), m.axis_point);
    const P3 p{0.1, 0.2, 0.3}, n0{0.0, 0.6, 0.8};
    const P3 a = image(T, p), b = image(T, {p[0] + n0[0], p[1] + n0[1], p[2] + n0[2]});
    double n[3];
    physics::turn_normal(rm, n0.data(), n);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(n[k], b[k] - a[k], 1e-12) << "t = " << t;
  }
}

// <mvrotadvfile> and <mvpathfile> (three angles, and a path, from a file) in a loop with a
// translation: angles about ZYX intrinsic and XYZ extrinsic (DualSPHysics's default), the
// path's centre carried by the path and kept from one run to the next; the file's first row
// is the rest pose and its first time the movement's start. Against the emulation.
TEST(MotionRigid, AngleAndPathFilesAreDualSPHysicsOwn) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "mvpathfile";
  std::filesystem::create_directories(dir);
  // time, ang1..3 [deg]; the path: time, x, y, z [m], ang1..3 [deg].
  std::ofstream(dir / "angles.csv") << "time;a1;a2;a3\n0.5;5;-3;2\n0.8;20;10;-15\n1.2;-10;25;5\n";
  std::ofstream(dir / "path.csv")
      << "t x y z a b c\n0 0.1 0 0 0 0 0\n0.4 0.3 0.1 -0.05 30 -10 5\n0.6 0.2 0.3 0.1 10 20 -30\n";
  CaseText t = paddle_tank();
  t.casedef_extra = R"(<motion><objreal ref="10"><begin mov="1" start="0.1" />
      <mvrotadvfile id="1" duration="0.6" anglesunits="degrees" next="2">
        <file name="angles.csv" /><center x="0.2" y="0.1" z="0.3" />
        <axes value="ZYX" /><intrinsic value="true" /></mvrotadvfile>
      <mvrect id="2" duration="0.2" next="3"><vel x="0.1" y="0" z="-0.2" /></mvrect>
      <mvpathfile id="3" duration="0.7" anglesunits="degrees" next="1">
        <file name="path.csv" /><center x="-0.1" y="0.2" z="0.5" /></mvpathfile>
      </objreal></motion>)";
  const Case c = read_case_text(t.str(), (dir / "case.xml").string(), dir);
  const Motion& m = c.motions.at(0);
  ASSERT_EQ(m.type, Motion::Type::chain);
  EXPECT_EQ(m.segments.at(0).type, Motion::Type::rot_adv_file);
  EXPECT_EQ(m.segments.at(2).type, Motion::Type::path_file);
  const double dt = 1e-3;
  std::vector<Mv> movs(3);
  movs[0] = mv(Mv::rotadvfile, 600, 1);
  movs[0].times = {0.5, 0.8, 1.2};
  movs[0].angles = {{5 * kDeg, -3 * kDeg, 2 * kDeg},
                    {20 * kDeg, 10 * kDeg, -15 * kDeg},
                    {-10 * kDeg, 25 * kDeg, 5 * kDeg}};
  movs[0].center = {0.2, 0.1, 0.3};
  movs[0].axes = "ZYX";
  movs[0].intrinsic = true;
  movs[1] = mv(Mv::rect, 200, 2);
  movs[1].vel = {0.1, 0.0, -0.2};
  movs[2] = mv(Mv::pathfile, 700, 0);
  movs[2].times = {0.0, 0.4, 0.6};
  movs[2].pos = {{0.1, 0.0, 0.0}, {0.3, 0.1, -0.05}, {0.2, 0.3, 0.1}};
  movs[2].angles = {
      {0.0, 0.0, 0.0}, {30 * kDeg, -10 * kDeg, 5 * kDeg}, {10 * kDeg, 20 * kDeg, -30 * kDeg}};
  movs[2].center = {-0.1, 0.2, 0.5};
  std::vector<double> ends;
  for (double e = 0.1; e < 4.0;)
    for (double d : {0.6, 0.2, 0.7}) ends.push_back(e += d);
  // Rows fall inside the movements too (kinks of the rates): away from them as well.
  for (double e = 0.1; e < 4.0; e += 1.5)
    for (double r : {0.3, 0.7, 1.2, 1.3}) ends.push_back(e + r);
  expect_as_dualsphysics(m, movs, 0.1, dt, 3.3, ends);
}

// Bad angle and path files' settings: refused naming the element and what was expected.
TEST(MotionRigid, BadAngleFileSettingsAreRefused) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "mvrotadvfile_bad";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "a.csv") << "0 0 0 0 0 0 0\n1 1 2 3 4 5 6\n";
  const std::pair<std::string, std::string> bad[] = {
      {R"(<mvrotadvfile id="1" duration="1" anglesunits="degrees"><file name="a.csv" />
        <center x="0" y="0" z="0" /><axes value="XYW" /></mvrotadvfile>)",
       "expected three of X, Y, Z"},
      {R"(<mvpathfile id="1" duration="1" anglesunits="degrees"><file name="a.csv" />
        <center x="0" y="0" z="0" /><movecenter value="false" /></mvpathfile>)",
       "movecenter false"},
      {R"(<mvpathfile id="1" duration="1" anglesunits="degrees"><file name="a.csv" />
        </mvpathfile>)",
       "center"},
  };
  for (const auto& [xml, says] : bad) {
    SCOPED_TRACE(xml);
    CaseText t = paddle_tank();
    t.casedef_extra =
        R"(<motion><objreal ref="10"><begin mov="1" start="0" />)" + xml + "</objreal></motion>";
    try {
      (void)read_case_text(t.str(), (dir / "case.xml").string(), dir);
      ADD_FAILURE() << "accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("case.xml:"), std::string::npos) << e.what();
    }
  }
}

// The CUDA backend's motion tables, evaluated here on the host: nodes h apart of the mixed
// chain above, interpolated (physics::interpolate_nodes) a fraction of the way between two
// nodes inside one movement, within 1e-10 m of the exact placement (the bound of
// interpolate_nodes's comment: the rotation vector of a turn about one axis is the Hermite of
// its angle, the translation's fourth derivative is small); and a motion turning about a
// moving axis (exp(t a) exp(t b), the case for J_l^-1) within the h^4 bound.
TEST(MotionRigid, TableInterpolationIsWithinItsBound) {
  const Case c = with_motion(mixed_loop("1"));
  const Motion& m = c.motions.at(0);
  const double h = 2e-3;
  const physics::V3 centre{m.axis_point[0], m.axis_point[1], m.axis_point[2]};
  double worst = 0.0;
  // Node pairs well inside each movement (mvrect, mvrot, mvcir, mvrotace, the second loop).
  for (double t0 : {0.31, 0.7, 1.2, 1.6, 2.05, 2.4}) {
    double n0[physics::kNodeSize], n1[physics::kNodeSize];
    physics::write_node(rigid_motion(sample_motion(m, t0), m.axis_point), n0);
    physics::write_node(rigid_motion(sample_motion(m, t0 + h), m.axis_point), n1);
    for (double s : {0.25, 0.5, 0.8}) {
      const physics::RigidMotion rm = physics::interpolate_nodes(n0, n1, s, h, centre);
      for (const P3& p : kPoints) {
        double x[3], u[3];
        physics::place_rigid(rm, p.data(), x, u);
        P3 v;
        const P3 y = placed(m, t0 + s * h, p, &v);
        for (int k = 0; k < 3; ++k) {
          EXPECT_NEAR(x[k], y[k], 1e-10) << "t = " << t0 + s * h;
          EXPECT_NEAR(u[k], v[k], 1e-5) << "t = " << t0 + s * h;
          worst = std::max(worst, std::abs(x[k] - y[k]));
        }
      }
    }
  }
  ::testing::Test::RecordProperty("worst_table_position_error_m", std::to_string(worst));
  // R(t) = exp(t a) exp(t b): omega = a + R_a b (case axes), an axis that moves. With h = 0.01
  // s and |a|, |b| ~ 1 rad/s the bound is ~ h^4 / 384 rad; without the end rate's J_l^-1 the
  // error would be ~ 2 h^3 |omega x omega'| / 27 (1e-7 rad).
  const physics::V3 a{0.3, -0.8, 0.5}, b{0.9, 0.2, -0.4};
  auto pose = [&](double t) {
    physics::RigidMotion r;
    const physics::Quat qa = physics::qrotation(physics::scale(t, a));
    r.q = physics::qmul(qa, physics::qrotation(physics::scale(t, b)));
    r.omega = physics::add(a, physics::qrotate(qa, b));
    return r;
  };
  const double hh = 0.01;
  for (double t0 : {0.0, 0.37, 1.9}) {
    double n0[physics::kNodeSize], n1[physics::kNodeSize];
    physics::write_node(pose(t0), n0);
    physics::write_node(pose(t0 + hh), n1);
    for (double s : {0.3, 0.5, 0.9}) {
      const physics::RigidMotion got = physics::interpolate_nodes(n0, n1, s, hh, {});
      const physics::RigidMotion want = pose(t0 + s * hh);
      const physics::V3 err =
          physics::rotation_vector(physics::qmul(got.q, physics::qconj(want.q)));
      EXPECT_LT(std::sqrt(physics::dot(err, err)), 1e-9) << "t = " << t0 + s * hh;
    }
  }
}

// A DualSPHysics-style case with a mixed chain (tests/data/solver/case/mixed_chain_2d.xml):
// run_case (what `wavetank run` does) accepts it and runs it on the CPU, and the stepped
// simulation holds the paddle's particles where the emulation puts them.
TEST(MotionRigid, ACaseWithAMixedChainRuns) {
  const std::string file =
      std::string(WAVETANK_SOURCE_DIR) + "/tests/data/solver/case/mixed_chain_2d.xml";
  const Case c = read_case(file);
  ASSERT_EQ(c.motions.size(), 1u);
  ASSERT_EQ(c.motions[0].type, Motion::Type::chain);
  const auto out = std::filesystem::path(::testing::TempDir()) / "mixed_chain_run";
  std::filesystem::remove_all(out);
  RunOptions o;
  o.out = out;
  o.t_max = 0.02;
  o.snapshots = false;
  const RunResult r = run_case(c, o);
  EXPECT_NEAR(r.t_end, 0.02, 1e-3);
  // The file's chain: from 0.01 s, 0.1 s at (0.05, 0, 0.02) m/s, then 40 deg/s about the y
  // axis through (-0.03, 0, 0.25) m for 0.15 s, then 0.1 s of mvcir and 0.15 s of mvrotace.
  std::vector<Mv> movs(4);  // on a 1e-5 s grid
  movs[0] = mv(Mv::rect, 10000, 1);
  movs[0].vel = {0.05, 0.0, 0.02};
  movs[1] = mv(Mv::rot, 15000, 2);
  movs[1].velang = 40 * kDeg;
  movs[1].p1 = {-0.03, 0.0, 0.25};
  movs[1].p2 = {-0.03, 1.0, 0.25};
  movs[2] = mv(Mv::cir, 10000, 3);
  movs[2].velang = -60 * kDeg;
  movs[2].ref = {-0.03, 0.0, 0.3};
  movs[2].p1 = {-0.03, 0.0, 0.25};
  movs[2].p2 = {-0.03, 1.0, 0.25};
  movs[3] = mv(Mv::rotace, 15000, -1);
  movs[3].aceang = 100 * kDeg;
  movs[3].velini = false;
  movs[3].p1 = {0.0, 0.0, 0.0};
  movs[3].p2 = {0.0, -1.0, 0.0};
  Simulation sim(c, SimulationOptions{2});
  for (double t_check : {0.08, 0.19, 0.3}) {
    while (sim.time() < t_check) sim.step();
    // The emulation on a 1e-5 s grid to the step's time (rounded: the positions move by
    // < 0.1 m/s x 5e-6 s between).
    const double t = sim.time();
    const M4 T = emulate(movs, 1000, int(std::lround(t / 1e-5)), 1e-5);
    const ParticleState& s = sim.state();
    std::size_t n = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.motion[i] < 0) continue;
      const P3 y = image(T, {s.x_ref[i], s.y_ref[i], s.z_ref[i]});
      EXPECT_NEAR(s.x[i], y[0], 1e-6) << "t = " << t;
      EXPECT_NEAR(s.y[i], y[1], 1e-12) << "t = " << t;
      EXPECT_NEAR(s.z[i], y[2], 1e-6) << "t = " << t;
      ++n;
    }
    EXPECT_GT(n, 20u);
  }
}

}  // namespace
}  // namespace wavetank::solver::test
