# The `python` controller: CPython embedded through pybind11 (Debian's
# python3 and python3-numpy). host.py is compiled into the module.
find_package(Python3 COMPONENTS Interpreter Development.Embed REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/src/host.py VES_HOST_SOURCE)
configure_file(src/host_source.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/host_source.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS src/host.py)
ves_add_plugin(python SOURCES src/interpreter.cpp src/field_arrays.cpp src/python_controller.cpp
               ${CMAKE_CURRENT_BINARY_DIR}/host_source.cpp
               LIBRARIES pybind11::embed ${CMAKE_DL_LIBS})
target_compile_definitions(python PRIVATE VES_PYTHON_EXECUTABLE="${Python3_EXECUTABLE}")
