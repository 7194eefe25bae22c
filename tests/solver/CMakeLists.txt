# Unit tests of the flow-solver point functions (solver/).
foreach(t flux preconditioning jacobian viscous boundary muscl diagonal residual_kernels
          jacobian_kernels block5_lanes anderson output_fields)
  flapwing_add_test(NAME solver_${t}_test SOURCES test_${t}.cpp LIBS flapwing::solver
                    LABELS unit)
endforeach()
flapwing_add_test(NAME solver_shock_tube_test SOURCES test_shock_tube.cpp LIBS flapwing::solver
                  LABELS verification)
flapwing_add_test(NAME solver_pseudo_time_test SOURCES test_pseudo_time.cpp LIBS flapwing::solver
                  LABELS verification)
flapwing_add_test(NAME solver_implicit_test SOURCES test_implicit.cpp LIBS flapwing::solver
                  LABELS verification)
flapwing_add_test(NAME solver_couette_test SOURCES test_couette.cpp LIBS flapwing::solver
                  LABELS verification)
