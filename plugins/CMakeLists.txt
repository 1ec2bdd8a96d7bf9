add_subdirectory(construction)
add_subdirectory(sensors)
add_subdirectory(algorithms)
