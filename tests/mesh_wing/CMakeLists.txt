flapwing_add_test(NAME mesh_wing_grid SOURCES test_wing_grid.cpp LIBS flapwing::mesh
                  LABELS unit verification)
flapwing_add_test(NAME mesh_wing_gcl SOURCES test_gcl.cpp LIBS flapwing::mesh
                  LABELS unit verification)
flapwing_add_test(NAME mesh_wing_rbf SOURCES test_rbf.cpp LIBS flapwing::mesh
                  LABELS unit verification)
flapwing_add_test(NAME mesh_wing_connect SOURCES test_connect.cpp LIBS flapwing::mesh
                  LABELS unit)
flapwing_add_test(NAME mesh_wing_case SOURCES test_wing_case.cpp
                  LIBS flapwing::mesh flapwing::io LABELS unit)
add_dependencies(mesh_wing_case flapwing-wing-grid)
flapwing_add_test(NAME mesh_wing_motion SOURCES test_motion_grid.cpp LIBS flapwing::mesh
                  LABELS unit verification)
flapwing_add_test(NAME mesh_wing_wall_geometry SOURCES test_wall_geometry.cpp LIBS flapwing::mesh
                  LABELS unit verification)
flapwing_add_test(NAME mesh_wing_co_grid SOURCES test_wing_co_grid.cpp LIBS flapwing::mesh
                  LABELS unit verification)
