ves_add_plugin(actuators SOURCES src/holonomic.cpp src/differential_drive.cpp src/motion.cpp)
