// VTK XML .vtu writer (see vtu_writer.hpp for the format reference).
#include "wavetank/solver/io/vtu_writer.hpp"

#include <array>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <fmt/core.h>

#include "wavetank/solver/physics/eos.hpp"

namespace wavetank::solver::io {

namespace {

constexpr char kB64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/// Streams bytes out as base64 (RFC 4648), carrying partial triples between calls.
class Base64Out {
 public:
  explicit Base64Out(std::ostream& os) : os_(os) {}
  void put(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      buf_[fill_++] = p[i];
      if (fill_ == 3) emit(3);
    }
  }
  void finish() {
    if (fill_ > 0) emit(fill_);
  }

 private:
  void emit(int n) {
    if (n < 3) std::memset(buf_.data() + n, 0, static_cast<std::size_t>(3 - n));
    const unsigned v = (unsigned{buf_[0]} << 16) | (unsigned{buf_[1]} << 8) | unsigned{buf_[2]};
    char out[4] = {kB64[(v >> 18) & 63], kB64[(v >> 12) & 63], n > 1 ? kB64[(v >> 6) & 63] : '=',
                   n > 2 ? kB64[v & 63] : '='};
    line_.append(out, 4);
    if (line_.size() >= 1 << 16) {
      os_ << line_;
      line_.clear();
    }
    fill_ = 0;
  }
  std::ostream& os_;
  std::array<unsigned char, 3> buf_{};
  int fill_ = 0;
  std::string line_;

 public:
  ~Base64Out() { os_ << line_; }
};

template <class T>
const char* vtk_type() {
  if constexpr (std::is_same_v<T, double>) return "Float64";
  if constexpr (std::is_same_v<T, float>) return "Float32";
  if constexpr (std::is_same_v<T, std::int32_t>) return "Int32";
  if constexpr (std::is_same_v<T, std::int64_t>) return "Int64";
  if constexpr (std::is_same_v<T, std::uint32_t>) return "UInt32";
  if constexpr (std::is_same_v<T, std::uint8_t>) return "UInt8";
}

/// Writes one <DataArray> of n tuples of `components` values of type T produced by get(i, c).
template <class T, class Get>
void data_array(std::ostream& os, const std::string& name, int components, std::size_t n,
                VtuEncoding enc, Get get) {
  os << "<DataArray type=\"" << vtk_type<T>() << "\" Name=\"" << name << "\"";
  if (components > 1) os << " NumberOfComponents=\"" << components << "\"";
  os << " format=\"" << (enc == VtuEncoding::ascii ? "ascii" : "binary") << "\">\n";
  if (enc == VtuEncoding::ascii) {
    for (std::size_t i = 0; i < n; ++i) {
      for (int c = 0; c < components; ++c) {
        const T v = get(i, c);
        if constexpr (std::is_floating_point_v<T>) {
          os << fmt::format("{:.17g}", v);
        } else {
          os << +v;
        }
        os << (c + 1 < components ? ' ' : '\n');
      }
    }
  } else {
    Base64Out b64(os);
    const std::uint64_t bytes = n * static_cast<std::uint64_t>(components) * sizeof(T);
    b64.put(&bytes, sizeof bytes);  // header_type="UInt64"
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < components; ++c) {
        const T v = get(i, c);
        b64.put(&v, sizeof v);
      }
    b64.finish();
  }
  os << "\n</DataArray>\n";
}

}  // namespace

