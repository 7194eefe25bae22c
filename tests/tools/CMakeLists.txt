flapwing_add_test(NAME tools_case_builder SOURCES test_case_builder.cpp LIBS flapwing_tools
                  LABELS unit)
