# beam: co-rotational 3D beam with restrained warping (issue 3).
add_library(flapwing_beam
  rotation.cpp
  section.cpp
  local_beam.cpp
  corotational_beam.cpp
  banded.cpp
  structure.cpp
  statics.cpp
  hht.cpp
  modal.cpp
)
add_library(flapwing::beam ALIAS flapwing_beam)
target_link_libraries(flapwing_beam PUBLIC flapwing_root Eigen3::Eigen)
