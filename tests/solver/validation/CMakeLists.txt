wavetank_test(test_solver_validation validation test_still_tank.cpp test_flume.cpp
              test_wall_impact.cpp
              LIBS wavetank::solver wavetank::analysis)
