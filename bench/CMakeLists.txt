# Benchmarks (Google Benchmark and `wavetank bench`); figures go to bench/RESULTS.md.
find_package(benchmark QUIET)

# bench_tracking: `wavetank track` throughput at 720p and 1080p (synthetic clips).
if(WAVETANK_HAVE_TRACKING)
  add_executable(bench_tracking tracking/bench_tracking.cpp)
  target_link_libraries(bench_tracking PRIVATE wavetank_options wavetank::tracking)
endif()

# bench_solver_gpu: the CUDA backend against the CPU on the 2D and 3D flumes (issue 7).
if(TARGET wavetank_solver)
  add_executable(bench_solver_gpu bench_solver_gpu.cpp)
  target_link_libraries(bench_solver_gpu PRIVATE wavetank_options wavetank::solver)
endif()

# bench_bodies: cost of floating bodies and mooring lines per SPH step (issue 6).
if(TARGET wavetank_solver)
  add_executable(bench_bodies bench_bodies.cpp)
  target_link_libraries(bench_bodies PRIVATE wavetank_options wavetank::solver)
endif()