void write_vtu(const std::filesystem::path& path, std::span<const Vec3> positions,
               const std::vector<VtuScalarField>& scalars,
               const std::vector<VtuVectorField>& vectors, VtuEncoding encoding,
               const double* time) {
  const std::size_t n = positions.size();
  for (const auto& f : scalars) {
    const std::size_t m = std::visit([](auto s) { return s.size(); }, f.values);
    if (m != n)
      throw std::invalid_argument(
          fmt::format("write_vtu: scalar field '{}' has {} values for {} "
                      "particles",
                      f.name, m, n));
  }
  for (const auto& f : vectors)
    if (f.values.size() != n)
      throw std::invalid_argument(
          fmt::format("write_vtu: vector field '{}' has {} values for {} "
                      "particles",
                      f.name, f.values.size(), n));
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream os(path, std::ios::binary);
  if (!os)
    throw std::runtime_error(fmt::format("write_vtu: cannot open '{}' for writing", path.string()));
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
        "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n";
  if (time) {
    // Field data need NumberOfTuples (VTK's XML readers read no tuple without it).
    os << "<FieldData>\n<DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
          "format=\"ascii\">\n"
       << fmt::format("{:.17g}", *time) << "\n</DataArray>\n</FieldData>\n";
  }
  os << "<Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n<PointData>\n";
  for (const auto& f : scalars)
    std::visit(
        [&](auto s) {
          using T = std::remove_cv_t<typename decltype(s)::element_type>;
          data_array<T>(os, f.name, 1, n, encoding, [&](std::size_t i, int) { return s[i]; });
        },
        f.values);
  for (const auto& f : vectors)
    data_array<double>(os, f.name, 3, n, encoding, [&](std::size_t i, int c) {
      return f.values[i][static_cast<std::size_t>(c)];
    });
  os << "</PointData>\n<Points>\n";
  data_array<double>(os, "Points", 3, n, encoding, [&](std::size_t i, int c) {
    return positions[i][static_cast<std::size_t>(c)];
  });
  os << "</Points>\n<Cells>\n";
  data_array<std::int64_t>(os, "connectivity", 1, n, encoding,
                           [](std::size_t i, int) { return static_cast<std::int64_t>(i); });
  data_array<std::int64_t>(os, "offsets", 1, n, encoding,
                           [](std::size_t i, int) { return static_cast<std::int64_t>(i + 1); });
  data_array<std::uint8_t>(os, "types", 1, n, encoding,
                           [](std::size_t, int) { return std::uint8_t{1}; });  // VTK_VERTEX
  os << "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  if (!os) throw std::runtime_error(fmt::format("write_vtu: write to '{}' failed", path.string()));
}

void write_particles_vtu(const std::filesystem::path& path, const InitialParticles& p,
                         VtuEncoding encoding, std::span<const double> pressure) {
  namespace nm = vtu_names;
  std::vector<std::uint8_t> kind(p.kind.size());
  for (std::size_t i = 0; i < kind.size(); ++i) kind[i] = static_cast<std::uint8_t>(p.kind[i]);
  std::vector<std::uint32_t> id(p.kind.size());
  for (std::size_t i = 0; i < id.size(); ++i) id[i] = static_cast<std::uint32_t>(i);
  std::vector<VtuScalarField> scalars{{nm::kId, std::span<const std::uint32_t>(id)},
                                      {nm::kDensity, std::span<const double>(p.density)}};
  if (!pressure.empty()) scalars.push_back({nm::kPressure, pressure});
  scalars.push_back({nm::kType, std::span<const std::uint8_t>(kind)});
  scalars.push_back({nm::kMk, std::span<const std::uint32_t>(p.mk)});
  std::vector<VtuVectorField> vectors{{nm::kVelocity, p.velocity}};
  if (!p.normal.empty()) vectors.push_back({nm::kNormal, p.normal});
  write_vtu(path, p.position, scalars, vectors, encoding);
}

void write_case_vtu(const std::filesystem::path& path, const Case& c, VtuEncoding encoding) {
  const auto& k = c.constants;
  const physics::TaitEos<double> eos(k.rho0, k.c0, k.gamma, k.b);
  std::vector<double> press(c.particles.density.size());
  for (std::size_t i = 0; i < press.size(); ++i) press[i] = eos.pressure(c.particles.density[i]);
  write_particles_vtu(path, c.particles, encoding, press);
}

}  // namespace wavetank::solver::io
