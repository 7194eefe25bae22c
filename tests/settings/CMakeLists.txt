# Settings tests build only settings.cpp (io's CGNS/HDF5 parts are not needed).
add_library(flapwing_settings_only STATIC ${PROJECT_SOURCE_DIR}/io/settings.cpp
            ${PROJECT_SOURCE_DIR}/io/settings_schema.cpp)
target_link_libraries(flapwing_settings_only PUBLIC flapwing_root tomlplusplus::tomlplusplus)
flapwing_add_test(NAME io_settings SOURCES test_settings.cpp LIBS flapwing_settings_only
                  LABELS unit)
