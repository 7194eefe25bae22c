# solver: layer 1 of the flow solver -- header-only point functions (gas model, inviscid and
# viscous fluxes, Weiss-Smith preconditioning, preconditioned Roe flux, flux Jacobians, MUSCL
# reconstruction, boundary ghost states). See solver/README.md.
add_library(flapwing_solver INTERFACE)
target_link_libraries(flapwing_solver INTERFACE flapwing_root Eigen3::Eigen)
add_library(flapwing::solver ALIAS flapwing_solver)
