# Mooring line model: statics against an independent elastic catenary, dynamics against
# lumped-chain theory, the stability limit, the MoorDynPlus reader, peak capture.
wavetank_test(test_solver_mooring unit
  test_catenary.cpp test_line_dynamics.cpp test_stability.cpp test_moorings_xml.cpp
  test_peaks.cpp test_system.cpp test_static.cpp test_vtk_lines.cpp
  LIBS wavetank::solver pugixml::pugixml)
target_compile_definitions(test_solver_mooring PRIVATE
  MOORING_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
# Against MoorDyn-C's reference outputs (data/README.md): the study's line and a grounded chain
# catenary under a prescribed fairlead motion.
wavetank_test(test_solver_mooring_moordyn validation test_moordyn_reference.cpp
  LIBS wavetank::solver wavetank::analysis pugixml::pugixml)
target_compile_definitions(test_solver_mooring_moordyn PRIVATE
  MOORING_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
