# Wing grids, prescribed motion, RBF deformation, GCL swept volumes, grid quality.
target_sources(flapwing_mesh PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/naca.cpp
  ${CMAKE_CURRENT_LIST_DIR}/wing_spacing.cpp
  ${CMAKE_CURRENT_LIST_DIR}/wing_section.cpp
  ${CMAKE_CURRENT_LIST_DIR}/wing_blocks.cpp
  ${CMAKE_CURRENT_LIST_DIR}/wing_grid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/wing_co_grid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/quality.cpp
  ${CMAKE_CURRENT_LIST_DIR}/wall_geometry.cpp)
target_link_libraries(flapwing_mesh PUBLIC Eigen3::Eigen)
target_sources(flapwing_mesh PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/motion.cpp
  ${CMAKE_CURRENT_LIST_DIR}/deform_gcl.cpp)
target_sources(flapwing_mesh PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/rbf.cpp
  ${CMAKE_CURRENT_LIST_DIR}/deform.cpp)
target_sources(flapwing_mesh PRIVATE ${CMAKE_CURRENT_LIST_DIR}/deform_connect.cpp)
target_sources(flapwing_mesh PRIVATE ${CMAKE_CURRENT_LIST_DIR}/wing_plot3d.cpp)
# The RBF evaluation loop vectorises only when sqrt need not set errno.
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/rbf.cpp PROPERTIES COMPILE_OPTIONS
                            "-fno-math-errno")
target_sources(flapwing_mesh PRIVATE ${CMAKE_CURRENT_LIST_DIR}/moving_grid.cpp)
target_sources(flapwing_mesh PRIVATE ${CMAKE_CURRENT_LIST_DIR}/deform_tfi.cpp)
