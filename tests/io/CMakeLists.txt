# Tests of the io module. They call cgnslib / HDF5 directly to build and inspect files
# independently of flapwing's own reader and writer.
add_library(io_test_support STATIC io_support.cpp raw_cgns.cpp)
target_link_libraries(io_test_support PUBLIC flapwing::io flapwing_test_main flapwing_cgns)

flapwing_add_test(NAME io_case_read SOURCES test_read_raw.cpp test_plot3d.cpp
                  LIBS io_test_support LABELS unit)
flapwing_add_test(NAME io_case_write SOURCES test_case_roundtrip.cpp
                  LIBS io_test_support LABELS unit)
flapwing_add_test(NAME io_bad_inputs SOURCES test_bad_inputs.cpp
                  LIBS io_test_support LABELS unit)
flapwing_add_test(NAME io_solution_writer SOURCES test_solution_writer.cpp
                  LIBS io_test_support LABELS unit)
flapwing_add_test(NAME io_checkpoint SOURCES test_checkpoint.cpp
                  LIBS io_test_support flapwing_hdf5 LABELS unit)

# ParaView's own reader on our output, where ParaView (pvpython) is installed.
find_program(FLAPWING_PVPYTHON pvpython)
set(FLAPWING_PARAVIEW_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/../../tools/check_paraview.py)
if(FLAPWING_PVPYTHON AND EXISTS ${FLAPWING_PARAVIEW_CHECK})
  flapwing_add_test(NAME io_paraview SOURCES test_paraview.cpp LIBS io_test_support
                    LABELS regression)
  target_compile_definitions(io_paraview PRIVATE FLAPWING_PVPYTHON="${FLAPWING_PVPYTHON}"
                             FLAPWING_PARAVIEW_CHECK="${FLAPWING_PARAVIEW_CHECK}")
endif()

# A second process holding a solution file open (as ParaView does) must not stop the writer.
add_executable(io_hdf5_holder hdf5_holder.cpp)
target_link_libraries(io_hdf5_holder PRIVATE flapwing_hdf5)
target_compile_definitions(io_solution_writer PRIVATE
                           FLAPWING_HDF5_HOLDER="$<TARGET_FILE:io_hdf5_holder>")
add_dependencies(io_solution_writer io_hdf5_holder)
