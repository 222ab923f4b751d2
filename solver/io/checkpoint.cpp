// Checkpoints of the simulation state: a versioned binary block with an FNV-1a 64-bit
// checksum of its payload, so that a truncated or altered file is refused.
//   "WTSIMCK1" | u32 version | u64 payload bytes | payload | u64 FNV-1a(payload)
// The payload is the time, the next dt, the counters, every persistent particle array in
// its current (cell) order, and the floating bodies with their mooring lines, so a restored
// run continues bitwise as if never stopped.
#include <cstring>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>

#include "wavetank/solver/simulation.hpp"

namespace wavetank::solver {

namespace {
constexpr char kMagic[8] = {'W', 'T', 'S', 'I', 'M', 'C', 'K', '1'};
constexpr std::uint32_t kVersion = 3;  // 2: floating bodies and mooring lines; 3: DtMin streak

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : s) {
    h ^= ch;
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
    buf.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
};

struct Reader {
  const std::string& buf;
  std::size_t pos = 0;
  void need(std::size_t n) const {
    if (pos + n > buf.size()) throw std::runtime_error("checkpoint: payload ends early");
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
    need(n * sizeof(T));
    v.resize(n);
    std::memcpy(v.data(), buf.data() + pos, n * sizeof(T));
    pos += n * sizeof(T);
  }
};

}  // namespace

void Simulation::save(std::ostream& out) const {
  Writer w;
  w.put(std::uint64_t(case_.particles.size()));
  w.put(case_.dp);
  w.put(case_.constants.h);
  w.put(t_);
  w.put(dt_next_);
  w.put(diag_.steps);
  w.put(diag_.dt_min_hits);
  w.put(diag_.dt_min_streak);
  w.put(diag_.excluded_position);
  w.put(diag_.excluded_density);
  w.put(diag_.excluded_nan);
  w.put(diag_.initial_fluid);
  w.put(diag_.last_dt);
  w.put(diag_.max_fluid_speed);
  for_each_persistent_array(s_, [&w](const auto& v) { w.put_vec(v); });
  w.put_vec(bodies_.checkpoint());
  out.write(kMagic, sizeof(kMagic));
  const std::uint32_t ver = kVersion;
  out.write(reinterpret_cast<const char*>(&ver), sizeof(ver));
  const std::uint64_t n = w.buf.size();
  out.write(reinterpret_cast<const char*>(&n), sizeof(n));
  out.write(w.buf.data(), std::streamsize(n));
  const std::uint64_t sum = fnv1a(w.buf);
  out.write(reinterpret_cast<const char*>(&sum), sizeof(sum));
  if (!out) throw std::runtime_error("checkpoint: write failed");
}

void Simulation::load(std::istream& in) {
  char magic[8];
  in.read(magic, sizeof(magic));
  if (!in || std::memcmp(magic, kMagic, sizeof(magic)) != 0)
    throw std::runtime_error("checkpoint: not a wavetank simulation checkpoint (bad magic)");
  std::uint32_t ver = 0;
  in.read(reinterpret_cast<char*>(&ver), sizeof(ver));
  if (!in || ver != kVersion)
    throw std::runtime_error("checkpoint: version " + std::to_string(ver) +
                             " not supported (expected " + std::to_string(kVersion) + ")");
  std::uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof(n));
  if (!in || n > (std::uint64_t(1) << 40)) throw std::runtime_error("checkpoint: bad size");
  std::string buf(n, '\0');
  in.read(buf.data(), std::streamsize(n));
  std::uint64_t sum = 0;
  in.read(reinterpret_cast<char*>(&sum), sizeof(sum));
  if (!in) throw std::runtime_error("checkpoint: file is truncated");
  if (sum != fnv1a(buf)) throw std::runtime_error("checkpoint: checksum mismatch (corrupt)");
  Reader r{buf};
  const auto np = r.get<std::uint64_t>();
  const auto dp = r.get<double>();
  const auto h = r.get<double>();
  if (np != case_.particles.size() || dp != case_.dp || h != case_.constants.h)
    throw std::runtime_error(
        "checkpoint: written for another case (particle count, dp or h "
        "differ from this case's)");
  t_ = r.get<double>();
  dt_next_ = r.get<double>();
  diag_.steps = r.get<std::uint64_t>();
  diag_.dt_min_hits = r.get<std::uint64_t>();
  diag_.dt_min_streak = r.get<std::uint64_t>();
  diag_.excluded_position = r.get<std::uint64_t>();
  diag_.excluded_density = r.get<std::uint64_t>();
  diag_.excluded_nan = r.get<std::uint64_t>();
  diag_.initial_fluid = r.get<std::uint64_t>();
  diag_.last_dt = r.get<double>();
  diag_.max_fluid_speed = r.get<double>();
  ParticleState s;
  for_each_persistent_array(s, [&r](auto& v) { r.get_vec(v); });
  std::vector<double> bodies;
  r.get_vec(bodies);
  bodies_.set_checkpoint(bodies);
  const std::size_t m = s.x.size();
  for (auto* v : {&s.x0, &s.y0, &s.z0, &s.vx0, &s.vy0, &s.vz0, &s.rho0, &s.ax, &s.ay, &s.az, &s.ar})
    v->assign(m, 0.0);
  s_ = std::move(s);
  // Rebuild the cell list in the saved order (a stable sort keeps equal-cell order).
  sort_into_cells();
}

}  // namespace wavetank::solver
