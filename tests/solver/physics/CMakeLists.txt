wavetank_test(test_solver_physics unit test_kernels.cpp test_eos.cpp test_damping.cpp test_mdbc.cpp
              test_mdbc_slip.cpp test_mdbc_float.cpp test_viscosity.cpp test_verlet.cpp test_shifting.cpp
              LIBS wavetank::solver)
