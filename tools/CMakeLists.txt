# Command-line tools around the solver.
add_library(flapwing_tools case_builder.cpp)
target_link_libraries(flapwing_tools PUBLIC flapwing::io flapwing::mesh flapwing_root)

add_executable(flapwing-case flapwing_case.cpp)
target_link_libraries(flapwing-case PRIVATE flapwing_tools CLI11::CLI11)
add_executable(flapwing-checkpoint flapwing_checkpoint.cpp)
target_link_libraries(flapwing-checkpoint PRIVATE flapwing::io CLI11::CLI11)
install(TARGETS flapwing-case flapwing-checkpoint)

include(${CMAKE_CURRENT_SOURCE_DIR}/wing.cmake)

# The benchmark flat plate of the flow solver (bench, convergence study, tests/solver_flow).
add_library(flapwing_bench_plate bench_plate.cpp)
target_link_libraries(flapwing_bench_plate PUBLIC flapwing::solver flapwing::mesh flapwing_root)
add_executable(flapwing-bench-flow bench_flow.cpp)
target_link_libraries(flapwing-bench-flow PRIVATE flapwing_bench_plate CLI11::CLI11)
add_executable(flapwing-conv-study conv_study.cpp)
target_link_libraries(flapwing-conv-study PRIVATE flapwing_bench_plate CLI11::CLI11)
