flapwing_add_test(NAME mesh_topology SOURCES test_topology.cpp LIBS flapwing::mesh LABELS unit)
flapwing_add_test(NAME mesh_halo SOURCES test_halo.cpp LIBS flapwing::mesh LABELS unit
                  RANKS 1 2 3 4)
flapwing_add_test(NAME mesh_profile SOURCES test_profile.cpp LIBS flapwing::mesh LABELS unit)
flapwing_add_test(NAME mesh_agree SOURCES test_agree.cpp LIBS flapwing::mesh LABELS unit
                  RANKS 1 2 3)
