flapwing_add_test(NAME coupling_transfer SOURCES test_transfer.cpp LIBS flapwing::coupling
                  LABELS unit)
flapwing_add_test(NAME coupling_checkpoint_partition SOURCES test_checkpoint_partition.cpp
                  LIBS flapwing::coupling LABELS regression RANKS 1 2 3 4)

# The program end to end (build a case, run, restart on another rank count, bad input).
add_test(NAME program_restart
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/program_restart.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(program_restart PROPERTIES LABELS "regression;mpi" RESOURCE_LOCK mpi
                     ENVIRONMENT "${FLAPWING_MPIEXEC_ENV}")

# Every example also runs, shortened, as a test.
add_test(NAME example_cavity
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_example.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} cavity --set pseudo.max_iterations=60)
add_test(NAME example_channel
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_example.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} channel --set pseudo.max_iterations=40)
set_tests_properties(example_cavity example_channel PROPERTIES LABELS "regression;mpi"
                     RESOURCE_LOCK mpi ENVIRONMENT "${FLAPWING_MPIEXEC_ENV}")

flapwing_add_test(NAME coupling_accelerators SOURCES test_accelerators.cpp
                  LIBS flapwing::coupling LABELS unit)
flapwing_add_test(NAME coupling_flow_setup SOURCES test_flow_setup.cpp
                  LIBS flapwing::coupling LABELS unit)

# The moving wing: the three Heathcote examples shortened on the coarse grid, and the
# flexible wing's restart and rank-count regression.
foreach(ex heathcote-rigid heathcote-flexible pitch-plunge)
  add_test(NAME example_${ex}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_example.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${ex} --set time.steps=2 --set pseudo.max_iterations=10
                   --set coupling.max_subiterations=3)
  set_tests_properties(example_${ex} PROPERTIES LABELS "regression;mpi" RESOURCE_LOCK mpi
                       ENVIRONMENT "${FLAPWING_MPIEXEC_ENV}")
endforeach()
add_test(NAME coupling_wing_regression
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/wing_regression.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(coupling_wing_regression PROPERTIES LABELS "regression;mpi"
                     RESOURCE_LOCK mpi ENVIRONMENT "${FLAPWING_MPIEXEC_ENV}")
flapwing_add_test(NAME coupling_periodic SOURCES test_periodic.cpp LIBS flapwing::coupling
                  LABELS unit)
add_test(NAME coupling_periodic_restart
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/periodic_restart.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(coupling_periodic_restart PROPERTIES LABELS "regression;mpi"
                     RESOURCE_LOCK mpi ENVIRONMENT "${FLAPWING_MPIEXEC_ENV}")
flapwing_add_test(NAME coupling_output_schedule SOURCES test_output_schedule.cpp
                  LIBS flapwing::coupling LABELS unit)
# The default case's convergence settings against its tightly converged loads (10 steps).
add_test(NAME coupling_converged_loads
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/converged_loads.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(coupling_converged_loads PROPERTIES LABELS "regression;mpi" RESOURCE_LOCK mpi
                     ENVIRONMENT "${FLAPWING_MPIEXEC_ENV}")
