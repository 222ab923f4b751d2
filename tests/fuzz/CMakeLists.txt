# libFuzzer targets of every parser (docs/fuzzing.md). Built only with clang and
# -DWAVETANK_FUZZ=ON, which scripts/fuzz.sh sets together with
# CMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined for the libraries.
option(WAVETANK_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)

# The dictionary of fuzz_case_xml: the hand-written fuzz_case_xml.dict with every key of the
# case reader's <parameter> table (solver/case/parameter_table.cpp), so that a key added to the
# reader reaches the fuzzer without a second list. wavetank_case_dict writes it and checks every
# entry; built in every configuration, where a unit test runs it.
add_executable(wavetank_case_dict case_dict.cpp)
target_link_libraries(wavetank_case_dict PRIVATE wavetank_options wavetank::solver)
target_include_directories(wavetank_case_dict PRIVATE ${PROJECT_SOURCE_DIR}/solver)
set(WAVETANK_CASE_DICT ${CMAKE_CURRENT_BINARY_DIR}/fuzz_case_xml.dict)
add_test(NAME fuzz_case_xml_dictionary
         COMMAND wavetank_case_dict ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_case_xml.dict
                 ${WAVETANK_CASE_DICT})
set_tests_properties(fuzz_case_xml_dictionary PROPERTIES LABELS unit)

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
# Written with the target, where scripts/fuzz.sh looks for NAME.dict.
add_custom_command(OUTPUT ${WAVETANK_CASE_DICT}
                   COMMAND wavetank_case_dict ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_case_xml.dict
                           ${WAVETANK_CASE_DICT}
                   DEPENDS wavetank_case_dict ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_case_xml.dict
                   COMMENT "fuzz_case_xml.dict: the hand-written entries and the parameter keys")
add_custom_target(fuzz_case_xml_dict DEPENDS ${WAVETANK_CASE_DICT})
add_dependencies(fuzz_case_xml fuzz_case_xml_dict)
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
