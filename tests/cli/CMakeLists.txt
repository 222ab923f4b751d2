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
wavetank_cli_test(test_cli_json test_cli_json.cpp)
if(WAVETANK_HAVE_TRACKING)
  target_compile_definitions(test_cli_json PRIVATE WAVETANK_HAVE_TRACKING=1)
endif()
wavetank_cli_test(test_cli_errors test_cli_errors.cpp)
if(WAVETANK_HAVE_TRACKING)
  target_compile_definitions(test_cli_errors PRIVATE WAVETANK_HAVE_TRACKING=1)
endif()
wavetank_cli_test(test_cli_tour test_cli_tour.cpp)
if(WAVETANK_HAVE_TRACKING)
  target_compile_definitions(test_cli_tour PRIVATE WAVETANK_HAVE_TRACKING=1)
endif()

# The run's ParaView files read by VTK itself (Debian's python3-vtk9, the system python, not
# a virtual environment's): skipped, with the reason, where it is not installed.
if(EXISTS /usr/bin/python3)
  add_test(NAME CliParaView.RunSnapshotsPvdReadByVtk
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_pvd.py
                   $<TARGET_FILE:wavetank> ${PROJECT_SOURCE_DIR}/data/flume2d/flume2d_waveC_dp0.01.xml
                   ${CMAKE_CURRENT_BINARY_DIR}/pvd_check)
  set_tests_properties(CliParaView.RunSnapshotsPvdReadByVtk PROPERTIES LABELS unit
                       SKIP_RETURN_CODE 77 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
else()
  message(STATUS "wavetank: no /usr/bin/python3: the ParaView test (tests/cli/check_pvd.py) is "
                 "not registered (scripts/install-deps.sh --test installs python3-vtk9)")
endif()
