# flapwing::mesh — multiblock data model, metrics, partition, halo exchange, communication helpers.
add_library(flapwing_mesh
  index.cpp transform.cpp block.cpp comm.cpp fault.cpp partition.cpp halo.cpp metrics.cpp box_grid.cpp
  zone_data.cpp profile.cpp)
add_library(flapwing::mesh ALIAS flapwing_mesh)
target_link_libraries(flapwing_mesh PUBLIC flapwing_root MPI::MPI_C)

# Wing grids, grid motion and RBF deformation.
include(${CMAKE_CURRENT_SOURCE_DIR}/wing.cmake)
