# The `wavetank` command: one file per subcommand (cmd_<name>.cpp), no logic of its own.
file(GLOB WAVETANK_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(wavetank main.cpp output.cpp parse_errors.cpp ${WAVETANK_CLI_SOURCES})
target_include_directories(wavetank PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wavetank PRIVATE wavetank_options wavetank::wavetheory wavetank::analysis
                      wavetank::solver wavetank::pipeline CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json)
if(WAVETANK_HAVE_TRACKING)
  target_link_libraries(wavetank PRIVATE wavetank::tracking tomlplusplus::tomlplusplus)
  target_compile_definitions(wavetank PRIVATE WAVETANK_HAVE_TRACKING=1)
endif()
if(WAVETANK_HAVE_CUDA)
  target_compile_definitions(wavetank PRIVATE WAVETANK_HAVE_CUDA=1)
endif()
target_compile_definitions(wavetank PRIVATE WAVETANK_VERSION="${PROJECT_VERSION}")
