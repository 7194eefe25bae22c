flapwing_add_test(NAME beam_element_unit SOURCES test_element.cpp LIBS flapwing::beam LABELS unit)
flapwing_add_test(NAME beam_statics_verification SOURCES test_statics.cpp LIBS flapwing::beam
                  LABELS verification)
