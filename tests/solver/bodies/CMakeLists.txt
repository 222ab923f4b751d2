wavetank_test(test_solver_bodies unit test_rigid_body.cpp test_body_resume.cpp
              LIBS wavetank::solver)
wavetank_test(test_solver_bodies_fluid validation test_buoyancy.cpp LIBS wavetank::solver)
wavetank_test(test_solver_decay validation test_decay.cpp
              LIBS wavetank::solver wavetank::analysis wavetank::wavetheory)
