add_subdirectory(ves)
