# Tests of the `wavetank` command itself: JSON keys and values, exit codes, messages.
# WAVETANK_EXE is the built executable; each test runs it as a user would.
function(wavetank_cli_test name)
  wavetank_test(${name} unit ${ARGN} LIBS nlohmann_json::nlohmann_json)
  target_sources(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE WAVETANK_EXE="$<TARGET_FILE:wavetank>")
  add_dependencies(${name} wavetank)
endfunction()

wavetank_cli_test(test_cli_wave test_cli_wave.cpp)
wavetank_cli_test(test_cli_analysis test_cli_analysis.cpp)
wavetank_cli_test(test_cli_resume test_cli_resume.cpp)
