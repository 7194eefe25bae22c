flapwing_add_test(NAME beam_element_unit SOURCES test_element.cpp LIBS flapwing::beam LABELS unit)
flapwing_add_test(NAME beam_statics_verification SOURCES test_statics.cpp LIBS flapwing::beam
                  LABELS verification)
flapwing_add_test(NAME beam_modal_verification SOURCES test_modal.cpp LIBS flapwing::beam
                  LABELS verification)
flapwing_add_test(NAME beam_torsion_verification SOURCES test_torsion.cpp LIBS flapwing::beam
                  LABELS verification)
flapwing_add_test(NAME beam_dynamics_verification SOURCES test_dynamics.cpp LIBS flapwing::beam
                  LABELS verification)
flapwing_add_test(NAME beam_plate_verification SOURCES test_plate.cpp LIBS flapwing::beam
                  LABELS verification)
flapwing_add_test(NAME beam_case_unit SOURCES test_case.cpp LIBS flapwing_beam_case LABELS unit)
flapwing_add_test(NAME beam_section_unit SOURCES test_section.cpp LIBS flapwing::beam LABELS unit)
flapwing_add_test(NAME beam_frame_verification SOURCES test_frame.cpp LIBS flapwing::beam
                  LABELS verification)
flapwing_add_test(NAME beam_consistent_inertia_unit SOURCES test_consistent_inertia.cpp
                  LIBS flapwing::beam LABELS unit)
flapwing_add_test(NAME beam_consistent_dynamics_verification SOURCES test_consistent_dynamics.cpp
                  LIBS flapwing::beam LABELS verification)
flapwing_add_test(NAME beam_damping_verification SOURCES test_damping.cpp LIBS flapwing::beam
                  LABELS verification)
flapwing_add_test(NAME beam_wing_damping_unit SOURCES test_wing_beam_damping.cpp
                  LIBS flapwing::coupling LABELS unit)
flapwing_add_test(NAME beam_case_statics_verification SOURCES test_case_statics.cpp
                  LIBS flapwing_beam_case LABELS verification)
flapwing_add_test(NAME beam_case_dynamics_verification SOURCES test_case_dynamics.cpp
                  LIBS flapwing_beam_case LABELS verification)
