# Construction types shared by the world, the algorithms and users' plugins.
add_library(ves_construction SHARED src/shape.cpp src/perimeter_follower.cpp src/build_order.cpp)
target_include_directories(ves_construction PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(ves_construction PUBLIC ves_plugin ves_core)

ves_add_plugin(construction SOURCES src/construction_world.cpp src/devices.cpp src/construction_spec.cpp src/shape_spec.cpp src/placement.cpp LIBRARIES ves_construction)
