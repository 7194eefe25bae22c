# Fault injection (label fault): errors on one rank, kill -9 during writes, signals, a held
# output prefix, the catalogue of bad inputs and a real full disk (a tmpfs: root only, skipped
# with exit code 77 elsewhere), on the cavity case at 2 ranks. Each script
# bounds every run with a timeout, so that a hang fails instead of waiting.
foreach(t errors kill signals catalogue full_disk)
  add_test(NAME fault_${t}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(fault_${t} PROPERTIES LABELS "fault;mpi" RESOURCE_LOCK mpi TIMEOUT 600
                       SKIP_RETURN_CODE 77
                       ENVIRONMENT "${FLAPWING_MPIEXEC_ENV}")
endforeach()
