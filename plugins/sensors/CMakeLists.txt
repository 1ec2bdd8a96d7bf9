ves_add_plugin(sensors SOURCES
  src/colour.cpp src/sonar_ring.cpp src/ray_proximity.cpp src/colour_detector.cpp
  src/hold_sensor.cpp src/perimeter_sensor.cpp src/sense_while.cpp src/positioning.cpp)
