cmake_minimum_required(VERSION 3.25)
project(flapwing VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Fluid-structure interaction of flexible flapping wings")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLAPWING_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLAPWING_NATIVE "Optimise for the build machine (-march=native)" OFF)
option(FLAPWING_TESTS "Build the test suite" ON)

add_compile_options(-Wall -Wextra)
# Math functions need not set errno (nothing reads it): sqrt becomes one instruction instead of
# an instruction plus a branch to the library call for negative arguments. Results are the same
# (IEEE sqrt either way); no value-changing optimisation (unlike -ffast-math).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-fno-math-errno)
endif()
# GCC 12 reports false -Wrestrict positives inside libstdc++ for string concatenation at -O2/-O3
# (GCC bug 105329); they are not in our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(FLAPWING_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FLAPWING_NATIVE)
  add_compile_options(-march=native)
endif()

# ---- Dependencies: Debian 12 packages only -------------------------------------------------
find_package(MPI REQUIRED COMPONENTS C)
# We use the C API from C++; keep the deprecated C++ bindings out.
add_compile_definitions(OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)

# Debian's CGNS 3.4 links the *serial* HDF5 (libhdf5_serial); use exactly that one.
find_path(FLAPWING_HDF5_INCLUDE hdf5.h PATHS /usr/include/hdf5/serial NO_DEFAULT_PATH)
find_path(FLAPWING_HDF5_INCLUDE hdf5.h)
find_library(FLAPWING_HDF5_LIB NAMES hdf5_serial hdf5)
if(NOT FLAPWING_HDF5_INCLUDE OR NOT FLAPWING_HDF5_LIB)
  message(FATAL_ERROR "serial HDF5 not found: apt-get install libhdf5-dev")
endif()
add_library(flapwing_hdf5 INTERFACE)
target_include_directories(flapwing_hdf5 SYSTEM INTERFACE ${FLAPWING_HDF5_INCLUDE})
target_link_libraries(flapwing_hdf5 INTERFACE ${FLAPWING_HDF5_LIB})

find_path(FLAPWING_CGNS_INCLUDE cgnslib.h)
find_library(FLAPWING_CGNS_LIB cgns)
if(NOT FLAPWING_CGNS_INCLUDE OR NOT FLAPWING_CGNS_LIB)
  message(FATAL_ERROR "CGNS not found: apt-get install libcgns-dev")
endif()
add_library(flapwing_cgns INTERFACE)
target_include_directories(flapwing_cgns SYSTEM INTERFACE ${FLAPWING_CGNS_INCLUDE})
target_link_libraries(flapwing_cgns INTERFACE ${FLAPWING_CGNS_LIB} flapwing_hdf5)

# Every module includes headers as "module/file.hpp" from the repository root.
add_library(flapwing_root INTERFACE)
target_include_directories(flapwing_root INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
configure_file(tools/version.hpp.in ${PROJECT_BINARY_DIR}/flapwing_version.hpp @ONLY)

# ---- Modules: folder = namespace = target ----------------------------------------------------
add_subdirectory(mesh)
add_subdirectory(io)
add_subdirectory(beam)
add_subdirectory(solver)
add_subdirectory(coupling)
add_subdirectory(tools)

# ---- Tests -----------------------------------------------------------------------------------
if(FLAPWING_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  set(FLAPWING_MPIEXEC_ENV
      "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  # flapwing_add_test(NAME <name> SOURCES <src...> LIBS <targets...> LABELS <labels...>
  #                   [RANKS <n...>])
  # Without RANKS the test runs as one plain process; with RANKS it is registered once per rank
  # count through mpiexec (--oversubscribe, root allowed) and never runs beside another MPI test.
  function(flapwing_add_test)
    cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS;RANKS" ${ARGN})
    add_executable(${T_NAME} ${T_SOURCES})
    target_link_libraries(${T_NAME} PRIVATE flapwing_test_main ${T_LIBS})
    if(NOT T_RANKS)
      add_test(NAME ${T_NAME} COMMAND ${T_NAME})
      set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}"
                           ENVIRONMENT "${FLAPWING_MPIEXEC_ENV}")
    else()
      foreach(np IN LISTS T_RANKS)
        add_test(NAME ${T_NAME}_np${np}
                 COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
                         $<TARGET_FILE:${T_NAME}>)
        set_tests_properties(${T_NAME}_np${np} PROPERTIES LABELS "${T_LABELS};mpi"
                             ENVIRONMENT "${FLAPWING_MPIEXEC_ENV}" RESOURCE_LOCK mpi
                             PROCESSORS ${np})
      endforeach()
    endif()
  endfunction()
  add_subdirectory(tests)
endif()
