# The camera sensor. It does not link the render library: it opens it with
# dlopen when a camera is made (eye_library.cpp), so modules loaded by every
# worker unit pull in no OpenSceneGraph or OSMesa.
ves_add_plugin(camera SOURCES src/camera_sensor.cpp src/eye_library.cpp ../sensors/src/colour.cpp ../sensors/src/sense_while.cpp LIBRARIES ves_open dl)
target_include_directories(camera PRIVATE $<TARGET_PROPERTY:ves_render,INTERFACE_INCLUDE_DIRECTORIES>)
add_dependencies(camera ves_render)
