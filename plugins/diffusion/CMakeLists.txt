ves_add_plugin(diffusion SOURCES
  src/diffusion_world.cpp src/proximity_ring.cpp src/diffusion_controller.cpp)
