# io: CGNS case files, CGNS time-series solution output and HDF5 checkpoints. Only this module
# includes cgnslib.h / hdf5.h.
set(FLAPWING_IO_SOURCES
    atomic_file.cpp
    cgns_file.cpp
    cgns_bc.cpp
    cgns_ranges.cpp
    cgns_read.cpp
    cgns_read_bc.cpp
    cgns_read_conn.cpp
    cgns_write_parts.cpp
    cgns_write.cpp
    series_file.cpp
    solution_series.cpp
    solution_writer.cpp
    surface_writer.cpp
    h5_file.cpp
    checkpoint.cpp
    file_series.cpp
    settings.cpp
    settings_schema.cpp)

add_library(flapwing_io ${FLAPWING_IO_SOURCES})
add_library(flapwing::io ALIAS flapwing_io)
target_link_libraries(flapwing_io PUBLIC flapwing::mesh flapwing_root PRIVATE flapwing_cgns
                      flapwing_hdf5)
# Settings: TOML through toml++.
target_link_libraries(flapwing_io PUBLIC tomlplusplus::tomlplusplus)
