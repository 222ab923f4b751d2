// CSV series of floating bodies and mooring lines (see io/body_series.hpp for the columns).
#include "wavetank/solver/io/body_series.hpp"

#include <fmt/format.h>

#include "wavetank/solver/bodies/floating.hpp"
#include "wavetank/solver/mooring/mooring_system.hpp"

namespace wavetank::solver::io {

std::string bodies_header(const FloatingBodies& b) {
  std::string h = "t [s]";
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::uint32_t mk = b.def(k).mkbound;
    auto group = [&](const char* const* names, const char* unit) {
      for (int i = 0; names[i]; ++i) h += fmt::format(",{}(mk{}) [{}]", names[i], mk, unit);
    };
    const char* pos[] = {"x", "y", "z", nullptr};
    const char* vel[] = {"vx", "vy", "vz", nullptr};
    const char* omg[] = {"wx", "wy", "wz", nullptr};
    const char* qua[] = {"qw", "qx", "qy", "qz", nullptr};
    const char* frc[] = {"fx", "fy", "fz", nullptr};
    const char* mom[] = {"mx", "my", "mz", nullptr};
    const char* mfr[] = {"mooring_fx", "mooring_fy", "mooring_fz", nullptr};
    group(pos, "m");
    group(vel, "m/s");
    group(omg, "rad/s");
    group(qua, "-");
    group(frc, "N");
    group(mom, "N m");
    if (b.moorings()) group(mfr, "N");
  }
  return h;
}

void write_bodies_row(std::ostream& out, double t, const FloatingBodies& b) {
  out << t;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const BodyState& s = b.state(k);
    const BodyLoads& l = b.loads(k);
    for (const physics::V3& v : {s.centre, s.velocity, s.omega})
      out << ',' << v.x << ',' << v.y << ',' << v.z;
    out << ',' << s.q.w << ',' << s.q.x << ',' << s.q.y << ',' << s.q.z;
    for (const physics::V3& v : {l.fluid_force, l.fluid_moment})
      out << ',' << v.x << ',' << v.y << ',' << v.z;
    if (b.moorings())
      out << ',' << l.mooring_force.x << ',' << l.mooring_force.y << ',' << l.mooring_force.z;
  }
  out << '\n';
}

std::string tensions_header(const mooring::MooringSystem& m) {
  std::string h = "t [s]";
  for (std::size_t i = 0; i < m.line_count(); ++i)
    h += fmt::format(
        ",line{0}_fairlead_tension [N],line{0}_anchor_tension [N],line{0}_fairlead_peak [N],"
        "line{0}_anchor_peak [N]",
        i);
  return h;
}

void write_tensions_row(std::ostream& out, double t, const mooring::MooringSystem& m) {
  out << t;
  for (const mooring::EndTensions& e : m.tensions())
    out << ',' << e.fairlead << ',' << e.anchor << ',' << e.fairlead_peak << ',' << e.anchor_peak;
  out << '\n';
}

}  // namespace wavetank::solver::io
