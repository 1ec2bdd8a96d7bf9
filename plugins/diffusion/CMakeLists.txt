ves_add_plugin(diffusion SOURCES
  src/scatter.cpp src/diffusion_world.cpp src/proximity_ring.cpp src/diffusion_controller.cpp)
