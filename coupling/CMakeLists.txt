# flapwing::coupling — the whole program: case set-up, time loop, outputs, restart.
add_library(flapwing_coupling setup.cpp flow_setup.cpp outputs.cpp history.cpp run.cpp
            transfer.cpp accelerator.cpp relaxation.cpp iqn_ils.cpp wing_beam.cpp
            wing_coupling.cpp profile_report.cpp periodic.cpp output_schedule.cpp stop.cpp
            prefix_lock.cpp)
add_library(flapwing::coupling ALIAS flapwing_coupling)
target_link_libraries(flapwing_coupling PUBLIC flapwing::io flapwing::solver flapwing::mesh
                      flapwing::beam flapwing_beam_case Eigen3::Eigen flapwing_root)

add_executable(flapwing main.cpp)
target_link_libraries(flapwing PRIVATE flapwing::coupling CLI11::CLI11)
install(TARGETS flapwing)
