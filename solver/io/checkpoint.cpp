// The checkpoint format of both backends (io/checkpoint.hpp): a versioned block with an
// FNV-1a 64-bit checksum of its payload, so that a truncated or altered file is refused.
#include "wavetank/solver/io/checkpoint.hpp"

#include <cstring>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "wavetank/solver/backend.hpp"

namespace wavetank::solver {

namespace {
constexpr char kMagic[8] = {'W', 'T', 'C', 'K', 'P', 'T', '0', '2'};
constexpr std::uint32_t kVersion = 1;

/// FNV-1a 64 (Fowler, Noll, Vo), continued from `h`.
std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

struct Writer {
  std::string buf;
  template <typename T>
  void put(const T& v) {
    buf.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <typename T>
  void put_vec(const std::vector<T>& v) {
    put(std::uint64_t(v.size()));
    if (!v.empty()) buf.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
};

struct Reader {
  const std::string& buf;
  std::size_t pos = 0;
  void need(std::size_t n) const {
    if (n > buf.size() - pos) throw std::runtime_error("checkpoint: payload ends early");
  }
  template <typename T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, buf.data() + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  template <typename T>
  void get_vec(std::vector<T>& v) {
    const auto n = get<std::uint64_t>();
    if (n > (buf.size() - pos) / sizeof(T))
      throw std::runtime_error("checkpoint: payload ends early");
    v.resize(n);
    if (n > 0) std::memcpy(v.data(), buf.data() + pos, n * sizeof(T));  // no null memcpy
    pos += n * sizeof(T);
  }
};

/// The counters in their order in the payload (D: Diagnostics or const Diagnostics).
template <typename D, typename F>
void for_each_field(D& d, F&& f) {
  f(d.steps);
  f(d.dt_min_hits);
  f(d.dt_min_streak);
  f(d.excluded_position);
  f(d.excluded_density);
  f(d.excluded_nan);
  f(d.initial_fluid);
  f(d.last_dt);
  f(d.max_fluid_speed);
}

}  // namespace

std::uint64_t case_fingerprint(const Case& c) {
  const InitialParticles& p = c.particles;
  std::uint64_t h = fnv1a(nullptr, 0);
  const std::uint64_t n = p.size(), nb = c.floatings.size(), nl = c.moorings ? 1 : 0;
  h = fnv1a(&n, sizeof n, h);
  h = fnv1a(&c.dp, sizeof c.dp, h);
  h = fnv1a(&c.constants.h, sizeof c.constants.h, h);
  h = fnv1a(&c.constants.c0, sizeof c.constants.c0, h);
  h = fnv1a(p.position.data(), p.position.size() * sizeof(Vec3), h);
  h = fnv1a(p.kind.data(), p.kind.size() * sizeof(ParticleKind), h);
  h = fnv1a(p.mk.data(), p.mk.size() * sizeof(std::uint32_t), h);
  h = fnv1a(&nb, sizeof nb, h);
  return fnv1a(&nl, sizeof nl, h);
}

void write_checkpoint(std::ostream& out, const Case& c, const CheckpointState& s) {
  Writer w;
  w.put(case_fingerprint(c));
  w.put(s.t);
  w.put(s.next_dt);
  for_each_field(s.diagnostics, [&w](const auto& v) { w.put(v); });
  w.put_vec(s.id);
  for (const auto* v : {&s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz, &s.rho}) w.put_vec(*v);
  w.put_vec(s.bodies);
  w.put_vec(s.body_normal_id);
  for (const auto* v : {&s.body_nx, &s.body_ny, &s.body_nz}) w.put_vec(*v);
  w.put_vec(s.lines);
  w.put_vec(s.sps_strain);
  w.put_vec(s.verlet_prev);
  w.put(s.verlet_count);
  out.write(kMagic, sizeof kMagic);
  out.write(reinterpret_cast<const char*>(&kVersion), sizeof kVersion);
  const std::uint64_t n = w.buf.size(), sum = fnv1a(w.buf.data(), w.buf.size());
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  out.write(w.buf.data(), std::streamsize(n));
  out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
  if (!out) throw std::runtime_error("checkpoint: write failed");
}

CheckpointState read_checkpoint(std::istream& in, const Case& c) {
  char magic[8];
  in.read(magic, sizeof magic);
  if (!in || std::memcmp(magic, kMagic, sizeof magic) != 0)
    throw std::runtime_error(
        "checkpoint: not a wavetank checkpoint of this format (bad magic; files written before "
        "the format common to both backends are not read: run the case again from its start)");
  std::uint32_t ver = 0;
  in.read(reinterpret_cast<char*>(&ver), sizeof ver);
  if (!in || ver != kVersion)
    throw std::runtime_error("checkpoint: version " + std::to_string(ver) +
                             " not supported (this build reads version " +
                             std::to_string(kVersion) + ")");
  std::uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  if (!in || n > (std::uint64_t(1) << 40)) throw std::runtime_error("checkpoint: bad size");
  std::string buf(n, '\0');
  in.read(buf.data(), std::streamsize(n));
  std::uint64_t sum = 0;
  in.read(reinterpret_cast<char*>(&sum), sizeof sum);
  if (!in) throw std::runtime_error("checkpoint: file is truncated");
  if (sum != fnv1a(buf.data(), buf.size()))
    throw std::runtime_error("checkpoint: checksum mismatch (corrupt)");
  Reader r{buf};
  if (r.get<std::uint64_t>() != case_fingerprint(c))
    throw std::runtime_error(
        "checkpoint: written for another case (its particles, dp, h, c0, bodies or lines "
        "differ from this case's)");
  CheckpointState s;
  s.t = r.get<double>();
  s.next_dt = r.get<double>();
  for_each_field(s.diagnostics, [&r](auto& v) { v = r.get<std::remove_cvref_t<decltype(v)>>(); });
  r.get_vec(s.id);
  for (auto* v : {&s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz, &s.rho}) r.get_vec(*v);
  r.get_vec(s.bodies);
  r.get_vec(s.body_normal_id);
  for (auto* v : {&s.body_nx, &s.body_ny, &s.body_nz}) r.get_vec(*v);
  r.get_vec(s.lines);
  if (r.pos < buf.size()) r.get_vec(s.sps_strain);  // absent in files of artificial-only builds
  if (r.pos < buf.size()) {                         // absent in files of builds without Verlet
    r.get_vec(s.verlet_prev);
    s.verlet_count = r.get<std::uint64_t>();
  }
  if (r.pos != buf.size()) throw std::runtime_error("checkpoint: trailing bytes in the payload");
  check_checkpoint(s, c);
  return s;
}

void check_checkpoint(const CheckpointState& s, const Case& c) {
  const std::size_t n = s.id.size(), np = c.particles.size();
  for (const auto* v : {&s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz, &s.rho})
    if (v->size() != n) throw std::runtime_error("checkpoint: particle arrays of unequal length");
  std::vector<std::uint8_t> seen(np, 0);
  for (std::uint32_t i : s.id) {
    if (i >= np || seen[i])
      throw std::runtime_error("checkpoint: particle id " + std::to_string(i) +
                               (i >= np ? " is not in the case" : " appears twice"));
    seen[i] = 1;
  }
  for (std::size_t i = 0; i < np; ++i)
    if (c.particles.kind[i] != ParticleKind::fluid && !seen[i])
      throw std::runtime_error("checkpoint: boundary particle " + std::to_string(i) +
                               " is missing (boundary particles are never excluded)");
  const std::size_t nn = s.body_normal_id.size();
  for (const auto* v : {&s.body_nx, &s.body_ny, &s.body_nz})
    if (v->size() != nn) throw std::runtime_error("checkpoint: body normals of unequal length");
  for (std::uint32_t i : s.body_normal_id)
    if (i >= np || c.particles.kind[i] != ParticleKind::floating)
      throw std::runtime_error("checkpoint: normal of particle " + std::to_string(i) +
                               ", which is not a floating body's");
  const bool sps = c.parameters.visco_treatment == ViscoTreatment::laminar_sps;
  if (!s.sps_strain.empty() && s.sps_strain.size() != 6 * n)
    throw std::runtime_error("checkpoint: " + std::to_string(s.sps_strain.size()) +
                             " SPS strain-rate components for " + std::to_string(n) +
                             " particles (expected six each)");
  if (sps && s.sps_strain.empty())
    throw std::runtime_error(
        "checkpoint: the case asks for laminar + SPS viscosity (ViscoTreatment 2) but the "
        "checkpoint was written by a run with artificial viscosity (it holds no SPS strain "
        "rates): resume with the ViscoTreatment it was written with, or start again");
  const bool verlet = c.parameters.step == StepAlgorithm::verlet;
  if (!s.verlet_prev.empty() && s.verlet_prev.size() != 4 * n)
    throw std::runtime_error("checkpoint: " + std::to_string(s.verlet_prev.size()) +
                             " Verlet previous-step values for " + std::to_string(n) +
                             " particles (expected four each)");
  if (verlet != !s.verlet_prev.empty())
    throw std::runtime_error(
        std::string("checkpoint: the case asks for ") +
        (verlet ? "Verlet (StepAlgorithm 1) but the checkpoint was written by a symplectic run"
                : "the symplectic scheme (StepAlgorithm 2) but the checkpoint was written by a "
                  "Verlet run") +
        ": resume with the StepAlgorithm it was written with, or start again");
  if (verlet && s.verlet_count >= std::uint64_t(c.parameters.verlet_steps))
    throw std::runtime_error("checkpoint: Verlet step counter " + std::to_string(s.verlet_count) +
                             " is not below VerletSteps (" +
                             std::to_string(std::uint64_t(c.parameters.verlet_steps)) +
                             "): written with another VerletSteps");
  std::uint64_t fluid = 0;
  for (std::uint32_t i : s.id) fluid += c.particles.kind[i] == ParticleKind::fluid ? 1 : 0;
  const Diagnostics& d = s.diagnostics;
  if (d.excluded() > d.initial_fluid || fluid != d.initial_fluid - d.excluded())
    throw std::runtime_error(
        "checkpoint: holds " + std::to_string(fluid) + " fluid particles, its counters say " +
        std::to_string(d.initial_fluid) + " less " + std::to_string(d.excluded()) + " excluded");
}

void Backend::save(std::ostream& out) const { write_checkpoint(out, case_def(), export_state()); }

void Backend::load(std::istream& in) { import_state(read_checkpoint(in, case_def())); }

double initial_peak(const Gauge& g) { return g.type == Gauge::Type::velocity ? 0.0 : -1e300; }

}  // namespace wavetank::solver
