add_subdirectory(construction)
add_subdirectory(sensors)
add_subdirectory(algorithms)
add_subdirectory(diffusion)
