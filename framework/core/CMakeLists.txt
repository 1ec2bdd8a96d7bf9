add_library(ves_core SHARED
  src/rng.cpp src/entity.cpp src/ray_grid.cpp src/ray_fan.cpp src/physics.cpp src/world.cpp)
target_include_directories(ves_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_include_directories(ves_core PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(ves_core PUBLIC ves_open PRIVATE ${BULLET_LIBRARIES})
# sqrt without errno, so the per-entity angle loop vectorises (ray_fan.cpp).
set_source_files_properties(src/ray_fan.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
