// Motion travel against the simulation domain (motion_travel.hpp).
#include "motion_travel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <fmt/core.h>

#include "wavetank/solver/bodies/motion.hpp"
#include "wavetank/wavetheory/madsen.hpp"

namespace wavetank::solver::detail {

namespace {

/// The element that defines the motion of mkbound `mk`: the <piston> for a paddle, else the
/// <objreal ref=mk>; the root when neither is found.
pugi::xml_node motion_element(const XmlSource& src, std::uint32_t mk, bool piston) {
  const pugi::xml_node root = src.root();
  if (piston)
    for (pugi::xml_node p :
         root.child("execution").child("special").child("wavepaddles").children("piston"))
      if (p.child("mkbound").attribute("value").as_int(-1) == static_cast<int>(mk)) return p;
  for (pugi::xml_node o : root.child("casedef").child("motion").children("objreal"))
    if (o.attribute("ref").as_int(-1) == static_cast<int>(mk)) return o;
  return root;
}

}  // namespace

void check_motion_travel(const XmlSource& src, const Case& c) {
  const Parameters& par = c.parameters;
  const InitialParticles& P = c.particles;
  for (const Motion& m : c.motions) {
    // A turning motion's displacement is its centre's, not its particles' travel: checked
    // for translations only.
    if (m.type == Motion::Type::none || m.turns) continue;
    // Rest bounding box of this mk's particles.
    const std::uint32_t mk = m.mkbound + c.mk_bound_first;
    Vec3 lo{}, hi{};
    bool any = false;
    for (std::size_t i = 0; i < P.position.size(); ++i) {
      if (P.kind[i] != ParticleKind::moving || P.mk[i] != mk) continue;
      for (std::size_t a = 0; a < 3; ++a) {
        lo[a] = any ? std::min(lo[a], P.position[i][a]) : P.position[i][a];
        hi[a] = any ? std::max(hi[a], P.position[i][a]) : P.position[i][a];
      }
      any = true;
    }
    if (!any) continue;
    // The displacement sampled over the run: 200 samples per period of the motion (1000 over
    // the run at least), and every row of a motion file.
    double period = par.time_max;
    if (m.type == Motion::Type::piston_wave) period = m.wave_period;
    if (m.type == Motion::Type::rect_sinusoidal)
      for (std::size_t a = 0; a < 3; ++a)
        if (m.frequency[a] > 0.0) period = std::min(period, 1.0 / m.frequency[a]);
    const double n_samples =
        std::clamp(200.0 * par.time_max / std::max(period, 1e-9), 1000.0, 200000.0);
    const auto n = static_cast<std::size_t>(n_samples);
    std::vector<double> times;
    for (std::size_t k = 0; k <= n; ++k) times.push_back(par.time_max * double(k) / double(n));
    for (double t : m.file_time) times.push_back(m.start + t);
    for (double t : times) {
      if (t < 0.0 || t > par.time_max) continue;
      const Vec3 d = sample_motion(m, t).displacement;
      for (std::size_t a = 0; a < 3; ++a) {
        const char axis = "xyz"[a];
        // Tolerance 2h: the solver keeps boundary particles that leave the domain (only fluid is
        // excluded) and its cell grid reaches beyond it, so a paddle at the domain's edge may
        // back off by a little; by more than the kernel support it leaves the grid.
        const double tol = 2.0 * c.constants.h;
        const bool below = lo[a] + d[a] < par.domain_min[a] - tol;
        const bool above = hi[a] + d[a] > par.domain_max[a] + tol;
        if (!below && !above) continue;
        const bool piston = m.type == Motion::Type::piston_wave;
        std::string why;
        if (piston) {
          const auto mp = wavetheory::madsen_from_height(m.wave_height, m.wave_period, m.depth,
                                                         m.wave_phase, m.ramp, m.wave_order >= 2);
          why = fmt::format(
              " (stroke S0 = {:.4g} m for H = {:g} m, T = {:g} s, d = {:g} m, Biesel H/S0 = "
              "{:.3g})",
              mp.stroke, m.wave_height, m.wave_period, m.depth, mp.biesel);
        }
        throw std::invalid_argument(fmt::format(
            "{}: the motion of mkbound {}{} takes its particles to {} = {:.4g} m at t = {:.4g} s, "
            "outside the simulation domain [{:.4g}, {:.4g}] m by more than 2h = {:.3g} m; expected "
            "a "
            "motion that stays inside it (a smaller {}, or a larger domain: <definition> or "
            "<simulationdomain>)",
            src.where(motion_element(src, m.mkbound, piston)), m.mkbound, why, axis,
            below ? lo[a] + d[a] : hi[a] + d[a], t, par.domain_min[a], par.domain_max[a], tol,
            piston ? "waveheight or a shorter waveperiod" : "amplitude"));
      }
    }
  }
}

}  // namespace wavetank::solver::detail
