// VTK XML UnstructuredGrid (.vtu) writer for particle sets: one vertex cell per particle,
// named point-data arrays, ParaView-readable. Used for the initial particles
// (`wavetank case --vtu`) and for the run's snapshots.
// Format: "VTK File Formats", Kitware, VTK User's Guide ch. 19 (XML formats, inline binary =
// base64 of a length header followed by the raw little-endian data).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "wavetank/solver/case/case.hpp"

namespace wavetank::solver::io {

/// One scalar per particle; the element type is kept in the file (Float64, Float32, Int32,
/// UInt32, UInt8).
struct VtuScalarField {
  std::string name;
  std::variant<std::span<const double>, std::span<const float>, std::span<const std::int32_t>,
               std::span<const std::uint32_t>, std::span<const std::uint8_t>>
      values;
};

/// One 3-vector per particle (Float64), e.g. velocity [m/s] or normal [m].
struct VtuVectorField {
  std::string name;
  std::span<const Vec3> values;
};

enum class VtuEncoding { ascii, base64 };

/// The point-data names of every particle file we write (`case --vtu`, the run's snapshots):
/// DualSPHysics's, as its PartVTK tool writes them (PartVTK's JPartVtk: Idp, Vel, Rhop, Type,
/// Press, Mk), so a DualSPHysics user's ParaView state files and filters work unchanged.
namespace vtu_names {
inline constexpr const char* kId = "Idp";          ///< particle id (UInt32)
inline constexpr const char* kVelocity = "Vel";    ///< velocity [m/s]
inline constexpr const char* kDensity = "Rhop";    ///< density [kg/m^3]
inline constexpr const char* kPressure = "Press";  ///< pressure from the equation of state [Pa]
inline constexpr const char* kType = "Type";       ///< 0 fixed, 1 moving, 2 floating, 3 fluid
inline constexpr const char* kMk = "Mk";           ///< GenCase mk
inline constexpr const char* kNormal = "Normal";   ///< mDBC normal [m] (DualSPHysics's name)
}  // namespace vtu_names

/// Writes PATH (parent folders created). Every field must have positions.size() entries,
/// otherwise std::invalid_argument names the field; I/O failures throw std::runtime_error
/// with the path. Positions in [m]. With `time` [s] the file carries it as the field data
/// TimeValue (VTK's convention: ParaView shows it as the time of a lone file).
void write_vtu(const std::filesystem::path& path, std::span<const Vec3> positions,
               const std::vector<VtuScalarField>& scalars,
               const std::vector<VtuVectorField>& vectors,
               VtuEncoding encoding = VtuEncoding::base64, const double* time = nullptr);

/// The initial particles of a case: Idp (the particle's index), Vel, Rhop, Press (where
/// `pressure` [Pa] is given, one per particle), Type (0 fixed, 1 moving, 2 floating, 3 fluid, as
/// ParticleKind), Mk and, when present, the mDBC Normal.
void write_particles_vtu(const std::filesystem::path& path, const InitialParticles& particles,
                         VtuEncoding encoding = VtuEncoding::base64,
                         std::span<const double> pressure = {});

/// A case's initial particles (`wavetank case --vtu`), Press from the case's equation of state
/// (Tait, with its rho0, c0, gamma and B), so that the file has a run snapshot's fields.
void write_case_vtu(const std::filesystem::path& path, const Case& c,
                    VtuEncoding encoding = VtuEncoding::base64);

}  // namespace wavetank::solver::io
