# Case reader tests: expressions, GenCase placement against GenCase outputs and hand-computed
# lattice counts, every supported element, every unsupported or malformed input, the .vtu writer,
# the run's .pvd collection and run_status.json.
wavetank_test(test_solver_case unit
  test_expression.cpp test_case_geometry.cpp test_case_elements.cpp test_case_errors.cpp
  test_case_seed.cpp test_flume2d_data.cpp test_vtu_writer.cpp test_run_output_files.cpp
  test_wave_paddles.cpp test_awas_input.cpp test_motion_chain.cpp test_motion_rigid.cpp
  test_gencase_suite.cpp
  test_case_normals_ops.cpp test_case_savedt.cpp test_motion_file_times.cpp
  test_case_gauges.cpp
  LIBS wavetank::solver pugixml::pugixml nlohmann_json::nlohmann_json)

# The reader's <parameter> table (solver/case/parameter_table.hpp, private to the solver, hence
# the include folder) against Parameters' defaults, the reader's errors and the table of
# docs/case-format.md.
wavetank_test(test_solver_case_parameters unit
  test_parameter_table.cpp test_parameter_doc.cpp
  LIBS wavetank::solver pugixml::pugixml)
target_include_directories(test_solver_case_parameters PRIVATE ${PROJECT_SOURCE_DIR}/solver)
