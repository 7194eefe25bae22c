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
