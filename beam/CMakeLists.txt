# beam: co-rotational 3D beam with restrained warping.
add_library(flapwing_beam
  rotation.cpp
  section.cpp
  local_beam.cpp
  corotational_beam.cpp
  consistent_inertia.cpp
  banded.cpp
  structure.cpp
  statics.cpp
  path_following.cpp
  time_function.cpp
  hht.cpp
  modal.cpp
)
add_library(flapwing::beam ALIAS flapwing_beam)
target_link_libraries(flapwing_beam PUBLIC flapwing_root Eigen3::Eigen)

# Case files and drivers of the standalone app (TOML through toml++).
add_library(flapwing_beam_case case.cpp case_toml.cpp case_geometry.cpp case_output.cpp case_run.cpp)
target_link_libraries(flapwing_beam_case PUBLIC flapwing_beam tomlplusplus::tomlplusplus)

add_executable(flapwing-beam main.cpp)
target_link_libraries(flapwing-beam PRIVATE flapwing_beam_case CLI11::CLI11)

# Benchmark of one HHT step of the 39-element wing beam (not a test).
add_executable(flapwing-bench-beam ${PROJECT_SOURCE_DIR}/tools/bench_beam.cpp)
target_link_libraries(flapwing-bench-beam PRIVATE flapwing_beam)
