# The pytest suites of the Python module, one ctest test per file, run with the module from
# the build folder (PYTHONPATH=BUILD/python). pytest exits 5 when it collects no test: ctest
# counts that as a failure, so a suite that stops collecting cannot pass silently.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
                RESULT_VARIABLE WAVETANK_HAVE_PYTEST OUTPUT_QUIET ERROR_QUIET)
if(NOT WAVETANK_HAVE_PYTEST EQUAL 0)
  message(WARNING "wavetank Python tests: pytest not found for ${Python3_EXECUTABLE} "
                  "(Debian: python3-pytest, scripts/install-deps.sh): the suites python.* are "
                  "not registered")
  return()
endif()

# wavetank_pytest(FILE LABEL): python.<stem>, run from a scratch folder so that pytest writes
# nothing into the source tree, with its own --basetemp so that suites running in parallel
# (ctest -j) never share or clean up each other's temporary folders.
function(wavetank_pytest file label)
  get_filename_component(stem ${file} NAME_WE)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${stem})
  file(MAKE_DIRECTORY ${work})
  add_test(NAME python.${stem}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs --basetemp=${work}/tmp
                   ${CMAKE_CURRENT_SOURCE_DIR}/${file}
           WORKING_DIRECTORY ${work})
  set_tests_properties(python.${stem} PROPERTIES LABELS ${label}
    ENVIRONMENT "PYTHONPATH=${WAVETANK_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;WAVETANK_CLI=$<TARGET_FILE:wavetank>;WAVETANK_SOURCE_DIR=${PROJECT_SOURCE_DIR};WAVETANK_TEST_TMP=${work};WAVETANK_BUILD_DIR=${CMAKE_BINARY_DIR};WAVETANK_CMAKE=${CMAKE_COMMAND}")
endfunction()

wavetank_pytest(test_theory.py unit)
wavetank_pytest(test_analysis.py unit)
wavetank_pytest(test_errors.py unit)
wavetank_pytest(test_solver.py unit)
wavetank_pytest(test_pipeline.py unit)
wavetank_pytest(test_stubs.py unit)
wavetank_pytest(test_install.py unit)
wavetank_pytest(test_example.py unit)
if(WAVETANK_HAVE_TRACKING)  # the tracking module exists only with OpenCV
  wavetank_pytest(test_tracking.py unit)
endif()
wavetank_pytest(test_pip.py unit)
