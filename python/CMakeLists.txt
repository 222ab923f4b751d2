# The Python module `wavetank` (python/wavetank: the package; python/src: the pybind11
# bindings of the libraries, one file per library; python/tests: its pytest suites).
# WAVETANK_WITH_PYTHON=AUTO builds it when Python 3 (interpreter, headers, NumPy) and
# pybind11's CMake package are found, ON makes their absence an error, OFF skips it.
# Python3_EXECUTABLE defaults to Debian's /usr/bin/python3: the interpreter whose
# python3-numpy, python3-pytest and python3-pandas packages scripts/install-deps.sh installs.
set(WAVETANK_HAVE_PYTHON OFF)
set(WAVETANK_HAVE_PYTHON OFF PARENT_SCOPE)
if(WAVETANK_WITH_PYTHON STREQUAL "OFF")
  return()
endif()
if(WAVETANK_SANITIZE)
  # An AddressSanitizer extension loads only into an interpreter started with libasan
  # preloaded: the tests would fail for a reason that is not theirs.
  set(why "WAVETANK_SANITIZE=ON (an ASan extension needs python3 started with libasan preloaded)")
  if(WAVETANK_WITH_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "WAVETANK_WITH_PYTHON=ON: ${why}")
  endif()
  message(STATUS "wavetank Python module: not built (WAVETANK_WITH_PYTHON=AUTO): ${why}")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the wavetank module")
endif()
if(WAVETANK_WITH_PYTHON STREQUAL "ON")
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
  find_package(pybind11 CONFIG REQUIRED)
else()
  find_package(Python3 QUIET COMPONENTS Interpreter Development.Module NumPy)
  if(NOT Python3_FOUND)
    message(STATUS "wavetank Python module: not built (WAVETANK_WITH_PYTHON=AUTO): Python 3 with "
                   "its headers and NumPy not found (Debian: python3-dev python3-numpy)")
    return()
  endif()
  find_package(pybind11 CONFIG QUIET)
  if(NOT pybind11_FOUND)
    message(STATUS "wavetank Python module: not built (WAVETANK_WITH_PYTHON=AUTO): pybind11's "
                   "CMake package not found (Debian: pybind11-dev)")
    return()
  endif()
endif()

# The package is assembled in BUILD/python/wavetank: the extension and the .py/.pyi files, so
# that PYTHONPATH=BUILD/python imports it from the build folder.
set(WAVETANK_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
pybind11_add_module(wavetank_python MODULE
  src/module.cpp
  src/errors.cpp
  src/theory.cpp
  src/analysis.cpp
  src/solver.cpp
  src/pipeline.cpp
)
target_link_libraries(wavetank_python PRIVATE wavetank_options wavetank::wavetheory
                      wavetank::analysis wavetank::solver wavetank::pipeline
                      Python3::NumPy)
set_target_properties(wavetank_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${WAVETANK_PYTHON_DIR}/wavetank)
target_compile_definitions(wavetank_python PRIVATE WAVETANK_VERSION="${PROJECT_VERSION}")
if(WAVETANK_HAVE_TRACKING)
  target_sources(wavetank_python PRIVATE src/tracking.cpp)
  target_link_libraries(wavetank_python PRIVATE wavetank::tracking)
  target_compile_definitions(wavetank_python PRIVATE WAVETANK_PYTHON_TRACKING=1)
endif()

file(GLOB WAVETANK_PYTHON_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/wavetank
     ${CMAKE_CURRENT_SOURCE_DIR}/wavetank/*.py ${CMAKE_CURRENT_SOURCE_DIR}/wavetank/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/wavetank/py.typed)
foreach(f ${WAVETANK_PYTHON_FILES})
  configure_file(wavetank/${f} ${WAVETANK_PYTHON_DIR}/wavetank/${f} COPYONLY)
endforeach()

# `cmake --install BUILD` puts the package into WAVETANK_PYTHON_INSTALL_DIR: by default the
# interpreter's site folder under the install prefix, PREFIX/lib/python3.X/dist-packages on
# Debian (/usr/local/lib/python3.11/dist-packages, which Debian's python3 searches), else
# sysconfig's posix_prefix platlib for PREFIX.
if(NOT DEFINED WAVETANK_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c [=[
import sys, sysconfig
prefix = sys.argv[1]
if "deb_system" in sysconfig.get_scheme_names():
    print("%s/lib/python%d.%d/dist-packages" % (prefix, *sys.version_info[:2]))
else:
    print(sysconfig.get_path("platlib", "posix_prefix", {"platbase": prefix, "base": prefix}))
]=] ${CMAKE_INSTALL_PREFIX}
    OUTPUT_VARIABLE WAVETANK_PYTHON_PLATLIB OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(WAVETANK_PYTHON_INSTALL_DIR ${WAVETANK_PYTHON_PLATLIB} CACHE PATH
      "Where `cmake --install` puts the Python package wavetank")
endif()
install(TARGETS wavetank_python LIBRARY DESTINATION ${WAVETANK_PYTHON_INSTALL_DIR}/wavetank
        COMPONENT python)
foreach(f ${WAVETANK_PYTHON_FILES})
  install(FILES wavetank/${f} DESTINATION ${WAVETANK_PYTHON_INSTALL_DIR}/wavetank COMPONENT python)
endforeach()

set(WAVETANK_HAVE_PYTHON ON PARENT_SCOPE)
message(STATUS "wavetank Python module: ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, NumPy "
               "${Python3_NumPy_VERSION}, pybind11 ${pybind11_VERSION})")

if(WAVETANK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
