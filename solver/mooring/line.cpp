// The lumped-mass line: node forces and the semi-implicit Euler step. Formulas follow Hall &
// Goupee (2015), Ocean Eng. 104, sec. 2 (eq. numbers below), and MoorDyn v1 / MoorDynPlus
// (ILine::DoRHS) for the seabed contact and friction.
#include "wavetank/solver/mooring/line.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/core.h>

#include "vec3.hpp"

namespace wavetank::solver::mooring {

using namespace detail;

namespace {

void require(bool ok, const LineConfig& c, const std::string& what) {
  if (!ok) throw std::invalid_argument(fmt::format("mooring {}: {}", c.name, what));
}

// Fraction of a segment below the free surface z_fs, linear in the node heights (MoorDyn's
// VOF scalar F, here the exact wetted fraction of the straight segment).
double wetted_fraction(double za, double zb, double z_fs) {
  const double lo = std::min(za, zb), hi = std::max(za, zb);
  if (hi <= z_fs) return 1.0;
  if (lo >= z_fs) return 0.0;
  return (z_fs - lo) / (hi - lo);
}

}  // namespace

Line::Line(const LineConfig& config, const MooringEnvironment& env) : config_(config), env_(env) {
  const LineProperties& p = config.props;
  require(std::isfinite(p.ea) && p.ea > 0.0, config, fmt::format("EA must be > 0 N, got {}", p.ea));
  require(std::isfinite(p.diameter) && p.diameter > 0.0, config,
          fmt::format("diameter must be > 0 m, got {}", p.diameter));
  require(std::isfinite(p.mass_per_length) && p.mass_per_length > 0.0, config,
          fmt::format("massDenInAir must be > 0 kg/m, got {}", p.mass_per_length));
  require(std::isfinite(p.length) && p.length > 0.0, config,
          fmt::format("length must be > 0 m, got {}", p.length));
  require(p.segments >= 1 && p.segments <= 100000, config,
          fmt::format("segments must be between 1 and 100000, got {}", p.segments));
  require(p.can >= 0.0 && p.cat >= 0.0, config, "can and cat must be >= 0");
  require(p.cdn >= 0.0 && p.cdt >= 0.0, config, "cdn and cdt must be >= 0");
  require(std::isfinite(p.ba), config, "ba must be finite");
  require(p.break_tension >= 0.0, config, "breaktension must be >= 0 N");

  n_ = p.segments;
  l_ = p.length / n_;
  area_ = std::numbers::pi / 4.0 * p.diameter * p.diameter;
  // BA < 0 is -zeta: BA = zeta (L/N) sqrt(EA w) (MoorDyn user guide, "Model stability and
  // segment damping"; MoorDynPlus ILine::Setup: c = zeta L/N sqrt(E rho), BA = c A).
  ba_ = p.ba < 0.0 ? -p.ba * l_ * std::sqrt(p.ea * p.mass_per_length) : p.ba;

  const double depth = config.water_depth >= 0.0 ? config.water_depth : env.water_depth;
  require(depth > 0.0, config, fmt::format("water depth must be > 0 m, got {}", depth));
  seabed_z_ = env.free_surface - depth;
  require(std::isfinite(env.seabed_dzdx) && std::isfinite(env.seabed_dzdy), config,
          "the seabed slope must be finite");
  bed_n_ = Vec3{-env.seabed_dzdx, -env.seabed_dzdy, 1.0};
  bed_n_ = (1.0 / norm(bed_n_)) * bed_n_;
  require(seabed_penetration(config.anchor) <= 1e-12, config,
          fmt::format(
              "the anchor (z = {} m) is below the seabed (z = {} m = freesurface - "
              "waterDepth{})",
              config.anchor[2], seabed_height(config.anchor[0], config.anchor[1]),
              env.seabed_dzdx != 0.0 || env.seabed_dzdy != 0.0 ? " + dzdx x + dzdy y there" : ""));
  const Vec3 span = config.fairlead - config.anchor;
  require(norm(span) > 0.0, config, "anchor and fairlead are at the same point");

  r_.resize(n_ + 1);
  v_.assign(n_ + 1, Vec3{});
  for (int i = 0; i <= n_; ++i) r_[i] = config.anchor + (static_cast<double>(i) / n_) * span;
  force_.assign(n_ + 1, Vec3{});
  bed_.assign(n_ + 1, Vec3{});
  accel_.assign(n_ + 1, Vec3{});
  seg_axial_.assign(n_, 0.0);
  seg_wet_.assign(n_, 1.0);
  seg_vec_.assign(n_, Vec3{});
}

double Line::seabed_height(double x, double y) const {
  return seabed_z_ + env_.seabed_dzdx * x + env_.seabed_dzdy * y;
}

double Line::seabed_penetration(const Vec3& r) const {
  // The vertical gap to the plane times n_z is the distance along the normal.
  return (seabed_height(r[0], r[1]) - r[2]) * bed_n_[2];
}

double Line::wet_weight_per_length() const {
  return (config_.props.mass_per_length - env_.rho_w * area_) * env_.gravity;
}

void Line::set_state(const std::vector<Vec3>& r, const std::vector<Vec3>& v) {
  if (r.size() != r_.size() || v.size() != v_.size())
    throw std::invalid_argument(fmt::format("mooring {}: set_state needs {} nodes, got {} and {}",
                                            config_.name, r_.size(), r.size(), v.size()));
  r_ = r;
  v_ = v;
}

void Line::set_fairlead(const Vec3& r, const Vec3& v) {
  r_.back() = r;
  v_.back() = v;
}

// MoorDyn's end tensions (Line::getNodeTen(N) / getNodeTen(0), MoorDyn_GetLineFairTen): the
// axial force T + C of the end segment, not the net force on the end node.
double Line::fairlead_tension() const { return std::abs(seg_axial_.back()); }
double Line::anchor_tension() const { return std::abs(seg_axial_.front()); }

void Line::set_anchor(const Vec3& r, const Vec3& v) {
  r_.front() = r;
  v_.front() = v;
}

std::array<Vec3, 3> Line::end_mass(bool fairlead) const {
  const LineProperties& p = config_.props;
  const Vec3 t = fairlead ? r_[n_] - r_[n_ - 1] : r_[1] - r_[0];
  const Vec3 q = norm(t) > 0.0 ? (1.0 / norm(t)) * t : Vec3{0.0, 0.0, 1.0};
  const double m = p.mass_per_length * 0.5 * l_;
  const double vol = area_ * 0.5 * l_ * seg_wet_[fairlead ? std::size_t(n_ - 1) : 0];
  std::array<Vec3, 3> mm{};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      mm[a][b] = (a == b ? m + env_.rho_w * vol * p.can : 0.0) +
                 env_.rho_w * vol * (p.cat - p.can) * q[a] * q[b];
  return mm;
}

double Line::potential_energy() const {
  const LineProperties& p = config_.props;
  double e = 0.0;
  std::vector<double> wet(n_);
  for (int i = 0; i < n_; ++i) {
    const double stretch = std::max(norm(r_[i + 1] - r_[i]) - l_, 0.0);
    e += 0.5 * p.ea / l_ * stretch * stretch;
    wet[i] = wetted_fraction(r_[i][2], r_[i + 1][2], env_.free_surface);
  }
  for (int i = 0; i <= n_; ++i) {
    const double len = (i == 0 || i == n_) ? 0.5 * l_ : l_;
    const double wet_len = 0.5 * l_ * ((i > 0 ? wet[i - 1] : 0.0) + (i < n_ ? wet[i] : 0.0));
    e += (p.mass_per_length * len - env_.rho_w * area_ * wet_len) * env_.gravity * r_[i][2];
    const double pen = std::max(seabed_penetration(r_[i]), 0.0);
    e += 0.5 * env_.k_bot * p.diameter * len * pen * pen;
  }
  return e;
}

void Line::evaluate(std::vector<Vec3>& accel) {
  const LineProperties& p = config_.props;
  const double rho_w = env_.rho_w, g = env_.gravity, d = p.diameter;
  const double cdn = p.cdn * drag_scale_, cdt = p.cdt * drag_scale_;
  accel.assign(n_ + 1, Vec3{});

  // Segments: tension only when stretched (eq. 2: T = EA (1/l - 1/l_s) (r_{i+1} - r_i)) and
  // internal damping on the strain rate (eq. 3: C = BA (dl_s/dt / l) unit vector).
  for (int i = 0; i < n_; ++i) {
    const Vec3 dr = r_[i + 1] - r_[i];
    const double ls = norm(dr);
    if (!(ls > 0.0) || !std::isfinite(ls))
      throw std::runtime_error(fmt::format(
          "mooring {}: segment {} has length {} m (nodes coincide or the state is not finite): "
          "the line went unstable; reduce dtM",
          config_.name, i, ls));
    const Vec3 u = (1.0 / ls) * dr;
    const double ls_dot = dot(u, v_[i + 1] - v_[i]);
    // A slack segment carries no tension, but its internal damping acts whatever the strain,
    // as in MoorDyn v1/v2 and MoorDynPlus (Line::getStateDeriv: Td = BA ldstr / l qs for every
    // segment), so that the model is MoorDyn's.
    const double tension = ls > l_ ? p.ea * (ls - l_) / l_ : 0.0;
    const double damping = ba_ * ls_dot / l_;
    seg_axial_[i] = tension + damping;
    seg_vec_[i] = seg_axial_[i] * u;
    seg_wet_[i] = wetted_fraction(r_[i][2], r_[i + 1][2], env_.free_surface);
  }

  touched_ = false;
  for (int i = 0; i <= n_; ++i) {
    // Length and wetted length attributed to the node: half of each adjacent segment.
    const double len = (i == 0 || i == n_) ? 0.5 * l_ : l_;
    const double wet_len =
        0.5 * l_ * ((i > 0 ? seg_wet_[i - 1] : 0.0) + (i < n_ ? seg_wet_[i] : 0.0));
    // Unit tangent: between the neighbours, or along the end segment (MoorDyn).
    const Vec3 tangent = i == 0    ? r_[1] - r_[0]
                         : i == n_ ? r_[n_] - r_[n_ - 1]
                                   : r_[i + 1] - r_[i - 1];
    // A fold (neighbours at one point) has no tangent: fall back to the segment before, then z.
    Vec3 q{0.0, 0.0, 1.0};
    if (norm(tangent) > 0.0) {
      q = (1.0 / norm(tangent)) * tangent;
    } else if (i > 0 && norm(r_[i] - r_[i - 1]) > 0.0) {
      q = (1.0 / norm(r_[i] - r_[i - 1])) * (r_[i] - r_[i - 1]);
    }

    Vec3 f{};
    if (i < n_) f += seg_vec_[i];
    if (i > 0) f -= seg_vec_[i - 1];
    // Wet weight (eq. 4): dry weight minus buoyancy of the wetted volume.
    f[2] -= (p.mass_per_length * len - rho_w * area_ * wet_len) * g;
    // Morison drag in still water (eqs. 6-7): transverse on d l, tangential on pi d l.
    const Vec3 vrel = -1.0 * v_[i];
    const Vec3 vq = dot(vrel, q) * q;
    const Vec3 vp = vrel - vq;
    f += (0.5 * rho_w * cdn * d * wet_len * norm(vp)) * vp;
    f += (0.5 * rho_w * cdt * std::numbers::pi * d * wet_len * norm(vq)) * vq;
    // Seabed: spring-damper per contact area d l along the bed's normal n (Hall & Goupee 2015
    // eq. 9, vertical on a flat bed), and MoorDynPlus's saturated-damping friction against
    // the velocity along the bed: F = min-switch(mu fricDamp |v_t|, mu |B_n|).
    Vec3 b{};
    const double pen = seabed_penetration(r_[i]);
    if (pen > 0.0) {
      touched_ = true;
      const Vec3& n = bed_n_;
      const double vn = dot(v_[i], n);
      const double bn = (pen * env_.k_bot - vn * env_.c_bot) * d * len;
      b = bn * n;
      const double mu = env_.friction_coefficient;
      if (mu > 0.0) {
        const double f_max = std::abs(bn) * mu;
        const Vec3 vt = v_[i] - vn * n;
        const double vh = norm(vt);
        double f_fric = vh * mu * env_.fric_damp;
        if (f_fric > env_.stat_dyn_fric_scale * f_max) f_fric = f_max;
        if (vh > 0.0) b -= (f_fric / vh) * vt;
      }
    }
    bed_[i] = b;
    f += b;
    force_[i] = f;

    if (i == 0 || i == n_) continue;
    // Mass matrix (eq. 5): m I + rho_w V [Can (I - q q^T) + Cat q q^T] = alpha I + beta q q^T,
    // inverted in closed form: (1/alpha) (I - beta / (alpha + beta) q q^T).
    const double m = p.mass_per_length * len;
    const double vol = area_ * wet_len;
    const double alpha = m + rho_w * vol * p.can;
    const double beta = rho_w * vol * (p.cat - p.can);
    const double fq = dot(f, q);
    accel[i] = (1.0 / alpha) * (f - (beta / (alpha + beta) * fq) * q);
  }
}

void Line::advance(double h, const Vec3& r_fair, const Vec3& v_fair) {
  evaluate(accel_);
  for (int i = 1; i < n_; ++i) {
    v_[i] += h * accel_[i];
    r_[i] += h * v_[i];
  }
  r_.back() = r_fair;
  v_.back() = v_fair;
}

}  // namespace wavetank::solver::mooring
