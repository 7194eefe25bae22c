flapwing_add_test(NAME io_settings SOURCES test_settings.cpp LIBS flapwing::io LABELS unit)
