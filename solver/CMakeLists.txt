# solver: SPH case -> particles -> time loop -> series and snapshots.
# Sources are taken from its sub-folders (case/, cpu/, bodies/, mooring/, io/ and the
# top-level src/); the CUDA backend (cuda/) is added only when a CUDA compiler was found.
file(GLOB WAVETANK_SOLVER_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/case/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cpu/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/bodies/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/mooring/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
if(WAVETANK_SOLVER_SOURCES)
  wavetank_module(solver ${WAVETANK_SOLVER_SOURCES})
  target_include_directories(wavetank_solver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(wavetank_solver PUBLIC wavetank::wavetheory
                        PRIVATE pugixml::pugixml fmt::fmt nlohmann_json::nlohmann_json
                                OpenMP::OpenMP_CXX Eigen3::Eigen)
  # The pair and mDBC passes are written to vectorise (cpu/interaction.cpp, cpu/mdbc.cpp,
  # cpu/candidates.hpp); the machine's own vector width (AVX2 / AVX-512) is what makes that
  # pay. Only those files, so that the rest of the build stays portable; WAVETANK_NATIVE=OFF
  # for a binary to copy elsewhere.
  # -fno-math-errno: sqrt without the errno branch, without which no pair loop vectorises.
  set(WAVETANK_PAIR_FLAGS -fno-math-errno)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native WAVETANK_HAS_MARCH_NATIVE)
  if(WAVETANK_NATIVE AND WAVETANK_HAS_MARCH_NATIVE)
    list(APPEND WAVETANK_PAIR_FLAGS -march=native)
  endif()
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cpu/interaction.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/cpu/mdbc.cpp
                              PROPERTIES COMPILE_OPTIONS "${WAVETANK_PAIR_FLAGS}")
else()
  add_library(wavetank_solver INTERFACE)
  add_library(wavetank::solver ALIAS wavetank_solver)
  target_include_directories(wavetank_solver INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
endif()

# The CUDA backend (solver/cuda/): its .cu files when nvcc was found (WAVETANK_HAVE_CUDA),
# otherwise the stubs that make `--device cuda` a clear error. Consumers see
# WAVETANK_HAVE_CUDA=1 in a CUDA build.
if(TARGET wavetank_solver AND NOT WAVETANK_SOLVER_SOURCES STREQUAL "")
  if(WAVETANK_HAVE_CUDA)
    file(GLOB WAVETANK_SOLVER_CUDA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cuda/*.cu)
    # Kernels and their launchers in .cu files; the host side of the backend (set-up, the
    # step's launch sequence and graphs, gauges' layout, checkpoints) in .cpp files that the
    # host compiler builds with the project's warnings.
    target_sources(wavetank_solver PRIVATE ${WAVETANK_SOLVER_CUDA_SOURCES}
                   ${CMAKE_CURRENT_SOURCE_DIR}/cuda/cuda_simulation.cpp
                   ${CMAKE_CURRENT_SOURCE_DIR}/cuda/gauges_host.cpp
                   ${CMAKE_CURRENT_SOURCE_DIR}/cuda/checkpoint_state.cpp)
    target_link_libraries(wavetank_solver PRIVATE CUDA::cudart)
    target_compile_definitions(wavetank_solver PUBLIC WAVETANK_HAVE_CUDA=1)
    target_compile_options(wavetank_solver PRIVATE
      $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -lineinfo>)
    # ptxas's per-kernel register and spill lines: for tuning kernels, not for every build's log.
    if(WAVETANK_PTXAS_VERBOSE)
      target_compile_options(wavetank_solver PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:-Xptxas=-v>)
    endif()
    # The fast-math twin of the interaction kernel (CudaOptions::fast_math).
    set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cuda/interaction_fast.cu
                                PROPERTIES COMPILE_OPTIONS "--use_fast_math")
    # C++17 for the device code where this CMake does not know nvcc's C++20 flag.
    if(CMAKE_VERSION VERSION_LESS 3.28)
      set_target_properties(wavetank_solver PROPERTIES CUDA_STANDARD 17)
    endif()
  else()
    target_sources(wavetank_solver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cuda/cuda_unavailable.cpp)
  endif()
  # The host node of the GPU's mooring lines: plain C++ with the project's warnings, built
  # with or without CUDA so that its host test (test_moorings_host.cpp) runs everywhere.
  target_sources(wavetank_solver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cuda/moorings_host.cpp)
endif()
