wavetank_test(test_solver_cpu unit test_neighbours.cpp test_interaction.cpp test_resume.cpp
              test_gauges.cpp test_save_dt.cpp test_stop.cpp test_output_times.cpp
              test_periodic.cpp test_range_trim.cpp test_pair_census.cpp
              LIBS wavetank::solver)
