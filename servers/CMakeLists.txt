add_subdirectory(ves)
add_subdirectory(explorer)
add_subdirectory(conductor)
