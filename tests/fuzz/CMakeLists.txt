# libFuzzer targets of every parser (docs/fuzzing.md). Built only with clang and
# -DWAVETANK_FUZZ=ON, which scripts/fuzz.sh sets together with
# CMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined for the libraries.
option(WAVETANK_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
if(NOT WAVETANK_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "WAVETANK_FUZZ=ON needs clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}")
endif()

# wavetank_fuzz(NAME SOURCE LIBS...): one fuzzer executable; its seed corpus is
# tests/fuzz/corpus/NAME (scripts/fuzz.sh copies it before a run).
function(wavetank_fuzz name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE wavetank_options ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

wavetank_fuzz(fuzz_case_xml fuzz_case_xml.cpp wavetank::solver)
wavetank_fuzz(fuzz_expression fuzz_expression.cpp wavetank::solver)
wavetank_fuzz(fuzz_csv fuzz_csv.cpp wavetank::analysis)
wavetank_fuzz(fuzz_dualsphysics fuzz_dualsphysics.cpp wavetank::analysis)
wavetank_fuzz(fuzz_dat fuzz_dat.cpp wavetank::analysis)

# The TOML campaign reader of `wavetank pipeline`, where pipeline/ has one: campaign.cpp alone
# (it needs only toml++), so that the rest of pipeline/ need not build with this clang.
if(EXISTS ${PROJECT_SOURCE_DIR}/pipeline/src/campaign.cpp)
  wavetank_fuzz(fuzz_campaign fuzz_campaign.cpp tomlplusplus::tomlplusplus)
  target_sources(fuzz_campaign PRIVATE ${PROJECT_SOURCE_DIR}/pipeline/src/campaign.cpp)
  target_include_directories(fuzz_campaign PRIVATE ${PROJECT_SOURCE_DIR}/pipeline/include)
  target_compile_definitions(fuzz_campaign PRIVATE
    WAVETANK_FUZZ_CAMPAIGN_BASE="${PROJECT_SOURCE_DIR}/data/nanociem")
endif()
