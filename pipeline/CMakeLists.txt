# pipeline: the campaign runner (TOML campaign -> theory, SPH, tracking, analysis -> one report).
# The only library that knows all the others (DESIGN.md). Tracking is optional: without OpenCV
# a campaign with a video (and no tracked trajectory) fails that stage with a clear message.
wavetank_module(pipeline
  src/campaign.cpp
  src/sweep.cpp
  src/executor_local.cpp
  src/slurm.cpp
  src/tasks.cpp
  src/slurm_status.cpp
  src/command.cpp
  src/align.cpp
  src/stamp.cpp
  src/records.cpp
  src/stage_theory.cpp
  src/stage_sph.cpp
  src/stage_experiment.cpp
  src/sections_waves.cpp
  src/sections_irregular.cpp
  src/sections_buoy.cpp
  src/buoy_records.cpp
  src/provenance.cpp
  src/pipeline.cpp
)
target_link_libraries(wavetank_pipeline
  PUBLIC wavetank::analysis wavetank::wavetheory
  PRIVATE wavetank::solver tomlplusplus::tomlplusplus fmt::fmt nlohmann_json::nlohmann_json)
if(WAVETANK_HAVE_TRACKING)
  target_link_libraries(wavetank_pipeline PRIVATE wavetank::tracking)
  target_compile_definitions(wavetank_pipeline PRIVATE WAVETANK_HAVE_TRACKING=1)
endif()

# The bundled synthetic experiment inputs of data/nanociem/ are written by this tool
# (data/nanociem/README.md): our own wave theory, noise and known clock offsets.
add_executable(wavetank_make_nanociem_synthetic tools/make_nanociem_synthetic.cpp)
target_link_libraries(wavetank_make_nanociem_synthetic PRIVATE wavetank_options
                      wavetank::wavetheory)
