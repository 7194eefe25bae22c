# solver: layer 1 point functions (header-only) + layers 2-4 (block sweeps, boundary plumbing,
# AF-ADI, pseudo-time iterations).
add_library(flapwing_solver residual.cpp boundary.cpp af_adi.cpp anderson.cpp flow_config.cpp
                flow_solver.cpp loads.cpp output_fields.cpp)
target_link_libraries(flapwing_solver PUBLIC flapwing_root flapwing::mesh Eigen3::Eigen)
add_library(flapwing::solver ALIAS flapwing_solver)
