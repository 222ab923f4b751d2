wavetank_test(test_solver_faults unit test_numerical_faults.cpp LIBS wavetank::solver)
