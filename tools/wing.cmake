# The wing grid generator and the mesh-motion benchmarks.
add_executable(flapwing-wing-grid ${CMAKE_CURRENT_LIST_DIR}/flapwing_wing_grid.cpp)
target_link_libraries(flapwing-wing-grid PRIVATE flapwing::io flapwing::mesh CLI11::CLI11)
install(TARGETS flapwing-wing-grid)

add_executable(bench_mesh_deform ${CMAKE_CURRENT_LIST_DIR}/bench_mesh_deform.cpp)
target_link_libraries(bench_mesh_deform PRIVATE flapwing::mesh)

add_executable(bench_mesh_levels ${CMAKE_CURRENT_LIST_DIR}/bench_mesh_levels.cpp)
target_link_libraries(bench_mesh_levels PRIVATE flapwing::io flapwing::mesh)
