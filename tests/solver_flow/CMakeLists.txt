flapwing_add_test(NAME flow_free_stream SOURCES test_free_stream.cpp LIBS flapwing::solver
                  LABELS verification RANKS 1 3)
flapwing_add_test(NAME flow_cavity SOURCES test_cavity.cpp LIBS flapwing::solver
                  LABELS verification)
