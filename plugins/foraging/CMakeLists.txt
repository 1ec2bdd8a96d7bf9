ves_add_plugin(foraging SOURCES
  src/world_parts.cpp src/food_field.cpp src/foraging_world.cpp src/device_fields.cpp src/light_sensor.cpp
  src/ground_sensor.cpp src/item_sensor.cpp src/rab_sensor.cpp src/rab_actuator.cpp src/leds_actuator.cpp
  src/foraging_controller.cpp src/message_medium.cpp src/wheel_turning.cpp)
target_include_directories(foraging PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
