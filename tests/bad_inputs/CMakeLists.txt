# The bad-input catalogue (docs/bad-inputs.md): one small file per case in files/, one row per
# case in catalogue.tsv, run through the `wavetank` executable by test_bad_inputs. Rows that
# need the tracking build (videos) are registered only when tracking/ is built.
wavetank_test(test_bad_inputs unit test_bad_inputs.cpp ${PROJECT_SOURCE_DIR}/tests/cli/run_cli.cpp
              LIBS nlohmann_json::nlohmann_json)
target_include_directories(test_bad_inputs PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_compile_definitions(test_bad_inputs PRIVATE WAVETANK_EXE="$<TARGET_FILE:wavetank>"
  WAVETANK_BAD_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}")
# `wavetank pipeline` is there when cli/cmd_pipeline.cpp is (cli/ globs its cmd_*.cpp).
if(EXISTS ${PROJECT_SOURCE_DIR}/cli/cmd_pipeline.cpp)
  target_compile_definitions(test_bad_inputs PRIVATE WAVETANK_HAVE_PIPELINE_CLI=1)
endif()
if(WAVETANK_HAVE_TRACKING)
  target_compile_definitions(test_bad_inputs PRIVATE WAVETANK_HAVE_TRACKING=1)
endif()
add_dependencies(test_bad_inputs wavetank)
