flapwing_add_test(NAME mesh_wing_grid SOURCES test_wing_grid.cpp LIBS flapwing::mesh
                  LABELS unit verification)
flapwing_add_test(NAME mesh_wing_gcl SOURCES test_gcl.cpp LIBS flapwing::mesh
                  LABELS unit verification)
flapwing_add_test(NAME mesh_wing_rbf SOURCES test_rbf.cpp LIBS flapwing::mesh
                  LABELS unit verification)
flapwing_add_test(NAME mesh_wing_connect SOURCES test_connect.cpp LIBS flapwing::mesh
                  LABELS unit)
