# GPU tests of the CUDA backend (label gpu). They build everywhere and skip cleanly where
# cudaGetDeviceCount reports no device (or the build has no CUDA backend).
wavetank_test(test_solver_gpu gpu test_backend_bodies.cpp test_cpu_vs_gpu.cpp
              test_gpu_checkpoint.cpp test_cross_backend_checkpoint.cpp test_gpu_bodies.cpp test_gpu_faults.cpp
              test_gpu_moorings.cpp test_gpu_periodic.cpp test_backend_awas.cpp test_backend_waves.cpp
              test_backend_verlet.cpp test_backend_time_step.cpp test_backend_min_fluid.cpp
              test_backend_mdbc_slip.cpp test_backend_save_dt.cpp
              test_backend_buoy_rest.cpp
              test_backend_force_mesh_gauges.cpp
              LIBS wavetank::solver wavetank::analysis wavetank::wavetheory)

# The host node of the GPU's mooring lines is plain C++ (cuda/moorings_host.hpp): checked on
# the host against the CPU's FloatingBodies coupling (bitwise), on every machine.
wavetank_test(test_solver_moorings_host unit test_moorings_host.cpp LIBS wavetank::solver)
target_include_directories(test_solver_moorings_host PRIVATE ${PROJECT_SOURCE_DIR}/solver)


# The buoy's rest draft on the CPU (test_backend_buoy_rest.cpp's CPU instance): minutes on 2
# cores, so label long; its CUDA instances are in test_solver_gpu above.
wavetank_test(test_solver_buoy_rest_cpu long test_backend_buoy_rest.cpp
              LIBS wavetank::solver wavetank::analysis)
target_compile_definitions(test_solver_buoy_rest_cpu PRIVATE WT_BUOY_REST_CPU)

# Particle shifting on both backends (test_backend_shifting.cpp): seconds on the CPU, so label
# validation; its CUDA instances skip without a device (run them with --gtest_filter=*cuda).
wavetank_test(test_solver_shifting validation test_backend_shifting.cpp
              LIBS wavetank::solver wavetank::wavetheory)
