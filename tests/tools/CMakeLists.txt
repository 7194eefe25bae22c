flapwing_add_test(NAME tools_case_builder SOURCES test_case_builder.cpp LIBS flapwing_tools
                  LABELS unit)

# tools/plot-history (Python, Debian's /usr/bin/python3 with python3-matplotlib): registered only
# when that interpreter can import matplotlib.
execute_process(COMMAND /usr/bin/python3 -c "import matplotlib"
                RESULT_VARIABLE FLAPWING_HAVE_MATPLOTLIB OUTPUT_QUIET ERROR_QUIET)
if(FLAPWING_HAVE_MATPLOTLIB EQUAL 0)
  add_test(NAME tools_plot_history
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_history.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(tools_plot_history PROPERTIES LABELS unit)
else()
  message(STATUS "tools_plot_history skipped: /usr/bin/python3 cannot import matplotlib "
                 "(install python3-matplotlib)")
endif()

# Benchmarks (label bench: `ctest -L bench`; tools/test.sh leaves them out). They print figures
# and assert nothing about time.
add_test(NAME bench_wing_coarse
         COMMAND bash ${PROJECT_SOURCE_DIR}/tools/bench-wing --level coarse --steps 4)
set_tests_properties(bench_wing_coarse PROPERTIES LABELS bench RESOURCE_LOCK mpi PROCESSORS 2
                     ENVIRONMENT "FLAPWING_BUILD=${PROJECT_BINARY_DIR};${FLAPWING_MPIEXEC_ENV}")

# tools/flapwing-study: a killed campaign resumes from its checkpoints; rigid -> flexible start.
add_test(NAME tools_study_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_resume.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_study_resume PROPERTIES LABELS "regression;mpi" RESOURCE_LOCK mpi
                     ENVIRONMENT "${FLAPWING_MPIEXEC_ENV}")

# tools/flapwing-post end to end (a short flexible-wing run, every ParaView picture, headless);
# skipped (exit 77) when the optional packages of tools/packages-post.txt are absent.
add_test(NAME tools_post
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_post.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_post PROPERTIES LABELS "post;mpi" RESOURCE_LOCK mpi SKIP_RETURN_CODE 77
                     ENVIRONMENT "${FLAPWING_MPIEXEC_ENV}" TIMEOUT 600)
