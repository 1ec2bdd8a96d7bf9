add_library(ves_core SHARED
  src/rng.cpp src/entity.cpp src/ray_grid.cpp src/ray_fan.cpp src/physics.cpp src/physics_regions.cpp src/physics_checkpoint.cpp src/world.cpp src/point_index.cpp)
target_include_directories(ves_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_include_directories(ves_core PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(ves_core PUBLIC ves_open PRIVATE ${BULLET_LIBRARIES})
# sqrt without errno and float compares that may not trap, so the per-entity
# loops of ray_fan.cpp vectorise (VES never enables floating-point traps).
set_source_files_properties(src/ray_fan.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
