# Catch2 v2 main shared by every test executable; it initialises MPI so that any test may use the
# communication helpers (a single process runs as an MPI singleton).
add_library(flapwing_test_main STATIC test_main.cpp)
target_link_libraries(flapwing_test_main PUBLIC Catch2::Catch2 MPI::MPI_C flapwing_root)
target_compile_definitions(flapwing_test_main PUBLIC
  FLAPWING_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FLAPWING_BINARY_DIR="${PROJECT_BINARY_DIR}")

foreach(module mesh mesh_wing io settings beam solver solver_flow coupling tools fault)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
