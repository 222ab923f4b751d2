// The CUDA backend's entry points in a build without CUDA (WAVETANK_HAVE_CUDA off): no
// device is ever reported and constructing a CudaSimulation is a clear error, never a
// silent CPU run.
#include <stdexcept>

#include "wavetank/solver/cuda_backend.hpp"

namespace wavetank::solver {

int cuda_device_count(std::string* why) {
  if (why) *why = "this build of wavetank has no CUDA backend (configured without nvcc)";
  return 0;
}

bool cuda_backend_built() { return false; }

struct CudaSimulation::Impl {};

CudaSimulation::CudaSimulation(const Case&, CudaOptions) {
  throw std::runtime_error(
      "CUDA backend: this build of wavetank has no CUDA backend (configure with "
      "-DWAVETANK_REQUIRE_CUDA=ON on a machine with nvcc)");
}
CudaSimulation::~CudaSimulation() = default;
double CudaSimulation::step() { return 0.0; }
std::uint64_t CudaSimulation::advance(std::uint64_t, double) { return 0; }
PassExtrema CudaSimulation::interact() { return {}; }
std::vector<CudaPhaseTime> CudaSimulation::profile_phases(int) { return {}; }
double CudaSimulation::time() const { return 0.0; }
double CudaSimulation::next_dt() const { return 0.0; }
ParticleState CudaSimulation::state() const { return {}; }
Diagnostics CudaSimulation::diagnostics() const { return {}; }
std::vector<ExcludedParticle> CudaSimulation::take_excluded() { return {}; }
bool CudaSimulation::stopped_on_nan() const { return false; }
const Case& CudaSimulation::case_def() const {
  throw std::runtime_error("CUDA backend: not built");
}
const FloatingBodies& CudaSimulation::bodies() const {
  throw std::runtime_error("CUDA backend: not built");
}
std::string CudaSimulation::device_name() const { return {}; }
void CudaSimulation::save(std::ostream&) const {}
void CudaSimulation::load(std::istream&) {}
void CudaSimulation::set_gauges(const std::vector<Gauge>&) {}
void CudaSimulation::measure_gauges() {}
std::vector<CudaGaugeReading> CudaSimulation::readings() const { return {}; }
void CudaSimulation::reset_peaks() {}
void CudaSimulation::reset_mooring_peaks() {}
std::vector<Vec3> CudaSimulation::velocities(const std::vector<Vec3>&) const { return {}; }

}  // namespace wavetank::solver
