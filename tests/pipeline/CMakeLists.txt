# pipeline tests: the campaign reader's errors, time alignment, the buoy record readers, stage
# stamps, the irregular and solitary waves' sections, and an end-to-end run of a trimmed
# campaign on inputs written by the test (known offsets, amplitudes, reflection, decay period),
# with its report opened in headless Chromium.
wavetank_test(test_pipeline_units unit test_campaign.cpp test_align_records.cpp
  test_sweep_slurm.cpp test_other_waves.cpp test_buoy_records.cpp test_buoy_theory.cpp
  LIBS wavetank::pipeline wavetank::analysis wavetank::wavetheory nlohmann_json::nlohmann_json)
# test_buoy_theory.cpp checks a function of the report's sections (pipeline/src/buoy_theory.hpp).
target_include_directories(test_pipeline_units PRIVATE ${PROJECT_SOURCE_DIR}/pipeline/src)
if(ZLIB_FOUND)
  wavetank_test(test_pipeline_e2e unit test_end_to_end.cpp
    LIBS wavetank::pipeline wavetank::analysis wavetank::wavetheory nlohmann_json::nlohmann_json
         ZLIB::ZLIB)
endif()

# The Slurm executor end to end on a one-node Slurm cluster the test starts itself (Debian's
# slurm-wlm and munge; scripts/install-deps.sh --test): a 2 x 2 sweep of the 2D flume, one
# task requeued mid-run and resumed to the uninterrupted run's series, the report of all four
# (check_slurm_sweep.py; about a minute on 2 cores). Skipped (77) where Slurm cannot run.
if(NOT WAVETANK_UNIT_TESTS_ONLY AND TARGET wavetank AND EXISTS /usr/bin/python3)
  add_test(NAME PipelineSlurm.SweepRequeuedTaskResumes
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_slurm_sweep.py
                   $<TARGET_FILE:wavetank> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/slurm_sweep)
  set_tests_properties(PipelineSlurm.SweepRequeuedTaskResumes PROPERTIES LABELS validation
                       SKIP_RETURN_CODE 77 TIMEOUT 600 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endif()

# The local executor's GPU pool on a machine with two or more CUDA devices: a sweep of two
# runs with --device cuda --jobs 2 runs one on each device (check_gpu_pool.py; seconds).
# Skipped (77) with fewer than two GPUs, as everywhere in CI.
if(NOT WAVETANK_UNIT_TESTS_ONLY AND TARGET wavetank AND EXISTS /usr/bin/python3
   AND WAVETANK_HAVE_CUDA)
  add_test(NAME PipelineGpuPool.TwoRunsOnTwoGpus
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_gpu_pool.py
                   $<TARGET_FILE:wavetank> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/gpu_pool)
  set_tests_properties(PipelineGpuPool.TwoRunsOnTwoGpus PROPERTIES LABELS gpu
                       SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
