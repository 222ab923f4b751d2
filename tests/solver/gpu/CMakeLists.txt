# GPU tests of the CUDA backend (label gpu). They build everywhere and skip cleanly where
# cudaGetDeviceCount reports no device (or the build has no CUDA backend).
wavetank_test(test_solver_gpu gpu test_backend_bodies.cpp test_cpu_vs_gpu.cpp
              test_gpu_checkpoint.cpp
              LIBS wavetank::solver)
