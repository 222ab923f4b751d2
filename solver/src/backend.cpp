// Choosing a backend (backend.hpp).
#include "wavetank/solver/backend.hpp"

#include <stdexcept>

#include "wavetank/solver/cuda_backend.hpp"
#include "wavetank/solver/simulation.hpp"

namespace wavetank::solver {

BackendOptions::Device parse_device(const std::string& name) {
  if (name == "cpu") return BackendOptions::Device::cpu;
  if (name == "cuda") return BackendOptions::Device::cuda;
  throw std::invalid_argument("device: \"" + name + "\" is not a backend (cpu or cuda)");
}

std::unique_ptr<Backend> make_backend(const Case& c, const BackendOptions& o) {
  if (o.device == BackendOptions::Device::cuda) {
    CudaOptions co;
    co.device = o.cuda_device;
    return std::make_unique<CudaSimulation>(c, co);
  }
  return std::make_unique<Simulation>(c, SimulationOptions{o.threads});
}

}  // namespace wavetank::solver
